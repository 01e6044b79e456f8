"""OMPL 2.0's RRTConnect on planc's scenes: the sampling-based peer of the benchmarks.

The robot is a point in [0, W] x [0, L] (x [0, H]); a state is valid when it lies in no
open clearance zone (lo - d, hi + d), planc's own clearance rule; motions are checked by
OMPL at a resolution of d / 4 (at most 1/1000 of the space).  RRTConnect finds paths of
straight segments in any direction, with no limit on their number, so it answers a
different question than planc's (at most N axis-parallel segments): a path it finds may
exist where planc proves none within N, and when it finds nothing it proves nothing.
Every path it returns is re-checked here exactly (each straight segment against each
open zone, by slab clipping), independently of OMPL's sampled check.

`pip install 'planc[ompl]'` (the ompl wheel); imported only here, lazily.
"""

from __future__ import annotations

import importlib.util
import itertools
import time
from collections.abc import Sequence
from typing import Any, NamedTuple

from ..errors import SolverUnavailable
from ..scene.model import Scene
from ..smt.zones import zones

Point = tuple[float, ...]


class PeerAnswer(NamedTuple):
    found: bool
    path: list[Point] | None
    seconds: float
    valid: bool  # the exact re-check of a found path (True when nothing was found)
    status: int = 0  # OMPL's PlannerStatus (e.g. 1 invalid start: inside an obstacle's zone)


def available() -> bool:
    return importlib.util.find_spec("ompl") is not None


def segment_hits_zone(
    p: Sequence[float], q: Sequence[float], lo: Sequence[float], hi: Sequence[float]
) -> bool:
    """Whether the closed segment p -> q meets the open box (lo, hi): clip t in [0, 1]
    against each axis' open slab."""
    t0, t1 = 0.0, 1.0
    for a, b, low, high in zip(p, q, lo, hi, strict=True):
        step = b - a
        if step == 0:
            if not low < a < high:
                return False
            continue
        u, v = (low - a) / step, (high - a) / step
        if u > v:
            u, v = v, u
        t0, t1 = max(t0, u), min(t1, v)
        if t0 >= t1:  # the open slabs leave no common t (touching is allowed)
            return False
    return t0 < t1


def path_is_clear(scene: Scene, path: Sequence[Point]) -> bool:
    boxes = [([float(v) for v in lo], [float(v) for v in hi]) for lo, hi in zones(scene)]
    inside = all(0 <= v <= float(w) for p in path for v, w in zip(p, scene.space, strict=True))
    ends = _close(path[0], scene.start) and _close(path[-1], scene.goal)
    clear = not any(segment_hits_zone(p, q, lo, hi) for p, q in itertools.pairwise(path) for lo, hi in boxes)
    return inside and ends and clear


def _close(p: Point, q: Sequence[Any]) -> bool:
    return all(abs(a - float(b)) <= 1e-9 * max(1.0, abs(a)) for a, b in zip(p, q, strict=True))


def plan(scene: Scene, budget: float, seed: int | None = None) -> PeerAnswer:
    """RRTConnect from start to goal within `budget` seconds; the path is simplified."""
    if not available():
        raise SolverUnavailable("peer ompl is not installed (pip install 'planc[ompl]')")
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    if seed is not None:
        ou.RNG.setSeed(seed)
    dim = scene.dim
    boxes = [([float(v) for v in lo], [float(v) for v in hi]) for lo, hi in zones(scene)]
    space = ob.RealVectorStateSpace(dim)
    bounds = ob.RealVectorBounds(dim)
    for k, w in enumerate(scene.space):
        bounds.setLow(k, 0.0)
        bounds.setHigh(k, float(w))
    space.setBounds(bounds)
    setup = og.SimpleSetup(space)

    def valid(state: Any) -> bool:
        q = [state[k] for k in range(dim)]
        return not any(all(lo[k] < q[k] < hi[k] for k in range(dim)) for lo, hi in boxes)

    setup.setStateValidityChecker(valid)
    start, goal = space.allocState(), space.allocState()
    for k in range(dim):
        start[k] = float(scene.start[k])
        goal[k] = float(scene.goal[k])
    setup.setStartAndGoalStates(start, goal)
    info = setup.getSpaceInformation()
    extent = max(float(w) for w in scene.space) or 1.0
    step = float(scene.clearance) / 4 if scene.clearance > 0 else extent / 1000
    info.setStateValidityCheckingResolution(min(step / extent, 0.001))
    setup.setPlanner(og.RRTConnect(info))
    t0 = time.perf_counter()
    status = int(setup.solve(budget).getStatus().value)
    found = bool(setup.haveExactSolutionPath())
    path = None
    if found:
        setup.simplifySolution()
        solution = setup.getSolutionPath()
        path = [tuple(solution.getState(i)[k] for k in range(dim)) for i in range(solution.getStateCount())]
    seconds = time.perf_counter() - t0
    del setup, info, space, bounds, start, goal  # release OMPL's objects before the next plan
    return PeerAnswer(found, path, seconds, path_is_clear(scene, path) if path else True, status)
