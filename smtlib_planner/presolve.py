"""Answers found before a solver is asked; each is as final as a solver's, and reported
as a presolve (``"presolve": "blocked" | "direct"`` in the result).

- ``blocked``: the start or goal lies in a clearance zone, so no path exists (`unsat`);
- ``direct``: a path with one segment per axis on which the start and goal differ, the
  axes in some order, is clear: a path of at most ``dim`` segments and the least L1 length
  there is (`sat`).  It is re-checked by `path.violations` like any solver's path.

Nothing here proves `unsat` beyond ``blocked``: every other proof comes from a solver.
On the paper's random scenes a direct path answers most reachable instances of the
rows with few obstacles (`benchmarks/presolve.txt`), which is where a solver's round trip
costs more than the search.
"""

from __future__ import annotations

import itertools

from .path import Point, _hits, _zones, blocked_reason, length
from .scene import Num, Scene

__all__ = ["blocked_reason", "direct_path", "presolve"]


def presolve(scene: Scene, direct: bool = True) -> tuple[str, str | list[Point]] | None:
    """("unsat", why) when the start or goal is blocked, ("sat", path) for a direct path
    (with `direct`), else None: a solver must answer."""
    zones = _zones(scene)
    reason = blocked_reason(scene, zones)
    if reason is not None:
        return "unsat", reason
    path = _direct(scene, zones) if direct else None
    return None if path is None else ("sat", path)


def direct_path(scene: Scene) -> list[Point] | None:
    """A clear path from start to goal moving along each differing axis once, or None."""
    zones = _zones(scene)
    if _hits(scene.start, scene.start, zones) or _hits(scene.goal, scene.goal, zones):
        return None
    return _direct(scene, zones)


def _direct(scene: Scene, zones: list[tuple[list[Num], list[Num]]]) -> list[Point] | None:
    """`direct_path` where start and goal are known to be clear of `zones`.

    Tries the axis orders in turn; a segment shared by several orders is tested once.
    Only paths within N segments and within L are returned."""
    start, goal = tuple(scene.start), tuple(scene.goal)
    moving = [k for k in range(scene.dim) if start[k] != goal[k]]
    if len(moving) > scene.segments:
        return None
    if scene.max_length is not None and length([start, goal]) > scene.max_length:  # the L1 distance
        return None
    clear: dict[tuple[Point, int], bool] = {}  # (from, axis) -> the move to the goal's value is clear
    for order in itertools.permutations(moving):
        point, path = start, [start]
        for k in order:
            nxt = (*point[:k], goal[k], *point[k + 1 :])
            ok = clear.get((point, k))
            if ok is None:
                ok = clear[(point, k)] = not _hits(point, nxt, zones)
            if not ok:
                break
            point = nxt
            path.append(point)
        else:
            return path
    return None
