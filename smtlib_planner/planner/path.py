"""Model -> path, and a validator that re-checks a path against the scene.

The validator shares no code with the encoder but the definition of a clearance zone
(`Box.zone`: lo - d, hi + d): it tests whether each closed segment, seen as a box, meets
a zone by overlapping intervals, where the encoder states formula (5) as a disjunction
of "both ends on one side", and it keeps every zone (the encoder drops those inside
another).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from fractions import Fraction
from typing import TYPE_CHECKING

from ..numbers import Num, exact, show_point
from ..scene.model import Point, Scene, Zone
from ..smt.formula import Problem

if TYPE_CHECKING:
    from ..solvers.base import Answer


def decode(problem: Problem, values: Mapping[str, Num]) -> list[Point]:
    """The path vertices of a model: each variable minus the origin (divided by the
    formula's scale), repeats removed."""
    origin, k = values[problem.origin], problem.scale
    if k == 1:
        points = [tuple(exact(values[name] - origin) for name in vertex) for vertex in problem.vertices]
    else:  # the formula's numbers were the scene's times k
        points = [
            tuple(exact(Fraction(values[name] - origin) / k) for name in vertex)
            for vertex in problem.vertices
        ]
    return simplify(points)


def answer_path(problem: Problem, answer: Answer) -> list[Point]:
    """A sat answer's path: the one an adapter planned itself, else decoded from its model."""
    return simplify(answer.path) if answer.path is not None else decode(problem, answer.values)


def simplify(points: Sequence[Point]) -> list[Point]:
    """Drop repeated vertices and vertices inside a straight run in one direction."""
    out: list[Point] = []
    for p in points:
        if out and p == out[-1]:
            continue
        if len(out) >= 2 and _straight(out[-2], out[-1], p):
            out[-1] = p
            continue
        out.append(p)
    return out


def tidy(scene: Scene, path: Sequence[Point]) -> list[Point]:
    """Shortcut detours: join two vertices directly when a clear straight segment can.

    Solvers return any path within N segments, detours included; this never adds
    segments or length.
    """
    zones = scene.zones()
    out = [path[0]]
    i = 0
    while i < len(path) - 1:
        j = len(path) - 1
        while j > i + 1 and not _clear(path[i], path[j], zones):
            j -= 1
        out.append(path[j])
        i = j
    return simplify(out)


def _clear(p: Point, q: Point, zones: Sequence[Zone]) -> bool:
    """p -> q is axis-parallel (or empty) and meets no zone."""
    if sum(a != b for a, b in zip(p, q, strict=True)) > 1:
        return False
    return not hits(p, q, zones)


def hits(p: Point, q: Point, zones: Sequence[Zone], index: FloatIndex | None = None) -> list[int]:
    """Indices of the zones (`Scene.zones`) that the closed box spanned by p and q meets;
    with `index`, only its candidates are tested (exactly, like all of them would be).
    A zone is met when, on every axis, it is not empty and overlaps the box's span."""
    box = [(a, b) if a <= b else (b, a) for a, b in zip(p, q, strict=True)]
    picked = range(len(zones)) if index is None else index.candidates(box)
    if len(box) == 2:  # one comparison chain per zone (the usual dimensions, unrolled)
        (a0, b0), (a1, b1) = box
        return [
            j
            for j in picked
            for (l0, l1), (h0, h1) in (zones[j],)
            if a0 < h0 and b0 > l0 and l0 < h0 and a1 < h1 and b1 > l1 and l1 < h1
        ]
    if len(box) == 3:
        (a0, b0), (a1, b1), (a2, b2) = box
        return [
            j
            for j in picked
            for (l0, l1, l2), (h0, h1, h2) in (zones[j],)
            if (a0 < h0 and b0 > l0 and l0 < h0)
            and (a1 < h1 and b1 > l1 and l1 < h1)
            and (a2 < h2 and b2 > l2 and l2 < h2)
        ]
    out = []
    for j in picked:
        lo, hi = zones[j]  # an empty (flat) zone meets nothing
        for (a, b), low, high in zip(box, lo, hi, strict=True):
            if not (low < high and a < high and b > low):
                break
        else:
            out.append(j)
    return out


class FloatIndex:
    """The zones as float arrays, to pick the few a segment may meet among many: rounding
    to floats is monotone, so a < high implies float(a) <= float(high), and no zone the
    segment meets is missed; `hits` then decides each candidate exactly."""

    FROM = 6000  # zones from which it pays (numpy's import: 0.07 s; the unrolled `hits` is cheap below)

    def __init__(self, zones: Sequence[Zone]) -> None:
        import numpy as np

        self.np = np
        # each number correctly rounded (ints by numpy, Fractions by their __float__)
        self.lo = np.array([lo for lo, _ in zones], dtype=np.float64)
        self.hi = np.array([hi for _, hi in zones], dtype=np.float64)
        self.nonempty = (self.lo <= self.hi).all(axis=1)

    @classmethod
    def of(cls, zones: Sequence[Zone]) -> FloatIndex | None:
        """An index of `zones`, or None when they are few (or beyond a float's range)."""
        if len(zones) < cls.FROM:
            return None
        try:
            return cls(zones)
        except OverflowError:
            return None

    def candidates(self, box: Sequence[tuple[Num, Num]]) -> list[int]:
        mask = self.nonempty.copy()
        for axis, (a, b) in enumerate(box):
            mask &= (self.hi[:, axis] >= float(a)) & (self.lo[:, axis] <= float(b))
        found: list[int] = self.np.flatnonzero(mask).tolist()
        return found


def _straight(a: Point, b: Point, c: Point) -> bool:
    """b lies between a and c on one axis-parallel line (so b is not a turn)."""
    moving = [k for k in range(len(a)) if not a[k] == b[k] == c[k]]
    if len(moving) != 1:
        return False
    k = moving[0]
    return (a[k] - b[k]) * (b[k] - c[k]) > 0


def length(path: Sequence[Point]) -> Num:
    """The L1 length of a path."""
    total = Fraction(0)
    for p, q in itertools.pairwise(path):
        total += sum((abs(Fraction(a) - Fraction(b)) for a, b in zip(p, q, strict=True)), Fraction(0))
    return exact(total)


def blocker(scene: Scene, point: Point, zones: Sequence[Zone] | None = None) -> int | None:
    """Index of the first obstacle whose clearance zone contains `point`, if any."""
    found = hits(point, point, scene.zones() if zones is None else zones)
    return found[0] if found else None


def violations(scene: Scene, path: Sequence[Point]) -> list[str]:
    """Every way `path` breaks the scene (empty when it is a valid plan)."""
    problems = []
    if not path:
        return ["the path is empty"]
    if tuple(path[0]) != tuple(scene.start) or tuple(path[-1]) != tuple(scene.goal):
        problems.append(f"the path runs from {list(path[0])} to {list(path[-1])}, not start to goal")
    for p in path:
        if len(p) != scene.dim or any(not 0 <= v <= w for v, w in zip(p, scene.space, strict=True)):
            problems.append(f"vertex {list(p)} lies outside the space")
        if scene.domain == "int" and any(not isinstance(v, int) and Fraction(v).denominator != 1 for v in p):
            problems.append(f"vertex {list(p)} is not on the integer grid")
    segs = list(itertools.pairwise(path))
    zones = scene.zones()
    index = FloatIndex.of(zones)
    if len(segs) > scene.segments:
        problems.append(f"{len(segs)} segments, more than N = {scene.segments}")
    for i, (p, q) in enumerate(segs, 1):
        if sum(a != b for a, b in zip(p, q, strict=True)) != 1:
            problems.append(f"segment {i} {list(p)} -> {list(q)} is not axis-parallel")
            continue
        for j in hits(p, q, zones, index):
            label = scene.obstacles[j].label(j)
            problems.append(f"segment {i} {list(p)} -> {list(q)} enters the clearance of {label}")
    if len(path) == 1 and hits(path[0], path[0], zones):
        problems.append("the start lies in a clearance zone")
    if scene.max_length is not None and length(path) > scene.max_length:
        problems.append(f"length {length(path)} exceeds L = {scene.max_length}")
    return problems


def blocked_reason(scene: Scene, zones: Sequence[Zone] | None = None) -> str | None:
    """Why no path can exist before any solving: the start or goal is in a zone."""
    zones = scene.zones() if zones is None else zones
    for what, point in (("start", scene.start), ("goal", scene.goal)):
        j = blocker(scene, point, zones)
        if j is not None:
            box = scene.obstacles[j]
            return f"the {what} {show_point(point)} lies in the clearance zone of {box.label(j)}"
    return None
