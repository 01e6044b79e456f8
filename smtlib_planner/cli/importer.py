"""`planc import`: a grid map (Moving AI `.map` with a `.scen` problem, or a ROS map_server
YAML) as a scene file on the cell lattice (see `scene/maps.py`); a mesh or voxel file, or
an OMPL.app problem (`.cfg`), as a scene whose boxes conservatively cover the world for a
robot box (see `scene/mesh.py`, `scene/ompl_cfg.py`)."""

from __future__ import annotations

import argparse
import math
import os
import sys
from fractions import Fraction
from typing import TYPE_CHECKING, Any

from ..errors import InternalError, SceneError, SceneProblem, UsageError
from ..text import printable, shown
from .common import Steps, stdout_guard

if TYPE_CHECKING:
    from ..scene.mesh import WorldProblem
    from ..scene.model import Scene

DESCRIPTION = (
    "Write the scene of a grid map: a Moving AI .map (with --scen FILE.scen --index I, or "
    "--start/--goal) or a ROS map_server .yaml naming a PGM/PNG image (occupied and unknown "
    "cells blocked).  Cell (c, r), row 0 the map's first row, is the point (c, r); the "
    "obstacles are few rectangles covering exactly the blocked cells; clearance 1, domain int. "
    "A path with at most N segments exists iff a 4-connected walk with at most N straight runs does.  "
    "Or a 3D world: a mesh (STL, OBJ, PLY, OFF, glTF/GLB, COLLADA) or binvox file with --resolution R, "
    "--start/--goal X,Y,Z and the robot (--robot MESH or --robot-size SX,SY,SZ), or an OMPL.app "
    "problem .cfg: every robot position whose box meets the world is blocked (cover: conservative), "
    "in world coordinates through the scene's frame."
)
GRID_SUFFIXES = (".map", ".yaml", ".yml")
DEFAULT_SEGMENTS = 32  # when the grid planner cannot say the fewest (a map too large for it)
# A 3D world whose cover walls the goal off is covered again at half the cell side, this
# many times at most (R / 4): a passage narrower than a cell of R is closed by the cells on
# its two sides, and opens at a finer lattice; a "no path" is then said of the finest.
REFINE = 2


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "map",
        metavar="MAP",
        help="a Moving AI .map, a ROS map_server .yaml, a mesh or voxel file, or an OMPL.app .cfg",
    )
    p.add_argument(
        "--scen",
        metavar="FILE.scen",
        help="a Moving AI problem list for the map (default: the one beside it)",
    )
    p.add_argument("--index", type=int, default=0, metavar="I", help="which problem of --scen, from 0 (0)")
    p.add_argument(
        "--agents",
        type=int,
        metavar="K",
        help="K robots: problems I .. I+K-1 of --scen (a MAPF scenario), each a robot of size 1/2",
    )
    p.add_argument("--start", metavar="X,Y", help="the start cell (column, row), instead of --scen")
    p.add_argument("--goal", metavar="X,Y", help="the goal cell (column, row), instead of --scen")
    p.add_argument(
        "--segments",
        type=int,
        metavar="N",
        help="at most N segments (default: the fewest a path needs, from planc's grid planner)",
    )
    p.add_argument(
        "--clearance", type=int, default=1, metavar="K", help="K - 1 free cells beside the path (1)"
    )
    p.add_argument("-o", "--output", metavar="SCENE.yaml", help="write here (default: standard output)")
    p.add_argument("--resolution", type=resolution, metavar="R", help="a 3D world's cell side, in its units")
    p.add_argument(
        "--robot", metavar="MESH", help="a 3D world's robot: its bounding box about its vertices' mean"
    )
    p.add_argument(
        "--robot-size", metavar="SX,SY,SZ", help="a 3D world's robot: a box of these sides, centred"
    )
    p.add_argument("--bounds", metavar="X0,Y0,Z0,X1,Y1,Z1", help="where the robot's reference point may go")
    p.add_argument(
        "--rotations",
        type=_rotation_set,
        metavar="SET",
        help="a 3D robot's turns: none (the start orientation throughout, the default), yaw:K "
        "(K equal turns about the up axis), cube (the 24 rotations mapping axes onto axes) or auto "
        "(none, yaw:4, yaw:8, cube in order, asked again as the cover is cut finer where their "
        "proofs of no path rest, down to R/16, until one has a path)",
    )
    p.add_argument(
        "--up", choices=("x", "y", "z"), help="the up axis of yaw:K (Y for an OMPL.app problem, else Z)"
    )


