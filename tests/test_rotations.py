"""A 3D robot that turns (`planc import --rotations`, `scene/rotations.py`): the robot's
boxes hold the robot at every orientation, a turn's boxes hold every pose along it, and an
imported plan is free for the robot mesh, checked by the tests' own means: the robot's
body (its mesh about its vertex mean, never the importer's turned copy) turned by each
quaternion of the result, each segment's swept box (exact for a box robot turned by
quarter turns) and each turn sampled every half degree, against the world's triangles by
`test_mesh.clip_meets`."""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path

import numpy as np
import pytest
import trimesh
from helpers import planc
from test_mesh import CFG, clip_meets, slot_world, swept_is_free

from smtlib_planner.experiments.se3 import matrix, slerp  # the lab's, apart from the importer's
from smtlib_planner.scene import mesh, rotations
from smtlib_planner.scene.load import read_scene

QUARTER = 1.5707963267948966


def body(folder: Path) -> np.ndarray:
    tri = np.asarray(trimesh.load(str(folder / "robot.stl")).triangles, dtype=float)
    return tri - mesh.vertex_mean(tri)


def plan_is_free(world: np.ndarray, robot: np.ndarray, result: dict, start_q: list[float]) -> bool:
    """Every segment's swept robot and every turn's sampled poses meet no world triangle."""
    path, quats = result["path_world"], result["rotations"]
    for (p, q), rot in zip(itertools.pairwise(path), quats, strict=True):
        turned = robot.reshape(-1, 3) @ matrix(rot).T
        if not swept_is_free(world, [p, q], -turned.min(axis=0), turned.max(axis=0)):
            return False
    order = [start_q, *quats]
    for i, (a, b) in enumerate(itertools.pairwise(order)):  # the turn before segment i + 1
        if np.allclose(np.abs(np.dot(a, b)), 1):
            continue
        at = np.array(path[i])
        for t in np.linspace(0, 1, 181):
            placed = robot @ matrix(list(slerp(a, b, t))).T + at
            lo, hi = placed.reshape(-1, 3).min(axis=0), placed.reshape(-1, 3).max(axis=0)
            near = [w for w in world if (w.min(axis=0) <= hi).all() and (w.max(axis=0) >= lo).all()]
            for w in near:  # the robot's triangles against the world's: a shared point, sampled
                box_lo, box_hi = w.min(axis=0), w.max(axis=0)
                if any(clip_meets(r, box_lo, box_hi) for r in placed):
                    return False
    return True


def test_a_robot_that_cannot_pass_as_it_starts_turns_through_the_slot(tmp_path: Path) -> None:
    slot_world(tmp_path)  # the robot turned a quarter about z does not fit the slot
    cfg = tmp_path / "turned.cfg"
    cfg.write_text(CFG.format(theta=QUARTER, goal_theta=QUARTER))
    plain = tmp_path / "plain.yaml"
    done = planc("import", str(cfg), "--resolution", "0.1", "--segments", "3", "-o", str(plain))
    assert done.returncode == 0, done.stderr
    assert planc("--solve", str(plain), "--solver", "yices").returncode == 1  # walled in without turns
    out = tmp_path / "yaw4.yaml"
    turning = ["--resolution", "0.1", "--rotations", "yaw:4", "--up", "z"]
    done = planc("import", str(cfg), *turning, "-o", str(out))
    assert done.returncode == 0, done.stderr
    assert ": yaw:4 at cell side 0.1: the fewest" in done.stderr  # only the set asked for is told
    scene = read_scene(str(out))
    assert len(scene.poses) == 4 and len(scene.turns) == 4 and scene.goal_pose == 0
    solved = planc("--solve", str(out), "--format", "json", "--ompl-path", str(tmp_path / "p.txt"))
    assert solved.returncode == 0, solved.stderr
    result = json.loads(solved.stdout)
    assert result["rotation_set"] == "yaw:4" and result["cover"] == "conservative"
    start_q = [math.cos(QUARTER / 2), 0, 0, math.sin(QUARTER / 2)]
    assert any(not np.allclose(np.abs(np.dot(q, start_q)), 1) for q in result["rotations"])  # it turned
    world = mesh.read_world(str(tmp_path / "slot.stl")).triangles
    assert plan_is_free(world, body(tmp_path), result, start_q)
    kept = {"path_world": [result["path_world"][0], result["path_world"][-1]], "rotations": [start_q]}
    assert not plan_is_free(world, body(tmp_path), kept, start_q)  # the check sees the wall
    # OMPL's form: a state per waypoint and pose, the goal in the goal's orientation
    states = [[float(v) for v in line.split()] for line in (tmp_path / "p.txt").read_text().splitlines()]
    assert states[0][:3] == result["path_world"][0] and states[-1][:3] == result["path_world"][-1]
    assert np.allclose(states[-1][3:], [0, 0, start_q[3], start_q[0]])


