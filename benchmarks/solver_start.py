"""How long a solver process takes to start and exit: what starting it before the scene
is read could save (issue 14).  Each binary gets `(exit)` on stdin, 10 runs.

    python benchmarks/solver_start.py > benchmarks/records/solver_start.txt
"""

from __future__ import annotations

import statistics
import subprocess
import time

from _common import ROOT  # noqa: F401  (this checkout first on the path)

from smtlib_planner.solvers.process import find_command

RUNS = 10


def main() -> None:
    print(f"# python benchmarks/solver_start.py: {RUNS} runs each, (exit) on stdin")
    for argv in (["yices-smt2"], ["z3", "-in"]):
        exe = find_command(argv[0])
        if exe is None:
            print(f"{argv[0]}: not installed")
            continue
        times = []
        for _ in range(RUNS):
            t0 = time.perf_counter()
            subprocess.run([exe, *argv[1:]], input="(exit)\n", capture_output=True, text=True, check=False)
            times.append(time.perf_counter() - t0)
        print(f"{argv[0]}: median {statistics.median(times) * 1000:.1f} ms, min {min(times) * 1000:.1f} ms")


if __name__ == "__main__":
    main()