_INTEGER = r"-?[0-9]{1,18}"  # ASCII digits only: not '²', not '0_4', not '--1'
_REAL = r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]{1,3})?"


def _cell(text: str, flag: str) -> tuple[int, int]:
    import re

    parts = text.strip().replace(" ", "").split(",")
    if len(parts) != 2 or not all(re.fullmatch(_INTEGER, p) for p in parts):
        raise SceneError(
            [SceneProblem(flag, 0, 0, "", f"expected X,Y (a column and a row), got {shown(text)!r}")]
        )
    return int(parts[0]), int(parts[1])


def resolution(text: str) -> float:
    """An argparse type: a cell side, a positive plain decimal number (no '1_0')."""
    import math
    import re

    value = float(text) if re.fullmatch(_REAL, text.strip()) else math.nan
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"must be a positive number, got {shown(text)!r}")
    return value


def _numbers(text: str | None, flag: str, count: int) -> tuple[float, ...] | None:
    import math

    if text is None:
        return None
    import re

    parts = text.strip().replace(" ", "").split(",")
    values = tuple(float(p) for p in parts if re.fullmatch(_REAL, p))
    if len(values) != count or len(parts) != count or not all(math.isfinite(v) for v in values):
        message = f"expected {count} numbers separated by commas, got {shown(text)!r}"
        raise SceneError([SceneProblem(flag, 0, 0, "", message)])
    return values


def run(args: argparse.Namespace) -> int:
    with Steps("planc import") as steps:  # on a terminal, what the import is doing
        if not args.map.lower().endswith(GRID_SUFFIXES):
            return run_world(args, steps)
        return run_map(args, steps)


def run_map(args: argparse.Namespace, steps: Steps) -> int:
    """`planc import MAP` (a Moving AI or ROS grid map)."""
    for flag in ("resolution", "robot", "robot_size", "bounds"):
        if getattr(args, flag) is not None:
            raise UsageError(
                f"--{flag.replace('_', '-')} is for a 3D world (a mesh or a .cfg), not a grid map"
            )
    from ..scene.maps import Problem, read_map, read_scen, scen_of, to_scene

    steps("reading the map")
    grid = read_map(args.map)
    if args.scen is None and not (args.start or args.goal) and args.map.lower().endswith(".map"):
        args.scen = scen_of(args.map)  # the problem list beside the map, as `planc family --maps` finds it
    if args.agents is not None:
        return _agents(args, grid, steps)
    if args.scen is not None:
        if args.start or args.goal:
            raise UsageError("give --scen or --start and --goal, not both")
        problems = read_scen(args.scen)
        if not 0 <= args.index < len(problems):
            raise UsageError(f"--index {args.index}: {args.scen} has problems 0 to {len(problems) - 1}")
        problem = problems[args.index]
        origin = f"problem {args.index} of {args.scen} (line {problem.line})"
    elif args.start and args.goal:
        problem = Problem(_cell(args.start, "--start"), _cell(args.goal, "--goal"), "--start/--goal")
        origin = f"start {args.start}, goal {args.goal}"
    else:
        raise UsageError("give the problem: --scen FILE.scen [--index I], or --start X,Y --goal X,Y")
    if args.clearance < 1:
        raise UsageError(
            "--clearance must be >= 1 (a cell is a lattice point; 0 lets paths cut between cells)"
        )
    if args.segments is not None and args.segments < 1:
        raise UsageError("--segments must be >= 1")
    name = os.path.splitext(os.path.basename(args.map))[0]
    steps("covering the map by rectangles")
    scene, cells = to_scene(
        grid, problem, args.segments or 1, name=f"{name}-{args.index if args.scen else 'cells'}"
    )
    scene = scene._replace(clearance=args.clearance)
    steps("finding the fewest segments")
    segments, how = _segments(scene, args.segments, "map")
    scene = scene._replace(segments=segments)
    steps.close()
    notes = [
        f"planc import {args.map}: {origin}",
        f"{grid.width} x {grid.height} cells, {cells} blocked, covered by {len(scene.obstacles)} rectangles;"
        " cell (c, r) is the point (c, r)",
        f"segments {segments}: {how}",
    ]
    if problem.optimal is not None:
        notes.append(
            f"the problem list's optimal length (8-connected, diagonals sqrt 2): {problem.optimal:g}"
        )
    if grid.note:
        notes.append(grid.note)
    _emit("".join(f"# {printable(line)}\n" for line in notes) + scene.to_yaml(), args.output)
    print(printable(f"planc import: {notes[1].split(';')[0]}; {notes[2]}"), file=sys.stderr)
    return 0


