"""Scene files -> validated `Scene`s: every problem collected, located, then raised as one
`SceneError` (see `../shared/CONTRACT.md`, "Scene file")."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, NamedTuple

from ..errors import SceneError, SceneProblem
from ..numbers import Num
from .compose import YNode, compose, from_value, int_box
from .model import Box, Domain, Frame, Point, Pose, Robot, Scene, Turn
from .reader import Reader, parse_number

KEYS = (
    "name", "space", "start", "goal", "obstacles", "clearance", "segments", "max_length", "domain", "frame",
    "cover", "robots", "max_makespan", "orientation", "poses", "turns", "goal_pose", "rotation_set",
)  # fmt: skip
POSE_KEYS = ("rotation", "obstacles")
TURN_KEYS = ("between", "obstacles")
MAX_POSES = 1000
FRAME_KEYS = ("origin", "step", "y_axis")
Y_AXES = ("up", "down")
COVERS = ("conservative",)
OBSTACLE_KEYS = ("lo", "hi", "name")
ROBOT_KEYS = ("name", "start", "goal", "size", "clearance", "segments")
MAX_ROBOTS = 1000
MAX_SEGMENTS = 10_000


class Field(NamedTuple):
    """A number read from a --flag (which wins) or from the file: its value (None when
    absent or wrong), the name to report it by, and its node (None for a flag)."""

    value: Num | None
    name: str
    node: YNode | None


def load_scene(text: str, source: str = "<scene>", overrides: Mapping[str, str] | None = None) -> Scene:
    """Validate a scene; `overrides` maps segments/clearance/max_length to CLI text."""
    return _scene(compose(text, source), source, overrides)


def scene_from_mapping(data: Mapping[str, Any], source: str = "<dict>") -> Scene:
    """Validate a scene given as a mapping of its fields (the scene file's keys; numbers as
    int, Fraction, float or decimal text; obstacles as mappings, [lo, hi] pairs or `Box`)."""
    if not isinstance(data, Mapping):
        raise SceneError([SceneProblem(source, 0, 0, "scene", "must be a mapping of scene fields")])
    fields = dict(data)
    if "obstacles" in fields and isinstance(fields["obstacles"], (list, tuple)):
        fields["obstacles"] = [_obstacle_value(b) for b in fields["obstacles"]]
    return _scene(from_value(fields, source), source, None)


def checked(scene: Scene, **changes: Any) -> Scene:
    """`scene` with `changes` (segments, clearance, max_length, ...), validated as a scene
    file would be: a `Scene` built in code gets the same checks as one read from YAML."""
    fields = {key: value for key, value in scene._asdict().items() if key in KEYS}
    fields["obstacles"] = list(scene.obstacles)
    for key in ("frame", "cover", "max_makespan", "orientation", "goal_pose", "rotation_set"):
        if fields[key] is None:
            del fields[key]
    if scene.poses:
        fields["poses"] = [
            {**({"rotation": p.rotation} if p.rotation is not None else {}),
             **({"obstacles": [_obstacle_value(b) for b in p.obstacles]} if i else {})}
            for i, p in enumerate(scene.poses)
        ]  # fmt: skip
        fields["turns"] = [
            {"between": list(t.between), "obstacles": [_obstacle_value(b) for b in t.obstacles]}
            for t in scene.turns
        ]
    else:
        del fields["poses"], fields["turns"]
    if scene.frame is not None:
        fields["frame"] = scene.frame._asdict()
    if fields["segments"] == 0:  # a Scene built in code without N: missing, unless given now
        del fields["segments"]
    if scene.robots:
        del fields["start"], fields["goal"]
        fields["robots"] = [robot._asdict() for robot in scene.robots]
        for robot in fields["robots"]:
            del robot["line"]
            if not robot["segments"] or "segments" in changes:  # segments=N: every robot's, as --segments
                del robot["segments"]
    else:
        del fields["robots"]
    fields.update(changes)
    valid = scene_from_mapping(fields, scene.source)
    given = scene.obstacles  # a Scene built in code may hold the short forms of a file
    if all(isinstance(b, Box) for b in given) and valid.obstacles == tuple(
        Box(b.lo, b.hi, b.name) for b in given
    ):
        valid = valid._replace(obstacles=tuple(given))  # their line numbers kept
    if valid.robots == tuple(robot._replace(line=0) for robot in scene.robots):
        valid = valid._replace(robots=scene.robots)
    return valid


def _obstacle_value(box: Any) -> Any:
    if isinstance(box, Box):
        fast = None if box.name else int_box(box.lo, box.hi)  # read without a node per number
        return fast or {"lo": box.lo, "hi": box.hi, **({"name": box.name} if box.name else {})}
    return box


def _scene(root: YNode, source: str, overrides: Mapping[str, str] | None) -> Scene:
    r = Reader(source)
    fields = r.mapping(root, "scene", KEYS)
    domain = _domain(r, fields)
    integer = domain == "int"
    several = "robots" in fields
    for key in ("space",) if several else ("space", "start", "goal"):
        if key not in fields:
            r.fail(root, key, "missing (required)")
    if several:
        for key in ("start", "goal"):
            if key in fields:
                r.fail(fields[key], key, "give start and goal, or robots, not both")
    space = _space(r, fields, integer)
    ends = {key: _end(r, fields, key, integer, space) for key in ("start", "goal") if key in fields}
    obstacles = _obstacles(r, fields.get("obstacles"), integer, len(space) if space else None)
    limits = _limits(r, root, fields, overrides or {}, integer)
    name = r.text(fields["name"], "name") if "name" in fields else None
    frame = _frame(r, fields["frame"], len(space) if space else None) if "frame" in fields else None
    cover = _cover(r, fields["cover"]) if "cover" in fields else None
    orientation = _orientation(r, fields["orientation"], space) if "orientation" in fields else None
    segments, clearance, max_length = limits
    clearance = 1 if clearance is None else clearance
    robots = _robots(r, fields["robots"], integer, space, clearance) if several else ()
    max_makespan = None
    if "max_makespan" in fields:
        max_makespan = r.number(fields["max_makespan"], "max_makespan", integer)
        if not several:
            r.fail(fields["max_makespan"], "max_makespan", "is for a scene with robots (robots:)")
        elif max_makespan is not None and max_makespan < 0:
            r.fail(fields["max_makespan"], "max_makespan", f"must be >= 0, got {max_makespan}")
    turning = _turning(r, fields, integer, space, tuple(obstacles))
    if turning[0] and several:
        r.fail(fields["poses"], "poses", "is for one robot that turns, not a scene with robots")
    if "segments" in (overrides or {}):  # --segments N: every robot's N
        robots = tuple(robot._replace(segments=0) for robot in robots)
    error = r.error()
    if error is not None:
        raise error
    assert space is not None and segments is not None
    if robots:  # the first robot's, for code that reads one robot (`Scene.robots`)
        ends = {"start": robots[0].start, "goal": robots[0].goal}
    return Scene(
        space=space,
        start=ends["start"] or (),
        goal=ends["goal"] or (),
        obstacles=tuple(obstacles),
        segments=int(segments),
        clearance=clearance,
        max_length=max_length,
        domain=domain,
        name=name,
        source=source,
        frame=frame,
        cover=cover,
        robots=robots,
        max_makespan=max_makespan,
        orientation=orientation,
        poses=turning[0],
        turns=turning[1],
        goal_pose=turning[2],
        rotation_set=turning[3],
    )


def _turning(
    r: Reader, fields: dict[str, YNode], integer: bool, space: Point | None, obstacles: tuple[Box, ...]
) -> tuple[tuple[Pose, ...], tuple[Turn, ...], int | None, str | None]:
    """A robot that turns: `poses:` (pose 0 the start's, with the scene's obstacles),
    `turns:` (pairs of poses, each once, with the obstacles of the turn), `goal_pose` and
    `rotation_set`; the last three only with `poses`."""
    dim = len(space) if space else None
    if "poses" not in fields:
        for key in ("turns", "goal_pose", "rotation_set"):
            if key in fields:
                r.fail(fields[key], key, "is for a robot that turns (poses:)")
        return (), (), None, None
    node = fields["poses"]
    if not r.check_tag(node, "poses"):
        return (), (), None, None
    if node.kind != "seq" or not node.value:
        r.fail(node, "poses", "must be a list of poses {rotation, obstacles}, at least one")
        return (), (), None, None
    if len(node.value) > MAX_POSES:
        r.fail(node, "poses", f"at most {MAX_POSES} poses, got {len(node.value)}")
        return (), (), None, None
    poses = []
    for i, item in enumerate(node.value):
        field = f"poses[{i}]"
        if not r.check_tag(item, field):
            continue
        if item.kind != "map":
            r.fail(item, field, "must be a mapping {rotation, obstacles}")
            continue
        own = r.mapping(item, field, POSE_KEYS)
        rotation = _orientation(r, own["rotation"], space, f"{field}.rotation") if "rotation" in own else None
        boxes = obstacles
        if i == 0 and "obstacles" in own:
            said = "pose 0 is the start's: its obstacles are the scene's"
            r.fail(own["obstacles"], f"{field}.obstacles", said)
        elif i:
            boxes = tuple(_obstacles(r, own.get("obstacles"), integer, dim, f"{field}.obstacles"))
        poses.append(Pose(rotation, boxes, item.line))
    turns = _turns(r, fields.get("turns"), integer, dim, len(node.value))
    goal_pose = None
    if "goal_pose" in fields:
        value = r.number(fields["goal_pose"], "goal_pose", True)
        if value is not None and not 0 <= value < len(node.value):
            said = f"must name a pose, 0 to {len(node.value) - 1}, got {value}"
            r.fail(fields["goal_pose"], "goal_pose", said)
        goal_pose = None if value is None else int(value)
    name = r.text(fields["rotation_set"], "rotation_set") if "rotation_set" in fields else None
    return tuple(poses), turns, goal_pose, name


def _turns(r: Reader, node: YNode | None, integer: bool, dim: int | None, count: int) -> tuple[Turn, ...]:
    if node is None or not r.check_tag(node, "turns"):
        return ()
    if node.kind != "seq":
        r.fail(node, "turns", "must be a list of turns {between: [i, j], obstacles}")
        return ()
    out: list[Turn] = []
    seen: dict[frozenset[int], int] = {}
    for i, item in enumerate(node.value):
        field = f"turns[{i}]"
        if not r.check_tag(item, field):
            continue
        if item.kind != "map":
            r.fail(item, field, "must be a mapping {between: [i, j], obstacles}")
            continue
        own = r.mapping(item, field, TURN_KEYS)
        if "between" not in own:
            r.fail(item, f"{field}.between", "missing (required)")
            continue
        pair = r.vector(own["between"], f"{field}.between", True, 2)
        if pair is None:
            continue
        a, b = int(pair[0]), int(pair[1])
        if a == b or not (0 <= a < count and 0 <= b < count):
            said = f"must name two poses, 0 to {count - 1}, got [{a}, {b}]"
            r.fail(own["between"], f"{field}.between", said)
            continue
        key = frozenset((a, b))
        if key in seen:
            r.fail(own["between"], f"{field}.between", f"turns[{seen[key]}] gives this turn too")
            continue
        seen[key] = i
        boxes = tuple(_obstacles(r, own.get("obstacles"), integer, dim, f"{field}.obstacles"))
        out.append(Turn((a, b), boxes, item.line))
    return tuple(out)


def _orientation(r: Reader, node: YNode, space: Point | None, field: str = "orientation") -> Point | None:
    """A robot's orientation: a unit quaternion [w, x, y, z] (to 1e-6); `orientation` is
    3D only, a pose's rotation may turn a planar robot too (about z)."""
    if not r.check_tag(node, field):
        return None
    if node.kind != "seq" or len(node.value) != 4:
        r.fail(node, field, "must be a unit quaternion [w, x, y, z]")
        return None
    values = [r.number(item, f"{field}[{i}]", False) for i, item in enumerate(node.value)]
    if any(v is None for v in values):
        return None
    quaternion = tuple(v for v in values if v is not None)
    if field == "orientation" and space is not None and len(space) != 3:
        r.fail(node, field, "is for a 3D scene (the robot's turn in space)")
        return None
    if abs(sum(float(v) ** 2 for v in quaternion) - 1) > 1e-6:
        r.fail(node, field, f"must be a unit quaternion, got {[str(v) for v in quaternion]}")
        return None
    return quaternion


