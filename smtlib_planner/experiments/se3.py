"""Rigid bodies in SE(3) as OMPL.app plans them: FCL's mesh-mesh collision (python-fcl, the
library OMPL.app uses) between the robot mesh at a pose and the world mesh, and OMPL's
RRTConnect in SE(3) with it: the peer of `planc bench peers PROBLEM.cfg`.

- `Checker.free(position, quaternion)`: whether the robot mesh (its body frame: about its
  vertex mean, before the start orientation) at that pose meets no world triangle;
- `plan_is_free`: a plan of planc's (`path_world`, one quaternion per segment, the start
  and goal orientation) checked pose by pose: each segment sampled at most `step` apart
  in its pose, each turn along the shortest arc at most `TURN_SAMPLE` radians apart.  A
  sampled check, not a proof, and it shares nothing with planc's cover;
- `rrt_connect`: OMPL's RRTConnect on the problem within a budget, motions checked at
  `RESOLUTION` of the space's extent (0.1%, as OMPL.app plans; OMPL's own default is 1%).
  When it finds nothing it proves nothing;
- `states_are_free`: a path of OMPL's states re-checked as `plan_is_free` checks planc's,
  between each two states at most `step` apart (linearly) and `TURN_SAMPLE` apart (along
  the shortest arc), as OMPL's SE(3) space interpolates.  Both planners' paths are
  re-checked at `FINE` of the volume's diagonal (0.05%): a path that OMPL's coarser motion
  check let through may meet the world between its checks.

`pip install 'planc[se3]'` (the ompl and python-fcl wheels); imported only here, lazily.
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Sequence
from typing import Any, NamedTuple

from ..errors import SolverUnavailable

RESOLUTION = 0.001  # OMPL's motion checks, a share of the space's extent
TURN_SAMPLE = math.radians(0.5)
FINE = 0.0005  # the re-check's step, a share of the volume's diagonal


def _fcl() -> Any:
    try:
        import fcl
    except ImportError:  # pragma: no cover - an optional dependency
        raise SolverUnavailable("FCL is not installed (pip install 'planc[se3]')") from None
    return fcl


def matrix(q: Sequence[float]) -> Any:
    """The rotation of the unit quaternion [w, x, y, z]."""
    import numpy as np

    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])  # fmt: skip


def slerp(a: Sequence[float], b: Sequence[float], t: float) -> Any:
    """The orientation a fraction t along the shortest arc from a to b."""
    import numpy as np

    qa, qb = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if qa @ qb < 0:
        qb = -qb
    angle = math.acos(min(1.0, float(qa @ qb)))
    if angle < 1e-12:
        return qa
    return (math.sin((1 - t) * angle) * qa + math.sin(t * angle) * qb) / math.sin(angle)


def _bvh(triangles: Any) -> Any:
    import numpy as np

    fcl = _fcl()
    model = fcl.BVHModel()
    flat = np.asarray(triangles, dtype=float).reshape(-1, 3)
    model.beginModel(len(flat), len(flat) // 3)
    model.addSubModel(flat, np.arange(len(flat)).reshape(-1, 3))
    model.endModel()
    return model


class Checker:
    """The robot mesh (body frame, T x 3 x 3) against the world mesh, by FCL."""

    def __init__(self, world: Any, body: Any) -> None:
        fcl = _fcl()
        self.fcl = fcl
        self.world = fcl.CollisionObject(_bvh(world), fcl.Transform())
        self.robot = _bvh(body)
        self.checks = 0

    def free(self, position: Sequence[float], quaternion: Sequence[float]) -> bool:
        import numpy as np

        fcl = self.fcl
        self.checks += 1
        pose = fcl.Transform(np.asarray(quaternion, dtype=float), np.asarray(position, dtype=float))
        robot = fcl.CollisionObject(self.robot, pose)
        hits: int = fcl.collide(robot, self.world, fcl.CollisionRequest(), fcl.CollisionResult())
        return hits == 0


def plan_is_free(
    checker: Checker,
    path: Sequence[Sequence[float]],
    rotations: Sequence[Sequence[float]],
    start: Sequence[float],
    goal: Sequence[float] | None,
    step: float,
) -> str | None:
    """Where a plan of planc's meets the world (None: nowhere, as sampled; module doc)."""
    import numpy as np

    for i, ((a, b), rot) in enumerate(zip(itertools.pairwise(path), rotations, strict=True), 1):
        p, q = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
        count = max(1, math.ceil(float(np.abs(q - p).max()) / step))
        for t in np.linspace(0, 1, count + 1):
            if not checker.free(p + t * (q - p), rot):
                return f"segment {i} meets the world at {[float(v) for v in p + t * (q - p)]}"
    order = [start, *rotations, *([] if goal is None else [goal])]
    for i, (a, b) in enumerate(itertools.pairwise(order)):  # turn i is at waypoint i
        angle = 2 * math.acos(min(1.0, abs(float(np.dot(a, b)))))
        count = math.ceil(angle / TURN_SAMPLE)
        for t in np.linspace(0, 1, count + 1) if count else ():
            if not checker.free(path[i], slerp(a, b, t)):
                return f"the turn at waypoint {i} meets the world"
    return None


