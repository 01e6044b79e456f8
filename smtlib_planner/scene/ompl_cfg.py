"""OMPL.app problem files (`.cfg`): a world mesh, a robot mesh, a start and a goal pose and
the volume the robot's reference point may take, read with OMPL.app's conventions:

- the meshes are named relative to the `.cfg`;
- a COLLADA file whose `up_axis` is `Z_UP` is turned Y-up as assimp does, (x, y, z) ->
  (x, z, -y), and the `.cfg`'s start, goal and volume are in that frame;
- the robot's reference point is the mean of its vertices, each once (`mesh.vertex_mean`,
  as `RigidBodyGeometry::getRobotCenter` takes it); the robot keeps the start orientation
  (`start.theta` about `start.axis.*`), and a goal with another orientation is refused
  (planc plans translations) unless the import lets the robot turn (`--rotations`).
"""

from __future__ import annotations

import configparser
import math
import os
import re
from typing import Any, NamedTuple

from .mesh import World, WorldProblem, fail, read_world, vertex_mean

Vector = tuple[float, float, float]


class Problem(NamedTuple):
    world: World
    robot: Any  # the robot's vertices, about its reference point, at the start orientation
    start: Vector
    goal: Vector
    bounds: tuple[Vector, Vector] | None
    name: str
    orientation: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)  # the start's, [w, x, y, z]
    robot_closed: Any = None  # per robot triangle: part of a closed part (`mesh.closed_triangles`)
    goal_orientation: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)  # the goal's


MAX_COORDINATE = 1e12  # a .cfg's numbers past this are refused (1e300 overflowed the lattice)


def _parser(path: str) -> configparser.ConfigParser:
    """The `.cfg` read as OMPL.app reads it: a BOM skipped, `%` a plain character (no
    interpolation), keys repeated outside `[problem]` accepted (OMPL.app's own Home.cfg
    repeats `aps` under `[planner]`; the last one counts); a key repeated in `[problem]`,
    text that is not UTF-8, or more than `files.CAPS["cfg"]` is a one-line `SceneError`."""
    from ..errors import SceneError, SceneProblem, UsageError
    from ..files import read_input
    from ..text import shown

    try:
        data = read_input(path, "cfg")
    except UsageError as exc:
        raise fail(path, "", str(exc).removeprefix(f"{path}: ")) from None
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        at = data.count(b"\n", 0, exc.start) + 1
        raise SceneError([SceneProblem(path, at, 1, "", f"not UTF-8 text (byte {exc.start})")]) from None
    section, seen = "", set()
    for number, line in enumerate(text.splitlines(), start=1):
        stripped = line.strip()
        if stripped.startswith("[") and stripped.endswith("]"):
            section = stripped[1:-1].strip()
        elif section == "problem" and "=" in stripped and not stripped.startswith(("#", ";")):
            key = stripped.split("=", 1)[0].strip().lower()
            if key in seen:
                problem = SceneProblem(path, number, 1, f"problem.{shown(key, 80)}", "given twice")
                raise SceneError([problem])
            seen.add(key)
    parser = configparser.ConfigParser(interpolation=None, strict=False)
    try:
        parser.read_string(text, path)
    except configparser.Error as exc:
        message = shown(exc.message.splitlines()[0], 200)
        raise fail(path, "", f"not an OMPL.app problem file: {message}") from None
    return parser


