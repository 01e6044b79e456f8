"""3D worlds in (`planc import MESH` / `PROBLEM.cfg`, `scene/mesh.py`): the cover blocks every
robot position that collides, checked by a triangle-box test of the tests' own (the
triangle clipped by the box's six planes, sharing nothing with the importer's separating
axes); every path found is free for the swept robot box; closed rooms are unsat, doors
are found; bad input is one line, exit 2 and no file."""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path

import numpy as np
import pytest
import trimesh
from helpers import ROOT, examples, planc
from hypothesis import given
from hypothesis import strategies as st

from smtlib_planner import api
from smtlib_planner.errors import SceneError
from smtlib_planner.scene import mesh
from smtlib_planner.scene.load import read_scene
from smtlib_planner.scene.ompl_cfg import read_cfg

MESHES = ROOT / "scenes" / "meshes"


def clip_meets(tri: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> bool:
    """Whether the triangle meets the closed box [lo, hi]: clip it by the box's six planes
    (Sutherland-Hodgman) and see whether anything is left."""
    poly = [np.asarray(v, dtype=float) for v in tri]
    for axis in range(3):
        for bound, keep in ((lo[axis], lambda x, b: x >= b - 1e-12), (hi[axis], lambda x, b: x <= b + 1e-12)):
            out: list[np.ndarray] = []
            for i, p in enumerate(poly):
                q = poly[(i + 1) % len(poly)]
                pin, qin = keep(p[axis], bound), keep(q[axis], bound)
                if pin:
                    out.append(p)
                if pin != qin and q[axis] != p[axis]:
                    t = (bound - p[axis]) / (q[axis] - p[axis])
                    out.append(p + t * (q - p))
            poly = out
            if not poly:
                return False
    return True


def swept_is_free(
    world_tri: np.ndarray, path: list[list[float]], below: np.ndarray, above: np.ndarray
) -> bool:
    """Every point of the path is free for the robot box: each axis-parallel segment's
    swept robot box is a box, and it meets no triangle."""
    for p, q in itertools.pairwise(path):
        lo = np.minimum(p, q) - below
        hi = np.maximum(p, q) + above
        if any(clip_meets(t, lo, hi) for t in world_tri):
            return False
    return True


def blocked_in(scene: object, points: np.ndarray) -> np.ndarray:
    out = np.zeros(len(points), dtype=bool)
    for lo, hi in scene.zones():  # type: ignore[attr-defined]
        out |= ((points > np.array(lo, dtype=float)) & (points < np.array(hi, dtype=float))).all(axis=1)
    return out


def slab(extents: tuple[float, float, float], centre: tuple[float, float, float]) -> trimesh.Trimesh:
    """A closed box of `extents` about `centre`."""
    return trimesh.creation.box(extents=extents, transform=trimesh.transformations.translation_matrix(centre))


def office() -> trimesh.Trimesh:
    """A 10 x 10 x 3 room of walls 0.2 thick, with a door 1.2 wide and 2 high in the wall x = 5."""
    door = [  # the middle wall x = 5 with a door at 4.4 <= y <= 5.6, z <= 2
        slab((0.2, 4.4, 3), (5, 2.2, 1.5)), slab((0.2, 4.4, 3), (5, 7.8, 1.5)),
        slab((0.2, 1.2, 1), (5, 5, 2.5)),
    ]  # fmt: skip
    return trimesh.util.concatenate(office_walls() + door)


def world_of(m: trimesh.Trimesh, source: str = "<mesh>") -> mesh.World:
    tri = np.asarray(m.triangles, dtype=float)
    return mesh.World(tri, np.zeros((0, 2, 3)), mesh.closed_triangles(np.asarray(m.faces), tri), source)


@given(
    seed=st.integers(0, 10**6),
    count=st.integers(1, 6),
    robot=st.tuples(*[st.floats(0, 0.3)] * 3),
    resolution=st.sampled_from([0.13, 0.2, 0.25]),
)
@examples(25)
def test_every_colliding_robot_position_is_blocked(
    seed: int, count: int, robot: tuple[float, float, float], resolution: float
) -> None:
    rng = np.random.default_rng(seed)
    tri = rng.random((count, 3, 3)) * 2
    world = mesh.World(tri, np.zeros((0, 2, 3)), np.zeros(count, dtype=bool), "<random>")
    half = np.array(robot) / 2
    covered = mesh.cover_world(world, resolution, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), half, half,
                               ((-0.5, -0.5, -0.5), (2.5, 2.5, 2.5)), 4, "r")  # fmt: skip
    scene = covered.scene
    origin = np.array([float(v) for v in scene.frame.origin])  # type: ignore[union-attr]
    points = rng.random((300, 3)) * 3 - 0.5
    collide = np.array([any(clip_meets(t, p - half, p + half) for t in tri) for p in points])
    blocked = blocked_in(scene, points - origin)
    assert not (collide & ~blocked).any(), points[collide & ~blocked][:3]


