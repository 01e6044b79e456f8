"""Emission time of the paper's largest Table I instance (640^3, M=512, N=18).

    python benchmarks/emit.py > benchmarks/records/emit.txt

Reports the best of REPEAT runs: in-process (encode + print to a string buffer, both
encodings) and end to end (`planc scene.yaml -o out.smt2`, a fresh Python each time).
"""

from __future__ import annotations

import io
import os
import platform
import subprocess
import tempfile
import time

from _common import PLANC, planc_env, warm_up

from smtlib_planner.scene.generate import random_scene
from smtlib_planner.scene.load import read_scene
from smtlib_planner.smt.compile import emit
from smtlib_planner.smt.encode import EncodeOptions

REPEAT = 7


def best(fn: object, repeat: int = REPEAT) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()  # type: ignore[operator]
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    scene = random_scene((640, 640, 640), 512, 18, seed=0)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "table1-640-M512.yaml")
        with open(path, "w") as f:
            f.write(scene.to_yaml())
        loaded = read_scene(path)
        size = 0
        print(f"# {platform.python_implementation()} {platform.python_version()}, {os.cpu_count()} cores")
        print("# instance: 640x640x640, M=512, N=18, d=1 (generate.random_scene seed 0)")
        print(f"load YAML      {best(lambda: read_scene(path)):.3f} s")
        for encoding in ("shared", "paper"):
            buf = io.StringIO()

            def run(encoding: str = encoding, buf: io.StringIO = buf) -> None:
                buf.seek(0)
                buf.truncate()
                emit(loaded, buf, EncodeOptions(encoding))

            t = best(run)
            size = len(buf.getvalue())
            print(f"emit {encoding:7s}   {t:.3f} s in-process ({size / 1e6:.1f} MB of SMT-LIB2)")
        out = os.path.join(tmp, "out.smt2")
        warm_up()
        t = best(lambda: subprocess.run([*PLANC, path, "-o", out], env=planc_env(), check=True))
        print(f"planc -o       {t:.3f} s end to end (python -m smtlib_planner scene.yaml -o out.smt2)")


if __name__ == "__main__":
    main()
