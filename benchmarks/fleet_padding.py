"""Padding-last symmetry breaking (`smt.fleet.PADDING_LAST`) off and on, side by side.

    for k in 8 10 12; do planc import MAPS/maze-32-32-4.map --agents $k -o /tmp/m$k.yaml; done
    python benchmarks/fleet_padding.py /tmp/m8.yaml /tmp/m10.yaml /tmp/m12.yaml \
        > benchmarks/records/fleet-padding.txt

Each scene's `--minimize makespan` (yices, in this process), off then on, two rounds.
"""

from __future__ import annotations

import sys
import time

import _common  # noqa: F401 - this checkout's planc first

import smtlib_planner as planc
from smtlib_planner.errors import SolverError
from smtlib_planner.smt import fleet

for rep in range(2):
    for path in sys.argv[1:]:
        for padding in (False, True):
            fleet.PADDING_LAST = padding
            scene = planc.load_scene(path)
            t0 = time.perf_counter()
            try:
                result = planc.plan(scene, minimize="makespan", timeout=120)
                solves = (
                    result.minimize.makespan.solves if result.minimize and result.minimize.makespan else "-"
                )
                what = f"{result.status} {result.makespan} solves {solves}"
            except SolverError:
                what = "timeout"
            print(f"{rep} {path} padding_last={padding}: {time.perf_counter() - t0:.2f} s {what}", flush=True)