@given(
    seed=st.integers(0, 10**6),
    axis=st.integers(0, 2),
    robot=st.sampled_from([0.0, 0.01, 0.05]),
    resolution=st.sampled_from([0.13, 0.3]),
)
@examples(25)
def test_flat_faces_and_thin_robots_make_valid_blocking_boxes(
    seed: int, axis: int, robot: float, resolution: float
) -> None:
    """A face flat on an axis, off the lattice, with a robot thinner than a unit: each box
    is a valid one (lo <= hi), and every robot position that meets the face is blocked."""
    from smtlib_planner.scene.load import checked

    rng = np.random.default_rng(seed)
    tri = rng.random((2, 3, 3)) * 2
    tri[:, :, axis] = rng.random((2, 1)) * 2  # each triangle in a plane of that axis
    world = mesh.World(tri, np.zeros((0, 2, 3)), np.zeros(2, dtype=bool), "<flat>")
    half = np.full(3, robot / 2)
    covered = mesh.cover_world(world, resolution, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), half, half,
                               ((-0.5, -0.5, -0.5), (2.5, 2.5, 2.5)), 4, "f")  # fmt: skip
    checked(covered.scene)  # a scene planc reads back
    origin = np.array([float(v) for v in covered.scene.frame.origin])  # type: ignore[union-attr]
    weights = rng.dirichlet(np.ones(3), size=200)  # points on the faces, and robots there
    on_faces = np.concatenate([weights @ t for t in tri])
    assert blocked_in(covered.scene, on_faces - origin).all()


def test_the_cover_is_conservative_for_closed_solids_and_voxels() -> None:
    solid = slab((2, 2, 2), (2, 2, 2))
    world = world_of(solid)
    assert world.closed.all()
    covered = mesh.cover_world(world, 0.25, (0.2, 0.2, 0.2), (3.8, 3.8, 3.8), np.zeros(3), np.zeros(3),
                               ((0, 0, 0), (4, 4, 4)), 3, "solid")  # fmt: skip
    inside = np.array([[2.0, 2.0, 2.0], [1.5, 2.5, 1.2], [2.9, 1.1, 2.2]])  # no triangle near: filled
    assert blocked_in(covered.scene, inside).all()
    voxels = mesh.read_world(str(MESHES / "chair.binvox"))
    assert len(voxels.voxels) > 1000
    lo, hi = voxels.voxels.min(axis=(0, 1)), voxels.voxels.max(axis=(0, 1))
    robot = np.full(3, 0.01)
    covered = mesh.cover_world(voxels, 0.03, tuple(lo - 0.04), tuple(hi + 0.04), robot, robot,
                               (tuple(lo - 0.05), tuple(hi + 0.05)), 3, "chair")  # fmt: skip
    origin = np.array([float(v) for v in covered.scene.frame.origin])  # type: ignore[union-attr]
    centres = voxels.voxels.mean(axis=1)
    assert blocked_in(covered.scene, centres - origin).all()


def test_the_office_door_is_found_and_the_path_is_free_for_the_robot() -> None:
    m = office()
    world = world_of(m)
    half = np.array([0.25, 0.25, 0.25])
    covered = mesh.cover_world(world, 0.2, (2.5, 5.0, 1.0), (7.5, 5.0, 1.0), half, half, None, 4, "office")
    result = api.plan(covered.scene, solver="yices")
    assert result.status == "sat"
    path = result.to_dict()["path_world"]
    assert path[0] == [2.5, 5, 1] and path[-1] == [7.5, 5, 1]
    assert swept_is_free(world.triangles, path, half, half)
    # a robot taller than the door (2 high, its floor 0.1 thick) cannot pass
    tall = np.array([0.25, 0.25, 1.0])
    covered = mesh.cover_world(world, 0.2, (2.5, 5.0, 1.4), (7.5, 5.0, 1.4), tall, tall, None, 6, "office")
    assert api.plan(covered.scene, solver="yices").status == "unsat"


def test_a_closed_room_is_unsat_at_every_n_the_grid_planner_can_tell() -> None:
    room = trimesh.util.concatenate(office_walls())
    world = world_of(room)
    half = np.full(3, 0.1)
    covered = mesh.cover_world(world, 0.25, (2.5, 5.0, 1.5), (12.0, 5.0, 1.5), half, half,
                               ((-1, -1, -1), (13, 11, 4)), 8, "closed")  # fmt: skip
    assert api.plan(covered.scene, solver="yices").status == "unsat"
    from smtlib_planner.solvers.grid import solve_grid

    assert solve_grid(covered.scene._replace(segments=10_000)).segments is None


def office_walls() -> list[trimesh.Trimesh]:
    """A closed room: four walls, a floor and a ceiling."""
    return [
        slab((10, 0.2, 3), (5, 0, 1.5)), slab((10, 0.2, 3), (5, 10, 1.5)), slab((0.2, 10, 3), (0, 5, 1.5)),
        slab((0.2, 10, 3), (10, 5, 1.5)), slab((10, 10, 0.2), (5, 5, 0)), slab((10, 10, 0.2), (5, 5, 3)),
    ]  # fmt: skip


def slot_world(folder: Path, width: float = 0.6) -> Path:
    """A wall x = 5 with a slot `width` wide (y, 0.6 unless given) and 2.4 high (z): a robot
    2 x 0.4 x 0.4 long along x passes it as it is; turned 90 degrees about z (0.4 x 2 x 0.4)
    it does not."""
    side = (10 - width) / 2  # the wall on either side of the slot
    parts = [
        slab((0.2, side, 6), (5, side / 2, 3)), slab((0.2, side, 6), (5, 10 - side / 2, 3)),
        slab((0.2, width, 1.8), (5, 5, 0.9)), slab((0.2, width, 1.8), (5, 5, 5.1)),
    ]  # fmt: skip
    trimesh.util.concatenate(parts).export(str(folder / "slot.stl"))
    trimesh.creation.box(extents=(2, 0.4, 0.4)).export(str(folder / "robot.stl"))
    return folder / "slot.stl"