def states_are_free(checker: Checker, states: Sequence[Sequence[float]], step: float) -> str | None:
    """Where a path of OMPL's states (x y z qx qy qz qw) meets the world, each motion
    sampled at most `step` and `TURN_SAMPLE` apart (None: nowhere, as sampled)."""
    import numpy as np

    for i, (a, b) in enumerate(itertools.pairwise(states), 1):
        p, q = np.asarray(a[:3], dtype=float), np.asarray(b[:3], dtype=float)
        qa, qb = [a[6], *a[3:6]], [b[6], *b[3:6]]
        angle = 2 * math.acos(min(1.0, abs(float(np.dot(qa, qb)))))
        count = max(1, math.ceil(float(np.linalg.norm(q - p)) / step), math.ceil(angle / TURN_SAMPLE))
        for t in np.linspace(0, 1, count + 1):
            if not checker.free(p + t * (q - p), slerp(qa, qb, t)):
                return f"motion {i} meets the world at {[round(float(v), 6) for v in p + t * (q - p)]}"
    return None


class PeerAnswer(NamedTuple):
    found: bool
    seconds: float
    states: Sequence[tuple[float, ...]] | None  # x y z qx qy qz qw, as OMPL prints them
    valid: bool  # the fine re-check (`states_are_free` at `step`; True when nothing was found)


def rrt_connect(
    checker: Checker,
    bounds: tuple[Any, Any],
    start: tuple[Sequence[float], Any],
    goal: tuple[Sequence[float], Any],
    budget: float,
    seed: int | None = 1,
    resolution: float = RESOLUTION,
    step: float | None = None,
) -> PeerAnswer:
    """OMPL's RRTConnect in SE(3) from the start pose (position, [w, x, y, z]) to the goal's,
    motions checked at `resolution` of the space's extent; its path re-checked at `step`
    (default: `FINE` of the bounds' diagonal)."""
    try:
        from ompl import base as ob
        from ompl import geometric as og
        from ompl import util as ou
    except ImportError:  # pragma: no cover - an optional dependency
        raise SolverUnavailable("OMPL is not installed (pip install 'planc[se3]')") from None

    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    if seed is not None:
        ou.RNG.setSeed(seed)
    space = ob.SE3StateSpace()
    box = ob.RealVectorBounds(3)
    for k in range(3):
        box.setLow(k, float(bounds[0][k]))
        box.setHigh(k, float(bounds[1][k]))
    space.setBounds(box)
    setup = og.SimpleSetup(space)

    def pose(state: Any) -> tuple[list[float], list[float]]:
        r = state.rotation()
        return [state.getX(), state.getY(), state.getZ()], [r.w, r.x, r.y, r.z]

    setup.setStateValidityChecker(lambda state: checker.free(*pose(state)))
    ends = []
    for position, q in (start, goal):
        state = space.allocState()
        state.setXYZ(*(float(v) for v in position))
        r = state.rotation()
        r.w, r.x, r.y, r.z = (float(v) for v in q)
        ends.append(state)
    setup.setStartAndGoalStates(ends[0], ends[1])
    info = setup.getSpaceInformation()
    info.setStateValidityCheckingResolution(resolution)
    setup.setPlanner(og.RRTConnect(info))
    t0 = time.perf_counter()
    setup.solve(budget)
    seconds = time.perf_counter() - t0
    answer = PeerAnswer(False, seconds, None, True)
    if setup.haveExactSolutionPath():
        solution = setup.getSolutionPath()
        states = []
        for i in range(solution.getStateCount()):
            (x, y, z), (w, qx, qy, qz) = pose(solution.getState(i))
            states.append((x, y, z, qx, qy, qz, w))
        if step is None:
            step = FINE * math.dist(bounds[0], bounds[1])
        valid = states_are_free(checker, states, step) is None
        answer = PeerAnswer(True, seconds, states, valid)
        del solution
    del setup, info, space, box, ends  # release OMPL's objects before the next plan,
    import gc

    gc.collect()  # and their cycles, before planc's exit freezes what is left (nanobind warns)
    return answer


