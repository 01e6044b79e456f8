"""Formula (2b) (consecutive segments turn) on and off, side by side on the same scenes.

    python benchmarks/turns.py > benchmarks/turns.txt
    python benchmarks/turns.py --length-per-segment > benchmarks/turns-length-per-segment.txt

--length-per-segment: formula (6) as first written (one length variable per segment), the
encoding (2b) was first measured with.

1. The hard questions of --minimize length: "no path of length L* - 1 within N" on
   160^3, M = 8, N = 10 scenes (L* from the exact grid planner), yices.
2. Table I rows end to end (yices session, presolve on), mean seconds per instance.
Each scene is solved both ways, one after the other, so machine drift cancels.
"""

from __future__ import annotations

import statistics
import sys
import time

from _common import ROOT  # noqa: F401 - puts this checkout on the path

from smtlib_planner import encode
from smtlib_planner.generate import random_scene
from smtlib_planner.grid import solve_grid
from smtlib_planner.path import blocked_reason
from smtlib_planner.runner import run
from smtlib_planner.solvers import batch_solver

ROWS = [(40, 32, 12), (80, 64, 14), (160, 128, 14), (320, 256, 16), (640, 512, 18)]


def timed(scene, adapter, turns: bool):  # type: ignore[no-untyped-def]
    encode.TURNS = turns
    t0 = time.perf_counter()
    status = run(scene, adapter, timeout=300).status
    return status, time.perf_counter() - t0


def main() -> None:
    adapter = batch_solver("yices")
    args = sys.argv[1:]
    if "--length-per-segment" in args:
        args.remove("--length-per-segment")
        encode.LENGTH_PER_AXIS = False
    count = int(args[0]) if args else 20
    scenes = [
        s for s in (random_scene((160, 160, 160), 8, 10, seed) for seed in range(60)) if not blocked_reason(s)
    ]
    print(f"## 1. no path of length L* - 1 (160^3, M=8, N=10, first {count} scenes with start and goal free)")
    print("| seed scene | L* | without (2b) s | with (2b) s | ratio |")
    print("|---|---|---|---|---|")
    ratios = []
    for scene in scenes[:count]:
        best = solve_grid(scene._replace(max_length=10**9)).length
        assert best is not None
        hard = scene._replace(max_length=best - 1)
        (a, t_off), (b, t_on) = timed(hard, adapter, False), timed(hard, adapter, True)
        assert a == b == "unsat"
        ratios.append(t_off / t_on)
        print(f"| {scene.name} | {best} | {t_off:.3f} | {t_on:.3f} | {t_off / t_on:.1f}x |", flush=True)
    print(f"\ngeometric mean speed-up: {statistics.geometric_mean(ratios):.1f}x\n")
    print("## 2. Table I rows, 40 seeds, mean s per instance end to end")
    print("| W | M | N | without (2b) | with (2b) | ratio |")
    print("|---|---|---|---|---|---|")
    for w, m, n in ROWS:
        off, on = [], []
        for seed in range(40):
            scene = random_scene((w, w, w), m, n, seed)
            (a, t_off), (b, t_on) = timed(scene, adapter, False), timed(scene, adapter, True)
            assert a == b
            off.append(t_off)
            on.append(t_on)
        x, y = statistics.mean(off), statistics.mean(on)
        print(f"| {w} | {m} | {n} | {x:.4f} | {y:.4f} | {x / y:.2f}x |", flush=True)
    encode.TURNS = True


if __name__ == "__main__":
    main()