CFG = """[problem]
world = slot.stl
robot = robot.stl
start.x = 2
start.y = 5
start.z = 3
start.theta = {theta}
start.axis.x = 0
start.axis.y = 0
start.axis.z = 1
goal.x = 8
goal.y = 5
goal.z = 3
goal.theta = {goal_theta}
goal.axis.x = 0
goal.axis.y = 0
goal.axis.z = 1
volume.min.x = 0
volume.min.y = 0
volume.min.z = 0
volume.max.x = 10
volume.max.y = 10
volume.max.z = 6
"""


def test_an_ompl_problem_passes_the_slot_only_in_the_orientation_that_fits(tmp_path: Path) -> None:
    slot_world(tmp_path)
    for theta, status in ((0, 0), (1.5707963267948966, 1)):
        cfg = tmp_path / f"slot-{status}.cfg"
        cfg.write_text(CFG.format(theta=theta, goal_theta=theta))
        out = tmp_path / f"slot-{status}.yaml"
        done = planc("import", str(cfg), "--resolution", "0.1", "--segments", "3", "-o", str(out))
        assert done.returncode == 0, done.stderr
        solved = planc("--solve", str(out), "--solver", "yices", "--format", "json")
        assert solved.returncode == status, solved.stdout + solved.stderr
        result = json.loads(solved.stdout)
        assert result["cover"] == "conservative"
        if status == 0:
            problem = read_cfg(str(cfg))
            world = problem.world.triangles
            assert swept_is_free(
                world, result["path_world"], -problem.robot.min(axis=0), problem.robot.max(axis=0)
            )
    # a half turn about z keeps the robot's box: it passes, and its path is written as OMPL
    # prints one, in OMPL.app's frame, with the start orientation (qx, qy, qz, qw) = (0, 0, 1, 0)
    cfg = tmp_path / "half.cfg"
    cfg.write_text(CFG.format(theta=math.pi, goal_theta=math.pi))
    out = tmp_path / "half.yaml"
    assert planc("import", str(cfg), "--resolution", "0.1", "--segments", "3", "-o", str(out)).returncode == 0
    assert read_scene(str(out)).orientation is not None
    path = tmp_path / "path.txt"
    assert planc("--solve", str(out), "--ompl-path", str(path)).returncode == 0
    states = [[float(v) for v in line.split()] for line in path.read_text().splitlines()]
    solved = json.loads(planc("--solve", str(out), "--format", "json").stdout)
    assert [s[:3] for s in states] == solved["path_world"]
    assert all(np.allclose(s[3:], [0, 0, 1, 0]) for s in states)
    cfg = tmp_path / "turned.cfg"
    cfg.write_text(CFG.format(theta=0, goal_theta=1.0))
    done = planc("import", str(cfg), "--resolution", "0.1", "-o", str(tmp_path / "turned.yaml"))
    assert done.returncode == 2 and "orientation" in done.stderr and not (tmp_path / "turned.yaml").exists()


def test_a_z_up_collada_world_is_turned_y_up_as_assimp_does(tmp_path: Path) -> None:
    box = slab((1, 2, 3), (5, 1, 2))
    text = trimesh.exchange.dae.export_collada(box).decode()
    (tmp_path / "w.dae").write_text(text.replace("<up_axis>Y_UP</up_axis>", "<up_axis>Z_UP</up_axis>"))
    trimesh.creation.box(extents=(0.2, 0.2, 0.2)).export(str(tmp_path / "r.stl"))
    (tmp_path / "p.cfg").write_text(
        "[problem]\nworld = w.dae\nrobot = r.stl\nstart.x = 0\nstart.y = 0\nstart.z = 0\n"
        "goal.x = 1\ngoal.y = 1\ngoal.z = 1\n"
    )
    problem = read_cfg(str(tmp_path / "p.cfg"))
    lo, hi = problem.world.triangles.min(axis=(0, 1)), problem.world.triangles.max(axis=(0, 1))
    # (x, y, z) -> (x, z, -y): x 4.5..5.5, y (was z) 0.5..3.5, z (was -y) -2..0
    assert np.allclose(lo, [4.5, 0.5, -2]) and np.allclose(hi, [5.5, 3.5, 0])
    assert np.allclose(problem.robot.mean(axis=0), 0)


def test_the_robot_s_reference_point_is_its_vertex_mean_as_ompl_app_takes_it(tmp_path: Path) -> None:
    """A square pyramid: its apex is a corner of 4 triangles, its base's corners of 2 or 3,
    so the corners' mean (x = 1.2, y = 1.3333) is not the mean of its five vertices,
    (1.2, 1, 1.2) by hand, which OMPL.app's sceneCenter takes.  In a Z_UP COLLADA file,
    turned Y-up (x, y, z) -> (x, z, -y) as assimp does: (1.2, 1.2, -1)."""
    vertices = np.array([[0, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0], [2, 1, 6]], dtype=float)
    faces = [[0, 2, 1], [0, 3, 2], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]]
    pyramid = trimesh.Trimesh(vertices, faces, process=False)
    corners = vertices[np.array(faces)].reshape(-1, 3).mean(axis=0)
    assert not np.allclose(corners, [1.2, 1.2, 1.2])  # the two means differ
    text = trimesh.exchange.dae.export_collada(pyramid).decode()
    (tmp_path / "r.dae").write_text(text.replace("<up_axis>Y_UP</up_axis>", "<up_axis>Z_UP</up_axis>"))
    slab((0.5, 0.5, 0.5), (20, 20, 20)).export(str(tmp_path / "w.stl"))
    (tmp_path / "p.cfg").write_text(
        "[problem]\nworld = w.stl\nrobot = r.dae\nstart.x = 5\nstart.y = 5\nstart.z = 5\n"
        "goal.x = 6\ngoal.y = 6\ngoal.z = 6\n"
    )
    problem = read_cfg(str(tmp_path / "p.cfg"))
    turned = vertices[:, [0, 2, 1]] * [1, 1, -1]  # the file's vertices, Y-up
    assert np.allclose(turned.mean(axis=0), [1.2, 1.2, -1])
    assert np.allclose(problem.robot.min(axis=0), turned.min(axis=0) - [1.2, 1.2, -1])
    assert np.allclose(problem.robot.max(axis=0), turned.max(axis=0) - [1.2, 1.2, -1])


