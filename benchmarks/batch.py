"""How the benchmark harness should run a solver: a process per scene, a long-lived
session, or yices in-process. Side by side on the same scenes, interleaved per scene.

    python benchmarks/batch.py [ROWS] [SEEDS]     (default rows below, 40 seeds)

Prints, per Table I row, the mean end-to-end seconds per instance (presolve, encode,
solve, decode, check) of each way, and the ratio to a process per scene.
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
from smtlib_planner.solvers import batch_solver, get_solver

ROWS = "10:2:6,20:4:8,40:16:10,80:32:12,160:64:14,320:128:14,640:256:16,640:512:18"


class Coarse:
    """The session as it was first written: a write (and flush) per 512 assertions."""

    def __init__(self, adapter):  # type: ignore[no-untyped-def]
        self.adapter = adapter
        self.name = adapter.name

    def prepare(self, job):  # type: ignore[no-untyped-def]
        self.adapter.prepare(job)

    def check(self, job, timeout):  # type: ignore[no-untyped-def]
        before, session.FLUSH_EVERY = session.FLUSH_EVERY, 512
        try:
            return self.adapter.check(job, timeout)
        finally:
            session.FLUSH_EVERY = before


def main() -> None:
    rows = parse_rows(sys.argv[1] if len(sys.argv) > 1 else ROWS)
    seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    ways = {
        "process per scene": get_solver("yices"),
        "session": batch_solver("yices"),
        "session, 512 assertions a write": Coarse(batch_solver("yices")),
        "in-process libyices": get_solver("yices-lib"),
    }
    for adapter in ways.values():  # start the session, load the library
        run(random_scene((10, 10, 10), 2, 6, 0, clearance=1), adapter, presolve=False)
    print(f"yices, {seeds} seeds per row, mean s per instance end to end (ratio to a process per scene)")
    print("| W | M | N | " + " | ".join(ways) + " |")
    print("|---|---|---|" + "---|" * len(ways))
    for w, m, n in rows:
        times: dict[str, list[float]] = {k: [] for k in ways}
        for seed in range(seeds):
            scene = random_scene((w, w, w), m, n, seed, clearance=1)
            statuses = set()
            for name, adapter in ways.items():
                t0 = time.perf_counter()
                statuses.add(run(scene, adapter).status)
                times[name].append(time.perf_counter() - t0)
            assert len(statuses) == 1, (w, m, n, seed, statuses)
        base = statistics.mean(times["process per scene"])
        cells = []
        for name in ways:
            mean = statistics.mean(times[name])
            cells.append(f"{mean:.4f} ({mean / base:.2f})")
        print(f"| {w} | {m} | {n} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main()
