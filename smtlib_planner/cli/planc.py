"""`planc SCENE [-o OUT]` compiles a scene to SMT-LIB2; `planc --solve SCENE` plans."""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING, Any

from ..choices import (
    CATEGORIES,
    ENCODING_CHOICES,
    FIRST_SHARE,
    FORMATS,
    LAZY_FROM,
    MINIMIZE_MODES,
    STATUSES,
    STRATEGIES,
)
from ..errors import SolverError, UsageError
from ..progress import shown
from .common import Steps, megabytes, print_failure, print_result, seconds, stdout_guard

if TYPE_CHECKING:
    from ..planner.options import PlanOptions
    from ..scene.model import Scene

OVERRIDES = ("segments", "clearance", "max_length")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", metavar="SCENE", help="scene file (YAML); '-' reads standard input")
    p.add_argument(
        "-o", "--output", metavar="OUT.smt2", help="write the SMT-LIB2 script here (default: stdout)"
    )
    p.add_argument(
        "--encoding",
        choices=ENCODING_CHOICES,
        help="shared: N+1 vertex variables (the default of the text); paper: the paper's letter, "
        "source and destination per segment joined by formula (3); stair (planar scenes): N+1 "
        "slots alternating x and y, one new variable each; auto: stair where planar, else shared "
        "(the default of --solve)",
    )
    p.add_argument("--segments", metavar="N", help="override the scene's segment limit N")
    p.add_argument("--clearance", metavar="D", help="override the scene's clearance d")
    p.add_argument("--max-length", metavar="L", dest="max_length", help="override the scene's length limit L")
    files = p.add_argument_group("SMT-LIB benchmark files (planc SCENE --benchmark)")
    files.add_argument(
        "--benchmark",
        action="store_true",
        default=None,
        help="a file the SMT-LIB benchmark library accepts as it is: its header, no options, "
        "no get-value, (exit) last; the status decided by solving (yices and z3 agree, the path "
        "checked, the grid planner too where cheap)",
    )
    files.add_argument("--status", choices=STATUSES, help="set the status by hand")
    files.add_argument("--category", choices=CATEGORIES, help="the file's category (crafted)")
    p.add_argument("--solve", action="store_true", help="solve the scene and print the checked path")
    group = p.add_argument_group("solving (planc --solve SCENE)")
    dests = [action.dest for action in _solve_arguments(group)]
    p.set_defaults(solve_flags=dests)  # given without --solve: a usage error