def test_auto_takes_the_first_set_with_a_path_and_says_so(tmp_path: Path) -> None:
    slot_world(tmp_path)
    cfg = tmp_path / "turned.cfg"
    cfg.write_text(CFG.format(theta=QUARTER, goal_theta=QUARTER))
    out = tmp_path / "auto.yaml"
    turning = ["--resolution", "0.1", "--rotations", "auto", "--up", "z"]
    done = planc("import", str(cfg), *turning, "-o", str(out))
    assert done.returncode == 0, done.stderr
    assert "none at cell side 0.1: no plan within" in done.stderr
    assert "yaw:4 at cell side 0.1: the fewest" in done.stderr
    assert read_scene(str(out)).rotation_set == "yaw:4"


def test_a_goal_orientation_outside_the_set_is_exit_2_and_no_file(tmp_path: Path) -> None:
    slot_world(tmp_path)
    cfg = tmp_path / "odd.cfg"
    cfg.write_text(CFG.format(theta=0, goal_theta=1.0))
    out = tmp_path / "odd.yaml"
    done = planc("import", str(cfg), "--resolution", "0.1", "--rotations", "yaw:4", "-o", str(out))
    assert done.returncode == 2 and "not one of the rotation set yaw:4" in done.stderr
    assert not out.exists()
    done = planc("import", str(cfg), "--resolution", "0.1", "--rotations", "auto", "-o", str(out))
    assert done.returncode == 2 and "the goal's orientation is in no set auto tries" in done.stderr
    assert not out.exists()
    bad = planc("import", str(cfg), "--rotations", "yaw:1")
    assert bad.returncode == 2 and "yaw:K takes K from 2 to 64" in bad.stderr


def table() -> tuple[np.ndarray, np.ndarray]:
    """A table: a top and four legs (closed boxes), about its vertex mean."""
    at = trimesh.transformations.translation_matrix
    parts = [trimesh.creation.box((4, 4, 0.5), transform=at((0, 0, 2)))]
    for x, y in itertools.product((-1.8, 1.8), repeat=2):
        parts.append(trimesh.creation.box((0.4, 0.4, 2), transform=at((x, y, 1))))
    m = trimesh.util.concatenate(parts)
    tri = np.asarray(m.triangles, dtype=float)
    tri = tri - mesh.vertex_mean(tri)
    return tri, mesh.closed_triangles(np.asarray(m.faces), tri)


def held(points: np.ndarray, boxes: list[tuple[np.ndarray, np.ndarray]]) -> bool:
    inside = np.zeros(len(points), dtype=bool)
    for lo, hi in boxes:
        inside |= ((points >= lo - 1e-9) & (points <= hi + 1e-9)).all(axis=1)
    return bool(inside.all())


def surface_points(tri: np.ndarray, count: int, rng: np.random.Generator) -> np.ndarray:
    """Points spread over the triangles' surfaces."""
    pick = rng.integers(0, len(tri), count)
    u, v = rng.random(count), rng.random(count)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    t = tri[pick]
    return t[:, 0] + u[:, None] * (t[:, 1] - t[:, 0]) + v[:, None] * (t[:, 2] - t[:, 0])


