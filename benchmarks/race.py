"""Would a race win?  Full and lazy started together on the machine's two cores, the first
answer taken, against each alone: the measurement behind the Decisions row on racing.

    python benchmarks/race.py SPLIT [MIN_SECONDS] > benchmarks/records/race.md

Scenes: the split's corpus (`auto_corpus.py`) where the better of full and lazy alone
takes MIN_SECONDS (0.1) or more.  Per scene, in turn: full alone, lazy alone (`api.plan`,
yices, no presolve), then both in two threads at once (each its own solver process; the
Python side shares one interpreter): `race` is the seconds until the first answer (the
other then runs on to its end here; a real race would end its process group at once).
The race's CPU is about twice its seconds (both strategies busy until the first answers).
"""

from __future__ import annotations

import sys
import threading
import time

from auto_corpus import corpus

from smtlib_planner import api
from smtlib_planner.scene.model import Scene


def alone(scene: Scene, strategy: str) -> float:
    t0 = time.perf_counter()
    api.plan(scene, solver="yices", strategy=strategy, presolve=False)
    return time.perf_counter() - t0


def race(scene: Scene) -> tuple[float, str]:
    first: list[tuple[float, str]] = []
    t0 = time.perf_counter()

    def run(strategy: str) -> None:
        api.plan(scene, solver="yices", strategy=strategy, presolve=False)
        first.append((time.perf_counter() - t0, strategy))

    threads = [threading.Thread(target=run, args=(s,)) for s in ("full", "lazy")]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return min(first)


def main() -> None:
    split = sys.argv[1]
    least = float(sys.argv[2]) if len(sys.argv) > 2 else 0.1
    print(f"<!-- python benchmarks/race.py {split} {least:g} (yices, no presolve) -->")
    print("| scene | full s | lazy s | race s (first) | won | race / best alone |")
    print("|---|---:|---:|---:|---|---:|")
    sums = {"full": 0.0, "lazy": 0.0, "best": 0.0, "race": 0.0}
    for _, label, scene in corpus(split):
        if scene.dim == 3 and len(scene.obstacles) < 100:
            continue
        f, z = alone(scene, "full"), alone(scene, "lazy")
        if min(f, z) < least:
            continue
        r, won = race(scene)
        for key, v in (("full", f), ("lazy", z), ("best", min(f, z)), ("race", r)):
            sums[key] += v
        print(f"| {label} | {f:.2f} | {z:.2f} | {r:.2f} | {won} | {r / min(f, z):.2f} |", flush=True)
    print(
        f"| all | {sums['full']:.2f} | {sums['lazy']:.2f} | {sums['race']:.2f} | | "
        f"{sums['race'] / max(sums['best'], 1e-9):.2f} |"
    )


if __name__ == "__main__":
    main()
