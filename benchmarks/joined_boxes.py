"""A mesh import's boxes joined where their zones make one box (`mesh.joined_boxes`),
checkouts side by side in one run: what the import takes, what it writes, and what the
plain solve of what it wrote takes.

    python benchmarks/joined_boxes.py ROUNDS ROTATIONS NAME=CHECKOUT [NAME=CHECKOUT ...] > OUT.md

The problem is the 3,400-triangle apartment of `benchmarks/turning.py` (`apartment(folder,
0, 3400)`).  Per checkout (`git worktree add PATH REV`), taken in turn ROUNDS times, best of
each: `planc import problem.cfg --rotations ROTATIONS -o scene.yaml` (wall), the boxes and
bytes it wrote, and `planc --solve scene.yaml` on it (wall; every run of the solves with
this checkout's planc, so only the scene differs).
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import ROOT, planc_env
from turning import apartment

RUN = (
    "import sys\n"
    "sys.meta_path[:] = [f for f in sys.meta_path if 'editable' not in repr(f)]\n"
    "sys.path.insert(0, sys.argv.pop(1))\n"
    "import importlib\n"
    "importlib.import_module('smtlib_planner.cli.main').entry()\n"
)


def _wall(argv: list[str]) -> float:
    t0 = time.perf_counter()
    done = subprocess.run(argv, capture_output=True, text=True, env=planc_env(), cwd=ROOT)
    if done.returncode != 0:
        raise SystemExit(f"{argv}: exit {done.returncode}: {done.stderr[-400:]}")
    return time.perf_counter() - t0


def main(argv: list[str]) -> None:
    rounds, rotations = int(argv[0]), argv[1]
    checkouts = dict(a.split("=", 1) for a in argv[2:]) or {"this": str(ROOT)}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        cfg = apartment(folder, 0, 3400)
        best = {n: [float("inf"), float("inf")] for n in checkouts}
        sizes = {}
        for _ in range(rounds):
            for name, path in checkouts.items():
                out = folder / f"{name}.yaml"
                command = ["import", str(cfg), "--rotations", rotations, "-o", str(out)]
                imported = _wall([sys.executable, "-c", RUN, path, *command])
                solved = _wall([sys.executable, "-c", RUN, str(ROOT), "--solve", str(out)])
                best[name] = [min(best[name][0], imported), min(best[name][1], solved)]
                text = out.read_text(encoding="utf-8")
                sizes[name] = (text.count("lo:"), os.path.getsize(out))
    print(f"# python benchmarks/joined_boxes.py {' '.join(argv)}: best of {rounds}, wall seconds, in turn\n")
    print("| checkout | import s | boxes written | MB written | `planc --solve` of it s |")
    print("|---|---:|---:|---:|---:|")
    for name in checkouts:
        boxes, size = sizes[name]
        print(f"| {name} | {best[name][0]:.1f} | {boxes:,} | {size / 1e6:.1f} | {best[name][1]:.1f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