def test_a_table_is_a_top_and_legs_and_its_boxes_hold_it_at_every_orientation() -> None:
    tri, closed = table()
    rng = np.random.default_rng(0)
    boxes = rotations.robot_boxes(tri, closed, 5)
    assert len(boxes) == 5  # the top and four legs, not one bounding box
    volume = sum(float(np.prod(hi - lo)) for lo, hi in boxes)
    assert volume < 0.5 * float(np.prod(tri.reshape(-1, 3).max(axis=0) - tri.reshape(-1, 3).min(axis=0)))
    for m in rotations.matrices("cube", 2):
        turned = tri @ m.T
        assert held(surface_points(turned, 3000, rng), rotations.robot_boxes(turned, closed))


@pytest.mark.parametrize("name", ["yaw:4", "yaw:3", "yaw:2", "cube"])
def test_a_turn_s_boxes_hold_every_pose_along_it(name: str) -> None:
    tri, closed = table()
    rng = np.random.default_rng(1)
    mats = rotations.matrices(name, 2)
    turns = rotations.neighbours(mats)
    assert turns and all(abs(angle - turns[0][3]) < 1e-9 for *_, angle in turns)
    radius = float(np.linalg.norm(tri.reshape(-1, 3), axis=1).max())
    for a, b, axis, angle in turns[:4]:
        first = tri @ mats[a].T
        boxes = rotations.turn_boxes(rotations.robot_boxes(first, closed), radius, axis, angle)
        assert len(boxes) <= rotations.TURN_BOXES
        signs = (1, -1) if angle > math.pi - 1e-9 else (1,)
        for sign in signs:
            for t in rng.random(12):
                m = rotations.axis_angle(axis, sign * angle * t)
                assert held(surface_points(first @ m.T, 600, rng), boxes), (a, b, t)
        end = rotations.axis_angle(axis, angle) @ mats[a]
        assert np.allclose(end, mats[b])  # the turn ends in pose b


def test_quaternions_compose_as_rotations_do() -> None:
    rng = np.random.default_rng(2)
    for _ in range(20):
        q1, q2 = rng.normal(size=4), rng.normal(size=4)
        q1, q2 = q1 / np.linalg.norm(q1), q2 / np.linalg.norm(q2)
        both = rotations.compose(tuple(q1), tuple(q2))
        assert np.allclose(matrix(list(both)), matrix(list(q1)) @ matrix(list(q2)))
        back = np.array(rotations.quaternion(matrix(list(q1))))
        assert np.allclose(back, q1) or np.allclose(back, -q1)


def test_fcl_finds_the_imported_plan_free_and_a_plan_that_keeps_its_pose_blocked(tmp_path: Path) -> None:
    """FCL (OMPL.app's collision library) on the robot mesh and the world mesh, the pose
    check that shares nothing with planc's cover, agrees with the tests' own check."""
    se3 = pytest.importorskip("smtlib_planner.experiments.se3")
    pytest.importorskip("fcl")
    slot_world(tmp_path)
    cfg = tmp_path / "turned.cfg"
    cfg.write_text(CFG.format(theta=QUARTER, goal_theta=QUARTER))
    out = tmp_path / "yaw4.yaml"
    turning = ["--resolution", "0.1", "--rotations", "yaw:4", "--up", "z"]
    assert planc("import", str(cfg), *turning, "-o", str(out)).returncode == 0
    result = json.loads(planc("--solve", str(out), "--format", "json").stdout)
    start_q = [math.cos(QUARTER / 2), 0, 0, math.sin(QUARTER / 2)]
    checker = se3.Checker(mesh.read_world(str(tmp_path / "slot.stl")).triangles, body(tmp_path))
    assert (
        se3.plan_is_free(checker, result["path_world"], result["rotations"], start_q, start_q, 0.005) is None
    )
    ends = [result["path_world"][0], result["path_world"][-1]]
    blocked = se3.plan_is_free(checker, ends, [start_q], start_q, start_q, 0.01)
    assert blocked is not None and blocked.startswith("segment 1 meets the world")


