"""`--explain` against the plain unsat answer: seconds, questions and set sizes, for both
shrinks, on the unreachable instances of Table I rows and on dense 3D scenes (yices,
in-process API calls, side by side in one run).

    python benchmarks/explain.py > benchmarks/records/explain.md
"""

from __future__ import annotations

import statistics
import time

from _common import ROOT  # noqa: F401 - puts this checkout first on the path

from smtlib_planner import api
from smtlib_planner.planner.explain import SHRINKS, explain
from smtlib_planner.scene.generate import random_scene, small_boxes_scene
from smtlib_planner.solvers.registry import get_solver

ROWS = [(40, 16, 10), (80, 32, 12), (160, 64, 14), (320, 128, 16)]  # Table I: W, M, N
SEEDS = 40  # instances drawn per row; the unreachable ones are explained
DENSE = [(320, 2048, 4, 0), (640, 4096, 4, 0), (1280, 16384, 5, 0)]  # side, boxes, N, seed
SOLVER = "yices"


def timed(scene, **kwargs):
    t0 = time.perf_counter()
    result = api.plan(scene, solver=SOLVER, **kwargs)
    return result, time.perf_counter() - t0


def explained(scene, shrink):
    t0 = time.perf_counter()
    found = explain(scene, get_solver(SOLVER), shrink=shrink)
    assert found is not None
    return found, time.perf_counter() - t0


def row(label, scenes):
    plain, times, sizes, checks, candidates = [], {s: [] for s in SHRINKS}, [], {s: [] for s in SHRINKS}, []
    presolved = 0
    for scene in scenes:
        result, seconds = timed(scene)
        assert result.status == "unsat"
        presolved += result.presolve is not None
        plain.append(seconds)
        found_sets = []
        for shrink in SHRINKS:
            found, seconds = explained(scene, shrink)
            times[shrink].append(seconds)
            checks[shrink].append(found["explain"]["checks"])
            found_sets.append(len(found["blocking"]))
        sizes.append(found_sets[0])
        candidates.append(found["explain"]["candidates"])
    mean = statistics.mean
    for shrink in SHRINKS:
        print(
            f"| {label} | {len(scenes)} ({presolved} presolved) | {shrink} | {mean(plain):.4f} "
            f"| {mean(times[shrink]):.4f} | {mean(times[shrink]) / mean(plain):.1f} "
            f"| {mean(checks[shrink]):.1f} | {mean(candidates):.1f} "
            f"| {mean(sizes):.2f} ({min(sizes)}-{max(sizes)}) |",
            flush=True,
        )


def main() -> None:
    print("| instances | unsat | shrink | plain unsat s (mean) | explain s (mean) | ratio | questions "
          "| grown set | blocking set (min-max) |")  # fmt: skip
    print("|---|---|---|---:|---:|---:|---:|---:|---:|")
    for w, m, n in ROWS:
        scenes = [random_scene((w, w), m, n, seed) for seed in range(SEEDS)]
        unsat = [s for s in scenes if api.plan(s, solver=SOLVER).status == "unsat"]
        row(f"Table I W={w} M={m} N={n}", unsat)
    for side, boxes, n, seed in DENSE:
        row(f"3D {side}^3, {boxes:,} boxes, N={n}", [small_boxes_scene(side, boxes, n, seed)])


if __name__ == "__main__":
    main()
