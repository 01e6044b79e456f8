"""An exact planner for tiny integer scenes, sharing no code with planc's encoder.

It walks every integer point of the space.  A move runs along one axis between two
integer points and is legal when every half-integer sample point along it lies outside
every open clearance box: the boxes' faces sit on integers, so a closed segment between
integer points enters an open box exactly when one of those samples does.
"""

from __future__ import annotations

import itertools
from fractions import Fraction

INF = float("inf")


def _inside(point, boxes) -> bool:
    return any(all(lo < p < hi for p, lo, hi in zip(point, blo, bhi, strict=True)) for blo, bhi in boxes)


def _open_boxes(scene):
    d = scene.clearance
    return [(tuple(v - d for v in b.lo), tuple(v + d for v in b.hi)) for b in scene.obstacles]


def _moves(p, space, boxes):
    """(q, length) for every legal straight move from integer point p."""
    for axis in range(len(p)):
        for step in (1, -1):
            q = list(p)
            while True:
                nxt = q[axis] + step
                if not 0 <= nxt <= space[axis]:
                    break
                mid = list(q)
                mid[axis] = Fraction(q[axis] + nxt, 2)
                q[axis] = nxt
                if _inside(mid, boxes) or _inside(q, boxes):
                    break
                yield tuple(q), abs(nxt - p[axis])


def shortest_within(scene, segments: int | None = None) -> tuple[int | None, float]:
    """(fewest segments, shortest length using at most N segments); (None, inf) when none."""
    n = scene.segments if segments is None else segments
    boxes = _open_boxes(scene)
    start, goal = tuple(scene.start), tuple(scene.goal)
    if _inside(start, boxes) or _inside(goal, boxes):
        return None, INF
    points = list(itertools.product(*(range(int(w) + 1) for w in scene.space)))
    moves = {p: list(_moves(p, scene.space, boxes)) for p in points if not _inside(p, boxes)}
    best = {start: 0}
    fewest = 0 if start == goal else None
    for k in range(1, n + 1):
        nxt = dict(best)
        for p, dist in best.items():
            for q, length in moves[p]:
                if dist + length < nxt.get(q, INF):
                    nxt[q] = dist + length
        best = nxt
        if fewest is None and goal in best:
            fewest = k
    return fewest, best.get(goal, INF)


def feasible(scene) -> bool:
    fewest, length = shortest_within(scene)
    if fewest is None:
        return False
    return scene.max_length is None or length <= scene.max_length