@pytest.mark.parametrize(
    ("make", "flags", "phrase"),
    [
        (lambda d: d.joinpath("empty.stl").write_text(""), [], "no triangle"),
        (lambda d: d.joinpath("junk.obj").write_text("this is not\na mesh\n"), [], "no triangle"),
        (lambda d: d.joinpath("nan.obj").write_text("v 0 0 0\nv nan 1 0\nv 0 0 1\nf 1 2 3\n"), [], "finite"),
        (lambda d: office().export(str(d / "o.stl")), ["--start", "5,2,1"], "lies in the cover"),
        (lambda d: office().export(str(d / "o.stl")), ["--resolution", "0.001"], "at most 20,000,000"),
        (lambda d: office().export(str(d / "o.stl")), ["--start", "50,5,1"], "outside the space"),
    ],
)
def test_a_bad_world_is_one_line_exit_2_and_no_file(
    tmp_path: Path, make: object, flags: list[str], phrase: str
) -> None:
    make(tmp_path)  # type: ignore[operator]
    source = next(p for p in tmp_path.iterdir())
    given = {"--resolution": "0.25", "--start": "2.5,5,1", "--goal": "7.5,5,1", "--robot-size": "0.4,0.4,0.4"}
    given.update(dict(zip(flags[::2], flags[1::2], strict=True)))
    out = tmp_path / "scene.yaml"
    done = planc("import", str(source), *[x for kv in given.items() for x in kv], "-o", str(out))
    assert done.returncode == 2 and phrase in done.stderr and len(done.stderr.splitlines()) == 1, done.stderr
    assert not out.exists()


def test_the_building_imports_and_its_storeys_are_closed() -> None:
    world = mesh.read_world(str(MESHES / "3storybuilding.glb"))
    half = np.full(3, 0.2)
    bounds = ((-30.0, -1.0, -5.0), (40.0, 12.0, 70.0))
    inside = mesh.cover_world(world, 1.1, (-12.0, 1.5, 20.0), (36.0, 1.5, 20.0), half, half, bounds, 6, "b")
    assert api.plan(inside.scene, solver="yices").status == "unsat"  # each storey is a closed box
    above = mesh.cover_world(world, 1.1, (-12.0, 10.5, 20.0), (36.0, 1.5, 20.0), half, half, bounds, 6, "b")
    result = api.plan(above.scene, solver="yices", presolve=False)
    assert result.status == "sat" and swept_is_free(
        world.triangles, result.to_dict()["path_world"], half, half
    )
    on_a_wall = tuple(float(v) for v in world.triangles[68].mean(axis=0))
    with pytest.raises(SceneError, match="lies in the cover"):
        mesh.cover_world(world, 1.1, on_a_wall, (36.0, 1.5, 20.0), half, half, bounds, 6, "b")


def test_an_octomap_tree_comes_in_as_its_occupied_leaves(tmp_path: Path) -> None:
    octomap = pytest.importorskip("octomap")  # a compiled binding: its wheels are for Linux
    tree = octomap.OcTree(0.1)
    for x in np.arange(0.05, 1.0, 0.1):  # a wall of leaves at x = 0.5..0.6, open above z = 0.6
        for z in np.arange(0.05, 0.6, 0.1):
            tree.updateNode(np.array([0.55, x, z]), True)
    tree.updateInnerOccupancy()
    assert tree.writeBinary(str(tmp_path / "wall.bt").encode())
    world = mesh.read_world(str(tmp_path / "wall.bt"))
    assert len(world.voxels) == 60 and np.allclose(world.voxels[:, 1] - world.voxels[:, 0], 0.1, atol=1e-5)
    half = np.full(3, 0.02)
    low = mesh.cover_world(world, 0.05, (0.2, 0.5, 0.2), (0.9, 0.5, 0.2), half, half,
                           ((0, 0, 0), (1, 1, 1)), 1, "wall")  # fmt: skip
    assert api.plan(low.scene, solver="yices").status == "unsat"  # straight through the wall: no
    result = api.plan(low.scene, solver="yices", segments=3)
    assert result.status == "sat" and max(p[2] for p in result.to_dict()["path_world"]) > 0.6
    origin = np.array([float(v) for v in low.scene.frame.origin])  # type: ignore[union-attr]
    assert blocked_in(low.scene, world.voxels.mean(axis=1) - origin).all()


