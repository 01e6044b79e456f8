"""planc's default against `--strategy full` and `--strategy lazy`, on the corpus of
`auto_corpus.py` (one split: fit or validate), side by side in one run.

    python benchmarks/auto.py measure SPLIT [FAMILY] [--done=TSV] > benchmarks/records/auto-SPLIT.tsv
    python benchmarks/auto.py table benchmarks/records/auto-validate.tsv > benchmarks/records/auto-validate.md

`measure`: per scene, the cheap features `features` computes and the
seconds of `api.plan` on the loaded scene (yices, no presolve, the encoding `auto`):
`full`, `lazy`, `default` (`--strategy auto`, what `planc --solve` runs) and `shared`
(`--strategy full --encoding shared`, the paper's formulas), each the median of ROUNDS runs
taken in turn (full, lazy, default, shared, full, ...), every status checked to agree.
`table`: per scene and per family the sums, and default / min(full, lazy).
"""

from __future__ import annotations

import math
import statistics
import sys
import time
from collections import defaultdict
from typing import NamedTuple

from auto_corpus import corpus

from smtlib_planner import api
from smtlib_planner.scene.model import Scene


class Features(NamedTuple):
    """What a rule for `auto` may look at: cheap to compute (one pass over the obstacles)."""

    dim: int
    obstacles: int
    segments: int
    near: int  # obstacles whose clearance zone meets the box that start and goal span
    coverage: float  # the zones' volumes summed, over the space's (overlaps count twice)
    grid: int  # points of the compressed grid: per axis, the distinct zone faces and ends


def features(scene: Scene) -> Features:
    d = scene.clearance
    span = [sorted(pair) for pair in zip(scene.start, scene.goal, strict=True)]
    faces: list[set[object]] = [{a, b} for a, b in span]
    near, volume = 0, 0.0
    for box in scene.obstacles:
        lo, hi = box.lo, box.hi
        meets = True
        size = 1.0
        for axis, (a, b) in enumerate(span):
            faces[axis].add(lo[axis] - d)
            faces[axis].add(hi[axis] + d)
            meets = meets and lo[axis] - d < b and hi[axis] + d > a
            size *= float(hi[axis] - lo[axis] + 2 * d)
        near += meets
        volume += size
    space = math.prod(float(w) for w in scene.space) or 1.0
    return Features(
        scene.dim, len(scene.obstacles), scene.segments, near, volume / space, math.prod(map(len, faces))
    )


ROUNDS = 3
RUNS = {
    "full": ("full", "auto"),
    "lazy": ("lazy", "auto"),
    "default": ("auto", "auto"),
    "shared": ("full", "shared"),
}
FEATURES = ("dim", "obstacles", "segments", "near", "coverage", "grid")


def timed(scene: Scene, strategy: str, encoding: str) -> tuple[str, float, str]:
    t0 = time.perf_counter()
    result = api.plan(
        scene, solver="yices", strategy=strategy, encoding=encoding, presolve=False, timeout=300
    )
    return result.status, time.perf_counter() - t0, result.strategy or ""


def measure(split: str, only: str | None = None, done: str | None = None) -> None:
    """Print the TSV (with `done`, a TSV of an earlier run: only the scenes it lacks, no header)."""
    seen = {r["scene"] for r in read(done)} if done else set()
    if not done:
        print("\t".join(("family", "scene", "status", *FEATURES, *RUNS, "default_ran")), flush=True)
    for family, label, scene in corpus(split, only):
        if label in seen:
            continue
        seconds: dict[str, list[float]] = defaultdict(list)
        statuses, ran = set(), ""
        for _ in range(ROUNDS):
            for column, (strategy, encoding) in RUNS.items():
                status, s, strategy_ran = timed(scene, strategy, encoding)
                statuses.add(status)
                seconds[column].append(s)
                if column == "default":
                    ran = strategy_ran
        assert len(statuses) == 1, (label, statuses)
        f = features(scene)._asdict()
        cells = [str(f[k]) if not isinstance(f[k], float) else f"{f[k]:.4f}" for k in FEATURES]
        times = [f"{statistics.median(seconds[c]):.4f}" for c in RUNS]
        print("\t".join((family, label, statuses.pop(), *cells, *times, ran)), flush=True)


def read(path: str) -> list[dict[str, str]]:
    with open(path, encoding="utf-8") as f:
        head, *lines = f.read().splitlines()
    keys = head.split("\t")
    return [dict(zip(keys, line.split("\t"), strict=True)) for line in lines]


def table(path: str) -> None:
    rows = read(path)
    print(f"<!-- python benchmarks/auto.py table {path} -->")
    print(
        "| family | scene | status | obstacles | N | full s | lazy s | default s | shared s | default ran "
        "| default / best |"
    )
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---|---:|")
    sums: dict[str, dict[str, float]] = defaultdict(lambda: defaultdict(float))
    for r in rows:
        t = {c: float(r[c]) for c in RUNS}
        best = min(t["full"], t["lazy"])
        for key in (r["family"], "all"):
            for c in RUNS:
                sums[key][c] += t[c]
            sums[key]["best"] += best
        print(
            f"| {r['family']} | {r['scene']} | {r['status']} | {int(r['obstacles']):,} | {r['segments']} "
            f"| {t['full']:.2f} | {t['lazy']:.2f} | {t['default']:.2f} | {t['shared']:.2f} "
            f"| {r['default_ran']} "
            f"| {t['default'] / best:.2f} |"
        )
    print()
    print(
        "| family | full s | lazy s | default s | shared s | best of full, lazy s | default / best "
        "| default / shared |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for key, s in sums.items():
        print(
            f"| {key} | {s['full']:.2f} | {s['lazy']:.2f} | {s['default']:.2f} | {s['shared']:.2f} "
            f"| {s['best']:.2f} "
            f"| {s['default'] / s['best']:.2f} | {s['default'] / s['shared']:.2f} |"
        )


if __name__ == "__main__":
    if sys.argv[1] == "measure":
        rest = [a for a in sys.argv[3:] if not a.startswith("--done=")]
        done = next((a.split("=", 1)[1] for a in sys.argv[3:] if a.startswith("--done=")), None)
        measure(sys.argv[2], rest[0] if rest else None, done)
    else:
        table(sys.argv[2])
