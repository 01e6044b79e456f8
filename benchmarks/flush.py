"""How often the session should flush a script into the solver: after every write (16
assertions) or once per 4 kB.  Side by side on the same scenes, interleaved per scene,
solver only (no presolve), one process.

    python benchmarks/flush.py [ROWS] [SEEDS] > benchmarks/flush.txt     (40 seeds)
"""

from __future__ import annotations

import statistics
import sys
import time

from _common import ROOT  # noqa: F401 - puts this checkout on the path

from smtlib_planner import session
from smtlib_planner.bench import parse_rows
from smtlib_planner.generate import random_scene
from smtlib_planner.runner import run
from smtlib_planner.solvers import batch_solver

ROWS = "10:2:6,20:2:6,40:16:10,160:32:12,320:128:14,640:512:18"
WAYS = {"every write": 1, "per 4 kB": 4096}


def main() -> None:
    rows = parse_rows(sys.argv[1] if len(sys.argv) > 1 else ROWS)
    seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    adapter = batch_solver("yices")
    run(random_scene((10, 10, 10), 2, 6, 0, clearance=1), adapter, presolve=False)
    print(f"yices session, {seeds} seeds per row, mean s per instance (ratio to a flush per write)")
    print("| W | M | N | " + " | ".join(WAYS) + " |")
    print("|---|---|---|" + "---|" * len(WAYS))
    for w, m, n in rows:
        times: dict[str, list[float]] = {k: [] for k in WAYS}
        for seed in range(seeds):
            scene = random_scene((w, w, w), m, n, seed, clearance=1)
            for name, size in WAYS.items() if seed % 2 else reversed(WAYS.items()):
                session.FLUSH_BYTES = size
                t0 = time.perf_counter()
                run(scene, adapter, presolve=False)
                times[name].append(time.perf_counter() - t0)
        base = statistics.mean(times["every write"])
        cells = [f"{statistics.mean(t):.4f} ({statistics.mean(t) / base:.2f})" for t in times.values()]
        print(f"| {w} | {m} | {n} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main()
