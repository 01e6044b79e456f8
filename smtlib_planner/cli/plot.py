"""`planc plot SCENE RESULT.json`: draw a scene and a result saved with --format json."""

from __future__ import annotations

import argparse
import os

from ..errors import UsageError

DESCRIPTION = "Draw a scene and a saved result."


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", metavar="SCENE", help="the scene file")
    p.add_argument("result", metavar="RESULT.json", help="the output of planc --solve --format json")
    p.add_argument("-o", "--output", metavar="FILE.png|FILE.svg", help="picture (default: RESULT.png)")


def run(args: argparse.Namespace) -> int:
    import json

    from ..plot import check_target, plot
    from ..scene.load import read_scene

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
