"""Compile scenes of 10,000 to 100,000 obstacles: time and peak memory grow with size.

    python benchmarks/large_compile.py > benchmarks/records/large_compile.txt

Each row runs `planc scene.yaml -o out.smt2` once as a fresh process and reads its peak
resident memory from the OS (ru_maxrss of the child).
"""

from __future__ import annotations

import os
import resource
import subprocess
import tempfile
import time

from _common import PLANC, planc_env, warm_up

from smtlib_planner.scene.generate import random_scene

SIZES = (10_000, 50_000, 100_000)
SEGMENTS = 10


def main() -> None:
    warm_up()
    print(f"# 1000x1000x1000, N={SEGMENTS}, random boxes (generate.random_scene seed 0)")
    print("| obstacles | YAML MB | SMT-LIB2 MB | seconds | peak RSS MB |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for m in SIZES:
            scene_path = os.path.join(tmp, f"m{m}.yaml")
            out = os.path.join(tmp, f"m{m}.smt2")
            with open(scene_path, "w") as f:
                f.write(random_scene((1000, 1000, 1000), m, SEGMENTS, seed=0).to_yaml())
            before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
            t0 = time.perf_counter()
            subprocess.run([*PLANC, scene_path, "-o", out], env=planc_env(), check=True)
            seconds = time.perf_counter() - t0
            peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
            rss = f"{peak / 1024:.0f}" if peak > before else f"<= {before / 1024:.0f}"
            size_in = os.path.getsize(scene_path) / 1e6
            size_out = os.path.getsize(out) / 1e6
            print(f"| {m:,} | {size_in:.1f} | {size_out:.0f} | {seconds:.1f} | {rss} |")


if __name__ == "__main__":
    main()