# Segments beyond the most any one robot needs alone, for the waits and side steps that
# robots make for each other (an import without --segments): `benchmarks/fleet_margin.py`
# measured how many the bundled maps' scenarios need (benchmarks/records/fleet-margin.md).
AGENT_MARGIN = 2


def _agents(args: argparse.Namespace, grid: Any, steps: Steps) -> int:
    """`--agents K`: the scenario's problems I .. I+K-1 as K robots on the map's cells."""
    if args.start or args.goal or args.scen is None:
        raise UsageError(
            "--agents takes its robots from a scenario: --scen FILE.scen, not --start and --goal"
        )
    steps("covering the map, each robot's fewest segments")
    scene, notes = agents_scene(
        args.map, grid, args.scen, args.index, args.agents, args.clearance, args.segments
    )
    steps.close()
    _emit("".join(f"# {printable(line)}\n" for line in notes) + scene.to_yaml(), args.output)
    print(printable(f"planc import: {args.agents} robots; {notes[2]}"), file=sys.stderr)
    return 0


def agents_scene(
    map_path: str,
    grid: Any,
    scen: str,
    index: int,
    agents: int,
    clearance: int = 1,
    segments: int | None = None,
) -> tuple[Scene, list[str]]:
    """The scene of problems `index` .. `index + agents - 1` of the scenario `scen` as robots
    of size 1/2 on `grid`, each with its own N (the fewest it needs alone + `AGENT_MARGIN`)
    unless `segments` is given; and the notes that say so."""
    from ..scene.maps import read_scen, to_scene
    from ..scene.model import Robot

    if agents < 1:
        raise UsageError("--agents must be >= 1")
    problems = read_scen(scen)
    chosen = problems[index : index + agents] if index >= 0 else []
    if len(chosen) < agents:
        raise UsageError(f"--index {index} --agents {agents}: {scen} has problems 0 to {len(problems) - 1}")
    scenes = [to_scene(grid, problem, 1)[0]._replace(clearance=clearance) for problem in chosen]
    alone = [_segments(scene, None, "map")[0] for scene in scenes]
    most = max(alone) + AGENT_MARGIN
    robots = tuple(
        Robot(
            f"agent{index + i}",
            s.start,
            s.goal,
            (Fraction(1, 2),) * 2,
            clearance,
            0 if segments else n + AGENT_MARGIN,
        )
        for i, (s, n) in enumerate(zip(scenes, alone, strict=True))
    )
    name = os.path.splitext(os.path.basename(map_path))[0]
    scene = scenes[0]._replace(
        robots=robots, segments=segments or most, name=f"{name}-agents-{index}-{agents}"
    )
    how = f"each robot's own: the fewest it needs alone + {AGENT_MARGIN}, for waits (the most: {most})"
    notes = [
        f"planc import {map_path}: problems {index} to {index + agents - 1} of {scen} as robots",
        f"{grid.width} x {grid.height} cells, covered by {len(scene.obstacles)} rectangles; "
        "cell (c, r) is the point (c, r); robots of size 1/2:"
        " two never share a cell or pass through each other",
        f"segments per robot: {f'{segments}, as given' if segments else how}",
    ]
    return scene, notes


def _segments(scene: Scene, given: int | None, what: str) -> tuple[int, str]:
    """N as given, or the fewest segments a path needs (`api.fewest_segments`), else
    DEFAULT_SEGMENTS with the reason."""
    segments, how, _ = _fewest(scene, given, what)
    return segments, how


def _fewest(scene: Scene, given: int | None, what: str) -> tuple[int, str, bool]:
    """`_segments`, and whether the grid planner proved the goal walled off."""
    from ..api import fewest_segments

    if given is not None:
        return given, "as given", False
    found = fewest_segments(scene)
    if found.segments is None:
        return DEFAULT_SEGMENTS, found.why.replace("too large", f"the {what} is too large", 1), found.walled
    return found.segments, found.why, False


def _emit(text: str, output: str | None) -> None:
    """The scene file, checked to read back, to `output` (whole or not at all) or stdout."""
    _readable(text, output or "<stdout>")
    if output is None:
        with stdout_guard():
            sys.stdout.write(text)
            sys.stdout.flush()
    else:
        _write(output, text)


