"""OMPL.app-style problems of the five kinds OMPL.app's rigid-body benchmarks are (its own
resources are not redistributable, so they are built here with trimesh's boxes and
cylinders, each with a `.cfg` as OMPL.app reads one):

- `cage` (bugtrap's kind): a rod 3 long, standing upright in a closed cage 5 wide, whose
  only exit is a square hole 0.6 wide in one wall.  Only lying along the hole's axis does
  the rod pass, so it must tip over inside (a turn no yaw makes) and stand up outside.
- `door` (Home's kind): a table (a top and four legs, 2 x 1.2 x 0.9) in a room whose door is
  1.1 wide and 2.2 high.  Upright or turned about the vertical, the table is at least 1.2
  wide; only on its side (0.9) does it pass.
- `corner` (Apartment's kind): a box 2 long and 0.5 thick in a corridor 1 wide that turns a
  corner, with a bay 3 x 3 at the corner; it yaws in the bay, and nowhere else it can.
- `cubicles` (cubicles' kind): a box 0.3 wide translating through three partitions, each
  with a gap 0.8 wide: narrower than two cells at the default cell side (side / 64 = 0.5).
- `z-up` (COLLADA, OMPL.app's own format): a world and a robot in Z_UP COLLADA files, the
  robot a cone whose vertex list and triangle corners have means 0.45 apart; it passes a
  slot with 0.1 to spare either side, so a reference point off by more is a collision.

`building(root)` is the bundled building of the repository at `root`, imported as a mesh
with a beam for a robot (the benchmarks' problem on a bundled mesh).

`build(kind, folder)` writes the meshes and `problem.cfg` and returns a `Kind`: the `.cfg`,
and for an independent check the robot's body (its triangles about its vertex mean, in the
frame OMPL.app reads the file in, worked out here from the vertices as written, not by
the importer) and the world's triangles in that frame.
"""

from __future__ import annotations

import itertools
import math
from pathlib import Path
from typing import Any, NamedTuple

KINDS = ("cage", "door", "corner", "cubicles", "z-up")

CFG = """[problem]
world = {world}
robot = {robot}
start.x = {start[0]}
start.y = {start[1]}
start.z = {start[2]}
start.theta = {theta}
start.axis.x = {axis[0]}
start.axis.y = {axis[1]}
start.axis.z = {axis[2]}
goal.x = {goal[0]}
goal.y = {goal[1]}
goal.z = {goal[2]}
goal.theta = {goal_theta}
goal.axis.x = {axis[0]}
goal.axis.y = {axis[1]}
goal.axis.z = {axis[2]}
volume.min.x = {low[0]}
volume.min.y = {low[1]}
volume.min.z = {low[2]}
volume.max.x = {high[0]}
volume.max.y = {high[1]}
volume.max.z = {high[2]}
"""


def _trimesh() -> Any:
    """trimesh, untyped (its annotations are partial), imported when a problem is built."""
    import importlib

    return importlib.import_module("trimesh")


class Kind(NamedTuple):
    name: str
    cfg: Path
    world: Any  # T x 3 x 3, in OMPL.app's frame
    body: Any  # the robot's T x 3 x 3 about its vertex mean, before the start orientation
    start_q: tuple[float, float, float, float]  # [w, x, y, z]
    goal_q: tuple[float, float, float, float]
    low: tuple[float, float, float]
    high: tuple[float, float, float]
    up: str  # the axis yaw turns about
    start: tuple[float, float, float]
    goal: tuple[float, float, float]
    flags: tuple[str, ...] = ()  # the import's flags besides the file (a mesh's: its start, goal, robot)

    @property
    def diagonal(self) -> float:
        return math.dist(self.low, self.high)

    def import_args(self) -> list[str]:
        """`planc import`'s arguments for this problem (the rotation set's flags not included)."""
        return [str(self.cfg), *self.flags]


