"""Smooth a checked path: each right-angle turn becomes a quarter circle (the paper's Fig. 2).

The arc at corner p between a segment along unit axis u (arriving) and one along v
(leaving) has radius r, starts at p - r u, ends at p + r v and is centred at
p - r u + r v.  r is the clearance d, shrunk so arcs never overlap: at most half of a
segment with turns at both ends, at most all of the first or last segment.

Why it cannot touch an obstacle: every point of the arc lies in the square with corners
p - r u, p and p + r v, within L-infinity distance r (1 - 1/sqrt 2) < 0.3 r of the
corner's two segments, and those keep L-infinity distance d from every obstacle (they
stay out of the open clearance zones).  So the arc keeps at least d - 0.3 r >= 0.7 d.
`clearance` measures what the smoothed path actually keeps, as a certified lower bound
on the Euclidean distance to the nearest obstacle (which is never below the L-infinity
one): exact on straight pieces, sampled on arcs with the sampling error subtracted.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction
from typing import Any, NamedTuple

from ..numbers import Num, exact, json_number
from ..scene.model import Scene
from .reports import keyed

Point = tuple[Num, ...]
SAMPLES = 512  # per arc: the bound is the sampled least distance minus (pi / 4) r / SAMPLES


class Arc(NamedTuple):
    corner: Point
    center: Point
    radius: Num
    start: Point
    end: Point


@keyed
class Smoothed(NamedTuple):
    """The smoothing report: an arc at each turn, what the smoothed path keeps and its length."""

    arcs: tuple[Arc, ...]
    clearance: float  # lower bound on the distance to the nearest obstacle (inf if none)
    length: float  # Euclidean length of the smoothed path

    def to_dict(self, number: Any = json_number) -> dict[str, Any]:
        return {
            "arcs": [
                {
                    "corner": [number(v) for v in a.corner],
                    "center": [number(v) for v in a.center],
                    "radius": number(a.radius),
                    "start": [number(v) for v in a.start],
                    "end": [number(v) for v in a.end],
                }
                for a in self.arcs
            ],
            "clearance": None if math.isinf(self.clearance) else round(self.clearance, 9),
            "length": round(self.length, 9),
        }

    @classmethod
    def from_dict(cls, data: Any) -> Smoothed:
        """The report that `to_dict` printed as `data` (exact where the text is)."""

        def point(values: Any) -> Point:
            return tuple(exact(Fraction(str(v))) for v in values)

        arcs = tuple(
            Arc(point(a["corner"]), point(a["center"]), exact(Fraction(str(a["radius"]))), point(a["start"]),
                point(a["end"]))
            for a in data.get("arcs") or ()
        )  # fmt: skip
        clearance = data.get("clearance")
        return cls(arcs, math.inf if clearance is None else float(clearance), float(data.get("length", 0)))


def _direction(a: Point, b: Point) -> tuple[int, int]:
    """(axis, sign) of the axis-parallel segment a -> b."""
    axes = [k for k in range(len(a)) if a[k] != b[k]]
    if len(axes) != 1:
        raise ValueError(f"not an axis-parallel segment: {a} -> {b}")
    k = axes[0]
    return k, 1 if b[k] > a[k] else -1


def _along(p: Point, axis: int, step: Num) -> Point:
    q = list(p)
    q[axis] = exact(Fraction(q[axis]) + Fraction(step))
    return tuple(q)


def arcs(path: Sequence[Point], clearance: Num) -> list[Arc]:
    """The arcs at the turns of `path` (vertices with consecutive ones differing in one
    coordinate); a reversal (a 180 degree turn) keeps its corner, as does d = 0."""
    return list(_arcs_at(path, clearance).values())


def _arcs_at(path: Sequence[Point], clearance: Num) -> dict[int, Arc]:
    """The arcs by the index of their corner vertex."""
    n = len(path) - 1
    if n < 2 or clearance <= 0:
        return {}
    dirs = [_direction(path[i], path[i + 1]) for i in range(n)]
    lengths = [abs(Fraction(path[i + 1][k]) - Fraction(path[i][k])) for i, (k, _) in enumerate(dirs)]
    turns = [dirs[i - 1][0] != dirs[i][0] for i in range(1, n)]  # at vertex i = 1..n-1

    def room(seg: int) -> Fraction:
        """How much of segment `seg` one of its arcs may use."""
        both = (seg > 0 and turns[seg - 1]) and (seg < n - 1 and turns[seg])
        return lengths[seg] / 2 if both else lengths[seg]

    out = {}
    for i in range(1, n):
        if not turns[i - 1]:
            continue
        r = min(Fraction(clearance), room(i - 1), room(i))
        (ku, su), (kv, sv) = dirs[i - 1], dirs[i]
        p = path[i]
        start = _along(p, ku, -su * r)
        end = _along(p, kv, sv * r)
        out[i] = Arc(p, _along(start, kv, sv * r), exact(r), start, end)
    return out


def _segment_distance(a: Sequence[float], b: Sequence[float], lo: Any, hi: Any) -> float:
    """Exact Euclidean distance from an axis-parallel segment to the nearest box: per
    axis the gap between two intervals (on all axes but one, a point's coordinate)."""
    import numpy as np

    s0, s1 = np.minimum(a, b), np.maximum(a, b)
    gap = np.maximum(np.maximum(lo - s1, 0.0), s0 - hi)
    return float(np.sqrt((gap * gap).sum(axis=1)).min())


def arc_points(center: Sequence[Any], start: Sequence[Any], end: Sequence[Any], samples: int) -> Any:
    """`samples` + 1 points along the quarter circle from `start` to `end` about
    `center`, as a (samples + 1, dim) float array."""
    import numpy as np

    c = np.array([float(v) for v in center])
    s = np.array([float(v) for v in start]) - c
    e = np.array([float(v) for v in end]) - c
    t = np.linspace(0.0, math.pi / 2, samples + 1)[:, None]
    return c + np.cos(t) * s + np.sin(t) * e


def _arc_distance(arc: Arc, samples: int, lo: Any, hi: Any) -> float:
    """A lower bound on the distance from the arc to the nearest box: the least over
    `samples` + 1 points, minus half the arc length between two (distance is
    1-Lipschitz)."""
    import numpy as np

    points = arc_points(arc.center, arc.start, arc.end, samples)
    gap = np.maximum(np.maximum(lo[None] - points[:, None], 0.0), points[:, None] - hi[None])
    near = float(np.sqrt((gap * gap).sum(axis=2)).min())
    return max(near - (math.pi / 4) * float(arc.radius) / samples, 0.0)


def pieces(path: Sequence[Point], at: dict[int, Arc]) -> list[tuple[str, Any]]:
    """The smoothed path in order: ("line", (a, b)) and ("arc", Arc) pieces."""
    out: list[tuple[str, Any]] = []
    current: Point = path[0]
    if len(path) == 1:  # start = goal: the path is one point
        return [("line", (current, current))]
    for i in range(1, len(path) - 1):
        arc = at.get(i)
        if arc is None:
            out.append(("line", (current, path[i])))
            current = path[i]
            continue
        if arc.start != current:
            out.append(("line", (current, arc.start)))
        out.append(("arc", arc))
        current = arc.end
    if current != path[-1]:
        out.append(("line", (current, path[-1])))
    return out


def smooth(scene: Scene, path: Sequence[Point], samples: int = SAMPLES) -> Smoothed:
    """Arcs at the turns of a checked path, its length and the clearance it keeps."""
    import numpy as np

    at = _arcs_at(path, scene.clearance)
    lo = np.array([[float(v) for v in b.lo] for b in scene.obstacles]).reshape(-1, scene.dim)
    hi = np.array([[float(v) for v in b.hi] for b in scene.obstacles]).reshape(-1, scene.dim)
    clearance = math.inf
    length = 0.0
    for kind, piece in pieces(path, at):
        if kind == "line":
            a, b = ([float(v) for v in q] for q in piece)
            length += math.dist(a, b)
            if len(lo):
                clearance = min(clearance, _segment_distance(a, b, lo, hi))
        else:
            length += math.pi / 2 * float(piece.radius)
            if len(lo):
                clearance = min(clearance, _arc_distance(piece, samples, lo, hi))
    return Smoothed(tuple(at.values()), clearance, length)