def _readable(text: str, source: str) -> None:
    """The scene about to be written reads back as a valid scene (else it is planc's bug)."""
    from ..scene.load import load_scene

    try:
        load_scene(text, source)
    except SceneError as exc:
        raise InternalError(f"planc import made a scene that planc rejects: {exc.lines()[0]}") from None


def _write(path: str, text: str) -> None:
    """No partial scene on an error (`files.output`)."""
    from ..files import output

    with output(path, encoding="utf-8", newline="\n") as out:
        out.write(text)


def _rotation_set(text: str) -> str:
    from ..scene.rotations import parse_set

    try:
        return parse_set(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def run_world(args: argparse.Namespace, steps: Steps) -> int:
    """`planc import MESH ...` or `planc import PROBLEM.cfg`."""
    from ..scene import mesh

    if args.scen is not None or args.clearance != 1:
        raise UsageError("--scen and --clearance are for grid maps; a 3D world takes --robot or --robot-size")
    if args.segments is not None and args.segments < 1:
        raise UsageError("--segments must be >= 1")
    steps("reading the world")
    turning = getattr(args, "rotations", None) not in (None, "none")
    cfg = args.map.lower().endswith(".cfg")
    if not turning and getattr(args, "up", None) is not None:
        raise UsageError("--up is the axis of --rotations yaw:K")
    problem = _cfg_problem(args, turning) if cfg else _mesh_problem(args)
    if turning:
        return _run_turning(args, steps, problem, cfg)
    world, start, goal, bounds, name, below, above, robot_note, orientation = problem[:9]
    resolution = args.resolution if args.resolution is not None else mesh.default_resolution(world, bounds)
    import time

    t0 = time.perf_counter()
    covered, segments, how, resolution = _refined(
        world, resolution, (start, goal, below, above, bounds, name), args.segments, steps
    )
    scene = covered.scene._replace(segments=segments)
    if orientation is not None:  # OMPL's frame of the robot: what --ompl-path writes
        scene = scene._replace(orientation=tuple(Fraction(repr(round(v, 12))) for v in orientation))
    steps("sampling the looseness of the cover")
    loose = mesh.looseness(world, scene, below, above)
    seconds = time.perf_counter() - t0
    steps.close()
    notes = [
        f"planc import {args.map}: start {list(start)}, goal {list(goal)}, {robot_note}",
        f"{covered.cells[0]} x {covered.cells[1]} x {covered.cells[2]} cells of side {resolution:g}, "
        f"{covered.blocked:,} blocked, covered by {len(scene.obstacles):,} boxes; looseness {loose:.1%} "
        "(free robot positions the cover blocks, sampled)",
        "world = origin + coordinate (frame: the world shifted to the space's low corner); every robot "
        "position whose box meets the world is blocked (cover: conservative)",
        f"segments {segments}: {how}",
    ]
    _emit("".join(f"# {printable(line)}\n" for line in notes) + scene.to_yaml(), args.output)
    print(
        printable(
            f"planc import: {notes[1].split(';')[0]}; looseness {loose:.1%}; {seconds:.2f} s; {notes[3]}"
        ),
        file=sys.stderr,
    )
    return 0


def _refined(
    world: Any, resolution: float, problem: tuple[Any, ...], given: int | None, steps: Steps
) -> tuple[Any, int, str, float]:
    """The world's cover and its N: cut again at half the cell side while the grid planner
    proves the goal walled off, `REFINE` times at most (and never past `MAX_CELLS`); the
    reason says at which side the path opened, or that none did."""
    from ..scene import mesh

    start, goal, below, above, bounds, name = problem
    coarser: list[float] = []  # the cell sides whose cover walled the goal off
    while True:
        covered = mesh.cover_world(
            world, resolution, start, goal, below, above, bounds, given or 1, name, report=steps
        )
        steps("finding the fewest segments")
        segments, how, walled = _fewest(covered.scene, given, "world")
        finer = math.prod(covered.cells) * 8 <= mesh.MAX_CELLS
        if not walled or len(coarser) == REFINE or not finer:
            break
        coarser.append(resolution)
        resolution /= 2
        steps(f"the cover walls the goal off at side {coarser[-1]:g}: cutting it again at {resolution:g}")
    sides = ", ".join(f"{r:g}" for r in coarser)
    if coarser and not walled:
        how = f"{how}, at cell side {resolution:g} (at side {sides} the cover walled the goal off)"
    elif walled:
        cap = f"at most {mesh.MAX_CELLS:,} cells"
        limit = f"at most {REFINE} halvings" if len(coarser) == REFINE else cap
        tried = f"; at side {sides} too" if coarser else ""
        how = f"{how}, at cell side {resolution:g}, the finest tried ({limit}{tried})"
    return covered, segments, how, resolution


CFG_FLAGS = ("start", "goal", "robot", "robot_size", "bounds")  # what a .cfg gives itself


def _cfg_problem(args: argparse.Namespace, turning: bool = False) -> WorldProblem:
    """An OMPL.app problem: everything from its .cfg (the flags that would give it refused)."""
    from ..scene.ompl_cfg import world_problem

    for flag in CFG_FLAGS:
        if getattr(args, flag) is not None:
            raise UsageError(f"--{flag.replace('_', '-')}: an OMPL.app problem gives it in its .cfg")
    return world_problem(args.map, turning)


def _mesh_problem(args: argparse.Namespace) -> WorldProblem:
    """A mesh or voxel world: the ends, the bounds and the robot (a mesh or a box) from flags."""
    import numpy as np

    from ..scene import mesh

    if args.resolution is None or args.start is None or args.goal is None:
        raise UsageError("a 3D world needs --resolution R, --start X,Y,Z and --goal X,Y,Z")
    if (args.robot is None) == (args.robot_size is None):
        raise UsageError("give the robot: --robot MESH or --robot-size SX,SY,SZ (one of them)")
    world = mesh.read_world(args.map)
    start, goal = _numbers(args.start, "--start", 3), _numbers(args.goal, "--goal", 3)
    assert start is not None and goal is not None
    corners = _numbers(args.bounds, "--bounds", 6)
    bounds = None if corners is None else (corners[:3], corners[3:])
    from ..scene.mesh import WorldProblem
    from ..scene.rotations import Robot, box_robot

    if args.robot is not None:
        read = mesh.read_world(args.robot)
        robot = read.triangles.reshape(-1, 3)
        robot = robot - mesh.vertex_mean(robot)
        below, above = -robot.min(axis=0), robot.max(axis=0)
        note = f"the robot {args.robot}, about its vertices' mean"
        body = Robot(robot.reshape(-1, 3, 3), read.closed, (1.0, 0.0, 0.0, 0.0))
    else:
        size = _numbers(args.robot_size, "--robot-size", 3)
        assert size is not None
        if min(size) < 0:
            raise UsageError("--robot-size: every side must be >= 0")
        below = above = np.asarray(size) / 2
        note = f"a robot box of {args.robot_size}, centred"
        body = box_robot(size)
    name = os.path.splitext(os.path.basename(args.map))[0]
    return WorldProblem(world, start, goal, bounds, name, below, above, note, None, body)


def _run_turning(args: argparse.Namespace, steps: Steps, problem: WorldProblem, cfg: bool) -> int:
    """`planc import ... --rotations SET`: the scene of a robot that turns (`turning_scene`)."""
    import time

    from ..planner.turning import turning_scene
    from ..scene.rotations import AXIS

    up = AXIS[args.up] if args.up else 1 if cfg else 2
    t0 = time.perf_counter()
    scene, tried, resolution = turning_scene(
        problem, args.rotations, args.resolution, up, args.segments, steps
    )
    seconds = time.perf_counter() - t0
    steps.close()
    counts = ", ".join(f"{len(p.obstacles):,}" for p in scene.poses)
    notes = [
        f"planc import {args.map}: start {list(problem.start)}, goal {list(problem.goal)}, "
        f"{problem.robot_note}",
        f"rotations {scene.rotation_set} about the {'xyz'[up]} axis: {len(scene.poses)} poses "
        f"(boxes per pose: {counts}), {len(scene.turns)} turns; cells of side {resolution:g}",
        "world = origin + coordinate; every pose of the robot (its boxes) and every turn's sweep that meets "
        "the world is blocked (cover: conservative)",
        f"segments {scene.segments}: " + "; ".join(tried),
    ]
    _emit("".join(f"# {printable(line)}\n" for line in notes) + scene.to_yaml(), args.output)
    print(printable(f"planc import: {notes[1]}; {seconds:.2f} s; {notes[3]}"), file=sys.stderr)
    return 0