def _slab(lo: tuple[float, ...], hi: tuple[float, ...]) -> Any:
    """A closed box from corner lo to corner hi."""
    trimesh = _trimesh()

    centre = [(a + b) / 2 for a, b in zip(lo, hi, strict=True)]
    extents = [b - a for a, b in zip(lo, hi, strict=True)]
    return trimesh.creation.box(extents=extents, transform=trimesh.transformations.translation_matrix(centre))


def _wall_with_hole(axis: int, at: tuple[float, float], lo: tuple[float, ...], hi: tuple[float, ...],
                    hole_lo: tuple[float, ...], hole_hi: tuple[float, ...]) -> list[Any]:  # fmt: skip
    """The slab [at] along `axis`, spanning lo..hi on the other two axes, less the hole
    hole_lo..hole_hi (on those axes): four slabs around the hole."""
    u, v = (a for a in range(3) if a != axis)
    parts = []
    for (u0, u1), (v0, v1) in (
        ((lo[u], hole_lo[u]), (lo[v], hi[v])), ((hole_hi[u], hi[u]), (lo[v], hi[v])),
        ((hole_lo[u], hole_hi[u]), (lo[v], hole_lo[v])), ((hole_lo[u], hole_hi[u]), (hole_hi[v], hi[v])),
    ):  # fmt: skip
        a, b = [0.0] * 3, [0.0] * 3
        a[axis], b[axis] = at
        a[u], b[u], a[v], b[v] = u0, u1, v0, v1
        parts.append(_slab(tuple(a), tuple(b)))
    return parts


def _cage() -> tuple[list[Any], Any, dict[str, Any]]:
    trimesh = _trimesh()

    lo, hi, t = (0.5, 0.5, 0.5), (5.5, 5.5, 5.5), 0.2  # the cage's inside, its walls t thick
    outer_lo, outer_hi = tuple(a - t for a in lo), tuple(b + t for b in hi)
    parts = [_slab(outer_lo, (lo[0], outer_hi[1], outer_hi[2]))]  # x = 0.3..0.5
    parts += _wall_with_hole(0, (hi[0], outer_hi[0]), outer_lo, outer_hi, (0, 2.7, 2.7), (0, 3.3, 3.3))
    for axis in (1, 2):
        for side in (0, 1):
            a, b = list(outer_lo), list(outer_hi)
            if side == 0:
                b[axis] = lo[axis]
            else:
                a[axis] = hi[axis]
            parts.append(_slab(tuple(a), tuple(b)))
    rod = trimesh.creation.cylinder(radius=0.15, height=3.0, sections=16)  # along z: upright
    where = dict(start=(3, 3, 3), goal=(9.5, 3, 3), low=(0, 0, 0), high=(12, 6, 6), theta=0, axis=(0, 0, 1))
    return parts, rod, where


def _door() -> tuple[list[Any], Any, dict[str, Any]]:
    trimesh = _trimesh()

    parts = _wall_with_hole(0, (4.9, 5.1), (0, 0, 0), (0, 5, 2.6), (0, 1.95, 0), (0, 3.05, 2.2))
    parts += [_slab((-0.2, -0.2, -0.2), (10.2, 5.2, 0)), _slab((-0.2, -0.2, 2.6), (10.2, 5.2, 2.8))]
    parts += [_slab((-0.2, -0.2, 0), (10.2, 0, 2.6)), _slab((-0.2, 5, 0), (10.2, 5.2, 2.6))]
    parts += [_slab((-0.2, 0, 0), (0, 5, 2.6)), _slab((10, 0, 0), (10.2, 5, 2.6))]
    table = [_slab((-1, -0.6, 0.8), (1, 0.6, 0.9))]
    for x, y in itertools.product((-0.95, 0.85), (-0.55, 0.45)):
        table.append(_slab((x, y, 0), (x + 0.1, y + 0.1, 0.8)))
    robot = trimesh.util.concatenate(table)
    where = dict(start=(2.5, 2.5, 1.3), goal=(7.5, 2.5, 1.3), low=(0, 0, 0), high=(10, 5, 2.6),
                 theta=0, axis=(0, 0, 1))  # fmt: skip
    return parts, robot, where


