"""`planc decode SCENE [ANSWER|-]`: what any solver printed for `planc SCENE`, as the
checked result `planc --solve` prints."""

from __future__ import annotations

import argparse
import sys

from ..choices import ENCODING_CHOICES, FORMATS
from ..errors import SolverError, UsageError
from .common import print_failure, print_result

DESCRIPTION = (
    "Read a solver's answer to `planc SCENE` (sat and the get-value list, or unsat; any "
    "solver's number forms) and print the checked result as planc --solve does: exit 0 path, "
    "1 no path, 3 an unreadable or wrong answer.  Example: planc s.yaml | z3 -in | planc decode s.yaml"
)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", metavar="SCENE", help="the scene file that was compiled")
    p.add_argument(
        "answer", metavar="ANSWER", nargs="?", default="-", help="the solver's output ('-': stdin)"
    )
    p.add_argument(
        "--encoding",
        choices=ENCODING_CHOICES,
        help="as compiled (default: the one whose variables the answer gives)",
    )
    p.add_argument("--segments", metavar="N", help="as compiled with --segments")
    p.add_argument("--clearance", metavar="D", help="as compiled with --clearance")
    p.add_argument("--max-length", metavar="L", dest="max_length", help="as compiled with --max-length")
    p.add_argument("--format", choices=FORMATS, help="result format (default yaml)")


def run(args: argparse.Namespace) -> int:
    from ..api import decode
    from ..scene.load import read_scene

    if args.scene == "-" and args.answer == "-":
        raise UsageError("the scene and the answer cannot both come from standard input")
    overrides = {k: getattr(args, k) for k in ("segments", "clearance", "max_length") if getattr(args, k)}
    scene = read_scene(args.scene, overrides)
    try:
        text, source = _read_answer(args.answer)
        result = decode(scene, text, encoding=args.encoding, source=f"answer {source}")
    except SolverError as exc:
        print_failure(exc, args.format)
        raise
    print_result(result.to_dict(), args.format)
    return result.exit_code


def _read_answer(name: str) -> tuple[str, str]:
    """The answer's text and what to call it: at most what planc keeps of a pipe
    solver's output, UTF-8; more, or other bytes, is an unreadable answer (exit 3)."""
    from ..solvers.process import OUTPUT_LIMIT

    source = "<stdin>" if name == "-" else name
    try:
        if name == "-":
            data = sys.stdin.buffer.read(OUTPUT_LIMIT + 1)
        else:
            with open(name, "rb") as f:
                data = f.read(OUTPUT_LIMIT + 1)
    except OSError as exc:
        raise UsageError(f"{name}: cannot read: {exc.strerror}") from None
    if len(data) > OUTPUT_LIMIT:
        raise SolverError(f"answer {source} is longer than {OUTPUT_LIMIT >> 20} MB (a solver's is cut there)")
    try:
        return data.decode("utf-8"), source
    except UnicodeDecodeError as exc:
        raise SolverError(f"answer {source} is not text (byte {exc.start} is not UTF-8)") from None