def _solve_arguments(group: argparse._ArgumentGroup) -> list[argparse.Action]:
    """The flags that only --solve takes; every default None, so a given one is seen."""
    add = group.add_argument
    return [
        add(
            "--solver",
            metavar="NAME",
            help="yices, z3, cvc5 (binary when installed, else in-process), yices-lib (yices' C "
            "library in-process), pysmt-yices, pysmt-z3, pysmt-cvc5 (in-process), grid (exact, "
            "no SMT) or all (every installed one, exit 3 on disagreement); default: the fastest installed",
        ),
        add("--solver-cmd", metavar='"CMD ARGS"', help="any SMT-LIB2 binary that reads the script on stdin"),
        add("--timeout", metavar="SECONDS", type=seconds, help="limit on each solver call"),
        add(
            "--memory",
            metavar="MB",
            type=megabytes,
            help="limit on the solver's address space (a solver binary: set in its process only)",
        ),
        add("--format", choices=FORMATS, help="result format (default yaml)"),
        add(
            "--plot",
            metavar="FILE.png|.svg|.html",
            help="also draw the scene and the path (.html: an interactive view)",
        ),
        add(
            "--minimize",
            metavar="GOALS",
            help="segments (fewest, within N), length (shortest, within N) or segments,length; "
            "makespan (a scene with robots: the least time the last robot arrives; its goals may "
            "come in any order, makespan,length: the shortest of the fastest); the result proves "
            "each optimum with an unsat answer just below it",
        ),
        add(
            "--ompl-path",
            metavar="FILE",
            help="also write the path as OMPL's PathGeometric::printAsMatrix does: a state a line, "
            "x y z qx qy qz qw in 3D (the scene's orientation; OMPL.app's frame for an imported .cfg), "
            "x y yaw in 2D",
        ),
        add(
            "--max-makespan",
            metavar="T",
            type=makespan,
            help="a scene with robots: every robot at its goal by time T (a whole number in an int scene)",
        ),
        add(
            "--minimize-mode",
            choices=MINIMIZE_MODES,
            help="incremental (default): one solver process answers every question by "
            "check-sat-assuming (yices, z3, yices-lib, cvc5); fresh: a new solve per question "
            "(any solver; the fallback)",
        ),
        add(
            "--strategy",
            choices=STRATEGIES,
            help="full: every obstacle against every segment (the paper's); lazy: obstacles join "
            "the formula as candidate paths hit them, on one incremental solver; auto (default): "
            f"lazy from {LAZY_FROM} obstacles where the solver has an incremental form, else full; "
            "full too where the zones do not pile up and the lazy loop's first round would load "
            f"{FIRST_SHARE * 100:.0f}%% of them or more (fitted on one corpus of maps and scenes, "
            "validated on another: BENCHMARKS.md, The default strategy)",
        ),
        add(
            "--explain",
            action="store_true",
            default=None,
            help="on unsat, name an irreducible set of blocking obstacles (no path with them alone, "
            "a path without any one of them), checked by a second method; and say whether N is the limit; "
            "with robots, the blocking robots too",
        ),
        add(
            "--no-presolve",
            action="store_true",
            default=None,
            dest="no_presolve",
            help="ask the solver even when the presolve knows the answer: start or goal in a "
            "clearance zone (unsat), or a clear direct path, one segment per axis, or one with a "
            "detour (sat)",
        ),
        add(
            "--smooth",
            action="store_true",
            default=None,
            help="replace each turn by a circular arc of radius d (less where segments are short); "
            "reports the arcs and the clearance the smoothed path keeps",
        ),
    ]


def ompl_path_text(scene: Scene, path: Any, poses: Any = None) -> str:
    """`path` as OMPL's `PathGeometric::printAsMatrix` prints it: one state a line, in world
    coordinates (the scene's frame); SE(3) `x y z qx qy qz qw` with the scene's orientation
    (the identity without one), SE(2) `x y yaw` with yaw 0.  With `poses` (a robot that
    turns: each segment's pose), each state takes its segment's rotation, and a turn at a
    waypoint is two states there, before and after it (the start's pose 0 first, the goal
    pose last)."""
    from ..numbers import json_number

    def turn(quaternion: Any) -> list[Any]:
        quaternion = quaternion or (1, 0, 0, 0)
        return [quaternion[1], quaternion[2], quaternion[3], quaternion[0]] if scene.dim == 3 else [0]

    states = [(point, scene.orientation) for point in path]
    if poses is not None and scene.poses:
        rotation = [pose.rotation for pose in scene.poses]
        order = [0, *poses, *([] if scene.goal_pose is None else [scene.goal_pose])]
        states = []
        for i, point in enumerate(path):  # waypoint i: in the pose of segment i, then of segment i + 1
            for r in dict.fromkeys(order[i : i + 2]) if i + 1 < len(order) else [order[i]]:
                states.append((point, rotation[r]))
    lines = []
    for point, quaternion in states:
        world = scene.frame.world(point) if scene.frame is not None else point
        lines.append(" ".join(str(json_number(v)) for v in (*world, *turn(quaternion))))
    return "\n".join(lines) + "\n"