def body_of(robot: Any, start: Sequence[float]) -> Any:
    """The robot's triangles in its body frame, from their copy at the start orientation."""
    return robot @ matrix(start)  # robot = body @ M(start).T


def compare(
    paths: Sequence[str],
    budget: float,
    rotations: str = "auto",
    resolution: float | None = None,
    seeds: int = 1,
    up: int = 1,
    motions: Sequence[float] = (RESOLUTION, 0.01),
) -> list[dict[str, Any]]:
    """Per OMPL.app problem: planc (the import with `rotations` about `up`, then the plan)
    and OMPL's RRTConnect (`seeds` runs of `budget` seconds at each share of `motions`),
    each path re-checked by FCL at `FINE` of the volume's diagonal (module doc)."""
    import numpy as np

    from ..api import plan
    from ..planner.turning import turning_scene
    from ..scene.ompl_cfg import world_problem

    rows = []
    for path in paths:
        t0 = time.perf_counter()
        problem = world_problem(path, turning=True)
        scene, tried, side = turning_scene(problem, rotations, resolution, up)
        result = plan(scene, solver="yices")
        seconds = time.perf_counter() - t0
        start_q, goal_q = problem.orientation, problem.goal_orientation
        assert start_q is not None and goal_q is not None  # an OMPL.app problem has both
        checker = Checker(problem.world.triangles, body_of(problem.robot.triangles, start_q))
        points = problem.world.triangles.reshape(-1, 3)
        bounds = problem.bounds or (points.min(axis=0), points.max(axis=0))
        step = FINE * math.dist(bounds[0], bounds[1])
        valid = None
        if result.status == "sat":
            world = result.to_dict()
            where = plan_is_free(checker, world["path_world"], world["rotations"], start_q, goal_q, step)
            valid = where is None
        rows.append({
            "problem": path, "planner": "planc", "found": result.status == "sat", "seconds": seconds,
            "valid": valid, "answer": result.status,
            "note": f"{scene.rotation_set}, N = {scene.segments}, cell side {side:g}; " + "; ".join(tried),
        })  # fmt: skip
        for share in motions:
            for seed in range(1, seeds + 1):
                peer = rrt_connect(
                    checker, (np.asarray(bounds[0]), np.asarray(bounds[1])), (problem.start, start_q),
                    (problem.goal, goal_q), budget, seed, share, step,
                )  # fmt: skip
                rows.append({
                    "problem": path, "planner": f"RRTConnect seed {seed}", "found": peer.found,
                    "seconds": peer.seconds, "valid": peer.valid if peer.found else None,
                    "answer": "path" if peer.found else f"none in {budget:g} s",
                    "note": f"SE(3), FCL, {share * 100:g}% motions",
                })  # fmt: skip
    return rows


def write(rows: list[dict[str, Any]], out: str) -> tuple[str, str]:
    """`rows` as OUT/peers-se3.csv and OUT/peers-se3.md."""
    import csv
    import os

    os.makedirs(out, exist_ok=True)
    keys = ["problem", "planner", "found", "seconds", "valid", "answer", "note"]
    csv_path, md_path = os.path.join(out, "peers-se3.csv"), os.path.join(out, "peers-se3.md")
    with open(csv_path, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        writer.writerows(rows)
    lines = [
        "| problem | planner | answer | seconds | path checked by FCL | note |",
        "|---|---|---|---:|---|---|",
    ]
    for row in rows:
        checked = {None: "-", True: "free", False: "COLLIDES"}[row["valid"]]
        name = os.path.basename(row["problem"])
        cells = [name, row["planner"], row["answer"], f"{row['seconds']:.2f}", checked, row["note"]]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", *recheck_summary(rows)]
    with open(md_path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return csv_path, md_path


def recheck_summary(rows: list[dict[str, Any]]) -> list[str]:
    """Per problem and motion resolution: RRTConnect's paths, and how many of them the fine
    re-check finds meeting the world."""
    import os

    counts: dict[tuple[str, str], list[int]] = {}
    for row in rows:
        if row["planner"].startswith("RRTConnect"):
            seen = counts.setdefault((os.path.basename(row["problem"]), row["note"]), [0, 0, 0])
            seen[0] += 1
            seen[1] += bool(row["found"])
            seen[2] += row["valid"] is False
    return [
        f"- {name}, RRTConnect with {note.split(', ')[-1]}: {found} paths in {runs} runs, "
        f"{bad} of them meeting the world at the re-check's step ({FINE * 100:g}% of the diagonal)"
        for (name, note), (runs, found, bad) in counts.items()
    ]
