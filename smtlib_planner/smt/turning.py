"""A scene whose robot turns (`poses:`) -> formula: the paper's formulas (1)-(6) for the
path, each segment in one pose, and the turns between them at waypoints.

The path is the shared encoding's (`encode.encode` without obstacles and without formula
(2b): a robot that turns may go on along one axis in another pose).  Then, with K poses:

- **poses**: segment i's pose is ``q_i - o``, one of 0..K-1 (``(or (= (- qi o) 0) ...)``);
  before the first segment the robot is in pose 0 (the start's), after the last in the
  scene's `goal_pose` when it has one, and the start (the goal) keeps clear of that pose's
  zones;
- **formula (5) per pose**: segment i in pose p keeps clear of pose p's zones, each line
  ``(or (not (= (- qi o) p)) CLEAR)`` (a zone table under a literal, `printer.guarded`);
- **turns**: at waypoint i (0..N, N only with a goal pose) the poses before and after it
  are equal, or a turn of the scene's list joins them and the waypoint keeps clear of that
  turn's zones.  Several turns at one waypoint take segments of length 0 between them.

Every atom is a difference atom, so the logic stays QF_IDL / QF_RDL (QF_LIA / QF_LRA with
a length limit) and every solver and printer takes the text.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from fractions import Fraction

from ..numbers import Num, exact, show_point
from ..scene.model import Box, Scene, Zone
from .encode import ORIGIN, EncodeOptions, encode, scale_of, scaled
from .formula import FALSE, TRUE, Node, Problem, diff, disj
from .zones import zones

POSE = "q"


class TurningProblem(Problem):
    """A `Problem` whose model also gives each segment's pose (`poses`, one name each)."""

    __slots__ = ("poses",)

    def __init__(self, base: Problem, poses: Sequence[str]) -> None:
        variables = [*base.variables, *poses]
        super().__init__(base.sort, base.origin, variables, base.vertices, base.lengths, base.scale)
        self.poses = tuple(poses)
        self.assertions = list(base.assertions)

    def names(self) -> list[str]:
        return [*super().names(), *self.poses]


Table = tuple[Zone, ...]


def pose_zones(scene: Scene, k: int) -> tuple[list[Table], dict[tuple[int, int], Table]]:
    """Each pose's zones and each turn's (both ways round), scaled by `k`; pose 0's
    obstacles are the scene's."""

    def of(boxes: tuple[Box, ...]) -> tuple[Zone, ...]:
        return tuple(zones(scaled(scene._replace(obstacles=boxes, max_length=None, poses=(), turns=()), k)))

    per_pose = [of(scene.obstacles if p == 0 else pose.obstacles) for p, pose in enumerate(scene.poses)]
    per_turn: dict[tuple[int, int], tuple[Zone, ...]] = {}
    for turn in scene.turns:
        a, b = turn.between
        per_turn[(a, b)] = per_turn[(b, a)] = of(turn.obstacles)
    return per_pose, per_turn


def _is(name: str, pose: int) -> Node:
    return diff("=", name, ORIGIN, pose)


def _isnt(name: str, pose: int) -> Node:
    return ("not", _is(name, pose))


def _inside(point: Sequence[Num], zone_list: Sequence[Zone]) -> bool:
    """Whether the (scaled) point lies in one of the open zones."""
    return any(all(lo < v < hi for v, lo, hi in zip(point, zl, zh, strict=True)) for zl, zh in zone_list)


def encode_turning(scene: Scene) -> TurningProblem:
    """The formula of a scene with `poses:` (see the module doc)."""
    k = scale_of(scene)
    base = encode(
        scene._replace(obstacles=(), poses=(), turns=()), EncodeOptions("shared", turns=False, scale=k)
    )
    n = scene.segments
    names = [f"{POSE}{i}" for i in range(1, n + 1)]
    problem = TurningProblem(base, names)
    problem.assertions += [(label, node) for label, node in _assertions(scene, problem, k) if node != TRUE]
    return problem