def _write_ompl_path(target: str, result: Any) -> None:
    """--ompl-path: the checked path, written whole or not at all; no file without a path."""
    from ..files import output

    scene = result.scene
    if result.path is None or scene is None:
        print(f"no path: {target} not written", file=sys.stderr)
        return
    with output(target, encoding="ascii", newline="\n") as out:
        out.write(ompl_path_text(scene, result.path, result.poses))
    print(f"wrote {target}", file=sys.stderr)


def makespan(text: str) -> Any:
    """An argparse type: a number >= 0 (exact: a decimal stays a fraction)."""
    from fractions import Fraction

    from ..numbers import exact

    try:
        value = Fraction(text)
    except (ValueError, ZeroDivisionError):
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0: {text!r}")
    return exact(value)


def run(args: argparse.Namespace) -> int:
    if args.benchmark is None:
        for flag in ("status", "category"):
            if getattr(args, flag) is not None:
                raise UsageError(f"--{flag} needs --benchmark")
    if args.solve and args.benchmark:
        raise UsageError("--benchmark writes a benchmark file; it cannot be combined with --solve")
    if not args.solve:
        for dest in args.solve_flags:
            if getattr(args, dest) is not None:
                raise UsageError(f"--{dest.replace('_', '-')} needs --solve")
        return compile_scene(args)
    if args.output:
        raise UsageError("-o writes the SMT-LIB2 script; it cannot be combined with --solve")
    return solve(args)


def load(args: argparse.Namespace) -> Scene:
    from ..scene.load import read_scene  # here: `planc --version` and `--help` read no scene

    overrides = {k: getattr(args, k) for k in OVERRIDES if getattr(args, k) is not None}
    return read_scene(args.scene, overrides)


def compile_scene(args: argparse.Namespace) -> int:
    from ..api import compile_scene as compile_to

    scene = load(args)
    options = {"status": args.status, "category": args.category or "crafted"}
    with stdout_guard():
        compile_to(scene, encoding=args.encoding or "shared", benchmark=bool(args.benchmark), **options,
                   output=args.output or sys.stdout, validated=True)  # fmt: skip
        sys.stdout.flush()
    return 0


def plan_options(args: argparse.Namespace) -> PlanOptions:
    """The flags of `planc --solve` as `PlanOptions`, checked before any work (its errors
    in terms of the flags)."""
    from ..errors import OptionError
    from ..planner.options import PlanOptions

    if args.plot:
        from ..plot import check_target

        check_target(args.plot)
    try:
        return PlanOptions.make(
            args.minimize, solver=args.solver, solver_cmd=args.solver_cmd, minimize_mode=args.minimize_mode,
            smooth=bool(args.smooth), strategy=args.strategy or "auto", explain=bool(args.explain),
            timeout=args.timeout, memory=args.memory, encoding=args.encoding or "auto",
            presolve=not args.no_presolve, max_makespan=args.max_makespan,
        )  # fmt: skip
    except OptionError as exc:
        raise exc.for_flags() from None


def solve(args: argparse.Namespace) -> int:
    """`planc --solve`: the one planning core (`planner.core.solve`), its result printed
    (and drawn)."""
    from .. import api
    from ..errors import OptionError
    from ..planner.core import solve as plan

    options = plan_options(args)
    try:
        try:
            adapter = api.solver_for(options)  # checked before anything else
            scene = load(args)
            if args.ompl_path and scene.robots:
                raise UsageError("--ompl-path writes one robot's path; a scene with robots has several")
            with Steps("planc") as steps, shown(steps):  # on a terminal, what the solve is doing
                result = plan(scene, options, adapter)
        except OptionError as exc:  # the solver's (--memory) or the scene's (an encoding in 3D)
            raise exc.for_flags() from None
    except SolverError as exc:
        print_failure(exc, args.format)
        raise
    if args.ompl_path:
        _write_ompl_path(args.ompl_path, result)
    if args.plot:
        from ..plot import plot

        plot(scene, result, args.plot)
        print(f"wrote {args.plot}", file=sys.stderr)  # stdout holds the result
    print_result(result.to_dict(), args.format)
    return result.exit_code
