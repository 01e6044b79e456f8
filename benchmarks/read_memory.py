"""What planc holds while it reads a large scene: peak memory (the process's max RSS) and
wall seconds of `planc --solve` in a fresh process, on 10^6 boxes (44 MB of text, in the
form `Scene.to_yaml` writes) and on a small scene under 200 MB of comments; with a second
checkout, both run side by side, interleaved, best of 2.

    python benchmarks/read_memory.py [OTHER_CHECKOUT] > benchmarks/records/read-memory.txt
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time

from _common import ROOT, planc_env
from suite.bench_read import scene_text


def boxes(path: str, count: int = 10**6) -> None:
    with open(path, "w") as f:
        f.write(scene_text(count, named=False, seed=1))


def comments(path: str, size: int = 200 * 10**6) -> None:
    with open(path, "w") as f:
        f.write((ROOT / "scenes" / "maze.yaml").read_text())
        line = "# " + "c" * 97 + "\n"
        f.write(line * (size // len(line)))


def once(checkout: str, scene: str) -> tuple[float, float]:
    """(wall seconds, peak MB) of one `planc --solve SCENE` from `checkout`."""
    env = planc_env()
    env["PYTHONPATH"] = checkout + os.pathsep + env.get("PYTHONPATH", "")
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "smtlib_planner", "--solve", scene], cwd=checkout, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    _, status, usage = os.wait4(proc.pid, 0)
    seconds = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) not in (0, 1):
        raise SystemExit(f"planc failed on {scene} in {checkout}")
    return seconds, usage.ru_maxrss / 1024


def main() -> None:
    checkouts = [str(ROOT), *sys.argv[1:2]]
    names = ["this checkout", *(f"other ({c})" for c in checkouts[1:])]
    with tempfile.TemporaryDirectory() as tmp:
        scenes = {
            "10^6 boxes (44 MB)": os.path.join(tmp, "boxes.yaml"),
            "200 MB of comments": os.path.join(tmp, "c.yaml"),
        }
        boxes(scenes["10^6 boxes (44 MB)"])
        comments(scenes["200 MB of comments"])
        print(f"{'scene':22s} {'checkout':40s} {'seconds':>8s} {'peak MB':>8s}")
        for label, scene in scenes.items():
            best: dict[str, tuple[float, float]] = {}
            for _ in range(2):
                for name, checkout in zip(names, checkouts, strict=True):
                    s, mb = once(checkout, scene)
                    old = best.get(name, (float("inf"), float("inf")))
                    best[name] = (min(old[0], s), min(old[1], mb))
            for name in names:
                print(f"{label:22s} {name:40s} {best[name][0]:8.2f} {best[name][1]:8.0f}")


if __name__ == "__main__":
    main()
