"""A scene with robots -> formula: each robot's paths as one robot's (formulas (1)-(6)),
a time per waypoint, the speed limit, and the robots kept apart.

Per robot r (variables ``r{r}x{i}``, ``r{r}t{i}``): the shared encoding of its own scene
(its start, goal and clearance; `encode.encode` with the prefix ``r{r}``), without
formula (2b): with times, a move forth and back along one axis is a plan of its own.  Then

- **times**: ``t0 = 0``; per segment i and axis a, ``t_i - t_{i-1} >= +-(a_i - a_{i-1})``:
  a segment of length l takes at least l (it moves along one axis, so per axis is exact).
  A time against a distance is not a difference: these atoms make the logic QF_LIA /
  QF_LRA (`encode.declared_logic`);
- **separation** (`separation`): the pieces of a robot's motion are its segments, each over
  ``[t_{i-1}, t_i]``, and its hold at the goal over ``[t_N, inf)``.  Two robots' pieces are
  apart in time (one ends before the other starts) or in space: along some axis the box
  that one piece sweeps, grown by both robots' sizes, stays on one side of the other's.
  A segment reserves its swept box for its whole time: this is exact for plans cut into
  segments as fine as the motion needs (on a unit grid with unit steps, it is MAPF with
  vertex, swap and following conflicts), and safe always: every instant lies in one
  piece of each robot that is not apart in time (`tests/test_fleet.py`);
- **makespan** (`makespan_bound`): every robot's last time within a bound;
- **padding last** (`_padding_last`): symmetry breaking that keeps every answer.

Sizes add: two robots stay apart by ``size_a + size_b`` per axis; an int scene's sum is
rounded up (its coordinates are integers, so the atoms are the same).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator, Sequence
from fractions import Fraction
from typing import NamedTuple

from ..numbers import Num, exact, show_point
from ..scene.model import Box, Point, Robot, Scene
from .encode import AXES, ORIGIN, EncodeOptions, encode, scale_of, stair_vertices, zone_assertions
from .formula import TRUE, Node, Problem, conj, diff, disj, lin

TIME = "t"
PADDING_LAST = False  # `_padding_last`: off, measured in docs/decisions.md (mixed: 0.6-1.6x)
HOLD = -1  # the piece index of a robot's hold at its goal, after its last waypoint


class Motion(NamedTuple):
    """One robot's variables: its waypoints (one name per axis) and their times."""

    vertices: tuple[tuple[str, ...], ...]
    times: tuple[str, ...]

    def piece(self, j: int) -> tuple[tuple[str, ...], tuple[str, ...], str, str | None]:
        """Piece j (1..N: segment j; `HOLD`: the hold): its two ends and its start and end
        time (None: it never ends)."""
        if j == HOLD:
            return self.vertices[-1], self.vertices[-1], self.times[-1], None
        return self.vertices[j - 1], self.vertices[j], self.times[j - 1], self.times[j]

    def pieces(self) -> list[int]:
        return [*range(1, len(self.vertices)), HOLD]


def robot_scene(scene: Scene, robot: Robot) -> Scene:
    """The one-robot scene of `robot`: its start, goal, clearance and N among the obstacles."""
    n = robot.segments or scene.segments
    return scene._replace(
        start=robot.start, goal=robot.goal, clearance=robot.clearance, segments=n, robots=()
    )


def motions(scene: Scene, encoding: str = "shared") -> tuple[Motion, ...]:
    """Every robot's variable names, as `encode_fleet` declares them (`stair`: N+1 slots
    that alternate x and y, each naming the coordinate it moves along anew)."""
    dim = scene.dim
    if encoding == "stair":
        out = []
        for r, robot in enumerate(scene.robots):
            n = robot.segments or scene.segments
            verts = stair_vertices(n, f"r{r}")
            out.append(Motion(tuple(verts), tuple(f"r{r}{TIME}{i}" for i in range(n + 2))))
        return tuple(out)
    return tuple(
        Motion(
            tuple(tuple(f"r{r}{AXES[a]}{i}" for a in range(dim)) for i in range(n + 1)),
            tuple(f"r{r}{TIME}{i}" for i in range(n + 1)),
        )
        for r, n in enumerate(robot.segments or scene.segments for robot in scene.robots)
    )


