"""Several robots: the lazy and full strategies side by side, to a first plan.

    python benchmarks/fleet_strategy.py [MAPS] [--agents 8,16] [--timeout S] \
        > benchmarks/records/fleet-strategy.md

Per map and K (the first K problems of its `-random-1.scen`, `planc import --agents`):
`planc.plan(scene, strategy=...)` in a child process stopped at the timeout, wall clock,
full then lazy, two rounds (the better of two). `-` is a timeout.
"""

from __future__ import annotations

import time
from typing import Any

from _common import bounded, mapf_arguments, mapf_scenarios

import smtlib_planner as planc
from smtlib_planner.errors import SolverError


def _plan(scene: Any, strategy: str) -> float | None:
    t0 = time.perf_counter()
    try:
        planc.plan(scene, strategy=strategy)
    except SolverError:
        return None
    return time.perf_counter() - t0


def main() -> None:
    args = mapf_arguments(__doc__.splitlines()[0], "8,16")
    print("| map | K | full s | lazy s | lazy / full |")
    print("|---|---|---|---|---|")
    totals = {"full": 0.0, "lazy": 0.0}
    for name, k, _, make in mapf_scenarios(args):
        scene = make()
        best: dict[str, float] = {}
        for _ in range(2):
            for strategy in ("full", "lazy"):
                took = bounded(_plan, (scene, strategy), args.timeout)
                best[strategy] = min(best.get(strategy, args.timeout), args.timeout if took is None else took)
        for strategy in totals:
            totals[strategy] += best[strategy]
        shown = {s: "-" if v >= args.timeout else f"{v:.2f}" for s, v in best.items()}
        print(
            f"| {name} | {k} | {shown['full']} | {shown['lazy']} | {best['lazy'] / best['full']:.2f} |",
            flush=True,
        )
    print(
        f"| total | | {totals['full']:.1f} | {totals['lazy']:.1f} | {totals['lazy'] / totals['full']:.2f} |"
    )
    print()
    print(f"A timeout counts as {args.timeout:g} s.")


if __name__ == "__main__":
    main()
