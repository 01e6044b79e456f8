"""`--minimize` against one plain solve, per solver, fresh and incremental, on paper-style scenes.

    python benchmarks/minimize.py [--scenes K] [SOLVER ...] > benchmarks/records/minimize.txt

100 scenes of the Table I row 160^3, M = 8, N = 10 (generate.random_scene seeds 0..99);
presolved scenes (start or goal in a zone) take no solver time and are left out.  Per
scene: one plain solve (a solver process, runner.run), then --minimize segments and
--minimize length, each fresh (a new solve per question) and incremental (one solver
kept open, check-sat-assuming); length also fresh without the grid planner's hint (a
plain binary search), one after the other so machine drift cancels.  Mean seconds,
and the ratio of the means to the plain solve.  --scenes K: the first K scenes only.
"""

from __future__ import annotations

import statistics
import sys
import time

from _common import ROOT  # noqa: F401 - puts this checkout first on sys.path

from smtlib_planner.planner.decider import Decider
from smtlib_planner.planner.optimize import minimize
from smtlib_planner.planner.path import blocked_reason
from smtlib_planner.planner.runner import run
from smtlib_planner.scene.generate import random_scene
from smtlib_planner.solvers.base import Job
from smtlib_planner.solvers.registry import get_solver

SEEDS = 100
ARGS = sys.argv[1:]
LIMIT = int(ARGS[ARGS.index("--scenes") + 1]) if "--scenes" in ARGS else None
SOLVERS = [a for i, a in enumerate(ARGS) if a != "--scenes" and (i == 0 or ARGS[i - 1] != "--scenes")]
SOLVERS = SOLVERS or ["yices", "z3"]
KEYS = (
    "segments fresh",
    "segments incremental",
    "length fresh, no hint",
    "length fresh",
    "length incremental",
)


def main() -> None:
    scenes = [random_scene((160, 160, 160), 8, 10, seed) for seed in range(SEEDS)]
    scenes = [s for s in scenes if blocked_reason(s) is None][:LIMIT]
    print(f"# {len(scenes)} of {SEEDS} scenes (160^3, M=8, N=10) with start and goal free; mean seconds")
    print("| solver | plain solve | " + " | ".join(KEYS) + " |")
    print("|---|---|" + "---|" * len(KEYS))
    for name in SOLVERS:
        adapter = get_solver(name)

        def decide(s, adapter=adapter):  # type: ignore[no-untyped-def]
            return run(s, adapter, Job(s), timeout=120)

        times: dict[str, list[float]] = {}
        for scene in scenes:
            t0 = time.perf_counter()
            decide(scene)
            times.setdefault("plain", []).append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            plain_search = minimize(scene, ["length"], decide, hints=False)
            times.setdefault("length fresh, no hint", []).append(time.perf_counter() - t0)
            for goal in ("segments", "length"):
                t0 = time.perf_counter()
                fresh = minimize(scene, [goal], decide)
                times.setdefault(f"{goal} fresh", []).append(time.perf_counter() - t0)
                form = get_solver(name).incremental
                if form is None or not form.available():
                    continue
                t0 = time.perf_counter()
                with Decider(scene, [goal], form, timeout=120) as incremental:
                    again = minimize(scene, [goal], incremental)
                times.setdefault(f"{goal} incremental", []).append(time.perf_counter() - t0)
                if fresh.status == "sat":  # every way finds the same optimum
                    assert fresh.extra["minimize"][goal]["value"] == again.extra["minimize"][goal]["value"]
                    if goal == "length":
                        value = fresh.extra["minimize"][goal]["value"]
                        assert value == plain_search.extra["minimize"][goal]["value"]
        plain = statistics.mean(times["plain"])
        cells = [f"{plain:.4f}"]
        for key in KEYS:
            mean = statistics.mean(times[key]) if key in times else None
            cells.append(f"{mean:.4f} ({mean / plain:.1f}x)" if mean is not None else "-")
        print(f"| {name} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main()
