"""Scale: 10^2 to 10^5 boxes in 3D, time and peak memory per strategy, end to end.

    python benchmarks/scale.py > benchmarks/records/scale.md     # also writes docs/scale.png

Each scene is `generate.small_boxes_scene(side, M, N, 0)` with the side grown as M^(1/3)
(the same density of boxes: 640^3 holds 512), start and goal in opposite corners.  Each
run is `planc --solve SCENE.yaml --solver yices --no-presolve --strategy S --format json`
as a fresh process, started from a small launcher that reports the process's peak
resident memory (ru_maxrss); seconds are wall time, YAML reading and start-up included.
A run past LIMIT seconds is stopped and shown as such.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import PLANC, ROOT, planc_env, warm_up

from smtlib_planner.scene.generate import small_boxes_scene

SIZES = (100, 316, 1000, 3162, 10000, 31623, 100000)
SEGMENTS = 12
LIMIT = 300
STRATEGIES = ("full", "lazy")
LAUNCHER = (
    "import json, resource, subprocess, sys; "
    "done = subprocess.run(sys.argv[2:], capture_output=True, text=True, timeout=float(sys.argv[1])); "
    "print(json.dumps({'code': done.returncode, 'out': done.stdout, 'err': done.stderr[-300:], "
    "'rss': resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss}))"
)


def side_for(boxes: int) -> int:
    return round(640 * (boxes / 512) ** (1 / 3))


def run(path: str, strategy: str) -> dict:
    argv = [*PLANC, "--solve", path, "--solver", "yices", "--no-presolve", "--strategy", strategy]
    t0 = time.perf_counter()
    try:
        done = subprocess.run(
            [sys.executable, "-c", LAUNCHER, str(LIMIT), *argv, "--format", "json"],
            capture_output=True, text=True, env=planc_env(), timeout=LIMIT + 30,
        )  # fmt: skip
        report = json.loads(done.stdout)
    except (subprocess.TimeoutExpired, json.JSONDecodeError):
        return {"seconds": None}
    seconds = time.perf_counter() - t0
    result = json.loads(report["out"]) if report["code"] in (0, 1) else {"status": f"exit {report['code']}"}
    return {"seconds": seconds, "rss": report["rss"] / 1024, "result": result}


def main() -> None:
    warm_up()
    rows = []
    print(f"<!-- python benchmarks/scale.py (yices, N = {SEGMENTS}, one run each, limit {LIMIT} s) -->")
    print("| boxes | space | status | full s | full MB | lazy s | lazy MB | lazy/full | lazy rounds, boxes |")
    print("|---:|---|---|---:|---:|---:|---:|---:|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for boxes in SIZES:
            side = side_for(boxes)
            path = str(Path(tmp) / f"scale-{boxes}.yaml")
            Path(path).write_text(small_boxes_scene(side, boxes, SEGMENTS, 0).to_yaml())
            runs = {s: run(path, s) for s in STRATEGIES}
            statuses = {r["result"].get("status") for r in runs.values() if r["seconds"] is not None}
            full, lazy = runs["full"], runs["lazy"]
            info = lazy["result"].get("lazy", {}) if lazy["seconds"] is not None else {}
            used = f"{info['rounds']} rounds, {info['obstacles']:,}" if info else "-"
            ratio = f"{lazy['seconds'] / full['seconds']:.2f}" if full["seconds"] and lazy["seconds"] else "-"
            print(
                f"| {boxes:,} | {side}^3 | {'/'.join(sorted(str(s) for s in statuses))} "
                f"| {_s(full)} | {_mb(full)} | {_s(lazy)} | {_mb(lazy)} | {ratio} | {used} |",
                flush=True,
            )
            rows.append((boxes, full, lazy))
    plot(rows, ROOT / "docs" / "scale.png")


def _s(r: dict) -> str:
    return f"> {LIMIT}" if r["seconds"] is None else f"{r['seconds']:.2f}"


def _mb(r: dict) -> str:
    return "-" if r["seconds"] is None else f"{r['rss']:.0f}"


def plot(rows: list, target: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    for label, key in (("full", 1), ("lazy", 2)):
        done = [(row[0], row[key]) for row in rows if row[key]["seconds"] is not None]
        left.loglog([b for b, _ in done], [r["seconds"] for _, r in done], marker="o", label=label)
        right.loglog([b for b, _ in done], [r["rss"] for _, r in done], marker="o", label=label)
    left.set(xlabel="boxes", ylabel="seconds, end to end", title="time")
    right.set(xlabel="boxes", ylabel="peak MB", title="memory")
    for ax in (left, right):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle(f"3D small boxes, density of 512 in 640^3, N = {SEGMENTS}, yices")
    fig.tight_layout()
    fig.savefig(target, dpi=100)


if __name__ == "__main__":
    main()
