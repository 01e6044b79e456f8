"""Several robots to a first plan: the shared encoding against the stair one first (what
`--encoding auto` does on a planar scene without --minimize).

    python benchmarks/fleet_stair.py MAPS_DIR [ROUNDS] > benchmarks/records/fleet-stair.md

Per Moving AI map and K (8 and 16 agents, the first K of its `-random-1.scen`, imported by
`planc import MAP --scen ... --agents K`): one `planc --solve SCENE --strategy full`
process per run, `--encoding shared` and `--encoding auto` taken in turn, ROUNDS rounds
(default 2), the best wall time of each; a run is stopped at 120 s.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

MAPS = ("maze-32-32-4", "random-64-64-20", "room-64-64-16", "warehouse-20-40-10-2-1", "empty-48-48")
LIMIT = 120.0


def planc(*args: str) -> tuple[float, dict | None]:
    t0 = time.perf_counter()
    try:
        done = subprocess.run(
            [sys.executable, "-m", "smtlib_planner", *args], capture_output=True, text=True, timeout=LIMIT
        )
    except subprocess.TimeoutExpired:
        return LIMIT, None
    return time.perf_counter() - t0, json.loads(done.stdout) if done.stdout.startswith("{") else None


def main() -> None:
    maps = Path(sys.argv[1])
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 2
    print("# Several robots to a first plan: shared against stair first\n")
    print(f"`python benchmarks/fleet_stair.py MAPS {rounds}`; the module doc says how.\n")
    print("| map | K | shared s | auto (stair first) s | ratio | answered by | makespan shared / auto |")
    print("|---|---:|---:|---:|---:|---|---|")
    totals = [0.0, 0.0]
    with tempfile.TemporaryDirectory() as tmp:
        for name in MAPS:
            for k in (8, 16):
                scene = Path(tmp) / f"{name}-{k}.yaml"
                scen = maps / f"{name}-random-1.scen"
                subprocess.run(
                    [sys.executable, "-m", "smtlib_planner", "import", str(maps / f"{name}.map"), "--scen",
                     str(scen), "--agents", str(k), "-o", str(scene)], capture_output=True, check=True,
                )  # fmt: skip
                best: dict[str, tuple[float, dict | None]] = {}
                for _ in range(rounds):
                    for encoding in ("shared", "auto"):
                        took, out = planc("--solve", str(scene), "--strategy", "full", "--encoding", encoding,
                                          "--format", "json")  # fmt: skip
                        if encoding not in best or took < best[encoding][0]:
                            best[encoding] = (took, out)
                (a, shared), (b, auto) = best["shared"], best["auto"]
                totals[0] += a
                totals[1] += b
                by = auto["encoding"] if auto else f"past {LIMIT:g} s"
                spans = "/".join(str(o["makespan"]) if o else "-" for o in (shared, auto))
                print(f"| {name} | {k} | {a:.2f} | {b:.2f} | {a / b:.2f} | {by} | {spans} |", flush=True)
    print(f"| total | | {totals[0]:.2f} | {totals[1]:.2f} | {totals[0] / totals[1]:.2f} | | |")


if __name__ == "__main__":
    main()
