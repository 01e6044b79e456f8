"""`planc bench table1`: the paper's Table I, regenerated beside the paper's numbers.

Each row draws `seeds` paper-style scenes (`generate.random_scene`) and solves them end
to end in-process as `planc --solve` does (presolve, compile, solve, decode, validate),
each worker through one long-lived solver process (`registry.batch_solver`), never a new
Python per instance.  The presolve answers instances whose start or goal lies in a
clearance zone, and those with a clear direct path or one with a detour, without a
solver; every such instance is solved again on the full encoding without it, in a second
pass (the `*_time_full` columns, which must agree): those are the figures to hold against
the paper's, whose Z3 saw every formula.

Output: DIR/table1.csv (the contract's columns, then `presolved`, `unreach_time_full`,
`reach_time_full`, `total_time_full`, `solver`, `seeds`) and DIR/table1.md (each row
beside the paper's).  A rerun skips the rows already in the CSV for the same solver and
seed count.
"""

from __future__ import annotations

import csv
import os
import time

from ..errors import UsageError
from ..files import Ledger, folder_output
from ..solvers.registry import default_solver
from .ompl_log import write_log
from .tasks import Outcome, Solved, Spec, Task, cells, measure, ompl_runs, statistics_of, write_csv

# W, M, N, reachable count, time, unreachable count, time, total count, time (Table I)
PAPER = [
    (10, 2, 6, 70, 0.008, 30, 0.000, 100, 0.005),
    (10, 4, 8, 59, 0.017, 41, 0.000, 100, 0.010),
    (10, 8, 10, 34, 0.023, 66, 0.006, 100, 0.012),
    (20, 2, 6, 75, 0.004, 25, 0.000, 100, 0.003),
    (20, 4, 8, 66, 0.012, 34, 0.000, 100, 0.008),
    (20, 8, 10, 44, 0.020, 56, 0.008, 100, 0.013),
    (20, 16, 10, 30, 0.030, 70, 0.016, 100, 0.020),
    (40, 2, 6, 80, 0.005, 20, 0.000, 100, 0.004),
    (40, 4, 8, 68, 0.014, 32, 0.000, 100, 0.009),
    (40, 8, 10, 52, 0.021, 48, 0.009, 100, 0.015),
    (40, 16, 10, 33, 0.035, 67, 0.019, 100, 0.024),
    (40, 32, 12, 13, 0.065, 87, 0.028, 100, 0.033),
    (80, 2, 6, 90, 0.005, 10, 0.000, 100, 0.005),
    (80, 4, 8, 68, 0.012, 32, 0.000, 100, 0.008),
    (80, 8, 10, 48, 0.021, 52, 0.008, 100, 0.014),
    (80, 16, 10, 30, 0.038, 70, 0.019, 100, 0.025),
    (80, 32, 12, 17, 0.079, 83, 0.036, 100, 0.043),
    (80, 64, 14, 7, 0.157, 93, 0.064, 100, 0.070),
    (160, 2, 6, 86, 0.004, 14, 0.000, 100, 0.004),
    (160, 4, 8, 77, 0.013, 23, 0.000, 100, 0.010),
    (160, 8, 10, 60, 0.022, 40, 0.010, 100, 0.017),
    (160, 16, 10, 39, 0.038, 61, 0.020, 100, 0.027),
    (160, 32, 12, 16, 0.084, 84, 0.039, 100, 0.046),
    (160, 64, 14, 8, 0.175, 92, 0.076, 100, 0.084),
    (160, 128, 14, 3, 0.313, 97, 0.128, 100, 0.134),
    (320, 2, 6, 85, 0.005, 15, 0.000, 100, 0.004),
    (320, 4, 8, 69, 0.013, 31, 0.000, 100, 0.009),
    (320, 8, 10, 60, 0.023, 40, 0.010, 100, 0.018),
    (320, 16, 10, 35, 0.040, 65, 0.020, 100, 0.027),
    (320, 32, 12, 18, 0.084, 82, 0.039, 100, 0.047),
    (320, 64, 14, 9, 0.193, 91, 0.081, 100, 0.091),
    (320, 128, 14, 3, 0.347, 97, 0.147, 100, 0.153),
    (320, 256, 16, 3, 0.743, 97, 0.315, 100, 0.328),
    (640, 2, 6, 87, 0.005, 13, 0.000, 100, 0.004),
    (640, 4, 8, 70, 0.013, 30, 0.000, 100, 0.009),
    (640, 8, 10, 56, 0.022, 44, 0.011, 100, 0.017),
    (640, 16, 10, 37, 0.039, 63, 0.019, 100, 0.027),
    (640, 32, 12, 21, 0.085, 79, 0.039, 100, 0.049),
    (640, 64, 14, 13, 0.193, 87, 0.084, 100, 0.098),
    (640, 128, 14, 5, 0.388, 95, 0.161, 100, 0.173),
    (640, 256, 16, 1, 0.870, 99, 0.357, 100, 0.363),
    (640, 512, 18, 0, 0.000, 100, 0.743, 100, 0.743),
]
COLUMNS = [
    "W", "L", "H", "M", "N", "reach_count", "reach_time", "unreach_count", "unreach_time",
    "total_count", "total_time", "presolved", "unreach_time_full", "reach_time_full",
    "total_time_full", "solver", "seeds",
]  # fmt: skip
Row = tuple[int, int, int]


def parse_rows(text: str | None) -> list[Row]:
    """`W:M:N,...` (W = L = H) or every row of Table I."""
    if not text:
        return [(w, m, n) for w, m, n, *_ in PAPER]
    rows = []
    for item in text.split(","):
        try:
            w, m, n = (int(v) for v in item.split(":"))
        except ValueError:
            raise UsageError(f"--rows: {item!r} is not W:M:N") from None
        if w < 1 or m < 0 or n < 1:
            raise UsageError(f"--rows: {item!r} needs W >= 1, M >= 0, N >= 1")
        rows.append((w, m, n))
    return rows


