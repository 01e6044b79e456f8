"""planc commands, checkouts side by side in one run: the best of ROUNDS wall times of each,
taken in turn, start-up included.

    python benchmarks/commands.py ROUNDS NAME=CHECKOUT [NAME=CHECKOUT ...] -- ARGS [-- ARGS ...] > OUT.md

Each ARGS is one planc command line (`--version`, `SCENE -o OUT.smt2`, `--solve SCENE`), run
as `python -c <planc's entry point> CHECKOUT ARGS` with this Python, its bytecode cached
and an editable install's finder set aside (as `pipe_overhead.py` runs them).  A CHECKOUT
is a folder with planc's sources (`git worktree add /tmp/old REV`).
"""

from __future__ import annotations

import subprocess
import sys
import time

from _common import planc_env
from pipe_overhead import RUN


def main(argv: list[str]) -> None:
    rounds = int(argv[0])
    split = [i for i, a in enumerate(argv) if a == "--"]
    checkouts = dict(a.split("=", 1) for a in argv[1 : split[0]])
    commands = [argv[i + 1 : j] for i, j in zip(split, [*split[1:], len(argv)], strict=True)]
    env = planc_env()
    for path in checkouts.values():
        subprocess.run([sys.executable, "-m", "compileall", "-q", f"{path}/smtlib_planner"], check=True)
    best = {(c, n): float("inf") for c in range(len(commands)) for n in checkouts}
    for _ in range(rounds):
        for c, args in enumerate(commands):
            for n, path in checkouts.items():
                t0 = time.perf_counter()
                done = subprocess.run([sys.executable, "-c", RUN, path, *args], capture_output=True, env=env)
                best[c, n] = min(best[c, n], time.perf_counter() - t0)
                if done.returncode not in (0, 1):
                    raise SystemExit(f"{n}: planc {' '.join(args)}: exit {done.returncode}")
    names = list(checkouts)
    print(f"# python benchmarks/commands.py {' '.join(argv)}: best of {rounds} wall seconds, taken in turn")
    print()
    ratios = " | ".join(f"{n} / {names[0]}" for n in names[1:])
    print(f"| planc | {' | '.join(names)} | {ratios} |")
    print("|---|" + "---:|" * (2 * len(names) - 1))
    for c, args in enumerate(commands):
        times = [best[c, n] for n in names]
        cells = " | ".join(f"{t:.3f}" for t in times)
        ratios = " | ".join(f"{t / times[0]:.2f}" for t in times[1:])
        print(f"| `{' '.join(args)}` | {cells} | {ratios} |")


if __name__ == "__main__":
    main(sys.argv[1:])