def gap(scene: Scene, a: int, b: int, scale: int) -> tuple[Num, ...]:
    """Per axis, how far apart robots a and b keep (their sizes' sum), in the formula's
    units: rounded up in an int scene."""
    out = []
    for sa, sb in zip(scene.robots[a].size, scene.robots[b].size, strict=True):
        total = Fraction(sa) + Fraction(sb)
        out.append(math.ceil(total) * scale if scene.domain == "int" else exact(total * scale))
    return tuple(out)


def meets(scene: Scene, a: int, b: int) -> bool:
    """Whether robots a and b can meet at all: a zero sum of sizes on one axis makes their
    open boxes disjoint always."""
    return all(sa + sb > 0 for sa, sb in zip(scene.robots[a].size, scene.robots[b].size, strict=True))


def separation(
    scene: Scene, moves: Sequence[Motion], origin: str, scale: int, a: int, j: int, b: int, k: int
) -> Node:
    """Piece j of robot a and piece k of robot b apart in time or in space (module doc)."""
    pa, qa, sa, ea = moves[a].piece(j)
    pb, qb, sb, eb = moves[b].piece(k)
    parts: list[Node] = []
    if ea is not None:
        parts.append(diff("<=", ea, sb, 0))
    if eb is not None:
        parts.append(diff("<=", eb, sa, 0))
    for axis, g in enumerate(gap(scene, a, b, scale)):
        ends_a = sorted({pa[axis], qa[axis]})
        ends_b = sorted({pb[axis], qb[axis]})
        parts.append(conj(diff("<=", x, y, -g) for x in ends_a for y in ends_b))  # a below b
        parts.append(conj(diff("<=", y, x, -g) for x in ends_a for y in ends_b))  # b below a
    return disj(parts)


def pairs(scene: Scene, encoding: str = "shared") -> Iterator[tuple[int, int, int, int]]:
    """Every (a, j, b, k): robots a < b that can meet, their pieces j and k."""
    moves = motions(scene, encoding)
    for a in range(len(moves)):
        for b in range(a + 1, len(moves)):
            if meets(scene, a, b):
                for j in moves[a].pieces():
                    for k in moves[b].pieces():
                        yield a, j, b, k


def obstacle_nodes(scene: Scene, r: int, boxes: Sequence[Box], encoding: str = "shared") -> list[Node]:
    """Formula (5) of robot r for `boxes` alone, on its variables (`encode_fleet` without
    `obstacles`)."""
    own = EncodeOptions(encoding, turns=False, scale=scale_of(scene))
    return zone_assertions(robot_scene(scene, scene.robots[r]), boxes, own, prefix=f"r{r}")


def separations(
    scene: Scene, scale: int, chosen: Iterable[tuple[int, int, int, int]], encoding: str = "shared"
) -> list[Node]:
    """The separation of each chosen (a, j, b, k) (the hold with itself is constants)."""
    moves = motions(scene, encoding)
    return [separation(scene, moves, ORIGIN, scale, a, j, b, k) for a, j, b, k in chosen]


def _robot_problem(scene: Scene, r: int, scale: int, obstacles: bool, encoding: str = "shared") -> Problem:
    """Robot r's path alone on its variables (`encode` with the prefix ``r{r}``): formulas
    (1)-(6) of its own scene, without (2b), its obstacles only with `obstacles`."""
    alone = robot_scene(scene, scene.robots[r])
    own = EncodeOptions(encoding, turns=False, scale=scale)
    return encode(alone if obstacles else alone._replace(obstacles=()), own, prefix=f"r{r}")


def own_nodes(scene: Scene, r: int) -> list[Node]:
    """Robot r's own formula without obstacles, as `encode_fleet` asserts it: its path's
    formulas on its variables, and its times (for `planner.fleet_explain`, which asks it
    under an assumption)."""
    one = _robot_problem(scene, r, scale_of(scene), obstacles=False)
    return [node for _, node in one.assertions] + _times(motions(scene)[r])