def _robots(r: Reader, node: YNode, integer: bool, space: Point | None, clearance: Num) -> tuple[Robot, ...]:
    """The robots of `robots:`, each field checked as one robot's are (`_end`, `_limits`);
    names given or `robot1`, `robot2`, ..., and unique."""
    if not r.check_tag(node, "robots"):
        return ()
    if node.kind != "seq" or not node.value:
        r.fail(node, "robots", "must be a list of robots {name, start, goal, size, clearance}, at least one")
        return ()
    if len(node.value) > MAX_ROBOTS:
        r.fail(node, "robots", f"at most {MAX_ROBOTS} robots, got {len(node.value)}")
        return ()
    out = []
    names: dict[str, int] = {}
    for i, item in enumerate(node.value):
        field = f"robots[{i}]"
        if not r.check_tag(item, field):
            continue
        if item.kind != "map":
            r.fail(item, field, "must be a mapping {name, start, goal, size, clearance}")
            continue
        fields = r.mapping(item, field, ROBOT_KEYS)
        robot = _robot(r, item, field, fields, integer, space, clearance, f"robot{i + 1}")
        if robot is None:
            continue
        if robot.name in names:
            r.fail(
                fields.get("name", item),
                f"{field}.name",
                f"{robot.name!r} names robots[{names[robot.name]}] too",
            )
            continue
        names[robot.name] = i
        out.append(robot)
    return tuple(out)


