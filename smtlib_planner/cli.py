"""Command line: ``planc SCENE [-o OUT]`` compiles; ``planc --solve SCENE`` plans."""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import TYPE_CHECKING

from . import __version__
from .errors import PlancError, SceneError, SolverError, UsageError
from .scene import Scene, read_scene

if TYPE_CHECKING:
    from .runner import Result
    from .solvers import Adapter

OVERRIDES = ("segments", "clearance", "max_length")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="planc",
        description="Compile a box-obstacle motion-planning scene to SMT-LIB2, or solve it.",
        epilog="Exit codes: 0 path found (or compiled), 1 no path within the limits, "
        "2 bad input or usage, 3 solver failure.  More commands: planc plot SCENE RESULT.json, "
        "planc bench table1|sweep-n|sweep-d|sweep-length|peers, planc selftest (each with --help).",
    )
    p.add_argument("scene", metavar="SCENE", help="scene file (YAML); '-' reads standard input")
    p.add_argument(
        "-o", "--output", metavar="OUT.smt2", help="write the SMT-LIB2 script here (default: stdout)"
    )
    p.add_argument(
        "--encoding",
        choices=("shared", "paper"),
        default="shared",
        help="shared: N+1 vertex variables (default); paper: the paper's letter, "
        "source and destination per segment joined by formula (3)",
    )
    p.add_argument("--segments", metavar="N", help="override the scene's segment limit N")
    p.add_argument("--clearance", metavar="D", help="override the scene's clearance d")
    p.add_argument("--max-length", metavar="L", dest="max_length", help="override the scene's length limit L")
    solve = p.add_argument_group("solving (planc --solve SCENE)")
    solve.add_argument("--solve", action="store_true", help="solve the scene and print the checked path")
    solve.add_argument(
        "--solver",
        metavar="NAME",
        help="yices, z3, cvc5 (binary when installed, else in-process), yices-lib (yices' C "
        "library in-process), pysmt-yices, pysmt-z3, pysmt-cvc5 (in-process), grid (exact, "
        "no SMT) or all (every installed one, exit 3 on disagreement); default: the fastest "
        "installed",
    )
    solve.add_argument(
        "--solver-cmd", metavar='"CMD ARGS"', help="any SMT-LIB2 binary that reads the script on stdin"
    )
    solve.add_argument("--timeout", metavar="SECONDS", type=_seconds, help="limit on each solver call")
    solve.add_argument("--format", choices=("yaml", "json"), help="result format (default yaml)")
    solve.add_argument("--plot", metavar="FILE.png|FILE.svg", help="also draw the scene and the path")
    solve.add_argument(
        "--minimize",
        metavar="GOALS",
        help="segments (fewest, within N), length (shortest, within N) or segments,length; "
        "the result proves the optimum with an unsat answer just below it",
    )
    solve.add_argument(
        "--minimize-mode",
        choices=("incremental", "fresh"),
        help="incremental (default): one solver process answers every question by check-sat-assuming "
        "(yices, z3, yices-lib, cvc5); fresh: a new solve per question (any solver; the fallback)",
    )
    solve.add_argument(
        "--no-presolve",
        action="store_true",
        default=None,
        dest="no_presolve",
        help="ask the solver even when the presolve knows the answer: start or goal in a "
        "clearance zone (unsat), or a clear direct path, one segment per axis, or one with a "
        "detour (sat)",
    )
    solve.add_argument(
        "--smooth",
        action="store_true",
        default=None,
        help="replace each turn by a circular arc of radius d (less where segments are short); "
        "reports the arcs and the clearance the smoothed path keeps",
    )
    p.add_argument("--version", action="version", version=f"planc {__version__}")
    return p


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number of seconds: {text!r}") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a positive number of seconds: {text!r}")
    return value


def load(args: argparse.Namespace) -> Scene:
    overrides = {k: getattr(args, k) for k in OVERRIDES if getattr(args, k) is not None}
    return read_scene(args.scene, overrides)