@pytest.mark.parametrize(
    ("args", "phrase"),
    [
        (["--robot-size", "-1,0.4,0.4"], "--robot-size: every side must be >= 0"),
        (["--robot-size", "0.4,0.4"], "--robot-size: expected 3 numbers"),
        (["--robot-size", "0.4,0.4,0.4", "--bounds", "0,0,0,1"], "--bounds: expected 6 numbers"),
        (["--robot-size", "0.4,0.4,0.4", "--bounds", "0,0,0,-1,5,5"], "every high corner must exceed"),
        (["--robot-size", "0.4,0.4,0.4", "--robot", "x.stl"], "--robot MESH or --robot-size"),
        (["--robot-size", "0.4,0.4,0.4", "--start", "nan,1,1"], "--start: expected 3 numbers"),
        (["--robot-size", "0.4,0.4,0.4", "--scen", "x.scen"], "--scen and --clearance are for grid maps"),
    ],
)
def test_bad_world_flags_are_one_line_and_no_file(tmp_path: Path, args: list[str], phrase: str) -> None:
    office().export(str(tmp_path / "o.stl"))
    out = tmp_path / "scene.yaml"
    given = {"--resolution": "0.25", "--start": "2.5,5,1", "--goal": "7.5,5,1"}
    given.update(dict(zip(args[::2], args[1::2], strict=True)))
    flags = [f"{k}={v}" for k, v in given.items()]  # `=`: a value may start with "-"
    done = planc("import", str(tmp_path / "o.stl"), *flags, "-o", str(out))
    assert done.returncode == 2 and phrase in done.stderr and len(done.stderr.splitlines()) == 1, done.stderr
    assert not out.exists()


@pytest.mark.parametrize(
    ("text", "flags", "phrase"),
    [
        ("[problem]\nrobot = r.stl\n", [], "world: missing (required)"),
        ("[problem]\nworld = slot.stl\nrobot = robot.stl\nstart.x = one\n", [], "start.x: must be a number"),
        ("not an ini file\n", [], "not an OMPL.app problem file"),
        ("[other]\n", [], "has a [problem] section"),
        (CFG.format(theta=0, goal_theta=0), ["--start", "1,1,1"], "--start: an OMPL.app problem gives it"),
        (CFG.format(theta=0, goal_theta=0).replace("slot.stl", "x%.stl"), [], "x%.stl: cannot read: no such"),
        (CFG.format(theta=0, goal_theta=0).replace("slot.stl", "%(a)s"), [], "%(a)s: cannot read: no such"),
        (CFG.format(theta=0, goal_theta=0).replace("slot.stl", "%(robot)s"), [], "%(robot)s: cannot read"),
        (CFG.format(theta=0, goal_theta=0) + "start.x = 3\n", [], "p.cfg:24:1: problem.start.x: given twice"),
        (CFG.format(theta=0, goal_theta=0).replace("= 10\n", "= 1e300\n"), [], "must be at most 1e+12"),
        (CFG.format(theta=0, goal_theta=0).replace("= 10\n", "= -1e300\n"), [], "must be at most 1e+12"),
    ],
)
def test_a_bad_ompl_problem_is_one_line_and_no_file(
    tmp_path: Path, text: str, flags: list[str], phrase: str
) -> None:
    slot_world(tmp_path)
    cfg = tmp_path / "p.cfg"
    cfg.write_text(text)
    out = tmp_path / "scene.yaml"
    done = planc("import", str(cfg), *flags, "-o", str(out))
    assert done.returncode == 2 and phrase in done.stderr and len(done.stderr.splitlines()) == 1, done.stderr
    assert not out.exists()


def test_world_flags_on_a_grid_map_are_refused() -> None:
    done = planc("import", str(ROOT / "scenes" / "maps" / "maze-32-32-4.map"), "--resolution", "1")
    assert done.returncode == 2 and "--resolution is for a 3D world" in done.stderr


def test_an_ompl_problem_not_in_utf8_is_located_at_its_line(tmp_path: Path) -> None:
    slot_world(tmp_path)
    cfg = tmp_path / "p.cfg"
    cfg.write_bytes(
        CFG.format(theta=0, goal_theta=0).replace("goal.x = 8", "goal.x = 8 \xb0").encode("latin-1")
    )
    done = planc("import", str(cfg), "-o", str(tmp_path / "scene.yaml"))
    assert done.returncode == 2 and done.stderr.startswith(f"{cfg}:11:1: not UTF-8"), done.stderr


def test_an_ompl_problem_as_ompl_app_reads_it_bom_and_repeated_planner_keys(tmp_path: Path) -> None:
    """OMPL.app's own Home.cfg repeats `aps=` under [planner]; editors on Windows write a BOM."""
    slot_world(tmp_path)
    cfg = tmp_path / "p.cfg"
    text = CFG.format(theta=1.5707963267948966, goal_theta=1.5707963267948966)
    cfg.write_text("\ufeff" + text + "[planner]\naps = 1\naps = 2\nnote = 100% sure\n", encoding="utf-8")
    out = tmp_path / "scene.yaml"
    done = planc("import", str(cfg), "--resolution", "0.1", "--segments", "3", "-o", str(out))
    assert done.returncode == 0, done.stderr
    assert out.exists()


def test_collides_answers_as_every_triangle_tested_against_every_point() -> None:
    """`mesh.collides` tests only the (triangle, point) pairs whose boxes meet: the same
    answers as the separating-axis test of every pair, on random triangles and points, with
    more triangles than one chunk."""
    rng = np.random.default_rng(5)
    for count in (1, 7, mesh.COLLIDE_CHUNK + 3):
        corners = rng.uniform(0, 10, (count, 1, 3)) + rng.uniform(-1.5, 1.5, (count, 3, 3))
        world = mesh.World(corners, np.zeros((0, 2, 3)), np.zeros(count, dtype=bool), "<random>")
        points = rng.uniform(-1, 11, (500, 3))
        below, above = rng.uniform(0, 1, 3), rng.uniform(0, 1, 3)
        centre, half = points + (above - below) / 2, (above + below) / 2
        expected = np.zeros(len(points), dtype=bool)
        for t in corners:
            expected |= mesh.overlaps(t[0] - centre, t[1] - centre, t[2] - centre, half)
        assert expected.any() and not expected.all()
        assert (mesh.collides(world, points, below, above) == expected).all()