def arrival_bound(
    scene: Scene, r: int, bound: Num, scale: int, strict: bool = False, encoding: str = "shared"
) -> Node:
    """Robot r at its goal by time `bound` (in the scene's units); `strict`: before it."""
    last = motions(scene, encoding)[r].times[-1]
    return diff("<" if strict else "<=", last, ORIGIN, exact(Fraction(bound) * scale))


def makespan_bound(
    scene: Scene, bound: Num, scale: int, strict: bool = False, encoding: str = "shared"
) -> Node:
    """Every robot at its goal by time `bound` (in the scene's units); `strict`: before it."""
    return conj(arrival_bound(scene, r, bound, scale, strict, encoding) for r in range(len(scene.robots)))


def encode_fleet(
    scene: Scene,
    *,
    together: bool = True,
    bound: Num | None = None,
    counts: bool = False,
    obstacles: bool = True,
    strict: bool = False,
    encoding: str = "shared",
) -> Problem:
    """The formula of a scene with robots (module doc): with `together`, every pair of
    pieces of every two robots kept apart; without, none (`planner.fleet` adds them as
    plans need them); `bound`: the makespan's (default: the scene's `max_makespan`);
    `counts`: a 0/1 variable per segment, 1 when the segment moves or waits (`used`);
    without `obstacles`, none of them (`obstacle_nodes` adds them as plans hit them);
    `strict`: every robot at its goal before `bound`, not by it; `encoding` "stair" (planar
    scenes): each robot's path as `encode`'s stair slots, and its first or last slot empty
    in time as well as in space (`_stair_ends`), so that it is a plan of at most N pieces."""
    k = scale_of(scene)
    bound = scene.max_makespan if bound is None else bound
    moves = motions(scene, encoding)
    variables = [ORIGIN]
    vertices: list[tuple[str, ...]] = []
    lengths: list[str] = []
    assertions: list[tuple[str, Node]] = []
    for r in range(len(scene.robots)):
        one = _robot_problem(scene, r, k, obstacles, encoding)
        variables += one.variables[1:] + list(moves[r].times)
        vertices += [(*v, t) for v, t in zip(one.vertices, moves[r].times, strict=True)]
        lengths += one.lengths
        assertions += one.assertions
        assertions += (("t", node) for node in _times(moves[r]))
        if encoding == "stair":
            assertions.append(("t", _stair_ends(moves[r])))
        if PADDING_LAST:
            assertions += (("s", node) for node in _padding_last(moves[r]))
        if counts:
            variables += used(moves[r], r)
            assertions += (("u", node) for node in _counted(moves[r], r, k))
    if together:
        assertions += (("7", node) for node in separations(scene, k, pairs(scene, encoding), encoding))
    if bound is not None:
        assertions.append(("8", makespan_bound(scene, bound, k, strict, encoding)))
    problem = Problem("Int" if scene.domain == "int" else "Real", ORIGIN, variables, vertices, lengths, k)
    problem.assertions = [(label, node) for label, node in assertions if node != TRUE]
    return problem


def used(move: Motion, r: int) -> list[str]:
    """Robot r's 0/1 variables ``r{r}u{i}``: segment i moves or waits (`encode_fleet`'s
    `counts`)."""
    return [f"r{r}u{i}" for i in range(1, len(move.vertices))]


def _counted(move: Motion, r: int, scale: int) -> list[Node]:
    """0 <= u_i <= 1, and u_i = 1 unless segment i keeps its place and its time."""
    out = []
    for i, u in enumerate(used(move, r), 1):
        a, b = move.vertices[i - 1], move.vertices[i]
        still = conj(
            [
                *(diff("=", x, y, 0) for x, y in zip(a, b, strict=True)),
                diff("=", move.times[i], move.times[i - 1], 0),
            ]
        )
        out += [
            diff(">=", u, ORIGIN, 0),
            diff("<=", u, ORIGIN, scale),
            disj([diff(">=", u, ORIGIN, scale), still]),
        ]
    return out


