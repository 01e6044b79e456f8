"""Experiment: the `near` policy's reach (1/REACH of the space's longest side) at REACH =
40, 80 and 160, against `hit`, on the stair encoding: medians of 3 interleaved runs of
`solve_lazy` (yices) on the hardest problem of Boston_0_256 and lak303d at k and k - 1.

    python benchmarks/lazy_reach.py [MAPS_DIR] > benchmarks/records/lazy_reach.txt
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

from _common import ROOT
from strategies import hardest

from smtlib_planner.planner import lazy
from smtlib_planner.smt.encode import EncodeOptions


def main() -> None:
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT.parent / "shared" / "maps"
    for name in ("Boston_0_256", "lak303d"):
        scene, k = hardest(folder, name)
        for n in (k, k - 1):
            variant = scene._replace(segments=n)
            times: dict[str, list[float]] = {}
            for _ in range(3):
                for reach in (40, 80, 160, 0):
                    lazy.REACH = reach or 40
                    policy = "hit" if reach == 0 else "near"
                    key = f"near 1/{reach}" if reach else "hit"
                    t0 = time.perf_counter()
                    lazy.solve_lazy(variant, "yices", policy=policy, options=EncodeOptions("stair"))
                    times.setdefault(key, []).append(time.perf_counter() - t0)
            cells = ", ".join(f"{key} {statistics.median(v):.2f} s" for key, v in times.items())
            print(f"{name} N={n}: {cells}", flush=True)


if __name__ == "__main__":
    main()