def test_a_scene_s_orientation_is_a_unit_quaternion_of_a_3d_robot() -> None:
    base = "space: [4, 4, 4]\nstart: [0, 0, 0]\ngoal: [4, 4, 4]\nsegments: 3\n"
    assert (
        api.load_scene({"space": [4, 4, 4], "start": [0, 0, 0], "goal": [4, 4, 4], "segments": 3}).orientation
        is None
    )
    from smtlib_planner.scene.load import load_scene

    assert load_scene(base + "orientation: [0, 0, 0, 1]\n").orientation == (0, 0, 0, 1)
    with pytest.raises(SceneError, match="orientation: must be a unit quaternion"):
        load_scene(base + "orientation: [1, 1, 0, 0]\n", "s.yaml")
    with pytest.raises(SceneError, match="orientation: is for a 3D scene"):
        load_scene("space: [4, 4]\nstart: [0, 0]\ngoal: [4, 4]\nsegments: 3\norientation: [1, 0, 0, 0]\n")


class Terminal:
    """A stderr that says it is a terminal, and keeps what was written."""

    def __init__(self, tty: bool = True) -> None:
        self.tty, self.parts = tty, []

    def isatty(self) -> bool:
        return self.tty

    def write(self, text: str) -> int:
        self.parts.append(text)
        return len(text)

    def flush(self) -> None:
        pass

    def text(self) -> str:
        return "".join(self.parts)


@pytest.mark.parametrize("tty", [True, False])
def test_the_import_shows_its_steps_on_a_terminal_only(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, tty: bool
) -> None:
    """On a terminal, `planc import` says what it is doing on one line, rewritten in
    place (the covering with its share done), and wipes it before its summary; in a log
    or a pipe only the summary is written."""
    import sys

    from smtlib_planner.cli import main

    world = tmp_path / "office.stl"
    office().export(world)
    terminal = Terminal(tty)
    monkeypatch.setattr(sys, "stderr", terminal)
    code = main(["import", str(world), "--resolution", "0.2", "--start", "2.5,5,1", "--goal", "7.5,5,1",
                 "--robot-size", "0.5,0.5,0.5", "-o", str(tmp_path / "office.yaml")])  # fmt: skip
    assert code == 0
    out = terminal.text()
    summary = out[out.rindex("planc import: ") :]
    assert "cells of side 0.2" in summary and summary.endswith("\n")
    if not tty:
        assert "\r" not in out and out.count("planc import:") == 1
        return
    shown = [part for part in terminal.parts if part.startswith("\r") and part.strip()]
    steps = [part.strip() for part in shown]
    assert steps[0] == "planc import: reading the world ..."
    assert "planc import: covering the world: 0%" in steps
    assert steps.index("planc import: merging the blocked cells into boxes ...") > steps.index(
        "planc import: covering the world: 0%"
    )
    assert "planc import: finding the fewest segments ..." in steps
    wiped = out[: out.rindex("planc import: ")]
    assert wiped.endswith("\r"), "the summary starts on a wiped line"
    assert wiped.rstrip("\r").endswith(" " * len(steps[-1]))


def test_steps_are_shown_at_most_every_so_often_and_each_new_step_at_once() -> None:
    from smtlib_planner.cli.common import Steps

    now = [0.0]
    terminal = Terminal()
    steps = Steps("planc x", stream=terminal, every=0.1, clock=lambda: now[0])
    steps("covering", 0.0)
    now[0] = 0.05
    steps("covering", 0.5)  # too soon: not shown
    steps("merging")  # a new step: shown at once
    now[0] = 0.2
    steps("merging")
    with steps:
        pass
    assert terminal.parts == [
        "\rplanc x: covering: 0%",
        "\r" + "planc x: merging ...".ljust(len("planc x: covering: 0%")),  # the longer line covered
        "\rplanc x: merging ...",
        "\r" + " " * len("planc x: merging ...") + "\r",
    ]


def test_a_cover_that_walls_the_goal_off_is_cut_again_finer(tmp_path: Path) -> None:
    """A slot 0.6 wide in a wall, a robot 0.3 wide: at a cell side of 0.8 the cells on the
    slot's two sides close it (a false wall), so the import covers the world again at half
    the side, where the slot opens, says so, and the path it leads to clears the world.
    Without the slot the goal stays walled off, and the import says at which side, after
    at most `REFINE` halvings."""
    from smtlib_planner.cli.importer import REFINE

    def imported(walls: list[trimesh.Trimesh], name: str) -> tuple[Path, str]:
        world = tmp_path / f"{name}.stl"
        trimesh.util.concatenate(office_walls() + walls).export(world)
        out = tmp_path / f"{name}.yaml"
        done = planc("import", str(world), "--resolution", "0.8", "--start", "2.5,5,1", "--goal", "7.5,5,1",
                     "--robot-size", "0.3,0.3,0.3", "-o", str(out))  # fmt: skip
        assert done.returncode == 0, done.stderr
        return out, out.read_text()

    slot = [slab((0.2, 4.7, 3), (5, 2.35, 1.5)), slab((0.2, 4.7, 3), (5, 7.65, 1.5))]  # 4.7 <= y <= 5.3 open
    scene_file, text = imported(slot, "slot")
    assert "cells of side 0.4," in text
    assert "at cell side 0.4 (at side 0.8 the cover walled the goal off)" in text
    done = planc("--solve", str(scene_file), "--format", "json")
    assert done.returncode == 0, done.stderr
    path = json.loads(done.stdout)["path_world"]
    tri = np.asarray(trimesh.util.concatenate(office_walls() + slot).triangles, dtype=float)
    half = np.array([0.15, 0.15, 0.15])
    assert swept_is_free(tri, path, half, half)

    closed = [slab((0.2, 10, 3), (5, 5, 1.5))]
    _, text = imported(closed, "closed")
    assert REFINE == 2 and "cells of side 0.2," in text
    assert "walled off, at cell side 0.2, the finest tried (at most 2 halvings; at side 0.8, 0.4 too)" in text


