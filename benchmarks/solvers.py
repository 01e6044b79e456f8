"""Which installed solver is fastest on planc's formulas (this sets solvers.PREFERENCE).

    python benchmarks/solvers.py > benchmarks/records/solvers.txt

Paper-style random scenes (generate.random_scene) at three Table I rows, the first SEEDS
whose start and goal are free (others are answered by the presolve without a solver),
plus hard small-box scenes; solved in-process through the runner (encode, solve,
decode, validate) by every installed solver; mean seconds per instance, end to end.
Pipe solvers start one process per instance, as `planc --solve` does.
"""

from __future__ import annotations

import statistics
import time

from _common import ROOT  # noqa: F401 - puts this checkout first on sys.path

from smtlib_planner.planner.path import blocked_reason
from smtlib_planner.planner.runner import run
from smtlib_planner.scene.generate import random_scene, small_boxes_scene
from smtlib_planner.solvers.registry import get_solver

ROWS = [((40, 40, 40), 8, 10), ((160, 160, 160), 32, 12), ((640, 640, 640), 128, 14)]
SEEDS = 10
SOLVERS = ["yices", "z3", "cvc5", "pysmt-yices", "pysmt-z3", "pysmt-cvc5", "grid"]


def main() -> None:
    adapters = [get_solver(n) for n in SOLVERS]
    adapters = [a for a in adapters if a.available()]
    print(f"# mean seconds per instance over {SEEDS} seeds (end to end, in-process runner)")
    print("| row | " + " | ".join(a.name for a in adapters) + " |")
    print("|---|" + "---|" * len(adapters))
    rows = [(f"{space[0]}^3 M={m} N={n}", _free(space, m, n)) for space, m, n in ROWS]
    rows.append(("small boxes 320^3 M=256 N=16", [small_boxes_scene(320, 256, 16, s) for s in range(SEEDS)]))
    for label, scenes in rows:
        cells = []
        for adapter in adapters:
            times = []
            for scene in scenes:
                t0 = time.perf_counter()
                try:
                    run(scene, adapter, timeout=60)
                except Exception as exc:  # a refused scene (grid too large) or a failure
                    times = []
                    cells.append(type(exc).__name__)
                    break
                times.append(time.perf_counter() - t0)
            if times:
                cells.append(f"{statistics.mean(times):.4f}")
        print(f"| {label} | " + " | ".join(cells) + " |")


def _free(space: tuple[int, int, int], m: int, n: int) -> list[object]:
    """The first SEEDS scenes of a row whose start and goal lie outside every zone."""
    out = []
    seed = 0
    while len(out) < SEEDS:
        scene = random_scene(space, m, n, seed)
        if blocked_reason(scene) is None:
            out.append(scene)
        seed += 1
    return out


if __name__ == "__main__":
    main()
