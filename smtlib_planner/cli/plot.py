"""`planc plot SCENE RESULT.json`: draw a scene and a result saved with --format json."""

from __future__ import annotations

import argparse
import os
from typing import TYPE_CHECKING, Any

from ..errors import UsageError
from ..text import shown

if TYPE_CHECKING:
    from ..scene.model import Scene

DESCRIPTION = "Draw a scene and a saved result."


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", metavar="SCENE", help="the scene file")
    p.add_argument("result", metavar="RESULT.json", help="the output of planc --solve --format json")
    p.add_argument(
        "-o",
        "--output",
        metavar="FILE.png|.svg|.html",
        help="picture or interactive view (default: RESULT.png)",
    )


def run(args: argparse.Namespace) -> int:
    import json

    from ..plot import check_target, plot
    from ..scene.load import read_scene

    target = args.output or os.path.splitext(args.result)[0] + ".png"
    check_target(target)
    scene = read_scene(args.scene)
    from ..files import read_input

    data = read_input(args.result, "result")  # at most CAPS["result"], noted as an input
    try:
        result = json.loads(data.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise UsageError(f"{args.result}: not UTF-8 text (byte {exc.start})") from None
    except ValueError as exc:
        raise UsageError(f"{args.result}: not JSON: {shown(str(exc))}") from None
    except RecursionError:
        raise UsageError(f"{args.result}: not a planc result (nested deeper than Python reads)") from None
    if not isinstance(result, dict) or "status" not in result:
        raise UsageError(f"{args.result}: not a planc result (no 'status')")
    mismatch = _mismatch(scene, result)
    if mismatch:
        raise UsageError(f"{args.result}: not a result of {args.scene}: {mismatch}")
    from ..planner.runner import Result

    try:
        read = Result.from_dict(result, scene)  # the one reading of a printed result
    except (TypeError, ValueError, KeyError, AttributeError, ZeroDivisionError) as exc:
        raise UsageError(f"{args.result}: unreadable result: {shown(str(exc))}") from None
    plot(scene, read, target)
    print(f"wrote {target}")
    return 0


def _mismatch(scene: Scene, result: dict[str, Any]) -> str | None:
    """Why `result` cannot be `scene`'s (its path's ends, its space, its blocking
    obstacles), or None."""
    from fractions import Fraction

    def exact(p: Any) -> tuple[Fraction, ...] | None:
        try:
            return tuple(Fraction(str(v)) for v in p)
        except (TypeError, ValueError, ZeroDivisionError):
            return None

    path = result.get("path_exact") or result.get("path")
    if isinstance(path, list) and path:
        ends = exact(path[0]), exact(path[-1])
        if ends[0] != tuple(Fraction(v) for v in scene.start):
            return f"its path starts at {path[0]}, the scene at {list(scene.start)}"
        if ends[1] != tuple(Fraction(v) for v in scene.goal):
            return f"its path ends at {path[-1]}, the scene's goal is {list(scene.goal)}"
        for p in path:
            q = exact(p)
            if (
                q is None
                or len(q) != scene.dim
                or not all(0 <= v <= w for v, w in zip(q, scene.space, strict=True))
            ):
                return f"its path leaves the scene's space {list(scene.space)} at {p}"
    for item in result.get("blocking") or []:
        index = item.get("index") if isinstance(item, dict) else None
        if not isinstance(index, int) or not 0 <= index < len(scene.obstacles):
            return f"it names obstacle {index}, and the scene has {len(scene.obstacles)}"
        box = scene.obstacles[index]
        same = exact(item.get("lo", ())) == tuple(map(Fraction, box.lo))
        if not same or exact(item.get("hi", ())) != tuple(map(Fraction, box.hi)):
            theirs, ours = f"{item.get('lo')} to {item.get('hi')}", f"{list(box.lo)} to {list(box.hi)}"
            return f"its blocking obstacle {index} is {theirs}, the scene's is {ours}"
    return None