def _grown_one_by_one(tight, extents, resolution, origin, space):
    """The obstacles of `mesh.grown_boxes` as the tests reckon them: box by box, exactly in
    Fractions (the zone (lo - u, hi + u) holds [t_lo - b, t_hi + a]), repeats dropped."""
    from fractions import Fraction

    unit = Fraction(repr(resolution)) / mesh.SUB
    out = []
    for a, b in extents:
        for t_lo, t_hi in tight:
            lo = [
                math.ceil((Fraction(float(t) - float(e)) - o) / unit - Fraction(1, 8))
                for t, e, o in zip(t_lo, b, origin, strict=True)
            ]
            hi = [
                math.floor((Fraction(float(t) + float(e)) - o) / unit + Fraction(1, 8))
                for t, e, o in zip(t_hi, a, origin, strict=True)
            ]
            lo = [min(v, w) for v, w in zip(lo, hi, strict=True)]
            if all(h + 1 > 0 for h in hi) and all((v - 1) * unit < w for v, w in zip(lo, space, strict=True)):
                box = (
                    tuple(min(max(v, 0) * unit, w) for v, w in zip(lo, space, strict=True)),
                    tuple(min(v * unit, w) for v, w in zip(hi, space, strict=True)),
                )
                if box not in out:
                    out.append(box)
    return out


@given(st.integers(0, 10**6))
def test_grown_boxes_are_each_box_grown_and_rounded_out(seed):
    """The importer's obstacles, made at once over the boxes and the robot's boxes, with
    each value's number shared: the same boxes, in the same order, as one by one."""
    from fractions import Fraction

    rng = np.random.default_rng(seed)
    resolution = float(rng.choice([0.25, 0.5, 1.1, 0.9375]))
    origin = tuple(Fraction(int(v)) for v in rng.integers(-3, 3, 3))
    space = tuple(Fraction(int(v)) * Fraction(repr(resolution)) for v in rng.integers(2, 9, 3))
    tight = []
    for _ in range(int(rng.integers(1, 12))):
        lo = np.array([float(o) for o in origin]) + rng.uniform(-1, float(max(space)) + 1, 3)
        tight.append((lo, lo + rng.uniform(0, 2, 3) * rng.integers(0, 2, 3)))
    if rng.random() < 0.3:
        tight.append(tight[0])  # a repeat
    extents = [(rng.uniform(-0.5, 1, 3), rng.uniform(-0.5, 1, 3)) for _ in range(int(rng.integers(1, 4)))]
    made = mesh.grown_boxes(tight, extents, resolution, origin, space)
    assert [(b.lo, b.hi) for b in made] == _grown_one_by_one(tight, extents, resolution, origin, space)
    assert all(type(v) is int for b in made for v in (*b.lo, *b.hi) if Fraction(v).denominator == 1)
    # the zone keeps what it holds an eighth of a unit inside, where the space does not cut it
    unit = Fraction(repr(resolution)) / mesh.SUB
    for a, b in extents:
        for t_lo, t_hi in tight:
            want_lo = [Fraction(float(t) - float(e)) - o for t, e, o in zip(t_lo, b, origin, strict=True)]
            want_hi = [Fraction(float(t) + float(e)) - o for t, e, o in zip(t_hi, a, origin, strict=True)]
            inside = all(w > 0 for w in want_lo) and all(w < s for w, s in zip(want_hi, space, strict=True))
            if not inside or any(w > v for w, v in zip(want_lo, want_hi, strict=True)):
                continue  # cut by the space, or a robot box that does not reach its reference point
            margin = unit / 8
            assert any(
                all(lo - unit + margin <= w for lo, w in zip(box.lo, want_lo, strict=True))
                and all(hi + unit - margin >= w for hi, w in zip(box.hi, want_hi, strict=True))
                for box in made
            )