def _assertions(scene: Scene, problem: Problem, k: int) -> Iterator[tuple[str, Node]]:
    count = len(scene.poses)
    n = scene.segments
    q = [f"{POSE}{i}" for i in range(1, n + 1)]
    verts = problem.vertices
    start = tuple(exact(Fraction(v) * k) for v in scene.start)
    goal = tuple(exact(Fraction(v) * k) for v in scene.goal)
    known = {0: start, n: goal}
    per_pose, per_turn = pose_zones(scene, k)
    neighbours = {a: sorted(b for (x, b) in per_turn if x == a) for a in range(count)}
    for name in q:
        yield "pose", disj([_is(name, p) for p in range(count)])
    for i in range(1, n + 1):
        first, last = verts[i - 1], verts[i]
        for p, table in enumerate(per_pose):
            if not table:
                continue
            if (i - 1 in known) != (i in known):  # one end is the start or the goal: folded
                end, free = (known[i - 1], last) if i - 1 in known else (known[i], first)
                node: Node = ("clears1", free, ORIGIN, table, end)
            else:
                node = ("clears", first, last, ORIGIN, table)
            yield "5", node if count == 1 else ("or", _isnt(q[i - 1], p), node)
    # the robot stands at the start in pose 0, and at the goal in the goal pose
    ends_in = scene.goal_pose is not None and _inside(goal, per_pose[scene.goal_pose])
    if _inside(start, per_pose[0]) or ends_in:
        yield "turn", FALSE
    # turns at the start: from pose 0 to segment 1's
    for p in range(1, count):
        if p not in neighbours[0] or _inside(start, per_turn[(0, p)]):
            yield "turn", _isnt(q[0], p)
    # turns at waypoints 1..N-1, between segment i's pose and segment i+1's
    for i in range(1, n if count > 1 else 1):
        before, after = q[i - 1], q[i]
        for a in range(count):
            yield "turn", disj([_isnt(before, a), _is(after, a), *(_is(after, b) for b in neighbours[a])])
            for b in neighbours[a]:
                table = per_turn[(a, b)]
                if table:
                    point = ("clears", verts[i], verts[i], ORIGIN, table)
                    yield "turn", ("or", _isnt(before, a), _isnt(after, b), point)
    # a turn at the goal: from segment N's pose to the goal pose
    if scene.goal_pose is not None:
        g = scene.goal_pose
        for a in range(count):
            if a != g and (a not in neighbours[g] or _inside(goal, per_turn[(a, g)])):
                yield "turn", _isnt(q[-1], a)


def describe_turning(scene: Scene) -> list[str]:
    """Header lines of a scene whose robot turns."""
    lines = [
        f"scene: {scene.name or '(unnamed)'} from {scene.source}",
        f"space {show_point(scene.space)}, start {show_point(scene.start)}, goal {show_point(scene.goal)}, "
        f"domain {scene.domain}",
        f"a robot that turns: {len(scene.poses)} poses ({scene.rotation_set or 'given'}), "
        f"{len(scene.turns)} turns between them, goal pose "
        f"{scene.goal_pose if scene.goal_pose is not None else 'any'}; obstacles per pose: "
        + ", ".join(str(len(p.obstacles)) for p in scene.poses),
        f"N = {scene.segments} segments, clearance d = {scene.clearance}, max_length L = "
        f"{scene.max_length if scene.max_length is not None else 'none'}, encoding shared (no formula (2b))",
        f"variables: x, y[, z] + vertex i = 0..N; {POSE}i - {ORIGIN} the pose of segment i; "
        f"coordinate = variable - {ORIGIN}",
    ]
    k = scale_of(scene)
    if k != 1:
        lines.append(
            f"scale {k}: every constant is the scene's number x {k}; coordinate = (variable - {ORIGIN}) / {k}"
        )
    return lines
