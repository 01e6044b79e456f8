"""One command run on an older commit and on this checkout, alternately, in one run.

    python benchmarks/versus.py REV ROUNDS COMMAND [ARGS...]

COMMAND runs with the checkout as working folder and first on PYTHONPATH: `python` is
this Python, anything else as given (`benchmarks/emit.py`, `-m smtlib_planner bench
table1 --rows ... --out {out}`, where `{out}` becomes a fresh folder whose files are
printed after the run).  Each round runs REV first, then this checkout; the machine's
speed drifts, so only side-by-side rounds are compared.
"""

from __future__ import annotations

import csv
import io
import os
import subprocess
import sys
import tempfile
import time

from _common import ROOT, planc_env


def run(label: str, checkout: str, argv: list[str]) -> None:
    with tempfile.TemporaryDirectory() as out:
        args = [a.replace("{out}", out) for a in argv]
        env = planc_env()
        env["PYTHONPATH"] = checkout + os.pathsep + env.get("PYTHONPATH", "")
        t0 = time.perf_counter()
        done = subprocess.run([sys.executable, *args], cwd=checkout, env=env, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        if done.returncode != 0:
            raise SystemExit(f"{label}: exit {done.returncode}: {done.stderr[-2000:]}")
        print(f"## {label}: {wall:.1f} s wall", flush=True)
        print(done.stdout, end="")
        for name in sorted(os.listdir(out)):
            if name.endswith((".csv", ".txt")):
                with open(os.path.join(out, name)) as f:
                    text = f.read()
                if name == "table1.csv":
                    print(table1_summary(text))
                print(f"### {name}\n{text}", end="", flush=True)


def table1_summary(text: str) -> str:
    """Per row: mean total s per instance end to end, and solver-only on the full encoding
    (an older table1.csv has only the unreachable instances' solver-only column)."""
    lines = []
    for r in csv.DictReader(io.StringIO(text)):
        full = r.get("total_time_full")
        if full is None:
            n, reach = int(r["total_count"]), int(r["reach_count"])
            full = str((reach * float(r["reach_time"]) + (n - reach) * float(r["unreach_time_full"])) / n)
        row = f"{r['W']}/{r['M']}/{r['N']}"
        lines.append(f"{row}: total {float(r['total_time']):.4f}, solver-only {float(full):.4f}")
    return "\n".join(lines)


def main() -> None:
    if len(sys.argv) < 4:
        raise SystemExit(__doc__)
    rev, rounds, argv = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    with tempfile.TemporaryDirectory() as tmp:
        old = os.path.join(tmp, "old")
        subprocess.run(["git", "worktree", "add", "-q", "--detach", old, rev], cwd=ROOT, check=True)
        try:
            print(f"# {' '.join(argv)}: {rev} (old) and {head.stdout.strip()} (new), {rounds} rounds")
            for i in range(1, rounds + 1):
                run(f"round {i}, old {rev}", old, argv)
                run(f"round {i}, new", str(ROOT), argv)
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", old], cwd=ROOT, check=True)


if __name__ == "__main__":
    main()