def _corner() -> tuple[list[Any], Any, dict[str, Any]]:
    trimesh = _trimesh()

    z0, z1 = -0.5, 1.5  # walls higher than the volume the robot's centre takes (z 0.25..0.75)
    parts = [
        _slab((-0.2, -0.2, z0), (9.2, 0, z1)),  # below leg 1 and the bay
        _slab((-0.2, 1, z0), (6, 9.2, z1)),  # above leg 1, left of the bay and of leg 2
        _slab((6, 3, z0), (7, 9.2, z1)),  # left of leg 2
        _slab((8, 3, z0), (9.2, 9.2, z1)),  # right of leg 2
        _slab((9, 0, z0), (9.2, 3, z1)),  # right of the bay
        _slab((-0.2, 0, z0), (0, 1, z1)),  # the corridor's closed end
    ]
    robot = trimesh.creation.box(extents=(2.0, 0.5, 0.5))
    where = dict(start=(1.5, 0.5, 0.5), goal=(7.5, 7.5, 0.5), low=(0, 0, 0.25), high=(9, 9, 0.75),
                 theta=0, goal_theta=math.pi / 2, axis=(0, 0, 1))  # fmt: skip
    return parts, robot, where


def _cubicles() -> tuple[list[Any], Any, dict[str, Any]]:
    trimesh = _trimesh()

    parts = []
    for x, gap in ((8, 25.3), (16, 5.1), (24, 17.7)):  # a gap 0.8 wide from y = gap
        parts.append(_slab((x, 0, 0), (x + 0.3, gap, 4)))
        parts.append(_slab((x, gap + 0.8, 0), (x + 0.3, 32, 4)))
    robot = trimesh.creation.box(extents=(0.3, 0.3, 0.3))
    where = dict(start=(3, 3, 2), goal=(29, 29, 2), low=(0, 0, 0.3), high=(32, 32, 3.7),
                 theta=0, axis=(0, 0, 1))  # fmt: skip
    return parts, robot, where


def _z_up() -> tuple[list[Any], Any, dict[str, Any]]:
    """In the file's Z-up frame: a wall y = 5..5.2 with a slot; a cone robot lying along x.
    OMPL.app reads both turned Y-up, (x, y, z) -> (x, z, -y), and the `.cfg` is in that frame.

    The cone (64 sections) has its apex in 64 triangles and each rim vertex in 4, so its
    triangle corners' mean lies 3/6 - 3/66 = 0.45 further along it than its vertex list's:
    the slot leaves 0.1 either side."""
    trimesh = _trimesh()

    parts = _wall_with_hole(1, (5, 5.2), (0, 0, 0), (10, 0, 4), (3.4, 0, 1.4), (6.6, 0, 2.6))
    robot = trimesh.creation.cone(radius=0.5, height=3.0, sections=64)
    robot.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, [0, 1, 0]))  # along +x
    # the vertex mean lies 3/66 from the base: the cone spans x 3.5..6.5 from there (Y-up: z = -y)
    at = 3.5 + 3 / 66
    where = dict(start=(at, 2, -2), goal=(at, 2, -8), low=(0, 0.5, -10), high=(10, 3.5, 0),
                 theta=0, axis=(0, 0, 1))  # fmt: skip
    return parts, robot, where