def _robot(
    r: Reader, node: YNode, field: str, fields: dict[str, YNode], integer: bool, space: Point | None,
    clearance: Num, default_name: str,
) -> Robot | None:  # fmt: skip
    for key in ("start", "goal"):
        if key not in fields:
            r.fail(node, f"{field}.{key}", "missing (required)")
    ends = {
        key: _end(r, fields, key, integer, space, f"{field}.{key}")
        for key in ("start", "goal")
        if key in fields
    }
    name = r.text(fields["name"], f"{field}.name") if "name" in fields else default_name
    own: Num | None = clearance
    if "clearance" in fields:
        own = r.number(fields["clearance"], f"{field}.clearance", integer)
        if own is not None and own < 0:
            r.fail(fields["clearance"], f"{field}.clearance", f"must be >= 0, got {own}")
            own = None
    segments = 0
    if "segments" in fields:
        n = r.number(fields["segments"], f"{field}.segments", True)
        if n is not None and not 1 <= n <= MAX_SEGMENTS:
            r.fail(fields["segments"], f"{field}.segments", f"must be between 1 and {MAX_SEGMENTS}, got {n}")
            n = None
        segments = -1 if n is None else int(n)
    size: Point | None = None if own is None else (own,) * (len(space) if space else 0)
    if "size" in fields:  # a half-extent: a half is allowed in an int scene (two robots' sum counts)
        size = _size(r, fields["size"], f"{field}.size", len(space) if space else None)
    ok = (
        None not in (ends.get("start"), ends.get("goal"), name, own, size)
        and len(ends) == 2
        and segments >= 0
    )
    if not ok or space is None:
        return None
    assert own is not None and size is not None and name is not None
    return Robot(name, ends["start"], ends["goal"], size, own, segments, node.line)  # type: ignore[arg-type]


