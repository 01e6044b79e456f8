"""Rectangles covering each Moving AI map's blocked cells: planc's cover against the
row-runs partition (each row's runs, equal runs of adjacent rows merged), and the time.

    python benchmarks/map_cover.py [MAPS_DIR]   (default ../shared/maps, else scenes/maps)
"""

from __future__ import annotations

import time

from _common import maps_folder

from smtlib_planner.scene.cover import cover, runs
from smtlib_planner.scene.maps import read_map


def main() -> None:
    folder = maps_folder()
    print("| map | cells | blocked | row runs | planc's cover | fewer | seconds |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for path in sorted(folder.glob("*.map")):
        grid = read_map(str(path))
        t0 = time.perf_counter()
        rects = cover(grid.blocked)
        seconds = time.perf_counter() - t0
        base = len(runs(grid.blocked))
        fewer = 1 - len(rects) / base if base else 0.0
        print(
            f"| {path.stem} | {grid.width} x {grid.height} | {int(grid.blocked.sum()):,} | {base:,} "
            f"| {len(rects):,} | {fewer:.0%} | {seconds:.2f} |"
        )


if __name__ == "__main__":
    main()
