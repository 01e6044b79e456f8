"""How many segments beyond its own fewest a robot of a MAPF scenario needs (`AGENT_MARGIN`).

    python benchmarks/fleet_margin.py [MAPS] [--agents 8,16] [--margins 1,2,3,4,6] [--timeout S] \
        > benchmarks/records/fleet-margin.md

For each map and K, the first K problems of its `-random-1.scen` as robots, each with N its
own fewest + margin; planc's default plan (in a child process), its status and wall-clock
seconds, `-` past the timeout (the whole call). Too few segments make the joint problem
unsat (robots cannot wait or step aside); too many make the formula larger.
"""

from __future__ import annotations

import time

from _common import bounded, mapf_arguments, mapf_scenarios

import smtlib_planner as planc
from smtlib_planner.cli import importer
from smtlib_planner.errors import SolverError


def _plan(scene: object) -> tuple[str, float] | None:
    t0 = time.perf_counter()
    try:
        return planc.plan(scene).status, time.perf_counter() - t0
    except SolverError:
        return None


def main() -> None:
    args = mapf_arguments(__doc__.splitlines()[0], "8,16")
    margins = [int(v) for v in args.margins.split(",")]
    print("| map | K | " + " | ".join(f"+{m}" for m in margins) + " |")
    print("|---|---|" + "---|" * len(margins))
    for name, k, _, make in mapf_scenarios(args):
        cells = []
        for margin in margins:
            importer.AGENT_MARGIN = margin
            answered = bounded(_plan, (make(),), args.timeout)
            cells.append("-" if answered is None else f"{answered[0]} {answered[1]:.2f} s")
        print(f"| {name} | {k} | " + " | ".join(cells) + " |", flush=True)
    print()
    print(f"Each plan bounded by {args.timeout:g} s of wall clock; `-`: past it.")


if __name__ == "__main__":
    main()
