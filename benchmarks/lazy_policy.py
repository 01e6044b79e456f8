"""The lazy strategy's refinement policies side by side: rounds, obstacles brought in and
seconds, on 1280^3 with 16,384 small boxes (N = 20) and on orz900d's last problem at its
fewest segments k and k - 1 (yices).

    python benchmarks/lazy_policy.py [MAPS_DIR] > benchmarks/records/lazy_policy.md
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from _common import ROOT

from smtlib_planner.planner import lazy
from smtlib_planner.scene.generate import small_boxes_scene
from smtlib_planner.scene.maps import read_map, read_scen, to_scene
from smtlib_planner.solvers.grid import solve_grid


def main() -> None:
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT.parent / "shared" / "maps"
    grid = read_map(str(folder / "orz900d.map"))
    scene, _ = to_scene(grid, read_scen(str(folder / "orz900d-random-1.scen"))[-1], 1)
    k = solve_grid(scene._replace(segments=200)).segments
    assert k is not None
    cases = [
        ("3D 1280^3, 16,384 boxes, N=20", small_boxes_scene(1280, 16384, 20, 0)),
        (f"orz900d N={k}", scene._replace(segments=k)),
        (f"orz900d N={k - 1}", scene._replace(segments=k - 1)),
    ]
    print("| scene | policy | reach (1/REACH of the longest side) | status | rounds | obstacles | seconds |")
    print("|---|---|---:|---|---:|---:|---:|")
    for label, case in cases:
        for policy, reach in (("hit", 0), ("near", 40)):
            lazy.REACH = reach or lazy.REACH
            t0 = time.perf_counter()
            result = lazy.solve_lazy(case, "yices", policy=policy)
            info = result.extra["lazy"]
            print(
                f"| {label} | {policy} | {reach or '-'} | {result.status} | {info['rounds']} "
                f"| {info['obstacles']:,} | {time.perf_counter() - t0:.2f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
