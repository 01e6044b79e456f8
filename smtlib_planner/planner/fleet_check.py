"""A joint plan checked against its scene by code that shares nothing with the encoder
(`smt.fleet`): each robot's path as one robot's (`path.violations`), its times, and every
two robots over continuous time, exactly.

Two robots collide when, at some instant, their open boxes of half-extent `size` meet:
on every axis their distance is below the sum of their sizes.  Both move linearly
between the instants where either has a waypoint, so per axis the distance is linear
there, the instants where it is below the sum are one open interval, and a collision is
a non-empty intersection of the axes' intervals; the waypoint instants are checked as
points.  Exact rationals throughout.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from fractions import Fraction

from ..numbers import Num, show_point
from ..scene.model import Point, Robot, Scene
from .path import length, violations

F = Fraction


def _one(scene: Scene, robot: Robot) -> Scene:
    n = robot.segments or scene.segments
    return scene._replace(
        start=robot.start, goal=robot.goal, clearance=robot.clearance, segments=n, robots=()
    )


def _moves(path: Sequence[Point]) -> list[Point]:
    """The path without its waits (a waypoint repeated)."""
    out = [path[0]]
    for p in path[1:]:
        if tuple(p) != tuple(out[-1]):
            out.append(p)
    return out


def plan_violations(
    scene: Scene, plans: Sequence[tuple[Sequence[Point], Sequence[Num]]], max_makespan: Num | None = None
) -> list[str]:
    """Every way the joint plan (per robot, in the scene's order: its path and its times)
    breaks the scene; empty when it is a valid plan."""
    if len(plans) != len(scene.robots):
        return [f"{len(plans)} robots' plans for {len(scene.robots)} robots"]
    problems = []
    for robot, (path, times) in zip(scene.robots, plans, strict=True):
        problems += [f"{robot.name}: {p}" for p in _robot_violations(scene, robot, path, times, max_makespan)]
    if problems:
        return problems
    for (ra, pa), (rb, pb) in itertools.combinations(zip(scene.robots, plans, strict=True), 2):
        instant = collision(ra.size, pa, rb.size, pb)
        if instant is not None:
            problems.append(f"{ra.name} and {rb.name} meet at time {instant}")
    return problems


def _robot_violations(
    scene: Scene, robot: Robot, path: Sequence[Point], times: Sequence[Num], max_makespan: Num | None
) -> list[str]:
    if not path or len(path) != len(times):
        return [f"{len(path)} waypoints and {len(times)} times"]
    problems = (
        []
        if len(path) - 1 <= scene.segments
        else [f"{len(path) - 1} segments, more than N = {scene.segments}"]
    )
    problems += violations(_one(scene, robot), _moves(path))
    if times[0] != 0:
        problems.append(f"it leaves at time {times[0]}, not 0")
    for i, (p, q) in enumerate(itertools.pairwise(path), 1):
        took = F(times[i]) - F(times[i - 1])
        if took < length([p, q]):
            problems.append(
                f"segment {i} {show_point(p)} -> {show_point(q)} takes {took}, faster than unit speed"
            )
    if max_makespan is not None and times[-1] > max_makespan:
        problems.append(f"it arrives at time {times[-1]}, after the makespan bound {max_makespan}")
    return problems


def _at(path: Sequence[Point], times: Sequence[Num], t: Fraction, after: bool) -> tuple[Fraction, ...]:
    """Where the robot is at `t` (just after `t` with `after`: the piece that starts there)."""
    for i in range(len(path) - 1):
        t0, t1 = F(times[i]), F(times[i + 1])
        if t0 <= t < t1 or (not after and t0 < t <= t1):
            share = (t - t0) / (t1 - t0)
            return tuple(F(a) + (F(b) - F(a)) * share for a, b in zip(path[i], path[i + 1], strict=True))
    return tuple(F(v) for v in (path[0] if t < F(times[0]) else path[-1]))


def position(path: Sequence[Point], times: Sequence[Num], t: Num) -> tuple[Fraction, ...]:
    """Where a robot of a joint plan is at time `t` (at its goal after its last waypoint)."""
    return _at(path, times, Fraction(t), after=True)


def _instants(path: Sequence[Point], times: Sequence[Num], t: Fraction) -> list[tuple[Fraction, ...]]:
    """Every position the robot has at instant `t` (several: waypoints at one time)."""
    found = [tuple(F(v) for v in p) for p, s in zip(path, times, strict=True) if F(s) == t]
    return found or [_at(path, times, t, after=True)]


def _near(p: Sequence[Fraction], q: Sequence[Fraction], gap: Sequence[Fraction]) -> bool:
    return all(abs(a - b) < g for a, b, g in zip(p, q, gap, strict=True))


def collision(
    size_a: Point,
    plan_a: tuple[Sequence[Point], Sequence[Num]],
    size_b: Point,
    plan_b: tuple[Sequence[Point], Sequence[Num]],
) -> Fraction | None:
    """An instant at which the two robots' open boxes meet, or None (module doc)."""
    gap = [F(a) + F(b) for a, b in zip(size_a, size_b, strict=True)]
    if any(g == 0 for g in gap):
        return None  # an empty open box meets nothing
    (path_a, times_a), (path_b, times_b) = plan_a, plan_b
    breaks = sorted({F(t) for t in (*times_a, *times_b)})
    for t in breaks:
        for p in _instants(path_a, times_a, t):
            if any(_near(p, q, gap) for q in _instants(path_b, times_b, t)):
                return t
    for u, v in itertools.pairwise(breaks):
        lo, hi = F(0), F(1)  # the share of (u, v) where every axis is near, open
        a0, a1 = _at(path_a, times_a, u, True), _at(path_a, times_a, v, False)
        b0, b1 = _at(path_b, times_b, u, True), _at(path_b, times_b, v, False)
        for axis, g in enumerate(gap):
            d0, d1 = a0[axis] - b0[axis], a1[axis] - b1[axis]
            if d0 == d1:
                if abs(d0) >= g:
                    lo, hi = F(1), F(0)
                continue
            e, f = (-g - d0) / (d1 - d0), (g - d0) / (d1 - d0)
            lo, hi = max(lo, min(e, f)), min(hi, max(e, f))
        if lo < hi:
            return u + (v - u) * (lo + hi) / 2
    return None