def test_bench_peers_of_an_ompl_problem_puts_planc_beside_rrt_connect(tmp_path: Path) -> None:
    pytest.importorskip("fcl")
    pytest.importorskip("ompl")
    slot_world(tmp_path)
    cfg = tmp_path / "turned.cfg"
    cfg.write_text(CFG.format(theta=QUARTER, goal_theta=QUARTER))
    args = ["bench", "peers", str(cfg), "--rotations", "cube", "--resolution", "0.1", "--budget", "1"]
    done = planc(*args, "--out", str(tmp_path / "out"))
    assert done.returncode == 0, done.stderr
    assert "nanobind" not in done.stderr  # OMPL's objects are released before planc exits
    table = (tmp_path / "out" / "peers-se3.md").read_text()
    rows = [line for line in table.splitlines() if line.startswith("| turned.cfg")]
    assert len(rows) == 3  # planc, then RRTConnect at 0.1% and at 1% motions
    assert "| planc | sat |" in rows[0] and "| free |" in rows[0]  # FCL finds planc's plan free
    assert "RRTConnect seed 1" in rows[1] and "0.1% motions" in rows[1] and "1% motions" in rows[2]
    assert "- turned.cfg, RRTConnect with 1% motions: " in table and "of them meeting the world" in table


def test_ompl_states_are_rechecked_between_them_finely(tmp_path: Path) -> None:
    """Two states either side of the slot's wall, the robot turned to fit the slot: free on
    a line through the slot, not on a line through the wall; the check between them finds
    the wall that the two states alone do not meet."""
    se3 = pytest.importorskip("smtlib_planner.experiments.se3")
    pytest.importorskip("fcl")
    slot_world(tmp_path)
    checker = se3.Checker(mesh.read_world(str(tmp_path / "slot.stl")).triangles, body(tmp_path))
    along_x = [0, 0, 0, 1]  # qx qy qz qw: the body as built, 2 long along x
    through = [[2, 5, 3, *along_x], [8, 5, 3, *along_x]]
    assert se3.states_are_free(checker, through, 0.005) is None
    wall = [[2, 2, 3, *along_x], [8, 2, 3, *along_x]]
    assert all(checker.free(s[:3], [s[6], *s[3:6]]) for s in wall)
    assert (se3.states_are_free(checker, wall, 0.005) or "").startswith("motion 1 meets the world")


def test_a_mesh_world_with_a_robot_box_turns_about_z(tmp_path: Path) -> None:
    """`planc import MESH --robot-size ... --rotations yaw:4`: a bar 6 long in y cannot pass
    a slot 2 wide, turned a quarter about z (up for a mesh) it can; without turns, walled."""
    at = trimesh.transformations.translation_matrix
    wall = [trimesh.creation.box((1, 9, 4), transform=at((10.5, 4.5, 2))),
            trimesh.creation.box((1, 9, 4), transform=at((10.5, 15.5, 2)))]  # fmt: skip
    trimesh.util.concatenate(wall).export(str(tmp_path / "slot.stl"))
    common = ["import", str(tmp_path / "slot.stl"), "--resolution", "0.5", "--start", "5,10,2"]
    common += ["--goal", "16,10,2", "--robot-size", "1,6,1", "--bounds", "0,0,0.5,21,20,3.5"]
    plain = planc(*common, "-o", str(tmp_path / "plain.yaml"))
    assert plain.returncode == 0 and "walled off" in plain.stderr
    done = planc(*common, "--rotations", "yaw:4", "-o", str(tmp_path / "yaw4.yaml"))
    assert done.returncode == 0, done.stderr
    assert "rotations yaw:4 about the z axis" in done.stderr
    result = json.loads(planc("--solve", str(tmp_path / "yaw4.yaml"), "--format", "json").stdout)
    assert result["status"] == "sat" and any(p != 0 for p in result["poses"])
    bar = rotations.box_robot((1, 6, 1)).triangles
    world = mesh.read_world(str(tmp_path / "slot.stl")).triangles
    assert plan_is_free(world, bar, result, [1, 0, 0, 0])