def compile_command(args: argparse.Namespace) -> int:
    from .compile import emit, emit_file

    scene = load(args)
    if args.output:
        emit_file(scene, args.output, args.encoding)
    else:
        with stdout_guard():
            emit(scene, sys.stdout, args.encoding)
            sys.stdout.flush()
    return 0


def solve_command(args: argparse.Namespace) -> int:
    from .runner import run, run_all
    from .solvers import ALL, Job, installed

    if args.solver and args.solver_cmd:
        raise UsageError("give --solver or --solver-cmd, not both")
    if args.plot:
        from .plot import check_target

        check_target(args.plot)
    goals = None
    if args.minimize_mode and not args.minimize:
        raise UsageError("--minimize-mode needs --minimize")
    if args.minimize:
        from .optimize import parse_goals

        goals = parse_goals(args.minimize)
        if args.solver and args.solver.lower() == ALL:
            raise UsageError("--minimize works with one solver, not --solver all")
    scene = load(args)
    job = Job(scene, args.encoding)
    presolve = not args.no_presolve
    try:
        if goals:
            result = _minimize(scene, goals, args)
        elif args.solver and args.solver.lower() == ALL:  # every solver asked, to compare
            result = run_all(scene, installed(), args.timeout, args.encoding, presolve)
        else:
            result = run(scene, _adapter(args), job, args.timeout, presolve, direct=presolve)
    except SolverError as exc:
        if args.format == "json":  # scripts still get a result to parse
            print_result({"status": "unknown", "error": str(exc)}, "json")
        raise
    if args.smooth and result.path is not None:
        from .runner import json_number
        from .smooth import smooth

        result.extra["smooth"] = smooth(scene, result.path).to_dict(json_number)
    out = result.to_dict(exact=scene.domain == "real")
    if args.plot:
        from .plot import plot

        plot(scene, out, args.plot)
    print_result(out, args.format)
    return result.exit_code


def _adapter(args: argparse.Namespace) -> Adapter:
    """The one solver asked: --solver-cmd, --solver, else the fastest installed."""
    from .solvers import command_solver, default_solver, get_solver

    if args.solver_cmd:
        return command_solver(args.solver_cmd)
    return get_solver(args.solver) if args.solver else default_solver()


def _minimize(scene: Scene, goals: list[str], args: argparse.Namespace) -> Result:
    import time

    from .optimize import minimize
    from .runner import run
    from .solvers import Job

    adapter = _adapter(args)

    def decide(s: Scene) -> Result:
        return run(s, adapter, Job(s, args.encoding), args.timeout)

    t0 = time.perf_counter()
    incremental = None
    if not args.solver_cmd and args.encoding == "shared" and args.minimize_mode != "fresh":
        from .incremental import Decider, backend_available

        if backend_available(adapter.name):
            incremental = Decider(scene, goals, adapter.name, args.timeout)
    try:
        result = minimize(scene, goals, incremental or decide)
    finally:
        if incremental is not None:
            incremental.close()
    if "minimize" in result.extra:
        result.extra["minimize"]["seconds"] = round(time.perf_counter() - t0, 6)
        result.extra["minimize"]["mode"] = "incremental" if incremental else "fresh"
    return result


def print_result(result: dict[str, object], fmt: str) -> None:
    if fmt == "json":
        import json

        text = json.dumps(result) + "\n"
    else:
        import yaml

        text = yaml.safe_dump(result, sort_keys=False, default_flow_style=None, width=100)
    with stdout_guard():
        sys.stdout.write(text)
        sys.stdout.flush()


class StdoutClosed(Exception):
    """Whoever reads planc's standard output has gone away."""


@contextmanager
def stdout_guard() -> Iterator[None]:
    """Tell a closed standard output apart from any other broken pipe (a solver's)."""
    try:
        yield
    except BrokenPipeError:
        raise StdoutClosed() from None


