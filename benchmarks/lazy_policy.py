"""The lazy strategy's refinement policies side by side: rounds, obstacles brought in and
seconds, on 1280^3 with 16,384 small boxes (N = 20) and on the hardest problem of each
large Moving AI map (`strategies.hardest`) at its fewest segments k and k - 1 (yices),
with how many times over each scene's zones cover its space (what `auto` decides by).

    python benchmarks/lazy_policy.py [MAPS_DIR] > benchmarks/records/lazy_policy.md
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from _common import ROOT
from strategies import MAPS, hardest

from smtlib_planner.planner import lazy
from smtlib_planner.scene.generate import small_boxes_scene


def main() -> None:
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT.parent / "shared" / "maps"
    cases = [("3D 1280^3, 16,384 boxes, N=20", small_boxes_scene(1280, 16384, 20, 0))]
    for name in MAPS:
        scene, k = hardest(folder, name)
        cases += [
            (f"{name} N={k}", scene._replace(segments=k)),
            (f"{name} N={k - 1}", scene._replace(segments=k - 1)),
        ]
    print("| scene | cover | policy | status | rounds | obstacles | seconds |")
    print("|---|---:|---|---|---:|---:|---:|")
    for label, case in cases:
        cover = lazy.Zones(case, lazy.scale_of(case)).cover(case)
        for policy in ("hit", "near", "auto"):
            t0 = time.perf_counter()
            result = lazy.solve_lazy(case, "yices", policy=policy)
            info = result.extra["lazy"]
            shown = f"auto ({info['policy']})" if policy == "auto" else policy
            print(
                f"| {label} | {cover:.2f} | {shown} | {result.status} | {info['rounds']} "
                f"| {info['obstacles']:,} | {time.perf_counter() - t0:.2f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
