"""How many segments beyond its own fewest a robot of a MAPF scenario needs (`AGENT_MARGIN`).

    python benchmarks/fleet_margin.py [MAPS] [--agents 8,16] [--margins 1,2,3,4,6] [--timeout S] \
        > benchmarks/records/fleet-margin.md

For each map and K, the first K problems of its `-random-1.scen` as robots, each with N its
own fewest + margin; planc's default plan (in a child process), its status and wall-clock
seconds, `-` past the timeout (the whole call). Too few segments make the joint problem
unsat (robots cannot wait or step aside); too many make the formula larger.
"""

from __future__ import annotations

import argparse
import time

from _common import bounded, maps_folder

import smtlib_planner as planc
from smtlib_planner.cli import importer
from smtlib_planner.errors import SolverError
from smtlib_planner.scene.maps import read_map

MAPS = ("maze-32-32-4", "empty-48-48", "random-64-64-20", "room-64-64-16", "warehouse-20-40-10-2-1")


def _plan(scene: object) -> tuple[str, float] | None:
    t0 = time.perf_counter()
    try:
        return planc.plan(scene).status, time.perf_counter() - t0
    except SolverError:
        return None


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("maps", nargs="?", help="the Moving AI maps' folder (PLANC_MAPS, else scenes/maps)")
    parser.add_argument("--agents", default="8,16")
    parser.add_argument("--margins", default="1,2,3,4,6")
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("--maps", dest="names", default=",".join(MAPS))
    args = parser.parse_args()
    folder = maps_folder([args.maps] if args.maps else [])
    margins = [int(v) for v in args.margins.split(",")]
    print("| map | K | " + " | ".join(f"+{m}" for m in margins) + " |")
    print("|---|---|" + "---|" * len(margins))
    for name in args.names.split(","):
        path, scen = folder / f"{name}.map", folder / f"{name}-random-1.scen"
        if not path.exists() or not scen.exists():
            continue
        grid = read_map(str(path))
        for k in (int(v) for v in args.agents.split(",")):
            cells = []
            for margin in margins:
                importer.AGENT_MARGIN = margin
                scene, _ = importer.agents_scene(str(path), grid, str(scen), 0, k)
                answered = bounded(_plan, (scene,), args.timeout)
                cells.append("-" if answered is None else f"{answered[0]} {answered[1]:.2f} s")
            print(f"| {name} | {k} | " + " | ".join(cells) + " |", flush=True)
    print()
    print(f"Each plan bounded by {args.timeout:g} s of wall clock; `-`: past it.")


if __name__ == "__main__":
    main()