def report(error: PlancError) -> None:
    """One line per problem on stderr, each starting with its location or 'planc:'."""
    if isinstance(error, SceneError):
        for line in error.problems:
            print(line, file=sys.stderr)
    else:
        print(f"planc: {error}", file=sys.stderr)


def selftest_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="planc selftest",
        description="Differential test: random scenes, every installed SMT solver and both encodings "
        "against the exact grid planner; disagreements are written out as minimal scene files.",
        epilog="Exit codes: 0 all agree, 3 some disagreement (see the files written).",
    )
    p.add_argument("--count", type=int, default=1000, help="number of random scenes (1000)")
    p.add_argument("--seed", type=int, default=0, help="random seed (0)")
    p.add_argument("--solver", metavar="NAMES", help="comma-separated solvers (default: every installed)")
    p.add_argument("--timeout", type=_seconds, default=60.0, help="limit on each solver call (60 s)")
    p.add_argument("--out", default="selftest-failures", help="folder for disagreement scenes")
    p.add_argument("--jobs", type=int, default=1, help="worker processes (1)")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    return p


def selftest_command(argv: list[str]) -> int:
    args = selftest_parser().parse_args(argv)
    from .selftest import selftest

    names = [n.strip() for n in args.solver.split(",")] if args.solver else None
    if names:
        from .solvers import get_solver

        for name in names:
            get_solver(name)  # unknown names fail now, with a hint
    if args.count < 1 or args.jobs < 1:
        raise UsageError("--count and --jobs must be >= 1")
    counts, written = selftest(
        args.count, args.seed, args.out, names, args.timeout, not args.quiet, args.jobs
    )
    print(
        f"selftest: {args.count} scenes, seed {args.seed}: "
        + ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
    )
    for path in written:
        print(f"disagreement written to {path}")
    return 3 if written else 0


# peers' default rows: small to large, few and many obstacles
PEER_ROWS = "20:4:8,40:32:12,160:8:10,160:64:14,640:16:10,640:256:16"


def bench_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="planc bench",
        description="Regenerate the paper's Table I (OUT/table1.csv and OUT/table1.md, each row "
        "beside the paper's numbers) or Figures 3-10 (OUT/sweep-*.csv and .png).",
    )
    p.add_argument(
        "what",
        choices=("table1", "sweep-n", "sweep-d", "sweep-length", "peers"),
        help="table1; sweep-n (Figs 3-6: N = 2..20); sweep-d (Figs 7-8: d = 1..20); "
        "sweep-length (Figs 9-10: L = 10..480); peers (planc, the grid planner and OMPL's "
        "RRTConnect on Table I rows: OUT/peers.csv and .md)",
    )
    p.add_argument("--budget", type=_seconds, help="peers: RRTConnect's time per scene (1 s)")
    p.add_argument("--rows", metavar="W:M:N,...", help="rows to run (default: all 42 of Table I)")
    p.add_argument("--seeds", type=int, default=100, help="scenes per row (100, as the paper)")
    p.add_argument("--solver", metavar="NAME", help="solver (default: the fastest installed)")
    p.add_argument("--jobs", type=int, default=1, help="worker processes (1)")
    p.add_argument("--timeout", type=_seconds, help="limit on each solver call")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run the scenes on a dask.distributed cluster (e.g. tcp://host:8786) instead of "
        "--jobs local processes; its workers need planc installed (pip install 'planc[dask]')",
    )
    return p