def _joined_pair_by_pair(boxes, most):
    """`rotations.joined` as the tests reckon it: every pair tried in turn, the first that adds
    the least volume joined, until `most` are left."""
    boxes = [(np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)) for lo, hi in boxes]
    while len(boxes) > most:
        best = None
        for i, j in itertools.combinations(range(len(boxes)), 2):
            lo, hi = np.minimum(boxes[i][0], boxes[j][0]), np.maximum(boxes[i][1], boxes[j][1])
            added = np.prod(hi - lo) - (
                np.prod(boxes[i][1] - boxes[i][0]) + np.prod(boxes[j][1] - boxes[j][0])
            )
            if best is None or added < best[0]:
                best = (added, i, j, lo, hi)
        _, i, j, lo, hi = best
        boxes = [b for k, b in enumerate(boxes) if k not in (i, j)] + [(lo, hi)]
    return boxes


@pytest.mark.parametrize("seed", range(40))
def test_joined_joins_the_cheapest_pair_first(seed):
    rng = np.random.default_rng(seed)
    boxes = []
    for _ in range(int(rng.integers(1, 30))):
        lo = rng.integers(-5, 5, 3) * 0.5  # on a lattice: ties happen, the first pair wins
        boxes.append((lo, lo + rng.integers(0, 4, 3) * 0.5))
    most = int(rng.integers(1, 9))
    made, want = rotations.joined(boxes, most), _joined_pair_by_pair(boxes, most)
    assert len(made) == len(want) == min(len(boxes), most)
    for (a_lo, a_hi), (b_lo, b_hi) in zip(made, want, strict=True):
        assert (a_lo == b_lo).all() and (a_hi == b_hi).all()


def test_a_cover_too_coarse_for_the_slot_is_cut_finer_where_the_proof_rests(tmp_path: Path) -> None:
    """At cells of side 2 the slot (0.6 wide, 0.1 either side of the turned robot) is closed
    by the cells on both its sides; the pieces under the boxes that the search's "no plan"
    rested on are cut finer, round by round, until the plan is found, free for the robot."""
    slot_world(tmp_path)
    cfg = tmp_path / "turned.cfg"
    cfg.write_text(CFG.format(theta=QUARTER, goal_theta=QUARTER))
    out = tmp_path / "coarse.yaml"
    done = planc("import", str(cfg), "--resolution", "2", "--rotations", "yaw:4", "--up", "z", "-o", str(out))
    assert done.returncode == 0, done.stderr
    assert "yaw:4 at cell side 2, " in done.stderr and " pieces of the cover cut finer in " in done.stderr
    assert "the fewest with a plan" in done.stderr
    solved = planc("--solve", str(out), "--format", "json")
    assert solved.returncode == 0, solved.stderr
    result = json.loads(solved.stdout)
    start_q = [math.cos(QUARTER / 2), 0, 0, math.sin(QUARTER / 2)]
    world = mesh.read_world(str(tmp_path / "slot.stl")).triangles
    assert plan_is_free(world, body(tmp_path), result, start_q)
    se3 = pytest.importorskip("smtlib_planner.experiments.se3")
    pytest.importorskip("fcl")
    checker = se3.Checker(world, body(tmp_path))  # FCL, OMPL.app's collision library, on the meshes
    path, turns = result["path_world"], result["rotations"]
    assert se3.plan_is_free(checker, path, turns, start_q, start_q, 0.005) is None  # < 0.05% of the diagonal


def test_no_plan_through_a_slot_too_narrow_is_said_of_pieces_cut_to_the_floor(tmp_path: Path) -> None:
    """A slot 0.3 wide passes the robot (0.4 thick) in no orientation of yaw:4: the import's
    "no plan" rests on pieces of the world each cut to R / 16 (or too large to cut)."""
    slot_world(tmp_path, 0.3)
    cfg = tmp_path / "turned.cfg"
    cfg.write_text(CFG.format(theta=QUARTER, goal_theta=QUARTER))
    out = tmp_path / "narrow.yaml"
    done = planc("import", str(cfg), "--resolution", "2", "--rotations", "yaw:4", "--up", "z", "-o", str(out))
    assert done.returncode == 0, done.stderr
    said = done.stderr.strip().splitlines()[-1]
    assert "no plan within 64 segments" in said and "the proof rests on " in said
    sides = said.split("the proof rests on ")[1]
    assert "at side 0.125" in sides  # R / 16
    assert not any(f"at side {s}," in sides or f"at side {s})" in sides for s in ("2", "1", "0.5", "0.25"))


