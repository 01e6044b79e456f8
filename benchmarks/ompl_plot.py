"""planc beside OMPL's RRTConnect, read the way OMPL users read benchmarks: `planc bench
peers --ompl-log`, OMPL's own parser (`ompl._benchmark_statistics.readBenchmarkLog`, as
`ompl_benchmark_statistics.py` runs it) into the SQLite database Planner Arena shows, and
a plot made from that database alone.

    python benchmarks/ompl_plot.py [SEEDS] > benchmarks/records/ompl-peers.txt

Writes benchmarks/records/ompl-peers.png and .log (the log planc wrote).
"""

from __future__ import annotations

import os
import sqlite3
import subprocess
import sys
import tempfile

from _common import PLANC, ROOT, planc_env

RECORDS = ROOT / "benchmarks" / "records"
ROWS = "20:4:8,40:32:12,160:8:10,160:64:14,640:16:10,640:256:16"


def main() -> None:
    from ompl._benchmark_statistics import readBenchmarkLog

    seeds = sys.argv[1] if len(sys.argv) > 1 else "20"
    log = RECORDS / "ompl-peers.log"
    with tempfile.TemporaryDirectory() as tmp:
        argv = [*PLANC, "bench", "peers", "--rows", ROWS, "--seeds", seeds, "--budget", "1", "--jobs", "2"]
        subprocess.run(
            [*argv, "--out", tmp, "--ompl-log", str(log)],
            env=planc_env(),
            check=True,
            stdout=subprocess.DEVNULL,
        )
        db = os.path.join(tmp, "benchmark.db")
        with open(os.devnull, "w") as quiet:
            stdout, sys.stdout = sys.stdout, quiet
            try:
                readBenchmarkLog(db, [str(log)], False)
            finally:
                sys.stdout = stdout
        rows = (
            sqlite3.connect(db)
            .execute(
                "SELECT p.name, r.W, r.M, r.time, r.status, e.name FROM runs r "
                "JOIN plannerConfigs p ON r.plannerid = p.id JOIN experiments e ON r.experimentid = e.id"
            )
            .fetchall()
        )
    print(f"# python benchmarks/ompl_plot.py {seeds}: {len(rows)} runs read back by OMPL's parser")
    columns = ("planner", "runs", "exact solution", "infeasible (proved)", "timeout", "invalid start or goal")
    print("| " + " | ".join((*columns, "median s")) + " |")
    print("|---|---|---|---|---|---|---|")
    planners = sorted({r[0] for r in rows})
    for name in planners:
        mine = [r for r in rows if r[0] == name]
        times = sorted(r[3] for r in mine if r[3] is not None)
        counts = [sum(1 for r in mine if r[4] in s) for s in ((6,), (9,), (4,), (1, 2))]
        median = times[len(times) // 2] if times else float("nan")
        shown = " | ".join(map(str, counts))
        print(f"| {name} | {len(mine)} | {shown} | {median:.4f} |")
    plot(rows, planners, RECORDS / "ompl-peers.png")


def plot(rows: list[tuple[object, ...]], planners: list[str], path: object) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 3.8))
    data = [[float(r[3]) for r in rows if r[0] == name and r[3] is not None] for name in planners]  # type: ignore[arg-type]
    left.boxplot(data, tick_labels=planners)
    left.set_yscale("log")
    left.set_ylabel("time per run (s)")
    left.set_title("time, from OMPL's benchmark database")
    outcomes = (
        ("exact solution", (6,), "C2"),
        ("infeasible (proved)", (9,), "C0"),
        ("timeout", (4,), "C3"),
        ("invalid start or goal", (1, 2), "C7"),
        ("approximate (fails the exact check)", (5,), "C1"),
        ("abort (grid too large)", (8,), "C4"),
    )
    bottom = [0] * len(planners)
    for label, status, colour in outcomes:
        counts = [sum(1 for r in rows if r[0] == name and r[4] in status) for name in planners]
        right.bar(planners, counts, bottom=bottom, label=label, color=colour)
        bottom = [b + c for b, c in zip(bottom, counts, strict=True)]
    right.set_ylabel("runs")
    right.set_title("outcome (OMPL's status)")
    right.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    fig.savefig(str(path), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
