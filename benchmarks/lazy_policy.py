"""The lazy strategy's refinement policies side by side: rounds, obstacles brought in and
seconds, on 1280^3 with 16,384 small boxes (N = 20) and on the hardest problem of each
large Moving AI map (`strategies.hardest`) at its fewest segments k and k - 1 (yices, the
encoding `plan` picks: stair on the maps, shared in 3D), with how many times over each
scene's zones cover its space and the policy `auto` picks by it.

    python benchmarks/lazy_policy.py [MAPS_DIR] > benchmarks/records/lazy_policy.md
"""

from __future__ import annotations

import time

from _common import maps_folder
from strategies import MAPS, hardest

from smtlib_planner.api import chosen_options
from smtlib_planner.planner import lazy
from smtlib_planner.scene.generate import small_boxes_scene
from smtlib_planner.smt.encode import EncodeOptions


def main() -> None:
    folder = maps_folder()
    cases = [("3D 1280^3, 16,384 boxes, N=20", small_boxes_scene(1280, 16384, 20, 0))]
    for name in MAPS:
        scene, k = hardest(folder, name)
        cases += [
            (f"{name} N={k}", scene._replace(segments=k)),
            (f"{name} N={k - 1}", scene._replace(segments=k - 1)),
        ]
    print("| scene | encoding | cover | policy | status | rounds | obstacles | seconds |")
    print("|---|---|---:|---|---|---:|---:|---:|")
    for label, case in cases:
        cover = lazy.Zones(case, lazy.scale_of(case)).cover(case)
        options = chosen_options(case, EncodeOptions("auto"))
        picked = "hit" if cover >= lazy.DENSE else "near"
        for policy in ("hit", "near"):
            t0 = time.perf_counter()
            result = lazy.solve_lazy(case, "yices", policy=policy, options=options)
            info = result.extra["lazy"]
            shown = f"{policy} (auto)" if policy == picked else policy
            print(
                f"| {label} | {options.encoding} | {cover:.2f} | {shown} | {result.status} "
                f"| {info['rounds']} "
                f"| {info['obstacles']:,} | {time.perf_counter() - t0:.2f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
