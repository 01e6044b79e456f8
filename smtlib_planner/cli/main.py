"""`planc`: the default command (compile or solve a scene) and the named commands.

A first word that names a command runs it (`planc bench table1 ...`), unless a file of
that name exists: `planc bench` compiles a scene file called `bench` (as does
`planc ./bench` always).  Everything else is the default command, `planc SCENE ...`.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Callable, Sequence
from types import ModuleType
from typing import NamedTuple, NoReturn

from ..errors import (
    InternalError,
    PlancError,
    SceneError,
    SolverError,
    StdoutClosed,
    StdoutFailed,
    Terminated,
)
from ..version import __version__

STDOUT_CLOSED = 141  # 128 + SIGPIPE: what `set -o pipefail` sees of `cat BIG | head` too


class Command(NamedTuple):
    module: str  # a module of this package with add_arguments(parser) and run(args)
    help: str


COMMANDS = {
    "bench": Command("bench", "the paper's Table I and Figures 3-10, and planc beside other planners"),
    "selftest": Command("selftest", "every installed solver against the exact grid planner"),
    "plot": Command("plot", "draw a scene and a result saved as JSON"),
    "decode": Command("decode", "a solver's answer to planc SCENE, as the checked result"),
    "family": Command("family", "a family of SMT-LIB benchmark files with trusted statuses"),
    "import": Command("importer", "a grid map (Moving AI, ROS), a 3D mesh or an OMPL.app problem as a scene"),
}
EPILOG = (
    "Exit codes: 0 path found (or compiled), 1 no path within the limits, 2 bad input or usage, "
    "3 solver failure, 4 internal error (--debug shows its traceback).  More commands: "
    "planc plot SCENE RESULT.json, planc decode SCENE ANSWER, "
    "planc family OUT, planc import MAP, planc bench table1|sweep-n|sweep-d|sweep-length|peers, "
    "planc selftest (each with --help)."
)


class Formatter(argparse.HelpFormatter):
    """argparse's help formatter with the terminal's width asked once, not once per
    argument added (each ask imported `shutil` and cost ~0.5 ms at every start)."""

    width: int | None = None

    def __init__(self, prog: str) -> None:
        if Formatter.width is None:
            try:
                columns = (
                    int(os.environ.get("COLUMNS", "")) or os.get_terminal_size(sys.stderr.fileno()).columns
                )
            except (ValueError, OSError):
                columns = 80
            Formatter.width = max(columns - 2, 20)
        super().__init__(prog, width=Formatter.width)


class Parser(argparse.ArgumentParser):
    """argparse's parser whose usage error is one line naming the command, and `--help`
    for the rest (not a screen of usage before it)."""

    def error(self, message: str) -> NoReturn:
        from ..text import shown

        self.exit(2, f"{self.prog}: {shown(message, 300)} (see {self.prog} --help)\n")


def _module(name: str) -> ModuleType:
    return importlib.import_module(f"{__package__}.{name}")


def build_parser() -> argparse.ArgumentParser:
    """The default command's parser: `planc SCENE [-o OUT]`, `planc --solve SCENE ...`."""
    p = Parser(
        prog="planc",
        description="Compile a box-obstacle motion-planning scene to SMT-LIB2, or solve it.",
        epilog=EPILOG,
        formatter_class=Formatter,
    )
    _module("planc").add_arguments(p)
    p.add_argument("--version", action="version", version=f"planc {__version__}")
    p.set_defaults(command="planc")
    return p


def commands_parser() -> argparse.ArgumentParser:
    """`planc COMMAND ...`: one subparser per named command."""
    p = Parser(prog="planc", epilog=EPILOG, formatter_class=Formatter)
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)
    for name, command in COMMANDS.items():
        module = _module(command.module)
        description = getattr(module, "DESCRIPTION", command.help)
        epilog = getattr(module, "EPILOG", None)
        parser = sub.add_parser(
            name, help=command.help, description=description, epilog=epilog, formatter_class=Formatter
        )
        module.add_arguments(parser)
    return p