def summarise(row: Row, outcomes: list[Outcome], solver: str, seeds: int) -> dict[str, str]:
    w, m, n = row
    return cells(COLUMNS, [w, w, w, m, n, *statistics_of(outcomes), solver, seeds])


def _done_rows(path: str, solver: str, seeds: int) -> dict[Row, dict[str, str]]:
    if not os.path.exists(path):
        return {}
    with open(path, newline="") as f:
        return {
            (int(r["W"]), int(r["M"]), int(r["N"])): r
            for r in csv.DictReader(f)
            if r.get("solver") == solver and r.get("seeds") == str(seeds) and set(COLUMNS) <= r.keys()
        }


def table1(
    rows: list[Row],
    out_dir: str,
    *,
    seeds: int = 100,
    solver: str | None = None,
    jobs: int = 1,
    timeout: float | None = None,
    scheduler: str | None = None,
    progress: bool = True,
    clock: dict[str, float] | None = None,
    ompl_log: str | None = None,
) -> list[dict[str, str]]:
    """Run the rows not already in DIR/table1.csv; write the CSV and the markdown (and
    each pass's wall seconds into `clock`, see `tasks.measure`); with `ompl_log`, also
    this run's instances in OMPL's benchmark log format."""
    name = solver or default_solver().name
    ledger = Ledger(out_dir)
    for written in ("table1.csv", "table1.md"):
        ledger.claim(written)  # a user's own table1.csv is not planc's to replace
    os.makedirs(out_dir, exist_ok=True)
    csv_path = os.path.join(out_dir, "table1.csv")
    done = _done_rows(csv_path, name, seeds)
    todo = [r for r in rows if r not in done]
    tasks = [Task(r, Spec(*r), seed, name, timeout) for r in todo for seed in range(seeds)]
    runs: list[tuple[Task, Solved]] = []
    t0 = time.perf_counter()
    for key, outcomes in measure(tasks, jobs, scheduler, clock, runs, progress):
        row: Row = key  # type: ignore[assignment]
        done[row] = summarise(row, outcomes, name, seeds)
        write_csv(csv_path, [done[r] for r in rows if r in done], COLUMNS, ledger)  # resumable per row
    results = [done[r] for r in rows]
    with folder_output(ledger, "table1.md") as f:
        f.write(markdown(results))
    if ompl_log is not None:
        shown = ",".join(f"{w}:{m}:{n}" for w, m, n in todo)
        setup = f"planc bench table1: the paper's Table I rows (W:M:N) {shown}"
        planners = {f"planc_{name}": ompl_runs(runs)}
        write_log(
            ompl_log,
            "planc-table1",
            planners,
            setup=setup,
            time_limit=timeout or 0,
            total_time=time.perf_counter() - t0,
        )
    return results


def markdown(results: list[dict[str, str]]) -> str:
    """Each row beside the paper's (in parentheses): end to end as planc runs, then the
    solver alone on the full encoding of every instance, each with its ratio to the paper."""
    paper = {(w, m, n): rest for w, m, n, *rest in PAPER}
    lines = [
        "| W=L=H | M | N | reachable (paper) | reach time s (paper) | unreach time s (paper) | "
        "total time s (paper) | paper / planc | solver only: reach / unreach / total s | "
        "paper / solver only |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        row = (int(r["W"]), int(r["M"]), int(r["N"]))
        p = paper.get(row)
        total, full = float(r["total_time"]), float(r["total_time_full"])
        share = 100 * int(r["reach_count"]) / int(r["total_count"])
        cells: list[str] = [f"{share:.0f}%", f"{float(r['reach_time']):.4f}"]
        cells += [f"{float(r['unreach_time']):.4f}", f"{total:.4f}"]
        solver_only = " / ".join(f"{float(r[k]):.4f}" for k in ("reach_time_full", "unreach_time_full"))
        ratios = ["-", "-"]
        if p is not None:
            reach_count, reach_time, _, unreach_time, _, total_time = p
            theirs: list[object] = [f"{reach_count}%", reach_time, unreach_time, total_time]
            cells = [f"{mine} ({paper_value})" for mine, paper_value in zip(cells, theirs, strict=True)]
            ratios = [_ratio(total_time, total), _ratio(total_time, full)]
        cells += [ratios[0], f"{solver_only} / {full:.4f}", ratios[1]]
        lines.append(f"| {row[0]} | {row[1]} | {row[2]} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _ratio(theirs: float, mine: float) -> str:
    ratio = theirs / mine if mine > 0 else 0.0
    return f"{ratio:.0f}x" if ratio >= 10 else f"{ratio:.1f}x"


def summary(results: list[dict[str, str]]) -> str:
    """One line for the terminal: how the rows compare with the paper's total times."""
    paper = {(w, m, n): rest[-1] for w, m, n, *rest in PAPER}
    ratios = []
    for r in results:
        theirs = paper.get((int(r["W"]), int(r["M"]), int(r["N"])))
        mine, full = float(r["total_time"]), float(r["total_time_full"])
        if theirs is not None and mine > 0 and full > 0:
            ratios.append((theirs / mine, theirs / full))
    if not ratios:
        return f"{len(results)} rows, none of them in the paper's Table I"
    ends, fulls = [a for a, _ in ratios], [b for _, b in ratios]
    tenfold = sum(a >= 10 for a in ends)
    return (
        f"{len(ratios)} rows of the paper's: end to end {min(ends):.1f}-{max(ends):.1f}x its speed "
        f"({tenfold} at 10x or more), solver only {min(fulls):.2f}-{max(fulls):.2f}x"
    )