def _size(r: Reader, node: YNode, field: str, dim: int | None) -> Point | None:
    if node.kind == "seq":
        size = r.vector(node, field, False, dim)
    else:
        one = r.number(node, field, False)
        size = None if one is None or dim is None else (one,) * dim
    if size is not None and any(v < 0 for v in size):
        r.fail(node, field, f"every half-extent must be >= 0, got {[str(v) for v in size]}")
        return None
    return size


def _frame(r: Reader, node: YNode, dim: int | None) -> Frame | None:
    if node.kind != "map":
        r.fail(node, "frame", "must be a mapping {origin: [...], step: [...]}")
        return None
    fields = r.mapping(node, "frame", FRAME_KEYS)
    values = {}
    for key in FRAME_KEYS[:2]:
        if key not in fields:
            r.fail(node, f"frame.{key}", "missing (required)")
            continue
        values[key] = r.vector(fields[key], f"frame.{key}", False, dim)
    origin, step = values.get("origin"), values.get("step")
    if step is not None and any(s == 0 for s in step):
        r.fail(fields["step"], "frame.step", "every step must be nonzero")
        return None
    y_axis = r.text(fields["y_axis"], "frame.y_axis") if "y_axis" in fields else "up"
    if y_axis is None:
        return None
    if y_axis not in Y_AXES:
        r.fail(fields["y_axis"], "frame.y_axis", f"must be up or down, got {y_axis!r}")
        return None
    return None if origin is None or step is None else Frame(origin, step, y_axis)


