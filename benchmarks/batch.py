"""How the benchmark harness should run a solver: a process per scene, a long-lived
session, or yices in-process. Side by side on the same scenes, interleaved per scene.

    python benchmarks/batch.py [ROWS] [SEEDS]     (default rows below, 40 seeds)

Prints, per Table I row, the mean end-to-end seconds per instance (presolve, encode,
solve, decode, check) of each way, and the ratio to a process per scene.
"""

from __future__ import annotations

import sys

from _common import Patched, side_by_side, warm

from smtlib_planner import session
from smtlib_planner.bench import parse_rows
from smtlib_planner.generate import random_scene
from smtlib_planner.solvers import batch_solver, get_solver

ROWS = "10:2:6,20:4:8,40:16:10,80:32:12,160:64:14,320:128:14,640:256:16,640:512:18"


def main() -> None:
    rows = parse_rows(sys.argv[1] if len(sys.argv) > 1 else ROWS)
    seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    ways = {
        "process per scene": get_solver("yices"),
        "session": batch_solver("yices"),
        # the session as it was first written: a write (and flush) per 512 assertions
        "session, 512 assertions a write": Patched(batch_solver("yices"), session, "FLUSH_EVERY", 512),
        "in-process libyices": get_solver("yices-lib"),
    }
    warm(ways)  # start the session, load the library
    print(f"yices, {seeds} seeds per row, mean s per instance end to end (ratio to a process per scene)")
    print("| W | M | N | " + " | ".join(ways) + " |")
    print("|---|---|---|" + "---|" * len(ways))
    for w, m, n in rows:
        scenes = (random_scene((w, w, w), m, n, seed, clearance=1) for seed in range(seeds))
        cells = side_by_side(ways, scenes, presolve=True, alternate=False)
        print(f"| {w} | {m} | {n} | {cells} |", flush=True)


if __name__ == "__main__":
    main()
