"""Command line: ``planc SCENE [-o OUT]`` compiles; ``planc --solve SCENE`` plans."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence

from . import __version__
from .errors import PlancError, SceneError
from .scene import Scene, read_scene

OVERRIDES = ("segments", "clearance", "max_length")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="planc",
        description="Compile a box-obstacle motion-planning scene to SMT-LIB2, or solve it.",
        epilog="Exit codes: 0 path found (or compiled), 1 no path within the limits, "
        "2 bad input or usage, 3 solver failure.",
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
    p.add_argument("--version", action="version", version=f"planc {__version__}")
    return p


def load(args: argparse.Namespace) -> Scene:
    overrides = {k: getattr(args, k) for k in OVERRIDES if getattr(args, k) is not None}
    return read_scene(args.scene, overrides)


def compile_command(args: argparse.Namespace) -> int:
    from .compile import emit, emit_file

    scene = load(args)
    if args.output:
        emit_file(scene, args.output, args.encoding)
    else:
        emit(scene, sys.stdout, args.encoding)
        sys.stdout.flush()
    return 0


def report(error: PlancError) -> None:
    """One line per problem on stderr, each starting with its location or 'planc:'."""
    if isinstance(error, SceneError):
        for line in error.problems:
            print(line, file=sys.stderr)
    else:
        print(f"planc: {error}", file=sys.stderr)


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as exc:  # argparse: --help/--version (0) or a usage error (2)
        return int(exc.code or 0)
    try:
        return compile_command(args)
    except PlancError as exc:
        report(exc)
        return exc.exit_code
    except BrokenPipeError:  # `planc scene.yaml | head`: the reader left, not an error
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # so the exit-time flush stays quiet
        return 0
    except KeyboardInterrupt:
        print("planc: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
