"""A robot that turns: the import, the plan full against lazy, FCL's check of the plan, and
OMPL's RRTConnect beside it, on OMPL.app-style problems built here (OMPL.app's own resources
are not on this machine).

    python benchmarks/turning.py [SEEDS [BUDGET]] > benchmarks/records/turning.md

The worlds (trimesh boxes; each seed its own):

- `apartment-T`: a 60 x 40 x 3 floor with outer walls, a floor slab and a ceiling, three
  inner walls with a door 1.2 wide each at a random place, and furniture (random boxes,
  none within 4 of the start or goal) up to T world triangles. The robot is a capsule 2.6
  long and 0.6 thick (4,098 vertices), at start and goal turned a quarter about z (along
  y): it passes a door only turned along x. Start (5, 20, 1.5), goal (55, 20, 1.5).
- `slot`: a wall with a slot 0.6 wide; the robot, 2 x 0.4 x 0.4, starts turned a quarter
  about z, so it must turn to pass and turn back at the goal.

Per problem: the import (`planner.turning.turning_scene`, `--rotations auto` about z: none,
yaw:4, yaw:8, cube in turn, at the cell side the longest side / 64, halved while no set has
a plan), in process, timed; then the plan at the import's
N (sat) and at N - 1 (unsat), `--strategy full` and `lazy`, each the best of 2 taken in
turn; FCL's check of the plan against the meshes (`experiments.se3.plan_is_free`, every
R/16 along segments, every half degree of turns); RRTConnect in SE(3) with FCL (BUDGET s,
default 30, seed 1), its path re-checked at ten times as many states.

Then the whole `planc import PROBLEM.cfg [--rotations SET --up z]` as a user runs it (one
process, wall clock, its N search included) on apartment-3400 seed 0, per set: the speed
goal of issue 35 is 10 s without turns and 60 s with cube.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import trimesh

from smtlib_planner.experiments import se3
from smtlib_planner.planner.options import PlanOptions
from smtlib_planner.planner.turning import solve_turning, turning_scene
from smtlib_planner.scene.ompl_cfg import world_problem
from smtlib_planner.solvers.registry import get_solver

CFG = """[problem]
world = {world}
robot = {robot}
start.x = {sx}
start.y = {sy}
start.z = {sz}
start.theta = {theta}
start.axis.z = 1
goal.x = {gx}
goal.y = {gy}
goal.z = {gz}
goal.theta = {theta}
goal.axis.z = 1
volume.min.x = {lx}
volume.min.y = {ly}
volume.min.z = {lz}
volume.max.x = {hx}
volume.max.y = {hy}
volume.max.z = {hz}
"""


def slab(extents: tuple[float, ...], centre: tuple[float, ...]) -> trimesh.Trimesh:
    return trimesh.creation.box(extents=extents, transform=trimesh.transformations.translation_matrix(centre))


def apartment(folder: Path, seed: int, triangles: int) -> Path:
    rng = np.random.default_rng(seed)
    parts = [
        slab((60, 0.3, 3), (30, 0, 1.5)), slab((60, 0.3, 3), (30, 40, 1.5)),
        slab((0.3, 40, 3), (0, 20, 1.5)), slab((0.3, 40, 3), (60, 20, 1.5)),
        slab((60, 40, 0.2), (30, 20, -0.1)), slab((60, 40, 0.2), (30, 20, 3.1)),
    ]  # fmt: skip
    for x in (15, 30, 45):
        d = rng.uniform(5, 35)
        parts += [slab((0.3, d - 0.6, 3), (x, (d - 0.6) / 2, 1.5))]
        parts += [slab((0.3, 40 - d - 0.6, 3), (x, d + 0.6 + (40 - d - 0.6) / 2, 1.5))]
    while sum(len(p.faces) for p in parts) < triangles:
        c = np.array((rng.uniform(1, 59), rng.uniform(1, 39), rng.uniform(0.3, 1.0)))
        if min(np.linalg.norm(c[:2] - [5, 20]), np.linalg.norm(c[:2] - [55, 20])) < 4:
            continue
        parts.append(slab(tuple(rng.uniform(0.3, 2.0, 3)), tuple(c)))
    trimesh.util.concatenate(parts).export(str(folder / "world.stl"))
    robot = trimesh.creation.capsule(height=2.0, radius=0.3, count=[64, 64])
    robot.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [0, 1, 0]))
    robot.export(str(folder / "robot.stl"))
    quarter = np.pi / 2  # the robot starts and ends along y: it passes the doors only turned
    values = dict(
        sx=5, sy=20, sz=1.5, gx=55, gy=20, gz=1.5, theta=quarter, lx=0, ly=0, lz=0.5, hx=60, hy=40, hz=2.5
    )
    cfg = folder / "problem.cfg"
    cfg.write_text(CFG.format(world="world.stl", robot="robot.stl", **values))
    return cfg


def slot(folder: Path, width: float = 0.6) -> Path:
    half = (10 - width) / 2  # the wall on either side of the slot
    parts = [
        slab((0.2, half, 6), (5, half / 2, 3)), slab((0.2, half, 6), (5, 10 - half / 2, 3)),
        slab((0.2, width, 1.8), (5, 5, 0.9)), slab((0.2, width, 1.8), (5, 5, 5.1)),
    ]  # fmt: skip
    trimesh.util.concatenate(parts).export(str(folder / "world.stl"))
    trimesh.creation.box(extents=(2, 0.4, 0.4)).export(str(folder / "robot.stl"))
    values = dict(sx=2, sy=5, sz=3, gx=8, gy=5, gz=3, theta=np.pi / 2, lx=0, ly=0, lz=0, hx=10, hy=10, hz=6)
    cfg = folder / "problem.cfg"
    cfg.write_text(CFG.format(world="world.stl", robot="robot.stl", **values))
    return cfg


def best(scene, strategy: str, rounds: int = 2):
    adapter = get_solver("yices")
    times, result = [], None
    for _ in range(rounds):
        t0 = time.perf_counter()
        result = solve_turning(scene, PlanOptions.make(solver="yices", strategy=strategy), adapter)
        times.append(time.perf_counter() - t0)
    return min(times), result


def main() -> None:
    seeds = int(sys.argv[1]) if len(sys.argv) > 1 else 2
    budget = float(sys.argv[2]) if len(sys.argv) > 2 else 30.0
    print("# A robot that turns: import, plan, FCL check, RRTConnect\n")
    command = f"python benchmarks/turning.py {seeds} {budget:g}"
    print(f"`{command}`; the module doc says what each column is.\n")
    head = ["problem", "world triangles", "boxes (all poses, turns)", "import s", "set", "N", "full s (N)"]
    head += ["lazy s (N)", "full s (N-1)", "lazy s (N-1)", "lazy boxes loaded (N)", "FCL check", "RRTConnect"]
    print("| " + " | ".join(head) + " |")
    print("|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---|---|")
    cases = [("slot", None, 0)] + [(f"apartment-{t}", s, t) for t in (600, 1800, 3400) for s in range(seeds)]
    for name, seed, triangles in cases:
        with tempfile.TemporaryDirectory() as tmp:
            folder = Path(tmp)
            cfg = slot(folder) if seed is None else apartment(folder, seed, triangles)
            problem = world_problem(str(cfg), turning=True)
            t0 = time.perf_counter()
            scene, tried, side = turning_scene(problem, "auto", None, 2)
            imported = time.perf_counter() - t0
            n = scene.segments
            boxes = sum(len(p.obstacles) for p in scene.poses) + sum(len(t.obstacles) for t in scene.turns)
            full, sat = best(scene, "full")
            lazy, lazy_sat = best(scene, "lazy")
            assert sat.status == lazy_sat.status
            below = scene._replace(segments=n - 1) if n > 1 else None
            full_u = lazy_u = None
            if below is not None:
                full_u, unsat = best(below, "full")
                lazy_u, lazy_unsat = best(below, "lazy")
                assert unsat.status == lazy_unsat.status == "unsat"
            checker = se3.Checker(
                problem.world.triangles, se3.body_of(problem.robot.triangles, problem.orientation)
            )
            check = "-"
            if sat.status == "sat":
                data = sat.to_dict()
                at = se3.plan_is_free(checker, data["path_world"], data["rotations"], problem.orientation,
                                      problem.goal_orientation, side / 16)  # fmt: skip
                check = "free" if at is None else f"COLLIDES: {at}"
            points = problem.world.triangles.reshape(-1, 3)
            bounds = problem.bounds or (points.min(axis=0), points.max(axis=0))
            ends = (problem.start, problem.orientation), (problem.goal, problem.goal_orientation)
            box = (np.asarray(bounds[0]), np.asarray(bounds[1]))
            peer = se3.rrt_connect(checker, box, ends[0], ends[1], budget, 1)
            rrt = f"none in {budget:g} s"
            if peer.found:
                rrt = f"path in {peer.seconds:.1f} s ({'free' if peer.valid else 'COLLIDES'})"
            label = name if seed is None else f"{name} seed {seed}"
            u = (f"{full_u:.2f}", f"{lazy_u:.2f}") if full_u is not None else ("-", "-")
            loaded = lazy_sat.lazy.obstacles if lazy_sat.lazy is not None else "-"
            cells = [label, f"{len(problem.world.triangles):,}", f"{boxes:,}", f"{imported:.1f}"]
            cells += [str(scene.rotation_set), str(n)]
            cells += [f"{full:.2f}", f"{lazy:.2f}", u[0], u[1], str(loaded), check, rrt]
            print("| " + " | ".join(cells) + " |", flush=True)
            print(
                f"<!-- {label}: {sat.status}; " + "; ".join(tried) + f"; cell side {side:g} -->", flush=True
            )


def imports() -> None:
    print("\n| apartment-3400 seed 0: `planc import PROBLEM.cfg` | seconds | what it says |")
    print("|---|---:|---|")
    with tempfile.TemporaryDirectory() as tmp:
        cfg = apartment(Path(tmp), 0, 3400)
        for flags in (
            [],
            ["--rotations", "yaw:4", "--up", "z"],
            ["--rotations", "cube"],
            ["--rotations", "auto", "--up", "z"],
        ):
            argv = [
                sys.executable,
                "-m",
                "smtlib_planner",
                "import",
                str(cfg),
                *flags,
                "-o",
                f"{tmp}/out.yaml",
            ]
            t0 = time.perf_counter()
            done = subprocess.run(argv, capture_output=True, text=True)
            seconds = time.perf_counter() - t0
            said = done.stderr.strip().splitlines()[-1].replace("|", "/") if done.stderr.strip() else ""
            print(
                f"| {' '.join(flags) or '(translation)'} | {seconds:.1f} | exit {done.returncode}: {said} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
    imports()