def building(root: Path) -> Kind:
    """The bundled three-storey building (`scenes/meshes/3storybuilding.glb`, Y up) with
    the start, goal and bounds of `docs/imports.md`'s example, the robot a beam 1.6 x 0.4
    x 0.4 (`--robot-size`, along x) instead of its cube."""
    path = root / "scenes" / "meshes" / "3storybuilding.glb"
    start, goal, size = (-12.0, 10.5, 20.0), (-12.0, 1.5, 60.0), (1.6, 0.4, 0.4)
    low, high = (-30.0, -1.0, -5.0), (40.0, 12.0, 70.0)

    def listed(values: tuple[float, ...]) -> str:
        return ",".join(map(str, values))

    flags = ["--resolution", "1.1", f"--start={listed(start)}", f"--goal={listed(goal)}"]
    flags += ["--robot-size", listed(size), f"--bounds={listed((*low, *high))}"]
    beam = _trimesh().creation.box(extents=size)
    body = _triangles(beam, about_mean=True)
    q = (1.0, 0.0, 0.0, 0.0)
    return Kind("building", path, _read(path, False), body, q, q, low, high, "y", start, goal, tuple(flags))


BUILDERS = {"cage": _cage, "door": _door, "corner": _corner, "cubicles": _cubicles, "z-up": _z_up}


def _z_up_text(mesh: Any) -> str:
    import logging

    trimesh = _trimesh()

    quiet = logging.getLogger("trimesh")
    level, quiet.level = quiet.level, logging.CRITICAL  # its normals warn without scipy
    try:
        text: str = trimesh.exchange.dae.export_collada(mesh).decode()
    finally:
        quiet.setLevel(level)
    assert "<up_axis>Y_UP</up_axis>" in text, "trimesh's COLLADA writer changed"
    return text.replace("<up_axis>Y_UP</up_axis>", "<up_axis>Z_UP</up_axis>")


def _triangles(loaded: Any, z_up: bool = False, about_mean: bool = False) -> Any:
    """A mesh's triangles as OMPL.app sees them: a Z_UP file's turned Y-up, (x, y, z) ->
    (x, z, -y), as assimp turns it; `about_mean`: about the mean of its vertices, each once
    (trimesh merges equal ones)."""
    import numpy as np

    vertices = np.asarray(loaded.vertices, dtype=float)
    if z_up:
        vertices = vertices[:, [0, 2, 1]] * [1, 1, -1]
    if about_mean:
        vertices = vertices - vertices.mean(axis=0)
    return vertices[np.asarray(loaded.faces)]


def _read(path: Path, z_up: bool, about_mean: bool = False) -> Any:
    """A mesh file's triangles (`_triangles`), the numbers as stored: an STL's are single
    precision."""
    return _triangles(_trimesh().load(str(path), force="mesh"), z_up, about_mean)


def build(kind: str, folder: Path) -> Kind:
    """Write `kind`'s meshes and `problem.cfg` into `folder` (module doc)."""
    trimesh = _trimesh()

    parts, robot, where = BUILDERS[kind]()
    world = trimesh.util.concatenate(parts)
    folder.mkdir(parents=True, exist_ok=True)
    if kind == "z-up":
        names = ("world.dae", "robot.dae")
        (folder / names[0]).write_text(_z_up_text(world))
        (folder / names[1]).write_text(_z_up_text(robot))
    else:
        names = ("world.stl", "robot.stl")
        world.export(str(folder / names[0]))
        robot.export(str(folder / names[1]))
    cfg = folder / "problem.cfg"
    cfg.write_text(CFG.format(world=names[0], robot=names[1], **{"goal_theta": where["theta"], **where}))
    world_tri, body = _read(folder / names[0], kind == "z-up"), _read(folder / names[1], kind == "z-up", True)
    where.setdefault("goal_theta", where["theta"])
    start_q, goal_q = (_quaternion(where[key], where["axis"]) for key in ("theta", "goal_theta"))
    up = "y" if kind == "z-up" else "z"
    low, high, ends = where["low"], where["high"], (where["start"], where["goal"])
    return Kind(kind, cfg, world_tri, body, start_q, goal_q, low, high, up, *ends)


def _quaternion(theta: float, axis: tuple[float, float, float]) -> tuple[float, float, float, float]:
    """[w, x, y, z] of a turn by theta about the unit `axis`."""
    half = math.sin(theta / 2)
    return (math.cos(theta / 2), axis[0] * half, axis[1] * half, axis[2] * half)