def read_cfg(path: str, turning: bool = False) -> Problem:
    """The problem of an OMPL.app `.cfg`; without `turning`, a goal whose orientation is
    not the start's is refused (the robot keeps the start orientation)."""
    parser = _parser(path)
    if not parser.has_section("problem"):
        raise fail(path, "problem", "an OMPL.app problem file has a [problem] section")
    section = parser["problem"]

    def number(key: str, default: float | None = None) -> float:
        text = section.get(key)
        if text is None:
            if default is None:
                raise fail(path, key, "missing (required)")
            return default
        try:
            value = float(text)
        except ValueError:
            raise fail(path, key, f"must be a number, got {text!r}") from None
        if not math.isfinite(value):
            raise fail(path, key, f"must be a finite number, got {text!r}")
        if abs(value) > MAX_COORDINATE:
            raise fail(path, key, f"must be at most {MAX_COORDINATE:.0e} in size, got {text!r}")
        return value

    def pose(which: str) -> tuple[Vector, float, Vector]:
        where = (number(f"{which}.x"), number(f"{which}.y"), number(f"{which}.z"))
        theta = number(f"{which}.theta", 0.0)
        axis = (
            number(f"{which}.axis.x", 0.0),
            number(f"{which}.axis.y", 0.0),
            number(f"{which}.axis.z", 1.0),
        )
        return where, theta, axis

    folder = os.path.dirname(path)
    meshes = {}
    for key in ("world", "robot"):
        name = section.get(key)
        if not name:
            raise fail(path, key, "missing (required): the mesh file, relative to the .cfg")
        meshes[key] = _y_up(read_world(os.path.join(folder, name)))
    start, theta, axis = pose("start")
    goal, goal_theta, goal_axis = pose("goal")
    if not turning and not _same_rotation(theta, axis, goal_theta, goal_axis):
        raise fail(
            path, "goal.theta",
            "the goal's orientation differs from the start's: planc plans translations of the robot, "
            "which keeps the start orientation, unless --rotations lets it turn",
        )  # fmt: skip
    robot = meshes["robot"].triangles.reshape(-1, 3)
    if not len(robot):
        raise fail(path, "robot", "the robot mesh has no triangle")
    robot = _rotated(robot - vertex_mean(robot), theta, axis)
    bounds = None
    keys = [f"volume.{c}.{a}" for c in ("min", "max") for a in "xyz"]
    if any(section.get(k) is not None for k in keys):
        lo = (number("volume.min.x"), number("volume.min.y"), number("volume.min.z"))
        hi = (number("volume.max.x"), number("volume.max.y"), number("volume.max.z"))
        bounds = (lo, hi)
    name = os.path.splitext(os.path.basename(path))[0]
    return Problem(
        meshes["world"], robot, start, goal, bounds, name, quaternion(theta, axis), meshes["robot"].closed,
        quaternion(goal_theta, goal_axis),
    )  # fmt: skip


def quaternion(theta: float, axis: Vector) -> tuple[float, float, float, float]:
    """The unit quaternion [w, x, y, z] of a turn by `theta` about `axis` (OMPL.app's
    `start.theta` and `start.axis.*`); the identity for no turn."""
    norm = math.sqrt(sum(a * a for a in axis))
    if theta == 0 or norm == 0:
        return (1.0, 0.0, 0.0, 0.0)
    half = math.sin(theta / 2) / norm
    return (math.cos(theta / 2), axis[0] * half, axis[1] * half, axis[2] * half)


def _y_up(world: World) -> World:
    """A COLLADA file that says `Z_UP`, turned Y-up as assimp does: (x, y, z) -> (x, z, -y)."""
    if not world.source.lower().endswith(".dae"):
        return world
    with open(world.source, encoding="utf-8", errors="replace") as f:
        head = f.read(1 << 16)
    found = re.search(r"<up_axis>\s*(\w+)\s*</up_axis>", head)
    if found is None or found.group(1).upper() != "Z_UP":
        return world

    def turn(v: Any) -> Any:
        import numpy as np

        return np.stack([v[..., 0], v[..., 2], -v[..., 1]], axis=-1) if v.size else v

    voxels = turn(world.voxels)
    if len(voxels):  # a box's corners, re-sorted per axis after the turn
        import numpy as np

        voxels = np.stack([voxels.min(axis=1), voxels.max(axis=1)], axis=1)
    return world._replace(triangles=turn(world.triangles), voxels=voxels)


def _rotation(theta: float, axis: Vector) -> Any:
    import numpy as np

    v = np.asarray(axis, dtype=float)
    norm = float(np.linalg.norm(v))
    if theta == 0 or norm == 0:
        return np.eye(3)
    x, y, z = v / norm
    k = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + math.sin(theta) * k + (1 - math.cos(theta)) * (k @ k)  # Rodrigues


def _rotated(points: Any, theta: float, axis: Vector) -> Any:
    return points @ _rotation(theta, axis).T


def _same_rotation(t1: float, a1: Vector, t2: float, a2: Vector) -> bool:
    import numpy as np

    return bool(np.allclose(_rotation(t1, a1), _rotation(t2, a2), atol=1e-9))


def world_problem(path: str, turning: bool = False) -> WorldProblem:
    """The problem of `path` as `planc import PROBLEM.cfg` covers it (`read_cfg`)."""
    from .rotations import Robot

    problem = read_cfg(path, turning)
    below, above = -problem.robot.min(axis=0), problem.robot.max(axis=0)
    note = f"the robot of {path}, about its vertices' mean, at the start orientation"
    robot = Robot(problem.robot.reshape(-1, 3, 3), problem.robot_closed, problem.orientation)
    return WorldProblem(
        problem.world, problem.start, problem.goal, problem.bounds, problem.name, below, above, note,
        problem.orientation, robot, problem.goal_orientation,
    )  # fmt: skip
