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

from ..files import Ledger, folder_output
from ..scene.paper import PAPER, Row
from ..solvers.registry import default_solver
from ..tasks import write_csv
from .instances import Outcome, Solved, Spec, Task, cells, measure, ompl_runs, statistics_of
from .ompl_log import write_log

COLUMNS = [
    "W", "L", "H", "M", "N", "reach_count", "reach_time", "unreach_count", "unreach_time",
    "total_count", "total_time", "presolved", "unreach_time_full", "reach_time_full",
    "total_time_full", "solver", "seeds",
]  # fmt: skip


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
