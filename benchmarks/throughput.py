"""Text throughput of the full encoding on many small boxes: encode + print, in-process.

    python benchmarks/throughput.py
    python benchmarks/versus.py REV 3 benchmarks/throughput.py   # against an older commit

Best of REPEAT runs per scene, printing into a string buffer (no disk): seconds, MB of
SMT-LIB2 and MB/s.  Formula (5) is nearly all of the text on these scenes.
"""

from __future__ import annotations

import io
import time

from _common import ROOT  # noqa: F401 - puts this checkout first on the path

from smtlib_planner.scene.generate import small_boxes_scene
from smtlib_planner.smt.compile import emit

REPEAT = 3
SCENES = [(640, 4096, 18), (1280, 16384, 20)]  # side, boxes, N (seed 0)


def main() -> None:
    for side, boxes, n in SCENES:
        scene = small_boxes_scene(side, boxes, n, 0)
        best, size = float("inf"), 0
        for _ in range(REPEAT):
            out = io.StringIO()
            t0 = time.perf_counter()
            emit(scene, out)
            best = min(best, time.perf_counter() - t0)
            size = len(out.getvalue())
        mb = size / 1e6
        print(f"{side}^3, {boxes:,} boxes, N={n}: {best:.3f} s, {mb:.1f} MB, {mb / best:.1f} MB/s")


if __name__ == "__main__":
    main()