def parse(argv: list[str]) -> argparse.Namespace:
    """Which command, and its arguments (argparse exits on --help or a usage error; an
    argument the command does not take is that command's error, not the top level's)."""
    if argv and argv[0] in COMMANDS and not os.path.isfile(argv[0]):
        parser = commands_parser()
        args, extra = parser.parse_known_args(argv)
        if extra:
            command = Parser(prog=f"planc {argv[0]}")
            command.error(f"unrecognized arguments: {' '.join(extra)}")
        return args
    if len(argv) > 1 and not os.path.exists(argv[0]) and argv[0] in MISTAKEN:
        Parser(prog="planc").error(f"{argv[0]!r} is neither a command nor a scene file: {MISTAKEN[argv[0]]}")
    return build_parser().parse_args(argv)


# first words a newcomer types for a command that is a flag
MISTAKEN = {
    "solve": "solving is planc --solve SCENE",
    "compile": "compiling is planc SCENE [-o OUT.smt2]",
    "explain": "planc --solve --explain SCENE",
    "minimize": "planc --solve --minimize segments SCENE",
}


def main(argv: Sequence[str] | None = None) -> int:
    from .. import program

    program.COMMAND_LINE[0] = True  # this process is planc's own: it may end what its solvers left
    argv = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in argv  # any command: an internal error's traceback
    argv = [a for a in argv if a != "--debug"]
    try:
        args = parse(argv)
    except SystemExit as exc:  # argparse: --help/--version (0) or a usage error (2)
        return int(exc.code or 0)
    name = COMMANDS[args.command].module if args.command in COMMANDS else "planc"
    return _guarded(lambda: int(_module(name).run(args)), debug)


def report(error: PlancError) -> None:
    """One line per problem on stderr, each starting with its location or 'planc:'; a
    solver's own words indented below its line."""
    if isinstance(error, SceneError):
        lines = error.lines()
    elif isinstance(error, SolverError):
        lines = error.lines()
        lines[0] = f"planc: {lines[0]}"
    else:
        lines = [f"planc: {error}"]
    from ..text import shown

    for line in lines:  # a name's ESC or newline escaped, a megabyte of bad value cut
        print(shown(line, 1000), file=sys.stderr)


def _end_solvers() -> None:
    """End every solver process group still running (only if any could have started)."""
    process = sys.modules.get("smtlib_planner.solvers.process")
    if process is not None:
        process.end_all()


def _silence_stdout() -> None:
    """Point stdout at /dev/null, so the exit-time flush of what could not be written
    stays quiet (and does not turn the exit code into 120)."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())


def _guarded(command: Callable[[], int], debug: bool = False) -> int:
    """Run a command; every planc error becomes its line(s) on stderr and its exit code.
    SIGINT, SIGTERM and SIGHUP (see `common.unwinding_signals`) end planc with 130, 143
    and 129, and every solver it started with it; anything unforeseen is exit 4."""
    from ..files import one_run
    from .common import unwinding_signals

    try:
        with unwinding_signals(), one_run():  # no output of the command replaces its inputs
            return command()
    except PlancError as exc:
        if isinstance(exc, StdoutFailed):
            _silence_stdout()
        report(exc)
        return exc.exit_code
    except StdoutClosed:  # `planc scene.yaml | head -c 10`: the text was not delivered whole
        _silence_stdout()
        return STDOUT_CLOSED  # quiet, as coreutils' `cat` killed by SIGPIPE; never 0
    except KeyboardInterrupt:
        _end_solvers()
        print("planc: interrupted", file=sys.stderr)
        return 130
    except Terminated as exc:
        _end_solvers()
        print("planc: terminated", file=sys.stderr)
        return 128 + exc.signum
    except Exception as exc:  # a bug of planc's: one line, the traceback only when asked
        _end_solvers()
        if debug:
            import traceback  # 5 imports: only when a bug's traceback is asked for

            traceback.print_exc()
        hint = "" if debug else " (--debug shows the traceback)"
        print(f"planc: internal error: {type(exc).__name__}: {str(exc)[:300]}{hint}", file=sys.stderr)
        return InternalError.exit_code


def entry() -> NoReturn:
    """The `planc` command (and `python -m smtlib_planner`): `main`, with the objects of
    the run frozen out of the interpreter's last collections at exit (`gc.freeze`): they
    are freed all the same, without a search for cycles among the formula's tuples (~6 ms
    of a 512-box solve's ~100 ms of CPU; `benchmarks/suite/bench_pipe.py`)."""
    code = main()
    import gc

    if "ompl" not in sys.modules:  # nanobind's OMPL counts its frozen objects as leaks at exit, and says so
        gc.freeze()
    raise SystemExit(code)


if __name__ == "__main__":
    entry()
