"""How much of Table I the presolve answers, and what it costs per instance.

    python benchmarks/presolve.py [SEEDS] > benchmarks/records/presolve.txt     (default 100 seeds)

Per row: instances with the start or goal blocked, instances with both free, how many of
those yices finds reachable (on the full encoding, no presolve), how many a direct path
answers and how many a path with one detour, and the mean seconds of the presolve itself
(blocked test, path search and the path check) beside the mean solver-only time of the
instances it answers.
"""

from __future__ import annotations

import statistics
import sys
import time

from _common import ROOT  # noqa: F401 - puts this checkout on the path

from smtlib_planner.experiments.table1 import PAPER
from smtlib_planner.planner.runner import run
from smtlib_planner.scene.generate import random_scene
from smtlib_planner.solvers.registry import batch_solver


def main() -> None:
    seeds = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    adapter = batch_solver("yices")
    print(f"# {seeds} seeds per Table I row; yices on the full encoding decides reachability")
    print("| W | M | N | blocked | free | reachable | direct | detour | presolve s | solver-only s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for w, m, n, *_ in PAPER:
        blocked = free = reachable = direct = detour = 0
        presolve_times, solver_times = [], []
        for seed in range(seeds):
            scene = random_scene((w, w, w), m, n, seed, clearance=1)
            t0 = time.perf_counter()
            quick = run(scene, adapter, direct=True)
            t1 = time.perf_counter()
            full = run(scene, adapter, presolve=False)
            t2 = time.perf_counter()
            assert quick.status == full.status, (w, m, n, seed)
            if quick.presolve is not None:
                presolve_times.append(t1 - t0)
                solver_times.append(t2 - t1)
            if quick.presolve == "blocked":
                blocked += 1
                continue
            free += 1
            reachable += full.status == "sat"
            direct += quick.presolve == "direct"
            detour += quick.presolve == "detour"
        cells = [blocked, free, reachable, direct, detour]
        cells += [f"{statistics.mean(presolve_times):.6f}", f"{statistics.mean(solver_times):.4f}"]
        print(f"| {w} | {m} | {n} | " + " | ".join(map(str, cells)) + " |", flush=True)


if __name__ == "__main__":
    main()
