"""`--minimize` against one plain solve, per solver, on paper-style scenes.

    python benchmarks/minimize.py [SOLVER ...] > benchmarks/minimize.txt

100 scenes of the Table I row 160^3, M = 8, N = 10 (generate.random_scene seeds 0..99);
the mean time of one plain solve, of --minimize segments and of --minimize length,
in-process (runner.run per decision), and their ratios.  Presolved scenes (start or
goal in a zone) take no solver time and are left out.
"""

from __future__ import annotations

import statistics
import sys
import time

from _common import ROOT  # noqa: F401 - puts this checkout first on sys.path

from smtlib_planner.generate import random_scene
from smtlib_planner.optimize import minimize
from smtlib_planner.path import blocked_reason
from smtlib_planner.runner import run
from smtlib_planner.solvers import Job, get_solver

SEEDS = 100
SOLVERS = sys.argv[1:] or ["yices", "z3", "cvc5"]


def main() -> None:
    scenes = [random_scene((160, 160, 160), 8, 10, seed) for seed in range(SEEDS)]
    scenes = [s for s in scenes if blocked_reason(s) is None]
    print(f"# {len(scenes)} of {SEEDS} scenes (160^3, M=8, N=10) with start and goal free; mean seconds")
    print("| solver | plain solve | --minimize segments | ratio | --minimize length | ratio |")
    print("|---|---|---|---|---|---|")
    for name in SOLVERS:
        adapter = get_solver(name)

        def decide(s, adapter=adapter):  # type: ignore[no-untyped-def]
            return run(s, adapter, Job(s), timeout=60)

        times: dict[str, list[float]] = {"plain": [], "segments": [], "length": []}
        for scene in scenes:
            for goal in times:
                t0 = time.perf_counter()
                if goal == "plain":
                    decide(scene)
                else:
                    minimize(scene, [goal], decide)
                times[goal].append(time.perf_counter() - t0)
        plain, seg, ln = (statistics.mean(times[g]) for g in ("plain", "segments", "length"))
        print(f"| {name} | {plain:.4f} | {seg:.4f} | {seg / plain:.1f}x | {ln:.4f} | {ln / plain:.1f}x |")


if __name__ == "__main__":
    main()