def bench_command(argv: list[str]) -> int:
    args = bench_parser().parse_args(argv)
    from .bench import parse_rows, summary, table1

    if args.seeds < 1 or args.jobs < 1:
        raise UsageError("--seeds and --jobs must be >= 1")
    from .solvers import default_solver, get_solver

    if args.budget is not None and args.what != "peers":
        raise UsageError("--budget is for peers")
    solver = get_solver(args.solver).name if args.solver else default_solver().name
    if args.what == "table1":
        t0, clock, rows = time.perf_counter(), dict[str, float](), parse_rows(args.rows)
        results = table1(rows, args.seeds, solver, args.jobs, args.out, args.timeout, args.scheduler, clock)
        print(f"wrote {os.path.join(args.out, 'table1.csv')} and {os.path.join(args.out, 'table1.md')}")
        passes = "".join(f", {name} {seconds:.1f} s" for name, seconds in clock.items())
        print(f"{summary(results)}; {time.perf_counter() - t0:.1f} s wall{passes}")
        return 0
    if args.what == "peers":
        from .peers import peers

        rows = parse_rows(args.rows or PEER_ROWS)
        peers(rows, args.seeds, args.budget or 1.0, args.jobs, args.out, args.scheduler)
        print(f"wrote {os.path.join(args.out, 'peers.csv')} and {os.path.join(args.out, 'peers.md')}")
        return 0
    if args.rows:
        raise UsageError("--rows is for table1 and peers; each sweep has the paper's rows")
    from .sweeps import SWEEPS, run_sweep

    csv_path = run_sweep(
        SWEEPS[args.what], args.seeds, solver, args.jobs, args.out, args.timeout, args.scheduler
    )
    print(f"wrote {csv_path} and {csv_path[:-4]}.png")
    return 0


def plot_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="planc plot", description="Draw a scene and a saved result.")
    p.add_argument("scene", metavar="SCENE", help="the scene file")
    p.add_argument("result", metavar="RESULT.json", help="the output of planc --solve --format json")
    p.add_argument("-o", "--output", metavar="FILE.png|FILE.svg", help="picture (default: RESULT.png)")
    return p


def plot_command(argv: list[str]) -> int:
    import json

    from .plot import check_target, plot

    args = plot_parser().parse_args(argv)
    target = args.output or os.path.splitext(args.result)[0] + ".png"
    check_target(target)
    scene = read_scene(args.scene)
    try:
        with open(args.result) as f:
            result = json.load(f)
    except OSError as exc:
        raise UsageError(f"{args.result}: cannot read: {exc.strerror}") from None
    except ValueError as exc:
        raise UsageError(f"{args.result}: not JSON: {exc}") from None
    if not isinstance(result, dict) or "status" not in result:
        raise UsageError(f"{args.result}: not a planc result (no 'status')")
    try:
        plot(scene, result, target)
    except (TypeError, ValueError, ZeroDivisionError) as exc:
        raise UsageError(f"{args.result}: unreadable path: {exc}") from None
    print(f"wrote {target}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        if argv[:1] == ["selftest"]:
            return _guarded(lambda: selftest_command(argv[1:]))
        if argv[:1] == ["bench"]:
            return _guarded(lambda: bench_command(argv[1:]))
        if argv[:1] == ["plot"]:
            return _guarded(lambda: plot_command(argv[1:]))
        args = build_parser().parse_args(argv)
    except SystemExit as exc:  # argparse: --help/--version (0) or a usage error (2)
        return int(exc.code or 0)
    return _guarded(lambda: _planc(args))


SOLVE_FLAGS = (
    "solver", "solver_cmd", "timeout", "format", "plot", "minimize", "minimize_mode", "smooth", "no_presolve",
)  # fmt: skip


def _planc(args: argparse.Namespace) -> int:
    if not args.solve:
        for flag in SOLVE_FLAGS:
            if getattr(args, flag) is not None:
                raise UsageError(f"--{flag.replace('_', '-')} needs --solve")
        return compile_command(args)
    if args.output:
        raise UsageError("-o writes the SMT-LIB2 script; it cannot be combined with --solve")
    return solve_command(args)


def _guarded(command: Callable[[], int]) -> int:
    """Run a command; every planc error becomes its line(s) on stderr and its exit code."""
    try:
        return command()
    except PlancError as exc:
        report(exc)
        return exc.exit_code
    except StdoutClosed:  # `planc scene.yaml | head`: the reader left, not an error
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # so the exit-time flush stays quiet
        return 0
    except KeyboardInterrupt:
        print("planc: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