def _cover(r: Reader, node: YNode) -> str | None:
    value = r.text(node, "cover")
    if value is not None and value not in COVERS:
        r.fail(node, "cover", f"must be {' or '.join(COVERS)}, got {value!r}")
        return None
    return value


def _domain(r: Reader, fields: dict[str, YNode]) -> Domain:
    if "domain" not in fields:
        return "int"
    value = r.text(fields["domain"], "domain")
    if value in ("int", "real"):
        return "int" if value == "int" else "real"
    if value is not None:
        r.fail(fields["domain"], "domain", f"must be 'int' or 'real', got {value!r}")
    return "int"


def _space(r: Reader, fields: dict[str, YNode], integer: bool) -> Point | None:
    if "space" not in fields:
        return None
    space = r.vector(fields["space"], "space", integer, None)
    if space is not None and any(w <= 0 for w in space):
        r.fail(fields["space"], "space", "every size must be > 0")
    return space


def _end(
    r: Reader, fields: dict[str, YNode], key: str, integer: bool, space: Point | None, field: str = ""
) -> Point | None:
    field = field or key
    point = r.vector(fields[key], field, integer, len(space) if space else None)
    if (
        point is not None
        and space is not None
        and not all(0 <= p <= w for p, w in zip(point, space, strict=True))
    ):
        r.fail(fields[key], field, f"{list(point)} lies outside the space {list(space)}")
    return point


def _obstacles(
    r: Reader, node: YNode | None, integer: bool, dim: int | None, field: str = "obstacles"
) -> list[Box]:
    if node is None or not r.check_tag(node, field):
        return []
    if node.kind != "seq":
        r.fail(node, field, "must be a list")
        return []
    if dim is None:
        return []
    boxes = (_obstacle(r, item, f"{field}[{i}]", integer, dim) for i, item in enumerate(node.value))
    return [box for box in boxes if box is not None]


