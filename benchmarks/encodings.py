"""The planar encodings side by side: yices-smt2 alone on the text planc emits for each
large Moving AI map's hardest problem, at k (sat) and k - 1 (unsat).

    python benchmarks/encodings.py [MAPS_DIR] [ROUNDS] > benchmarks/records/encodings.md

Texts: `shared` (N+1 vertices, formula (2b)) and `stair` (N+1 slots alternating x and
y).  Two variants of stair lost (BENCHMARKS.md, Decisions; `git show 00fd6e7:benchmarks/
encodings.py`).  Each text is compiled once; the solver runs ROUNDS times per text, the texts interleaved, and
the table gives the median seconds (parse and solve, one process per run).
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time

from _common import maps_folder
from strategies import MAPS, hardest

from smtlib_planner import api
from smtlib_planner.solvers.process import find_command


def solve(exe: str, text: str) -> tuple[str, float]:
    t0 = time.perf_counter()
    out = subprocess.run([exe], input=text, capture_output=True, text=True, check=False).stdout
    return (out.split() or ["(none)"])[0], time.perf_counter() - t0


def main() -> None:
    folder = maps_folder()
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    exe = find_command("yices-smt2")  # as planc finds it (the venv's bin too)
    assert exe is not None, "yices-smt2 is not installed"
    names = ("shared", "stair")
    columns = " | ".join(f"{n} s" for n in names)
    print(f"| scene | status | MB shared / stair | {columns} | stair/shared |")
    print("|---|---|---|" + "---:|" * (len(names) + 1))
    for name in MAPS:
        scene, k = hardest(folder, name)
        for n in (k, k - 1):
            variant = scene._replace(segments=n)
            stair = api.compile_scene(variant, encoding="stair")
            texts = {"shared": api.compile_scene(variant, encoding="shared"), "stair": stair}
            times: dict[str, list[float]] = {key: [] for key in texts}
            statuses = set()
            for _ in range(rounds):
                for key, text in texts.items():
                    status, seconds = solve(exe, text)
                    statuses.add(status)
                    times[key].append(seconds)
            assert len(statuses) == 1, (name, n, statuses)
            medians = {key: statistics.median(values) for key, values in times.items()}
            size = f"{len(texts['shared']) / 1e6:.1f} / {len(stair) / 1e6:.1f}"
            cells = " | ".join(f"{medians[key]:.2f}" for key in names)
            ratio = medians["stair"] / medians["shared"]
            print(f"| {name} N={n} (k={k}) | {statuses.pop()} | {size} | {cells} | {ratio:.2f} |", flush=True)


if __name__ == "__main__":
    main()
