"""A turning robot's import, checkouts side by side: how a cover too coarse for a passage is
cut finer (the whole world at R/2, or the pieces a proof rests on), its time and its word.

    python benchmarks/turning_cuts.py ROUNDS NAME=CHECKOUT [NAME=CHECKOUT ...] > OUT.md

Problems (built here, as in `benchmarks/turning.py`):
- `slot R=2`: a wall with a slot 0.6 wide; the robot (2 x 0.4 x 0.4) starts and ends turned
  a quarter about z, so it must turn to pass; at cells of side 2 the slot is shut by the
  cells on its two sides (the margin is 0.1 a side).  yaw:4.
- `narrow slot R=2`: the same with a slot 0.3 wide, which the robot passes in no pose of
  yaw:4: a proof of no plan.
- `apartment-3400`: `turning.apartment(_, 0, 3400)` at the default side (the longest / 64),
  with yaw:4, auto and cube (about z).

Each is one `planc import PROBLEM.cfg --rotations SET` process, wall clock, every checkout
in turn ROUNDS times, the best kept.  A CHECKOUT is a folder with planc's sources
(`git worktree add /tmp/old REV`), run with this Python, an editable install's finder set
aside.  The last columns are what each import says of N.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

from turning import apartment, slot

RUN = (
    "import sys\n"
    "sys.meta_path[:] = [f for f in sys.meta_path if 'editable' not in repr(f)]\n"
    "sys.path.insert(0, sys.argv.pop(1))\n"
    "sys.argv[0] = 'planc'\n"
    "from smtlib_planner.cli.main import entry\n"
    "entry()\n"
)


def main(argv: list[str]) -> None:
    rounds = int(argv[0])
    checkouts = dict(a.split("=", 1) for a in argv[1:])
    print(f"# python benchmarks/turning_cuts.py {' '.join(argv)}: best of {rounds}, taken in turn")
    print()
    names = list(checkouts)
    seconds, says = " | ".join(f"{n} s" for n in names), " | ".join(f"{n} says" for n in names)
    print(f"| problem | set | {seconds} | {says} |")
    print("|---|---|" + "---:|" * len(names) + "---|" * len(names))
    with tempfile.TemporaryDirectory() as tmp:
        folders = {key: Path(tmp) / key for key in ("slot", "narrow", "apartment")}
        for folder in folders.values():
            folder.mkdir()
        problems = [
            ("slot R=2", slot(folders["slot"], 0.6), ["--resolution", "2", "--rotations", "yaw:4"]),
            ("narrow slot R=2", slot(folders["narrow"], 0.3), ["--resolution", "2", "--rotations", "yaw:4"]),
        ]
        cfg = apartment(folders["apartment"], 0, 3400)
        problems += [("apartment-3400", cfg, ["--rotations", name]) for name in ("yaw:4", "auto", "cube")]
        for label, cfg, flags in problems:
            best = {n: float("inf") for n in names}
            said = dict.fromkeys(names, "")
            for _ in range(rounds):
                for n, path in checkouts.items():
                    argv_ = [sys.executable, "-c", RUN, path, "import", str(cfg), *flags, "--up", "z"]
                    t0 = time.perf_counter()
                    done = subprocess.run([*argv_, "-o", f"{tmp}/out.yaml"], capture_output=True, text=True)
                    seconds = time.perf_counter() - t0
                    if done.returncode != 0:
                        raise SystemExit(f"{n} {label}: exit {done.returncode}: {done.stderr[-300:]}")
                    best[n] = min(best[n], seconds)
                    last = done.stderr.strip().splitlines()[-1]
                    said[n] = "segments " + last.split("; segments ", 1)[-1].replace("|", "/")
            cells = " | ".join(f"{best[n]:.1f}" for n in names)
            words = " | ".join(said[n] for n in names)
            print(f"| {label} | {flags[-1]} | {cells} | {words} |", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
