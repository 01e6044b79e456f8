"""Several robots: the lazy and full strategies side by side, to a first plan.

    python benchmarks/fleet_strategy.py [MAPS] [--agents 8,16] [--timeout S] \
        > benchmarks/records/fleet-strategy.md

Per map and K (the first K problems of its `-random-1.scen`, `planc import --agents`):
`planc.plan(scene, strategy=...)` in a child process stopped at the timeout, wall clock,
full then lazy, two rounds (the better of two). `-` is a timeout.
"""

from __future__ import annotations

import argparse
import time
from typing import Any

from _common import bounded, maps_folder

import smtlib_planner as planc
from smtlib_planner.cli.importer import agents_scene
from smtlib_planner.errors import SolverError
from smtlib_planner.scene.maps import read_map

MAPS = ("maze-32-32-4", "empty-48-48", "random-64-64-20", "room-64-64-16", "warehouse-20-40-10-2-1")


def _plan(scene: Any, strategy: str) -> float | None:
    t0 = time.perf_counter()
    try:
        planc.plan(scene, strategy=strategy)
    except SolverError:
        return None
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("maps", nargs="?", help="the Moving AI maps' folder (PLANC_MAPS, else scenes/maps)")
    parser.add_argument("--agents", default="8,16")
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("--maps", dest="names", default=",".join(MAPS))
    args = parser.parse_args()
    folder = maps_folder([args.maps] if args.maps else [])
    print("| map | K | full s | lazy s | lazy / full |")
    print("|---|---|---|---|---|")
    totals = {"full": 0.0, "lazy": 0.0}
    for name in args.names.split(","):
        path, scen = folder / f"{name}.map", folder / f"{name}-random-1.scen"
        if not path.exists() or not scen.exists():
            continue
        grid = read_map(str(path))
        for k in (int(v) for v in args.agents.split(",")):
            scene, _ = agents_scene(str(path), grid, str(scen), 0, k)
            best: dict[str, float] = {}
            for _ in range(2):
                for strategy in ("full", "lazy"):
                    took = bounded(_plan, (scene, strategy), args.timeout)
                    best[strategy] = min(
                        best.get(strategy, args.timeout), args.timeout if took is None else took
                    )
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
