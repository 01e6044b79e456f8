"""The scene model: an axis-aligned box obstacle and a validated planning problem."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any, Literal, NamedTuple

from ..numbers import Num, decimal

Point = tuple[Num, ...]
Domain = Literal["int", "real"]
Zone = tuple[Point, Point]


# NamedTuple rather than dataclass: immutable all the same, and `dataclasses` (through
# `inspect`) would add ~13 ms to every start of planc.
class Box(NamedTuple):
    """An axis-aligned obstacle [lo, hi] (closed; its clearance zone is open)."""

    lo: Point
    hi: Point
    name: str | None = None
    line: int = 0

    def label(self, index: int) -> str:
        """Human name of obstacle `index` (0-based) for messages."""
        where = f" at line {self.line}" if self.line else ""
        named = f" ({self.name})" if self.name else ""
        return f"obstacle {index + 1}{named}{where}"

    def zone(self, clearance: Num) -> Zone:
        """The open box (lo - d, hi + d) that no point of a path may enter (formula (5));
        empty on an axis where d = 0 and the box is flat."""
        return tuple(v - clearance for v in self.lo), tuple(v + clearance for v in self.hi)


def zones_of(boxes: Sequence[Box], clearance: Num) -> list[Zone]:
    """`box.zone(clearance)` for each of `boxes`, each number object's v - d and v + d made
    once (an import's boxes share their numbers: 200,000 boxes, a few thousand values)."""
    below: dict[int, Num] = {}
    above: dict[int, Num] = {}
    keep = []  # the numbers keyed by id, alive until the end (they are, in `boxes`)

    def down(v: Num) -> Num:
        found = below.get(id(v))
        if found is None:
            found = below[id(v)] = v - clearance
            keep.append(v)
        return found

    def up(v: Num) -> Num:
        found = above.get(id(v))
        if found is None:
            found = above[id(v)] = v + clearance
            keep.append(v)
        return found

    return [(tuple(map(down, box.lo)), tuple(map(up, box.hi))) for box in boxes]


class Robot(NamedTuple):
    """One robot of a scene with `robots:` (`../shared/CONTRACT.md`, "Several robots"): its
    point keeps `clearance` from every obstacle, and the open box of half-extent `size`
    (per axis) about it never meets another robot's."""

    name: str
    start: Point
    goal: Point
    size: Point
    clearance: Num
    segments: int = 0  # its own N; 0: the scene's
    line: int = 0


class Pose(NamedTuple):
    """One orientation of a robot that turns (`../shared/CONTRACT.md`, "Importing meshes"):
    its rotation, a unit quaternion [w, x, y, z] in the world frame (None: not given, an
    abstract pose), and the obstacles a segment in this pose keeps clear of (pose 0's are
    the scene's `obstacles`: the start orientation)."""

    rotation: Point | None
    obstacles: tuple[Box, ...]
    line: int = 0


class Turn(NamedTuple):
    """A turn the robot may make in place, at a waypoint, between poses `between` (either
    way): the waypoint keeps clear of `obstacles` (the turn's swept robot, covered)."""

    between: tuple[int, int]
    obstacles: tuple[Box, ...]
    line: int = 0


class Frame(NamedTuple):
    """World coordinates of a scene: world = origin + step * coordinate, per axis (a
    negative step flips the axis).  Exact numbers, as read.  `y_axis` is how a picture
    shows the world's y: "up", or "down" for image rows (a Moving AI map's row 0 on top)."""

    origin: Point
    step: Point
    y_axis: str = "up"

    def world(self, point: Sequence[Num]) -> tuple[Num, ...]:
        return tuple(o + s * v for o, s, v in zip(self.origin, self.step, point, strict=True))


class Drawing(NamedTuple):
    """How `Scene.plot` and `Result.plot` draw: `plot.figure` and `plot.png`."""

    figure: Callable[[Any, Any, Any], Any]  # (scene, result or None, axes or None)
    png: Callable[[Any, Any], bytes]


# Installed once, when the package is imported (`smtlib_planner/__init__.py`), from `plot`,
# a later layer of the pipeline, so that the model imports nothing above it.
DRAWING: list[Drawing] = []


def drawing() -> Drawing:
    if not DRAWING:  # pragma: no cover - the package's __init__ always runs first
        raise RuntimeError("smtlib_planner installs its drawing when it is imported")
    return DRAWING[0]


_LAST_ZONES: tuple[tuple[Box, ...], Num, list[Zone]] | None = None
_LAST_DENOMINATOR: tuple[tuple[Any, ...], int] | None = None  # (what it was of, the denominator)


class Scene(NamedTuple):
    """A validated planning problem; coordinates are int (domain int) or Fraction."""

    space: Point
    start: Point
    goal: Point
    obstacles: tuple[Box, ...] = ()
    segments: int = 0  # 0 in a Scene built in code: not given yet (`plan(scene, segments=N)`)
    clearance: Num = 1
    max_length: Num | None = None
    domain: Domain = "int"
    name: str | None = None
    source: str = "<scene>"
    frame: Frame | None = None  # world coordinates, when the scene has them
    cover: str | None = None  # "conservative": the obstacles cover a world's (a mesh import's)
    # several robots (`robots:`); then `start` and `goal` are the first one's,
    # and only `planner.fleet` plans it (`core.solve` and the compiler hand it there)
    robots: tuple[Robot, ...] = ()
    max_makespan: Num | None = None  # with robots: every robot at its goal by then
    orientation: Point | None = None  # 3D: the robot's orientation, a unit quaternion [w, x, y, z]
    # a robot that turns: its poses (pose 0, the start's, has `obstacles`), the turns between
    # them, the pose it must end in (None: any) and the set's name (`yaw:4`, `cube`)
    poses: tuple[Pose, ...] = ()
    turns: tuple[Turn, ...] = ()
    goal_pose: int | None = None
    rotation_set: str | None = None

    @property
    def dim(self) -> int:
        return len(self.space)

    def zones(self) -> list[Zone]:
        """Every obstacle's clearance zone, in the obstacles' order (empty ones included).
        The last list made is kept for the same obstacles and d: a large scene's zones are
        asked for by the encoder, the lazy index and each check of a path."""
        global _LAST_ZONES
        d = self.clearance
        last = _LAST_ZONES  # one read: another thread may replace it
        if last is not None and last[0] is self.obstacles and last[1] == d and type(last[1]) is type(d):
            return list(last[2])
        zones = zones_of(self.obstacles, d)
        if len(zones) < 64:
            return zones
        _LAST_ZONES = (self.obstacles, d, zones)
        return list(zones)  # the kept list stays the callers' to change

    def denominator(self) -> int:
        """The common denominator of every number of the scene (1 for int scenes).  The
        last one made is kept for the same boxes (by identity: they are tuples, and kept
        alive by the key) and equal small fields: a turning scene's 200,000 boxes are asked
        for at every question of the search for N, each scene a `_replace` of the last."""
        global _LAST_DENOMINATOR
        heavy = (self.obstacles, self.poses, self.turns, self.robots)
        small = (self.space, self.start, self.goal, self.clearance, self.domain)
        last = _LAST_DENOMINATOR  # one read: another thread may replace it
        same = last is not None and all(a is b for a, b in zip(last[0][:4], heavy, strict=True))
        if same and last is not None and last[0][4:] == small:  # equal numbers: equal denominators
            return last[1]
        value = self._denominator()
        _LAST_DENOMINATOR = (heavy + small, value)
        return value

    def _denominator(self) -> int:
        numbers: list[Num] = [*self.space, *self.start, *self.goal, self.clearance]
        for robot in self.robots:
            numbers += [*robot.start, *robot.goal, robot.clearance]
            if self.domain == "real":  # an int scene's sizes act rounded up (`fleet`)
                numbers += robot.size
        for box in self.obstacles:
            numbers += [*box.lo, *box.hi]
        for boxes in [pose.obstacles for pose in self.poses[1:]] + [turn.obstacles for turn in self.turns]:
            for box in boxes:
                numbers += [*box.lo, *box.hi]
        # ints need no Fraction (which costs a second on 100,000 boxes)
        return math.lcm(1, *{v.denominator for v in numbers if not isinstance(v, int)})

    def plot(self, ax: Any = None) -> Any:
        """The scene as a matplotlib Figure (drawn on `ax` when given; `plot.figure`)."""
        return drawing().figure(self, None, ax)

    def _repr_png_(self) -> bytes:
        return drawing().png(self, None)

    def to_yaml(self) -> str:
        """The scene as a scene file that `load_scene` reads back to an equal scene
        (ValueError for a fraction with no finite decimal form).  Obstacles may be in a
        file's short forms (`[lo, hi]`, `{"lo": ..., "hi": ..., "name": ...}`); a scene
        built without `segments` (0) is written without it, to be given when it is read
        (`--segments N`, `segments=N`)."""
        scene = self._replace(obstacles=tuple(_as_box(b) for b in self.obstacles))

        written: dict[int, tuple[Num, str]] = {}  # by id: an import's boxes share their numbers

        def text(v: Num) -> str:
            known = written.get(id(v))
            if known is None or known[0] is not v:
                known = written[id(v)] = (v, decimal(v))
            return known[1]

        def vec(p: Sequence[Num]) -> str:
            return "[" + ", ".join(map(text, p)) + "]"

        lines = []
        if scene.name:
            lines.append(f"name: {_quote(scene.name)}")
        lines.append(f"space: {vec(scene.space)}")
        if scene.robots:
            lines.append("robots:")
            for robot in scene.robots:
                lines.append(
                    f"  - {{name: {_quote(robot.name)}, start: {vec(robot.start)}, goal: {vec(robot.goal)}, "
                    f"size: {vec(robot.size)}, clearance: {decimal(robot.clearance)}"
                    + (f", segments: {robot.segments}}}" if robot.segments else "}")
                )
        else:
            lines += [f"start: {vec(scene.start)}", f"goal: {vec(scene.goal)}"]
        if scene.obstacles:
            lines.append("obstacles:")
            for box in scene.obstacles:
                named = f", name: {_quote(box.name)}" if box.name else ""
                lines.append(f"  - {{lo: {vec(box.lo)}, hi: {vec(box.hi)}{named}}}")
        else:
            lines.append("obstacles: []")
        lines.append(f"clearance: {decimal(scene.clearance)}")
        if scene.segments:
            lines.append(f"segments: {scene.segments}")
        if scene.max_length is not None:
            lines.append(f"max_length: {decimal(scene.max_length)}")
        if scene.max_makespan is not None:
            lines.append(f"max_makespan: {decimal(scene.max_makespan)}")
        lines.append(f"domain: {scene.domain}")
        if scene.frame is not None:
            down = ", y_axis: down" if scene.frame.y_axis == "down" else ""
            lines.append(f"frame: {{origin: {vec(scene.frame.origin)}, step: {vec(scene.frame.step)}{down}}}")
        if scene.cover is not None:
            lines.append(f"cover: {scene.cover}")
        if scene.orientation is not None:
            lines.append(f"orientation: {vec(scene.orientation)}")
        if scene.poses:
            lines += _turning_yaml(scene, vec)
        return "\n".join(lines) + "\n"


def _turning_yaml(scene: Scene, vec: Callable[[Sequence[Num]], str]) -> list[str]:
    """The `poses:`, `turns:`, `goal_pose` and `rotation_set` lines of a robot that turns."""

    def boxes(items: tuple[Box, ...], indent: str) -> list[str]:
        if not items:
            return [f"{indent}obstacles: []"]
        out = [f"{indent}obstacles:"]
        for box in map(_as_box, items):
            named = f", name: {_quote(box.name)}" if box.name else ""
            out.append(f"{indent}  - {{lo: {vec(box.lo)}, hi: {vec(box.hi)}{named}}}")
        return out

    lines = []
    if scene.rotation_set is not None:
        lines.append(f"rotation_set: {_quote(scene.rotation_set)}")
    lines.append("poses:")
    for i, pose in enumerate(scene.poses):
        rotation = f"rotation: {vec(pose.rotation)}" if pose.rotation is not None else ""
        if i == 0:  # its obstacles are the scene's
            lines.append(f"  - {{{rotation}}}")
            continue
        lines.append(f"  - {rotation}" if rotation else "  - obstacles: []" if not pose.obstacles else "  -")
        if rotation or pose.obstacles:
            lines += boxes(pose.obstacles, "    ")
    if scene.turns:
        lines.append("turns:")
        for turn in scene.turns:
            lines.append(f"  - between: [{turn.between[0]}, {turn.between[1]}]")
            lines += boxes(turn.obstacles, "    ")
    if scene.goal_pose is not None:
        lines.append(f"goal_pose: {scene.goal_pose}")
    return lines


def _as_box(box: Any) -> Box:
    """A `Box` from a scene file's forms of an obstacle (a `Box`, [lo, hi] or a mapping)."""
    if isinstance(box, Box):
        return box
    if isinstance(box, dict):
        return Box(tuple(box["lo"]), tuple(box["hi"]), box.get("name"))
    lo, hi = box
    return Box(tuple(lo), tuple(hi))


def _quote(text: str) -> str:
    from ..text import yaml_quoted

    return yaml_quoted(text)
