"""How often the session should flush a script into the solver: after every write (16
assertions, as planc does) or once per 4 kB (the variant below, kept only here).  Side by
side on the same scenes, interleaved per scene, solver only (no presolve), one process.

    python benchmarks/flush.py [ROWS] [SEEDS] > benchmarks/flush.txt     (40 seeds)
"""

from __future__ import annotations

import subprocess
import sys

from _common import Patched, side_by_side, warm

from smtlib_planner import session
from smtlib_planner.bench import parse_rows
from smtlib_planner.generate import random_scene
from smtlib_planner.solvers import batch_solver

ROWS = "10:2:6,20:2:6,40:16:10,160:32:12,320:128:14,640:512:18"
FLUSH_BYTES = 4096


def send_per_4kb(proc: subprocess.Popen[str], produce: session.Produce, ending: str) -> None:
    """`session._send`, flushing once FLUSH_BYTES characters are pending instead of after
    every write."""
    stdin = proc.stdin
    assert stdin is not None
    pending = 0

    def write(text: str) -> None:
        nonlocal pending
        stdin.write(text)
        pending += len(text)
        if pending >= FLUSH_BYTES:
            stdin.flush()
            pending = 0

    try:
        produce(write)
        stdin.write(ending)
        stdin.flush()
    except OSError:
        pass


def main() -> None:
    rows = parse_rows(sys.argv[1] if len(sys.argv) > 1 else ROWS)
    seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    adapter = batch_solver("yices")
    ways = {"every write": adapter, "per 4 kB": Patched(adapter, session, "_send", send_per_4kb)}
    warm(ways)
    print(f"yices session, {seeds} seeds per row, mean s per instance (ratio to a flush per write)")
    print("| W | M | N | " + " | ".join(ways) + " |")
    print("|---|---|---|" + "---|" * len(ways))
    for w, m, n in rows:
        scenes = (random_scene((w, w, w), m, n, seed, clearance=1) for seed in range(seeds))
        print(f"| {w} | {m} | {n} | {side_by_side(ways, scenes, presolve=False)} |", flush=True)


if __name__ == "__main__":
    main()
