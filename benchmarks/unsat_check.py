"""What confirming an outside solver's unsat costs: the exact grid planner (the check
`planner/runner.confirmed_unsat` makes) on imported Moving AI maps, Table I rows and 3D
scenes, one N below their fewest, timed in-process; the compressed grid's points beside
each, which `CONFIRM_POINTS` bounds.

    python benchmarks/unsat_check.py MAPS_FOLDER > benchmarks/records/unsat-check.txt
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import tempfile
import time

from _common import PLANC, ROOT

import smtlib_planner as planc
from smtlib_planner.errors import GridTooLarge
from smtlib_planner.planner.runner import CONFIRM_POINTS
from smtlib_planner.scene.generate import random_scene
from smtlib_planner.solvers.grid import Grid, solve_grid

MAPS = ("den520d", "orz900d", "Boston_0_256", "lak303d", "maze-128-128-2", "warehouse-20-40-10-2-1")


def measure(name: str, scene: planc.Scene) -> None:
    try:
        points = math.prod(Grid(scene, 1 << 26).shape)
    except GridTooLarge:
        print(f"{name:34s} {len(scene.obstacles):6d} {scene.dim}D  past 2^26 points: not checked")
        return
    t0 = time.perf_counter()
    answer = solve_grid(scene._replace(segments=max(scene.segments - 1, 1)), timeout=60)
    seconds = time.perf_counter() - t0
    within = "yes" if points <= CONFIRM_POINTS else "no"
    boxes = len(scene.obstacles)
    print(f"{name:34s} {boxes:6d} {scene.dim}D {points:10,d} {within:>6s} {answer.status:5s} {seconds:7.3f}")


def main() -> None:
    maps = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "scenes" / "maps")
    print("made by: python benchmarks/unsat_check.py ../shared/maps (from the repository's top folder)")
    print(f"budget: {CONFIRM_POINTS:,} grid points; python {sys.version.split()[0]}, {os.cpu_count()} cores")
    print(f"{'scene':34s} {'boxes':>6s} dim {'points':>10s} {'within':>6s} {'N-1':5s} {'seconds':>7s}")
    with tempfile.TemporaryDirectory() as tmp:
        for name in MAPS:
            source = os.path.join(maps, f"{name}.map")
            if not os.path.exists(source):
                continue
            out = os.path.join(tmp, f"{name}.yaml")
            subprocess.run(
                [*PLANC, "import", source, "--index", "20", "-o", out], capture_output=True, check=True
            )
            measure(f"{name} (problem 20)", planc.load_scene(out))
    for w, m, n in ((320, 128, 14), (640, 512, 18), (1280, 1024, 20)):
        measure(f"Table I {w}:{m}:{n} seed 0", random_scene((w, w), m, n, 0))
    for w, m, n in ((64, 64, 10), (160, 256, 14), (640, 512, 18)):
        measure(f"3D {w}:{m}:{n} seed 0", random_scene((w, w, w), m, n, 0))


if __name__ == "__main__":
    main()
