"""Reading 100,000 boxes: the scene file (`read_scene`) and a `Scene` built in code
(`checked`, what `api.plan` does with one), best of 2, in-process.

    python benchmarks/read_large.py
    python benchmarks/versus.py REV 2 $PWD/benchmarks/read_large.py   # against an older commit

It imports planc from the path it is given (no `_common`), so `versus.py` can run it,
by its absolute path, on a checkout that predates it.
"""

from __future__ import annotations

import os
import tempfile
import time

from smtlib_planner.scene.generate import small_boxes_scene
from smtlib_planner.scene.load import checked, read_scene


def best(run) -> float:
    times = []
    for _ in range(2):
        t0 = time.perf_counter()
        run()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    scene = small_boxes_scene(3713, 100000, 12, 0)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "boxes.yaml")
        with open(path, "w") as out:
            out.write(scene.to_yaml())
        size = os.path.getsize(path) / 1e6
        print(f"read_scene, 100,000 boxes ({size:.1f} MB): {best(lambda: read_scene(path)):.2f} s")
    print(f"checked(Scene), 100,000 boxes: {best(lambda: checked(scene)):.2f} s")


if __name__ == "__main__":
    main()
