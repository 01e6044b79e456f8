"""`planc import MAP`: a grid map (Moving AI `.map` with a `.scen` problem, or a ROS
map_server YAML) as a scene file on the cell lattice (see `scene/maps.py`)."""

from __future__ import annotations

import argparse
import os
import sys
from typing import TYPE_CHECKING

from ..errors import GridTooLarge, InternalError, SceneError, SceneProblem, UsageError
from .common import stdout_guard

if TYPE_CHECKING:
    from ..scene.model import Scene

DESCRIPTION = (
    "Write the scene of a grid map: a Moving AI .map (with --scen FILE.scen --index I, or "
    "--start/--goal) or a ROS map_server .yaml naming a PGM/PNG image (occupied and unknown "
    "cells blocked).  Cell (c, r), row 0 the map's first row, is the point (c, r); the "
    "obstacles are few rectangles covering exactly the blocked cells; clearance 1, domain int. "
    "A path with at most N segments exists iff a 4-connected walk with at most N straight runs does."
)
DEFAULT_SEGMENTS = 32  # when the grid planner cannot say the fewest (a map too large for it)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("map", metavar="MAP", help="a Moving AI .map or a ROS map_server .yaml")
    p.add_argument("--scen", metavar="FILE.scen", help="a Moving AI problem list for the map")
    p.add_argument("--index", type=int, default=0, metavar="I", help="which problem of --scen, from 0 (0)")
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


def _cell(text: str, flag: str) -> tuple[int, int]:
    parts = text.replace(" ", "").split(",")
    if len(parts) != 2 or not all(p.lstrip("-").isdigit() for p in parts):
        raise SceneError([SceneProblem(flag, 0, 0, "", f"expected X,Y (a column and a row), got {text!r}")])
    return int(parts[0]), int(parts[1])


def run(args: argparse.Namespace) -> int:
    from ..scene.maps import Problem, read_map, read_scen, to_scene

    grid = read_map(args.map)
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
    scene, cells = to_scene(
        grid, problem, args.segments or 1, name=f"{name}-{args.index if args.scen else 'cells'}"
    )
    scene = scene._replace(clearance=args.clearance)
    segments, how = _segments(scene, args.segments)
    scene = scene._replace(segments=segments)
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
    text = "".join(f"# {line}\n" for line in notes) + scene.to_yaml()
    _readable(text, args.output or "<stdout>")
    if args.output is None:
        with stdout_guard():
            sys.stdout.write(text)
            sys.stdout.flush()
    else:
        _write(args.output, text)
    print(f"planc import: {notes[1].split(';')[0]}; {notes[2]}", file=sys.stderr)
    return 0


def _segments(scene: Scene, given: int | None) -> tuple[int, str]:
    """N as given, or the fewest segments a path needs (planc's grid planner)."""
    from ..solvers.grid import solve_grid

    if given is not None:
        return given, "as given"
    try:
        answer = solve_grid(scene._replace(segments=4 * int(scene.space[0] + scene.space[1]) + 4))
    except GridTooLarge:
        return DEFAULT_SEGMENTS, "the map is too large for the grid planner to find the fewest"
    if answer.segments is None:
        return DEFAULT_SEGMENTS, "no path at any N (planc's grid planner): the goal is walled off"
    return max(answer.segments, 1), "the fewest with which a path exists (planc's grid planner)"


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