@examples(50)
@given(st.integers(0, 10**6))
def test_joined_boxes_keep_the_union_of_the_zones(seed):
    """`mesh.joined_boxes`: every point at a multiple of half the numbers' least step lies in
    some zone of the joined boxes exactly when it lies in some zone of the boxes given (the
    zones' ends are multiples of that step, so this is the whole union, boundaries too);
    never more boxes; rows of boxes that share their faces become one."""
    import random
    from fractions import Fraction

    from smtlib_planner.scene.model import Box

    rng = random.Random(seed)
    dim = rng.choice([2, 3])
    step = rng.choice([Fraction(1), Fraction(1, 2), Fraction(1, 3)])
    d = step * rng.randint(0, 2)
    boxes = []
    for _ in range(rng.randint(1, 10)):
        lo = [step * rng.randint(0, 4) for _ in range(dim)]
        if boxes and rng.random() < 0.5:  # a neighbour along one axis: the same cross-section
            other = rng.choice(boxes)
            axis = rng.randrange(dim)
            lo = list(other.lo)
            lo[axis] = other.hi[axis] + step * rng.randint(-1, 2)
            hi = list(other.hi)
            hi[axis] = lo[axis] + step * rng.randint(0, 2)
        else:
            hi = [v + step * rng.randint(0, 2) for v in lo]
        boxes.append(Box(tuple(lo), tuple(hi)))
    joined = mesh.joined_boxes(boxes, d)
    assert len(joined) <= len(boxes)

    def covered(given, p):
        return any(all(a - d < x < b + d for a, x, b in zip(box.lo, p, box.hi, strict=True)) for box in given)

    half = step / 2
    low = min(v for box in boxes for v in box.lo) - d - step
    high = max(v for box in boxes for v in box.hi) + d + step
    axis_points = [low + half * i for i in range(int((high - low) / half) + 1)]
    for p in itertools.product(axis_points, repeat=dim):
        assert covered(boxes, p) == covered(joined, p), (boxes, d, p)
    row = [Box((i, 0), (i + 1, 1)) for i in range(5)]  # five unit squares in a row: one box when d > 0
    assert mesh.joined_boxes(row, 1) == [Box((0, 0), (5, 1))]
    assert mesh.joined_boxes(row, 0) == row  # d = 0: the open zones leave the lines between them free


def test_zones_of_and_the_kept_denominator():
    """`model.zones_of` is each box's zone (numbers shared or not); `Scene.denominator`,
    kept for the same boxes, is made again when a number changes."""
    from fractions import Fraction

    from smtlib_planner.scene.model import Box, Scene, zones_of

    third, half = Fraction(1, 3), Fraction(1, 2)
    boxes = (Box((third, 1, half), (1, 2, 2)), Box((Fraction(1, 3), third, 0), (half, 2, Fraction(5, 2))))
    for d in (Fraction(1, 7), 1, 0):
        assert zones_of(boxes, d) == [box.zone(d) for box in boxes]
    scene = Scene((4, 4, 4), (0, 0, 0), (4, 4, 4), boxes, 3, clearance=Fraction(1, 4), domain="real")
    assert scene.denominator() == 12
    assert scene._replace(segments=5).denominator() == 12
    assert scene._replace(clearance=Fraction(1, 5)).denominator() == 30
    assert scene._replace(obstacles=(Box((0, 0, 0), (1, 1, Fraction(1, 11))),)).denominator() == 44
    assert scene.denominator() == 12


@given(st.integers(0, 10**6))
def test_pieces_cut_finer_still_hold_the_world_and_only_shrink(seed):
    """`scene.pieces`: after rounds of cutting random pieces finer, every sampled point of
    the world's surface (its triangles: a closed box's and loose ones) still lies in some
    piece's tight box; each new piece lies in the tight box of a piece it was cut from, and
    the pieces not cut stay as they were; no piece is finer than the floor."""
    from smtlib_planner.scene.pieces import FLOOR, Pieces

    rng = np.random.default_rng(seed)
    closed = trimesh.creation.box(
        extents=rng.uniform(0.2, 2, 3),
        transform=trimesh.transformations.translation_matrix(rng.uniform(1, 3, 3)),
    )
    loose = rng.uniform(0, 4, (int(rng.integers(1, 6)), 3, 3))
    tri = np.concatenate([np.asarray(closed.triangles, dtype=float), loose])
    world = mesh.World(tri, np.zeros((0, 2, 3)), np.arange(len(tri)) < len(closed.triangles), "random")
    step = float(rng.choice([0.5, 0.7, 1.0]))
    low = tri.reshape(-1, 3).min(axis=0) - step
    shape = tuple(int(v) for v in np.ceil((tri.reshape(-1, 3).max(axis=0) + step - low) / step))
    lattice = mesh.Lattice(low, step, shape)
    pieces = Pieces(world, mesh.blocked_cells(world, lattice), lattice)
    u, v = rng.random((2, 400, 1))
    flip = (u + v) > 1
    u, v = np.where(flip, 1 - u, u), np.where(flip, 1 - v, v)
    which = rng.integers(0, len(tri), 400)
    points = tri[which, 0] + u * (tri[which, 1] - tri[which, 0]) + v * (tri[which, 2] - tri[which, 0])
    tol = 1e-9 * step
    cut_any = False
    for _ in range(4):
        held = ((points[:, None] >= pieces.lo[None] - tol) & (points[:, None] <= pieces.hi[None] + tol)).all(
            axis=2
        )
        assert held.any(axis=1).all()
        chosen = np.unique(rng.choice(len(pieces), size=max(1, len(pieces) // 2)))
        cut = chosen[~pieces.final(chosen)]
        rest = np.setdiff1d(np.arange(len(pieces)), cut)
        before = (pieces.lo.copy(), pieces.hi.copy())
        assert pieces.refine(chosen) == len(cut)
        cut_any |= len(cut) > 0
        kept = len(rest)
        assert (pieces.lo[:kept] == before[0][rest]).all() and (pieces.hi[:kept] == before[1][rest]).all()
        new_lo, new_hi = pieces.lo[kept:], pieces.hi[kept:]
        inside = (new_lo[:, None] >= before[0][cut][None] - tol) & (
            new_hi[:, None] <= before[1][cut][None] + tol
        )
        assert inside.all(axis=2).any(axis=1).all()
        assert (pieces.level <= FLOOR).all()
    assert cut_any