@pytest.mark.parametrize("seed", range(8))
def test_every_pose_that_meets_a_random_world_is_blocked_in_every_orientation_of_cube(seed: int) -> None:
    """A random world of boxes and a random robot (two boxes, so not symmetric, at a random
    start orientation): every robot pose that FCL finds meeting the world, sampled in each of
    cube's 24 orientations and along each of its 72 turns, lies in that pose's (or that
    turn's) zones."""
    se3 = pytest.importorskip("smtlib_planner.experiments.se3")
    pytest.importorskip("fcl")
    from test_mesh import world_of

    rng = np.random.default_rng(seed)
    at = trimesh.transformations.translation_matrix
    blocks = [
        trimesh.creation.box(rng.uniform(0.3, 3, 3), transform=at(rng.uniform(1, 9, 3))) for _ in range(6)
    ]
    world = world_of(trimesh.util.concatenate(blocks))
    parts = [
        trimesh.creation.box(rng.uniform(0.2, 1.5, 3), transform=at(rng.uniform(-0.5, 0.5, 3)))
        for _ in range(2)
    ]
    shape = trimesh.util.concatenate(parts)
    start = rng.normal(size=4)
    start = tuple(float(v) for v in start / np.linalg.norm(start) * np.sign(start[0]))
    tri = np.asarray(shape.triangles, dtype=float)
    body = tri - mesh.vertex_mean(tri)
    robot = rotations.Robot(
        body @ matrix(start).T, mesh.closed_triangles(np.asarray(shape.faces), tri), start
    )
    ends, bounds = ((0.5, 0.5, 0.5), (9.5, 9.5, 9.5)), ((0.0, 0.0, 0.0), (10.0, 10.0, 10.0))
    scene, _ = rotations.TurningCover(
        world.__class__(*world), robot, 0.5, "cube", 2, ends, bounds, "t"
    ).scene()
    assert len(scene.poses) == 24 and len(scene.turns) == 72
    checker = se3.Checker(world.triangles, body)
    origin = np.array([float(v) for v in scene.frame.origin])

    def missed(boxes, orientations) -> int:
        zones = [box.zone(scene.clearance) for box in boxes]
        lo = np.array([[float(v) for v in z[0]] for z in zones]).reshape(-1, 3)
        hi = np.array([[float(v) for v in z[1]] for z in zones]).reshape(-1, 3)
        count = 0
        for q in orientations:
            for p in rng.uniform(0, 10, (120, 3)):
                if not checker.free(p, q) and not ((p - origin > lo) & (p - origin < hi)).all(axis=1).any():
                    count += 1
        return count

    for pose in scene.poses:
        assert missed(pose.obstacles, [[float(v) for v in pose.rotation]]) == 0
    for turn in scene.turns[::6]:  # every sixth turn, at five orientations along it
        a, b = (scene.poses[k].rotation for k in turn.between)
        along = [slerp([float(v) for v in a], [float(v) for v in b], t) for t in np.linspace(0, 1, 5)]
        assert missed(turn.obstacles, along) == 0


@pytest.mark.parametrize("name", ["cube", "yaw:4", "yaw:3", "yaw:8"])
def test_each_pose_s_quaternion_is_its_rotation_half_turns_too(name: str) -> None:
    """A half turn has w = 0: its quaternion's signs come from the matrix's symmetric part
    (three of cube's 24 came out as other rotations before)."""
    for up in range(3):
        for m in rotations.matrices(name, up):
            q = rotations.quaternion(m)
            assert np.allclose(matrix(list(q)), m, atol=1e-12) and q[0] >= 0
