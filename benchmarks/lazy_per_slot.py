"""Experiment: the lazy strategy loading formula (5) per (slot, zone) instead of per zone
for every slot: a zone that slot j of a candidate path meets joins slots j - w .. j + w
only (w = 0, 1, 2; "all" is planc's way, every slot).  Each slot's formula (5) is built
for it alone (no work for the other slots).  Stair encoding, `hit`, yices, the hardest
problem of three large Moving AI maps at k and k - 1; medians of ROUNDS interleaved runs
against planc's `solve_lazy` (`hit`, every slot, the same computation as "all" without
this script's bookkeeping).

    python benchmarks/lazy_per_slot.py [MAPS_DIR] > benchmarks/records/lazy_per_slot.txt
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

from _common import ROOT
from strategies import hardest

from smtlib_planner.planner.lazy import Zones, solve_lazy
from smtlib_planner.scene.model import Scene, Zone
from smtlib_planner.smt.encode import EncodeOptions, scale_of
from smtlib_planner.smt.formula import Node
from smtlib_planner.smt.zones import zones
from smtlib_planner.solvers.base import Job
from smtlib_planner.solvers.registry import incremental_solver

ROUNDS = 3


def zone_list(scene: Scene, indices: set[int]) -> list[Zone]:
    """The zones of the obstacles `indices` as the encoder writes them (an int scene)."""
    return zones(scene._replace(obstacles=tuple(scene.obstacles[i] for i in sorted(indices))))


def solve(scene: Scene, window: int | None) -> tuple[str, int, int]:
    """Status, rounds and (slot, zone) pairs loaded; `window` None loads every slot."""
    import numpy as np

    options = EncodeOptions("stair", scale=scale_of(scene))
    zones = Zones(scene, 1)
    job = Job(scene._replace(obstacles=()), options)
    solver = incremental_solver("yices", job, None)
    assert solver is not None
    slots = scene.segments + 1
    active: list[set[int]] = [set() for _ in range(slots)]

    def nodes_for(pairs: list[tuple[int, int]]) -> list[Node]:
        by_slot: dict[int, set[int]] = {}
        for j, z in pairs:
            if z not in active[j]:
                active[j].add(z)
                by_slot.setdefault(j, set()).add(z)
        vertices = job.problem.vertices  # slot j + 1's formula (5), built for that slot alone
        return [
            ("clears", vertices[j], vertices[j + 1], "o", tuple(zone_list(scene, zs)))
            for j, zs in by_slot.items()
        ]

    nodes = nodes_for([(j, z) for z in zones.on_routes(scene) for j in range(slots)])
    rounds = 0
    while True:
        answer = solver.ask([], nodes, [], None)
        rounds += 1
        if answer.status != "sat":
            break
        o = answer.values["o"]
        points = [tuple(answer.values[name] - o for name in v) for v in job.problem.vertices]
        pairs = []
        for j in range(slots):
            span = range(slots) if window is None else range(max(0, j - window), min(slots, j + window + 1))
            for z in np.flatnonzero(zones.met(points[j], points[j + 1])).tolist():
                pairs += [(i, z) for i in span]
        if not pairs:
            break
        nodes = nodes_for(pairs)
    solver.close()
    return answer.status, rounds, sum(map(len, active))


def main() -> None:
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT.parent / "shared" / "maps"
    runs = {
        "solve_lazy": lambda s: solve_lazy(s, "yices", policy="hit", options=EncodeOptions("stair")),
        "all": lambda s: solve(s, None),
        "window 2": lambda s: solve(s, 2),
        "window 0": lambda s: solve(s, 0),
    }
    for name in ("lak303d", "Boston_0_256", "orz900d"):
        scene, k = hardest(folder, name)
        for n in (k, k - 1):
            variant = scene._replace(segments=n)
            times: dict[str, list[float]] = {key: [] for key in runs}
            for _ in range(ROUNDS):  # interleaved
                for key, run in runs.items():
                    t0 = time.perf_counter()
                    run(variant)
                    times[key].append(time.perf_counter() - t0)
            medians = {key: statistics.median(values) for key, values in times.items()}
            base = medians["solve_lazy"]
            cells = ", ".join(f"{key} {m:.2f} s ({m / base:.2f}x)" for key, m in medians.items())
            print(f"{name} N={n}: {cells}", flush=True)


if __name__ == "__main__":
    main()
