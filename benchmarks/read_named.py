"""Reading 20,000 named boxes: names as `Scene.to_yaml` writes them (`name: "box-0"`,
read by the pattern reader) and plain (`name: box-0`, read by YAML); best of 5 reads
in-process, per checkout, alternated over 3 rounds.

    python benchmarks/read_named.py [OTHER_CHECKOUT] > benchmarks/records/history/read-named-fast-path.txt
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile

from _common import ROOT, planc_env
from suite.bench_read import scene_text

READ = (
    "import sys, time\nfrom smtlib_planner.scene.load import read_scene\n"
    "best = float('inf')\nfor _ in range(5):\n    t0 = time.perf_counter(); read_scene(sys.argv[1])\n"
    "    best = min(best, time.perf_counter() - t0)\nprint(best)\n"
)


def write(path: str, quoted: bool, count: int = 20_000) -> None:
    with open(path, "w") as f:
        f.write(scene_text(count, named=True, quoted=quoted))


def main() -> None:
    checkouts = [*sys.argv[1:2], str(ROOT)]
    best: dict[tuple[str, str], float] = {}
    with tempfile.TemporaryDirectory() as tmp:
        files = {"quoted": os.path.join(tmp, "q.yaml"), "plain": os.path.join(tmp, "p.yaml")}
        write(files["quoted"], True)
        write(files["plain"], False)
        for _ in range(3):
            for checkout in checkouts:
                env = planc_env()
                env["PYTHONPATH"] = checkout + os.pathsep + env.get("PYTHONPATH", "")
                for form, path in files.items():
                    argv = [sys.executable, "-c", READ, path]  # run from tmp: `-c` puts its folder first
                    out = subprocess.run(
                        argv, env=env, capture_output=True, cwd=tmp, text=True, check=True
                    ).stdout
                    key = (checkout, form)
                    best[key] = min(best.get(key, float("inf")), float(out))
    print(f"{'checkout':40s} {'names':8s} {'seconds':>8s}")
    for (checkout, form), seconds in sorted(best.items()):
        print(f"{checkout:40s} {form:8s} {seconds:8.3f}")


if __name__ == "__main__":
    main()
