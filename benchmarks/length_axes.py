"""Formula (6) with a length variable per segment and axis (now) or per segment (before),
side by side on the same scenes.

    python benchmarks/length_axes.py > benchmarks/length_axes.txt

1. "no path of length L* - 1" (L* from the exact grid planner) on the first 20 scenes of
   160^3, M = 8, N = 10 with start and goal free, yices, a process per question.
2. --minimize length (fresh, grid hint) on the same scenes, yices.
"""

from __future__ import annotations

import statistics
import time

from _common import ROOT  # noqa: F401 - puts this checkout on the path

from smtlib_planner import encode
from smtlib_planner.generate import random_scene
from smtlib_planner.grid import solve_grid
from smtlib_planner.optimize import minimize
from smtlib_planner.path import blocked_reason
from smtlib_planner.runner import run
from smtlib_planner.solvers import Job, get_solver


def timed(fn, per_axis: bool):  # type: ignore[no-untyped-def]
    encode.LENGTH_PER_AXIS = per_axis
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def main() -> None:
    adapter = get_solver("yices")
    scenes = [random_scene((160, 160, 160), 8, 10, seed) for seed in range(60)]
    scenes = [s for s in scenes if blocked_reason(s) is None][:20]
    print("| scene | L* | proof, per segment s | per axis s | --minimize length, per segment | per axis |")
    print("|---|---|---|---|---|---|")
    proofs: dict[bool, list[float]] = {False: [], True: []}
    searches: dict[bool, list[float]] = {False: [], True: []}
    for scene in scenes:
        best = solve_grid(scene._replace(max_length=10**9)).length
        assert best is not None
        hard = scene._replace(max_length=best - 1)

        def decide(s):  # type: ignore[no-untyped-def]
            return run(s, adapter, Job(s), timeout=300)

        for per_axis in (False, True):
            result, seconds = timed(lambda hard=hard: decide(hard), per_axis)
            assert result.status == "unsat"
            proofs[per_axis].append(seconds)
        for per_axis in (False, True):
            result, seconds = timed(lambda scene=scene: minimize(scene, ["length"], decide), per_axis)
            assert result.extra["minimize"]["length"]["value"] == best
            searches[per_axis].append(seconds)
        cells = [f"{proofs[False][-1]:.3f}", f"{proofs[True][-1]:.3f}"]
        cells += [f"{searches[False][-1]:.3f}", f"{searches[True][-1]:.3f}"]
        print(f"| {scene.name} | {best} | " + " | ".join(cells) + " |", flush=True)
    encode.LENGTH_PER_AXIS = True
    for label, table in (("proofs", proofs), ("--minimize length", searches)):
        before, now = statistics.mean(table[False]), statistics.mean(table[True])
        print(f"\n{label}: mean {before:.3f} s per segment, {now:.3f} s per axis ({before / now:.0f}x)")


if __name__ == "__main__":
    main()