def _obstacle(r: Reader, node: YNode, field: str, integer: bool, dim: int) -> Box | None:
    if not r.check_tag(node, field):
        return None
    name = None
    ints = getattr(node, "ints", None)  # an obstacle line read without YAML (`compose.IntLine`)
    if ints is None and not integer:  # its decimals, in a real scene (`compose.BoxLine`)
        ints = getattr(node, "decimals", None)
    if ints is not None and len(ints[0]) == len(ints[1]) == dim:
        lo, hi = ints
        name = getattr(node, "name", None)
    elif node.kind == "map":
        fields = r.mapping(node, field, OBSTACLE_KEYS)
        for key in ("lo", "hi"):
            if key not in fields:
                r.fail(node, field, f"missing {key!r}")
        lo = r.vector(fields["lo"], f"{field}.lo", integer, dim) if "lo" in fields else None
        hi = r.vector(fields["hi"], f"{field}.hi", integer, dim) if "hi" in fields else None
        if "name" in fields:
            name = r.text(fields["name"], f"{field}.name")
    elif node.kind == "seq" and len(node.value) == 2:
        lo = r.vector(node.value[0], f"{field}[0]", integer, dim)
        hi = r.vector(node.value[1], f"{field}[1]", integer, dim)
    else:
        r.fail(node, field, "must be {lo: [...], hi: [...]} or [[lo...], [hi...]]")
        return None
    if lo is None or hi is None:
        return None
    bad = [i for i in range(dim) if lo[i] > hi[i]]
    if bad:
        r.fail(node, field, f"lo > hi on axis {'xyz'[bad[0]]} ({lo[bad[0]]} > {hi[bad[0]]})")
        return None
    return Box(lo, hi, name, node.line)


def _limits(
    r: Reader, root: YNode, fields: dict[str, YNode], overrides: Mapping[str, str], integer: bool
) -> tuple[Num | None, Num | None, Num | None]:
    """segments, clearance and max_length, each checked against its range."""
    segments = _number(r, fields, overrides, "segments", True)
    if segments.value is None and segments.name == "segments" and "segments" not in fields:
        r.fail(root, "segments", "missing (required; or give it as an override: --segments N, segments=N)")
    elif segments.value is not None and not 1 <= segments.value <= MAX_SEGMENTS:
        r.fail(segments.node, segments.name, f"must be between 1 and {MAX_SEGMENTS}, got {segments.value}")
    clearance = _number(r, fields, overrides, "clearance", integer)
    if clearance.value is not None and clearance.value < 0:
        r.fail(clearance.node, clearance.name, f"must be >= 0, got {clearance.value}")
    max_length = _number(r, fields, overrides, "max_length", integer)
    if max_length.value is not None and max_length.value < 0:
        r.fail(max_length.node, max_length.name, f"must be >= 0, got {max_length.value}")
    return segments.value, clearance.value, max_length.value


def _number(
    r: Reader, fields: dict[str, YNode], overrides: Mapping[str, str], key: str, integer: bool
) -> Field:
    if key in overrides:
        flag = "--" + key.replace("_", "-")
        try:
            return Field(parse_number(str(overrides[key]), integer), flag, None)
        except ValueError as exc:
            r.fail(None, flag, str(exc))
            return Field(None, flag, None)
    if key not in fields:
        return Field(None, key, None)
    return Field(r.number(fields[key], key, integer), key, fields[key])


def read_scene(path: str, overrides: Mapping[str, str] | None = None) -> Scene:
    """Load a scene file; '-' reads standard input."""
    from ..errors import UsageError
    from ..files import read_input

    source = "<stdin>" if path == "-" else path
    try:
        data = read_input(path, "scene", source)
    except UsageError as exc:
        message = str(exc).removeprefix(f"{source}: ")
        raise SceneError([SceneProblem(source, 0, 0, "", message)]) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        col = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise SceneError(
            [SceneProblem(source, line, col, "", f"not UTF-8 text (byte {exc.start})")]
        ) from None
    del data  # the text alone from here: a large file is not held twice
    return load_scene(text, source, overrides)
