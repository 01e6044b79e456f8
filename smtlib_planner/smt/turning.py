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
# which obstacles a formula holds: per pose (by index), per turn (by its `between`)
Parts = tuple[dict[int, tuple[Box, ...]], dict[tuple[int, int], tuple[Box, ...]]]


def all_parts(scene: Scene) -> Parts:
    """Every pose's obstacles (pose 0's are the scene's) and every turn's."""
    poses = {p: scene.obstacles if p == 0 else pose.obstacles for p, pose in enumerate(scene.poses)}
    return poses, {turn.between: turn.obstacles for turn in scene.turns}


def _table(scene: Scene, boxes: tuple[Box, ...], k: int) -> Table:
    return tuple(zones(scaled(scene._replace(obstacles=boxes, max_length=None, poses=(), turns=()), k)))


def neighbours(scene: Scene) -> dict[int, list[int]]:
    """Per pose, the poses a turn of the scene joins it to."""
    out: dict[int, list[int]] = {p: [] for p in range(len(scene.poses))}
    for turn in scene.turns:
        a, b = turn.between
        out[a].append(b)
        out[b].append(a)
    return {p: sorted(others) for p, others in out.items()}


def _is(name: str, pose: int) -> Node:
    return diff("=", name, ORIGIN, pose)


def _isnt(name: str, pose: int) -> Node:
    return ("not", _is(name, pose))


def _inside(point: Sequence[Num], zone_list: Sequence[Zone]) -> bool:
    """Whether the (scaled) point lies in one of the open zones."""
    return any(all(lo < v < hi for v, lo, hi in zip(point, zl, zh, strict=True)) for zl, zh in zone_list)


def encode_turning(scene: Scene, parts: Parts | None = None) -> TurningProblem:
    """The formula of a scene with `poses:` (see the module doc), with the obstacles of
    `parts` (default: all of them; `planner.turning`'s lazy strategy starts with none)."""
    k = scale_of(scene)
    base = encode(
        scene._replace(obstacles=(), poses=(), turns=()), EncodeOptions("shared", turns=False, scale=k)
    )
    names = [f"{POSE}{i}" for i in range(1, scene.segments + 1)]
    problem = TurningProblem(base, names)
    items = [
        *_structure(scene, problem),
        *obstacle_nodes(scene, problem, all_parts(scene) if parts is None else parts),
    ]
    problem.assertions += [(label, node) for label, node in items if node != TRUE]
    return problem


def _structure(scene: Scene, problem: TurningProblem) -> Iterator[tuple[str, Node]]:
    """What holds whatever the obstacles: each segment in a pose, turns along the list."""
    count = len(scene.poses)
    q = problem.poses
    near = neighbours(scene)
    for name in q:
        yield "pose", disj([_is(name, p) for p in range(count)])
    for p in range(1, count):  # the turn at the start, from pose 0 to segment 1's
        if p not in near[0]:
            yield "turn", _isnt(q[0], p)
    for i in range(1, len(q) if count > 1 else 1):  # at waypoints 1..N-1
        for a in range(count):
            if len(near[a]) + 1 < count:
                yield "turn", disj([_isnt(q[i - 1], a), _is(q[i], a), *(_is(q[i], b) for b in near[a])])
    g = scene.goal_pose
    if g is not None:  # the turn at the goal, from segment N's pose to the goal pose
        for a in range(count):
            if a != g and a not in near[g]:
                yield "turn", _isnt(q[-1], a)


def obstacle_nodes(scene: Scene, problem: TurningProblem, parts: Parts) -> list[tuple[str, Node]]:
    """Formula (5) per pose for the poses' obstacles of `parts`, and the turns' obstacles
    of `parts` at the waypoints (the module doc); what the lazy strategy adds."""
    k = problem.scale
    count = len(scene.poses)
    q = problem.poses
    n = len(q)
    verts = problem.vertices
    start = tuple(exact(Fraction(v) * k) for v in scene.start)
    goal = tuple(exact(Fraction(v) * k) for v in scene.goal)
    known = {0: start, n: goal}
    out: list[tuple[str, Node]] = []
    for p, boxes in parts[0].items():
        table = _table(scene, boxes, k)
        if not table:
            continue
        # the robot stands at the start in pose 0, and at the goal in the goal pose
        if (p == 0 and _inside(start, table)) or (p == scene.goal_pose and _inside(goal, table)):
            out.append(("turn", FALSE))
        for i in range(1, n + 1):
            first, last = verts[i - 1], verts[i]
            if (i - 1 in known) != (i in known):  # one end is the start or the goal: folded
                end, free = (known[i - 1], last) if i - 1 in known else (known[i], first)
                node: Node = ("clears1", free, ORIGIN, table, end)
            else:
                node = ("clears", first, last, ORIGIN, table)
            out.append(("5", node if count == 1 else ("or", _isnt(q[i - 1], p), node)))
    for (a, b), boxes in parts[1].items():
        table = _table(scene, boxes, k)
        if not table:
            continue
        for x, y in ((a, b), (b, a)):
            if x == 0 and _inside(start, table):  # at the start, from pose 0
                out.append(("turn", _isnt(q[0], y)))
            for i in range(1, n):
                point = ("clears", verts[i], verts[i], ORIGIN, table)
                out.append(("turn", ("or", _isnt(q[i - 1], x), _isnt(q[i], y), point)))
            if y == scene.goal_pose and _inside(goal, table):  # at the goal, to the goal pose
                out.append(("turn", _isnt(q[-1], x)))
    return out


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
