"""Answers found before a solver is asked; each is as final as a solver's, and reported
as a presolve (``"presolve": "blocked" | "direct" | "detour"`` in the result).

- ``blocked``: the start or goal lies in a clearance zone, so no path exists (`unsat`);
- ``direct``: a path with one segment per axis on which the start and goal differ, the
  axes in some order, is clear: a path of at most ``dim`` segments and the least L1 length
  there is (`sat`); else one detour first (`_detour`, a bounded search).  Either path is
  re-checked by `path.violations` like any solver's path.

Nothing here proves `unsat` beyond ``blocked``: every other proof comes from a solver.
On the paper's random scenes a direct path answers most reachable instances of the
rows with few obstacles (`benchmarks/records/presolve.txt`), which is where a solver's round trip
costs more than the search.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import NamedTuple

from ..numbers import Num
from ..scene.model import Point, Scene, Zone
from .path import blocked_reason, hits, length


class Presolved(NamedTuple):
    """An answer without a solver: unsat, "blocked", and the `reason`; or sat, "direct"
    or "detour", and the `path`."""

    status: str
    kind: str
    reason: str | None = None
    path: list[Point] | None = None


def presolve(scene: Scene, direct: bool = True) -> Presolved | None:
    """`Presolved("unsat", "blocked", why)` when the start or goal is blocked; with
    `direct`, `Presolved("sat", "direct" or "detour", path)` when such a path is clear;
    else None: a solver must answer."""
    zones = scene.zones()
    reason = blocked_reason(scene, zones)
    if reason is not None:
        return Presolved("unsat", "blocked", reason=reason)
    if not direct:
        return None
    path = _direct(scene, zones)
    if path is not None:
        return Presolved("sat", "direct", path=path)
    path = _detour(scene, zones)
    return None if path is None else Presolved("sat", "detour", path=path)


def direct_path(scene: Scene) -> list[Point] | None:
    """A clear path from start to goal moving along each differing axis once, or None."""
    zones = scene.zones()
    if hits(scene.start, scene.start, zones) or hits(scene.goal, scene.goal, zones):
        return None
    return _direct(scene, zones)


def _direct(scene: Scene, zones: Sequence[Zone]) -> list[Point] | None:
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
                ok = clear[(point, k)] = not hits(point, nxt, zones)
            if not ok:
                break
            point = nxt
            path.append(point)
        else:
            return path
    return None


DETOUR_CHECKS = 48  # segment tests `_detour` may spend before leaving the scene to a solver


def _detour(scene: Scene, zones: Sequence[Zone]) -> list[Point] | None:
    """A clear path that first moves along one axis to a candidate coordinate (a face of a
    zone, a wall, the goal's), then takes a direct path: one segment more than `_direct`
    at most.  Nearest candidates first; gives up after `DETOUR_CHECKS` segment tests, so it
    costs little where it fails (many obstacles), and a solver decides."""
    start, goal = tuple(scene.start), tuple(scene.goal)
    if scene.segments < 2:
        return None
    checks = 0
    for k in range(scene.dim):
        values: set[Num] = {0, scene.space[k], goal[k]}
        values.update(v for lo, hi in zones for v in (lo[k], hi[k]) if 0 <= v <= scene.space[k])
        values.discard(start[k])
        for value in sorted(values, key=lambda v: _gap(v, start[k])):
            if checks >= DETOUR_CHECKS:
                return None
            step = _gap(value, start[k])
            if scene.max_length is not None and step > scene.max_length:
                continue
            via = (*start[:k], value, *start[k + 1 :])
            checks += 1
            if hits(start, via, zones):
                continue
            left = None if scene.max_length is None else scene.max_length - step
            rest = _direct(scene._replace(start=via, segments=scene.segments - 1, max_length=left), zones)
            checks += 2 * scene.dim
            if rest is not None:
                return [start, *rest]
    return None


def _gap(a: Num, b: Num) -> Num:
    return a - b if a >= b else b - a
