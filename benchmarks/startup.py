"""Start-up cost of planc's commands: a fresh Python per run, bytecode cached, as after
pip install.  With a second checkout, both interleaved run by run; and, where valgrind
is installed, the instructions each command executes (callgrind: the same count run
after run, whatever else the machine does), which this machine's drifting speed cannot
blur.

    python benchmarks/startup.py [OTHER_CHECKOUT] > benchmarks/records/history/startup-lazy-imports.txt
"""

from __future__ import annotations

import os
import shutil
import statistics
import subprocess
import sys
import time

from _common import PLANC, ROOT, planc_env

RUNS = 21
COMMANDS = (["--version"], ["scenes/maze.yaml", "-o", "{tmp}"], ["--solve", "scenes/maze.yaml"])


def once(checkout: str, args: list[str]) -> float:
    env = planc_env()
    env["PYTHONPATH"] = checkout + os.pathsep + env.get("PYTHONPATH", "")
    argv = [a.replace("{tmp}", os.path.join(checkout, ".startup.smt2")) for a in args]
    t0 = time.perf_counter()
    subprocess.run([*PLANC, *argv], cwd=checkout, env=env, capture_output=True, check=False)
    return time.perf_counter() - t0


def instructions(checkout: str, args: list[str]) -> int | None:
    """Instructions one run executes, counted by callgrind (hash seed fixed)."""
    env = planc_env()
    env["PYTHONPATH"] = checkout + os.pathsep + env.get("PYTHONPATH", "")
    env["PYTHONHASHSEED"] = "0"
    argv = [a.replace("{tmp}", os.path.join(checkout, ".startup.smt2")) for a in args]
    tool = ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null"]
    done = subprocess.run([*tool, *PLANC, *argv], cwd=checkout, env=env, capture_output=True, text=True)
    found = [line for line in done.stderr.splitlines() if "Collected :" in line]
    return int(found[0].rsplit(":", 1)[1]) if found else None


def main() -> None:
    checkouts = {"this": str(ROOT)}
    if len(sys.argv) > 1:
        checkouts = {"other": os.path.abspath(sys.argv[1]), **checkouts}
    print(f"# python benchmarks/startup.py {' '.join(sys.argv[1:])}: median of {RUNS} runs, ms")
    for args in COMMANDS:
        times: dict[str, list[float]] = {name: [] for name in checkouts}
        for path in checkouts.values():  # bytecode written, files cached
            once(path, args)
        for _ in range(RUNS):
            for name, path in checkouts.items():
                times[name].append(once(path, args))
        medians = {name: statistics.median(t) * 1000 for name, t in times.items()}
        shown = ", ".join(f"{name} {ms:.1f}" for name, ms in medians.items())
        ratio = f", this / other {medians['this'] / medians['other']:.2f}" if "other" in medians else ""
        print(f"planc {' '.join(args)}: {shown}{ratio}")
    if shutil.which("valgrind"):
        print("# instructions per run (valgrind --tool=callgrind), millions")
        for args in COMMANDS:
            counts = {name: instructions(path, args) for name, path in checkouts.items()}
            shown = ", ".join(f"{name} {(n or 0) / 1e6:.1f}" for name, n in counts.items())
            ratio = ""
            if counts.get("other") and counts.get("this"):
                ratio = f", this / other {counts['this'] / counts['other']:.3f}"  # type: ignore[operator]
            print(f"planc {' '.join(args)}: {shown}{ratio}")
    for path in checkouts.values():
        if os.path.exists(os.path.join(path, ".startup.smt2")):
            os.remove(os.path.join(path, ".startup.smt2"))


if __name__ == "__main__":
    main()
