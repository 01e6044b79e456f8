"""`--explain` against the plain unsat answer: seconds, questions and set sizes, for both
shrinks (and, on the dense 3D scenes, grown from the lazy strategy's active set), on the
unreachable instances of Table I rows and on dense 3D scenes (yices, in-process API
calls, side by side in one run).  "presolved": unsat because the start or goal lies in a
clearance zone, which is most of Table I's unreachable instances.

    python benchmarks/explain.py > benchmarks/records/explain.md
"""

from __future__ import annotations

import statistics
import time

from _common import ROOT  # noqa: F401 - puts this checkout first on the path

from smtlib_planner import api
from smtlib_planner.planner.explain import SHRINKS, explain
from smtlib_planner.planner.options import incremental_for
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


def explained(scene, shrink, start=None):
    t0 = time.perf_counter()
    adapter = get_solver(SOLVER)
    found = explain(scene, adapter, form=incremental_for(adapter), shrink=shrink, start=start)
    assert found is not None
    return found, time.perf_counter() - t0


LAZY_START = "deletion, grown from the lazy set"


def row(label, scenes, from_lazy=False):
    """One line per way of explaining: means over `scenes`, which are all unsat."""
    ways = [*SHRINKS, LAZY_START] if from_lazy else list(SHRINKS)
    plain, presolved = [], 0
    times, checks, candidates, sizes = ({w: [] for w in ways} for _ in range(4))
    for scene in scenes:
        result, seconds = timed(scene)
        assert result.status == "unsat"
        presolved += result.presolve is not None
        plain.append(seconds)
        for way in ways:
            if way == LAZY_START:
                lazy = api.plan(scene, solver=SOLVER, strategy="lazy", presolve=False)
                found, seconds = explained(scene, "deletion", lazy.support)
            else:
                found, seconds = explained(scene, way)
            times[way].append(seconds)
            blocking, report = found
            checks[way].append(report.checks)
            candidates[way].append(report.candidates)
            sizes[way].append(len(blocking))
    mean = statistics.mean
    for way in ways:
        print(
            f"| {label} | {len(scenes)} ({presolved} presolved) | {way} | {mean(plain):.4f} "
            f"| {mean(times[way]):.4f} | {mean(times[way]) / mean(plain):.2f} "
            f"| {mean(checks[way]):.1f} | {mean(candidates[way]):.1f} "
            f"| {mean(sizes[way]):.2f} ({min(sizes[way])}-{max(sizes[way])}) |",
            flush=True,
        )


def main() -> None:
    print("| instances | unsat | way | plain unsat s (mean) | explain s (mean, after it) | ratio | questions "
          "| grown set | blocking set (min-max) |")  # fmt: skip
    print("|---|---|---|---:|---:|---:|---:|---:|---:|")
    for w, m, n in ROWS:
        scenes = [random_scene((w, w), m, n, seed) for seed in range(SEEDS)]
        unsat = [s for s in scenes if api.plan(s, solver=SOLVER).status == "unsat"]
        row(f"Table I W={w} M={m} N={n}", unsat)
    for side, boxes, n, seed in DENSE:
        row(f"3D {side}^3, {boxes:,} boxes, N={n}", [small_boxes_scene(side, boxes, n, seed)], from_lazy=True)


if __name__ == "__main__":
    main()
