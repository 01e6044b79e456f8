"""`planc decode SCENE [ANSWER|-]`: what any solver printed for `planc SCENE`, as the
checked result `planc --solve` prints."""

from __future__ import annotations

import argparse
import sys

from ..errors import UsageError
from .common import print_result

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
        choices=("shared", "paper", "stair", "auto"),
        default="shared",
        help="as compiled (shared)",
    )
    p.add_argument("--segments", metavar="N", help="as compiled with --segments")
    p.add_argument("--clearance", metavar="D", help="as compiled with --clearance")
    p.add_argument("--max-length", metavar="L", dest="max_length", help="as compiled with --max-length")
    p.add_argument("--format", choices=("yaml", "json"), help="result format (default yaml)")


def run(args: argparse.Namespace) -> int:
    from ..api import decode
    from ..scene.load import read_scene

    if args.scene == "-" and args.answer == "-":
        raise UsageError("the scene and the answer cannot both come from standard input")
    overrides = {k: getattr(args, k) for k in ("segments", "clearance", "max_length") if getattr(args, k)}
    scene = read_scene(args.scene, overrides)
    if args.answer == "-":
        text, source = sys.stdin.read(), "<stdin>"
    else:
        try:
            with open(args.answer) as f:
                text, source = f.read(), args.answer
        except OSError as exc:
            raise UsageError(f"{args.answer}: cannot read: {exc.strerror}") from None
    result = decode(scene, text, encoding=args.encoding, source=f"answer {source}")
    print_result(result.to_dict(), args.format)
    return result.exit_code