def _times(move: Motion) -> list[Node]:
    """t0 = 0, and each segment at most at unit speed (module doc)."""
    out = [diff("=", move.times[0], ORIGIN, 0)]
    for i in range(1, len(move.times)):
        t0, t1 = move.times[i - 1], move.times[i]
        for x0, x1 in zip(move.vertices[i - 1], move.vertices[i], strict=True):
            if x0 == x1:  # a stair slot keeps this coordinate's name: only time goes on
                out.append(diff(">=", t1, t0, 0))
                continue
            out.append(lin(">=", ((1, t1), (-1, t0), (-1, x1), (1, x0)), 0))
            out.append(lin(">=", ((1, t1), (-1, t0), (1, x1), (-1, x0)), 0))
    return out


def _stair_ends(move: Motion) -> Node:
    """The stair slots' first or last is empty, and instant: N+1 slots, N pieces (the
    encoding's own "slot 1 or slot N+1 is empty" says it of the path only; a wait there
    would be a piece more)."""

    def empty(j: int) -> Node:
        a, b = move.vertices[j - 1], move.vertices[j]
        still = [diff("=", x, y, 0) for x, y in zip(a, b, strict=True) if x != y]
        return conj([*still, diff("=", move.times[j], move.times[j - 1], 0)])

    return disj([empty(1), empty(len(move.vertices) - 1)])


def _padding_last(move: Motion) -> list[Node]:
    """Symmetry breaking that keeps every answer: a segment of length 0 and time 0 (padding)
    is followed by padding only, and two waits in a row (length 0) are one wait and then
    padding.  Padding removed from the middle of a plan and put after its last waypoint,
    or a wait merged into the wait before it, asks nothing new of the other robots (the
    hold at the goal, or the one longer wait, asked it already)."""
    out = []

    def still(i: int) -> Node:
        a, b = move.vertices[i - 1], move.vertices[i]
        return conj(diff("=", x, y, 0) for x, y in zip(a, b, strict=True))

    def instant(i: int) -> Node:
        return diff("=", move.times[i], move.times[i - 1], 0)

    for i in range(1, len(move.vertices) - 1):
        out.append(disj([("not", conj([still(i), instant(i)])), conj([still(i + 1), instant(i + 1)])]))
        out.append(disj([("not", conj([still(i), still(i + 1)])), instant(i + 1)]))
    return out


def describe_fleet(scene: Scene) -> list[str]:
    """Header lines of a scene with robots: what each variable means."""
    lines = [
        f"scene: {scene.name or '(unnamed)'} from {scene.source}",
        f"space {show_point(scene.space)}, {len(scene.robots)} robots, {len(scene.obstacles)} obstacles, "
        f"domain {scene.domain}",
    ]
    for r, robot in enumerate(scene.robots):
        lines.append(
            f"robot r{r} ({robot.name}): start {show_point(robot.start)}, goal {show_point(robot.goal)}, "
            f"clearance {robot.clearance}, size {show_point(robot.size)}, "
            f"N = {robot.segments or scene.segments}"
        )
    lines += [
        f"N = {scene.segments} segments per robot (unless its own is given), max_length L = "
        f"{scene.max_length if scene.max_length is not None else 'none'} per robot, max_makespan "
        f"{scene.max_makespan if scene.max_makespan is not None else 'none'}, encoding shared",
        f"variables: r<robot><axis><i> vertex i of a robot's path, r<robot>t<i> the time it is there; "
        f"value = variable - {ORIGIN}",
        "a segment of length l takes at least l; pieces (segments, the hold at the goal) of two robots "
        "are apart in time or in space",
    ]
    k = scale_of(scene)
    if k != 1:
        lines.append(
            f"scale {k}: every constant is the scene's number x {k}; value = (variable - {ORIGIN}) / {k}"
        )
    return lines


def point_of(values: dict[str, Num], names: Sequence[str], origin: str, scale: int) -> Point:
    """A waypoint (or a time) from a model's values."""
    base = values[origin]
    return tuple(exact(Fraction(values[n] - base) / scale) for n in names)
