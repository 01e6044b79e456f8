"""Experiment: seed the lazy strategy (policy hit) with the zones around the grid planner's
path on the large maps' hardest sat problems (yices), grid time included.

    python benchmarks/lazy_seed.py > benchmarks/records/lazy_seed.txt
"""

from __future__ import annotations

import itertools
import time
from pathlib import Path

from _common import ROOT
from strategies import hardest

from smtlib_planner.planner import lazy
from smtlib_planner.planner.path import decode
from smtlib_planner.scene.model import Scene
from smtlib_planner.smt.encode import SHARED, scale_of
from smtlib_planner.solvers.base import Job
from smtlib_planner.solvers.grid import solve_grid
from smtlib_planner.solvers.registry import incremental_solver


def run(scene: Scene, grow: int) -> tuple[str, float, float, int, int]:
    t0 = time.perf_counter()
    grid = solve_grid(scene)
    grid_seconds = time.perf_counter() - t0
    options = SHARED._replace(scale=scale_of(scene))
    loader = lazy.Loader(scene, options, "hit")
    zones = loader.zones
    job = Job(scene._replace(obstacles=()), options)
    solver = incremental_solver("yices", job)
    assert solver is not None
    seed = set().union(*(zones.hit(route) for route in lazy.routes(scene)))
    for p, q in itertools.pairwise(grid.path or []):  # the zones within `grow` of its segments
        mask = zones.real.copy()
        for axis in range(scene.dim):
            lo, hi = min(p[axis], q[axis]) - grow, max(p[axis], q[axis]) + grow
            mask &= (zones.hi[:, axis] > lo) & (zones.lo[:, axis] < hi)
        seed |= set(mask.nonzero()[0].tolist())
    nodes, rounds = loader._add(seed), 0
    while True:
        answer = solver.ask([], nodes, [], None)
        rounds += 1
        if answer.status != "sat":
            break
        more = loader.more(decode(job.problem, answer.values), "yices")
        if more is None:
            break
        nodes = more
    solver.close()
    return answer.status, grid_seconds, time.perf_counter() - t0, rounds, len(loader.active)


def main() -> None:
    folder = ROOT.parent / "shared" / "maps"
    print("| map | N | grow | status | grid s | total s | rounds | obstacles |")
    print("|---|---:|---:|---|---:|---:|---:|---:|")
    for name in ("orz900d", "Boston_0_256", "lak303d"):
        scene, k = hardest(Path(folder), name)
        for grow in (1, 3, 8):
            status, g, total, rounds, used = run(scene._replace(segments=k), grow)
            print(
                f"| {name} | {k} | {grow} | {status} | {g:.2f} | {total:.2f} | {rounds} | {used:,} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
