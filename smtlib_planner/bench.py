"""`planc bench table1`: the paper's Table I, regenerated beside the paper's numbers.

Each row draws `seeds` paper-style scenes (`generate.random_scene`) and solves them end
to end in-process as `planc --solve` does (presolve, compile, solve, decode, validate),
each worker through one long-lived solver process (`solvers.batch_solver`), never a new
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

import collections
import csv
import os
import statistics
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from .errors import SolverError, UsageError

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


Spec = tuple[int, int, int, int, int | None]  # W (= L = H), M, N, d, max_length
Task = tuple[object, Spec, int, str, float | None]  # key, spec, seed, solver, timeout
Outcome = tuple[str, float, bool, float | None]  # status, seconds, presolved, solver-only seconds


def _scene(task: Task) -> Any:
    from .generate import random_scene

    _, (w, m, n, d, limit), seed, _, _ = task
    return random_scene((w, w, w), m, n, seed, clearance=d, max_length=limit)


def instance(task: Task) -> tuple[object, int, str, float, bool]:
    """Seed `seed` of a spec as `planc --solve` runs it: (key, seed, status, seconds end
    to end, whether the presolve answered)."""
    from .runner import run
    from .solvers import batch_solver

    key, _, seed, solver, timeout = task
    adapter, scene = batch_solver(solver), _scene(task)
    t0 = time.perf_counter()
    result = run(scene, adapter, timeout=timeout, direct=True)
    return key, seed, result.status, time.perf_counter() - t0, result.presolve is not None


def solver_only(task: Task) -> tuple[object, int, str, float]:
    """The same instance solved on the full encoding, no presolve: (key, seed, status,
    seconds)."""
    from .runner import run
    from .solvers import batch_solver

    key, _, seed, solver, timeout = task
    adapter, scene = batch_solver(solver), _scene(task)
    t0 = time.perf_counter()
    status = run(scene, adapter, timeout=timeout, presolve=False).status
    return key, seed, status, time.perf_counter() - t0


def measure(
    tasks: list[Task], jobs: int, scheduler: str | None = None, clock: dict[str, float] | None = None
) -> Iterator[tuple[object, list[Outcome]]]:
    """Every task as planc runs it, then each presolved one again, solver only (two
    passes, so no end-to-end time is taken while another worker's solver-only run holds
    a core); yields each key with its outcomes once both passes are done for it.  The
    wall seconds of each pass go into `clock` ("planc", "solver only")."""
    clock = {} if clock is None else clock
    first: dict[tuple[object, int], tuple[str, float, bool]] = {}
    solver = tasks[0][3] if tasks else None
    t0 = time.perf_counter()
    for key, seed, status, seconds, presolved in run_tasks(tasks, jobs, instance, scheduler, solver):
        first[(key, seed)] = (status, seconds, presolved)
    clock["planc"] = time.perf_counter() - t0
    again = [t for t in tasks if first[(t[0], t[2])][2]]
    pending = collections.Counter(t[0] for t in again)
    seeds: dict[object, list[int]] = collections.defaultdict(list)
    for key, _, seed, _, _ in tasks:
        seeds[key].append(seed)
    full: dict[tuple[object, int], float] = {}

    def outcomes(key: object) -> list[Outcome]:
        return [(*first[(key, s)], full.get((key, s))) for s in seeds[key]]

    for key in seeds:
        if not pending[key]:
            yield key, outcomes(key)
    t1 = time.perf_counter()
    for key, seed, status, seconds in run_tasks(again, jobs, solver_only, scheduler, solver):
        if status != first[(key, seed)][0]:
            raise SolverError(f"seed {seed} of {key}: presolve {first[(key, seed)][0]}, solver {status}")
        full[(key, seed)] = seconds
        pending[key] -= 1
        if not pending[key]:
            yield key, outcomes(key)
    clock["solver only"] = time.perf_counter() - t1


def _mean(values: Sequence[float]) -> float:
    return statistics.mean(values) if values else 0.0


def statistics_of(outcomes: list[Outcome]) -> list[object]:
    """reach count and mean time, unreach count and time, total, presolved; unreach,
    reach and total time on the full encoding (no presolve)."""
    reach = [t for status, t, _, _ in outcomes if status == "sat"]
    unreach = [t for status, t, _, _ in outcomes if status != "sat"]
    reach_full = [full if full is not None else t for status, t, _, full in outcomes if status == "sat"]
    unreach_full = [full if full is not None else t for status, t, _, full in outcomes if status != "sat"]
    every = [t for _, t, _, _ in outcomes]
    values: list[object] = [len(reach), _mean(reach), len(unreach), _mean(unreach), len(every), _mean(every)]
    full_total = _mean([*reach_full, *unreach_full])
    return [*values, sum(p for _, _, p, _ in outcomes), _mean(unreach_full), _mean(reach_full), full_total]


def cells(columns: list[str], values: list[object]) -> dict[str, str]:
    return {k: (f"{v:.5f}" if isinstance(v, float) else str(v)) for k, v in zip(columns, values, strict=True)}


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
    seeds: int,
    solver: str | None,
    jobs: int,
    out_dir: str,
    timeout: float | None,
    scheduler: str | None = None,
    clock: dict[str, float] | None = None,
) -> list[dict[str, str]]:
    """Run the rows not already in DIR/table1.csv; write the CSV and the markdown (and
    each pass's wall seconds into `clock`, see `measure`)."""
    from .solvers import default_solver

    name = solver or default_solver().name
    os.makedirs(out_dir, exist_ok=True)
    csv_path = os.path.join(out_dir, "table1.csv")
    done = _done_rows(csv_path, name, seeds)
    todo = [r for r in rows if r not in done]
    tasks: list[Task] = [(r, (*r, 1, None), seed, name, timeout) for r in todo for seed in range(seeds)]
    for key, outcomes in measure(tasks, jobs, scheduler, clock):
        row: Row = key  # type: ignore[assignment]
        done[row] = summarise(row, outcomes, name, seeds)
        write_csv(csv_path, [done[r] for r in rows if r in done])  # resumable after each row
    results = [done[r] for r in rows]
    with open(os.path.join(out_dir, "table1.md"), "w") as f:
        f.write(markdown(results))
    return results


def warm_up(solver: str) -> None:
    """Import what an instance needs and start `solver`'s long-lived process, once per
    worker before any instance is timed: a worker's first instance would otherwise pay
    for both (`benchmarks/costs.txt`: a session's first script)."""
    from .generate import random_scene
    from .runner import run
    from .solvers import batch_solver

    run(random_scene((10, 10, 10), 2, 6, 0, clearance=1), batch_solver(solver), presolve=False)


def run_tasks(
    tasks: Sequence[Any],
    jobs: int,
    work: Callable[[Any], Any],
    scheduler: str | None = None,
    solver: str | None = None,
) -> Iterator[Any]:
    """`work(task)` for every task: here, in `jobs` worker processes (in order), or on the
    dask.distributed cluster at `scheduler` (as they finish).  With `solver`, each local
    worker is warmed up first (`warm_up`)."""
    from tqdm import tqdm

    if solver is not None and scheduler is None and tasks and jobs <= 1:
        warm_up(solver)

    bar = tqdm(total=len(tasks), unit="scene", disable=not tasks or not sys.stderr.isatty(), file=sys.stderr)
    if scheduler is not None:
        for outcome in _on_cluster(tasks, work, scheduler):
            yield outcome
            bar.update()
    elif jobs <= 1:
        for task in tasks:
            yield work(task)
            bar.update()
    else:
        import multiprocessing

        setup = {"initializer": warm_up, "initargs": (solver,)} if solver is not None else {}
        with multiprocessing.get_context("spawn").Pool(jobs, **setup) as pool:  # type: ignore[arg-type]
            for outcome in pool.imap(work, tasks, chunksize=4):
                yield outcome
                bar.update()
    bar.close()


CONNECT_SECONDS = 30  # to reach a --scheduler before giving up


def _on_cluster(tasks: Sequence[Any], work: Callable[[Any], Any], scheduler: str) -> Iterator[Any]:
    """The tasks on a dask.distributed cluster (its workers need planc installed)."""
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise UsageError("--scheduler needs dask.distributed: pip install 'planc[dask]'") from None
    try:
        client = Client(scheduler, timeout=CONNECT_SECONDS)  # type: ignore[no-untyped-call]
    except (OSError, TimeoutError, ValueError) as exc:
        raise UsageError(f"--scheduler {scheduler}: cannot connect: {exc}") from None
    with client:
        futures = client.map(work, list(tasks), pure=False)
        for future in as_completed(futures):  # type: ignore[no-untyped-call]
            yield future.result()


def write_csv(path: str, rows: list[dict[str, str]], columns: list[str] = COLUMNS) -> None:
    """Write through a temporary file, so an interrupted run leaves the last good table."""
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)
    os.replace(tmp, path)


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
