"""`planc bench sweep-n | sweep-d | sweep-length`: the paper's Figures 3-10.

The same seeded scenes as Table I (the obstacles depend on the row and seed only), with
one parameter swept: N = 2..20 (Figs 3-6, three rows), d = 1..20 (Figs 7-8) or
L = 10..480 (Figs 9-10).  Each sweep writes DIR/NAME.csv and DIR/NAME.png, a figure
shaped like the paper's: reachable count, then mean time per instance.
"""

from __future__ import annotations

import os
import time
from typing import NamedTuple

from ..files import Ledger
from ..tasks import write_csv
from .instances import Outcome, Solved, Spec, Task, cells, measure, ompl_runs, statistics_of
from .ompl_log import write_log


class Sweep(NamedTuple):
    name: str
    rows: tuple[tuple[int, int, int], ...]  # W (= L = H), M, N when N is not swept
    param: str  # "N", "d" or "L"
    values: tuple[int, ...]
    figures: str


SWEEPS = {
    "sweep-n": Sweep(
        "sweep-n", ((80, 32, 0), (160, 8, 0), (40, 32, 0)), "N", tuple(range(2, 21)), "Figs 3-6"
    ),
    "sweep-d": Sweep("sweep-d", ((160, 8, 10),), "d", tuple(range(1, 21)), "Figs 7-8"),
    "sweep-length": Sweep("sweep-length", ((160, 8, 10),), "L", tuple(range(10, 481, 10)), "Figs 9-10"),
}
COLUMNS = [
    "W", "M", "param", "value", "reach_count", "reach_time", "unreach_count", "unreach_time",
    "total_count", "total_time", "presolved", "unreach_time_full", "reach_time_full",
    "total_time_full", "solver", "seeds",
]  # fmt: skip


def _spec(sweep: Sweep, row: tuple[int, int, int], value: int) -> Spec:
    w, m, n = row
    if sweep.param == "N":
        return Spec(w, m, value)
    if sweep.param == "d":
        return Spec(w, m, n, clearance=value)
    return Spec(w, m, n, max_length=value)


def run_sweep(
    sweep: Sweep,
    out_dir: str,
    *,
    solver: str,
    seeds: int = 100,
    jobs: int = 1,
    timeout: float | None = None,
    scheduler: str | None = None,
    progress: bool = True,
    ompl_log: str | None = None,
) -> str:
    """Run the sweep; returns the CSV path (the PNG lies beside it).  With `ompl_log`,
    every instance also in OMPL's benchmark log format."""
    ledger = Ledger(out_dir)
    for written in (f"{sweep.name}.csv", f"{sweep.name}.png"):
        ledger.claim(written)  # before any work: a user's own file there is not planc's to replace
    keys = [(row, value) for row in sweep.rows for value in sweep.values]
    tasks = [
        Task((row, value), _spec(sweep, row, value), seed, solver, timeout)
        for row, value in keys
        for seed in range(seeds)
    ]
    runs: list[tuple[Task, Solved]] = []
    t0 = time.perf_counter()
    outcomes: dict[object, list[Outcome]] = dict(measure(tasks, jobs, scheduler, None, runs, progress))
    if ompl_log is not None:
        setup = f"planc bench {sweep.name}: {sweep.figures} of the paper, {sweep.param} swept"
        planners = {f"planc_{solver}": ompl_runs(runs)}
        total = time.perf_counter() - t0
        write_log(
            ompl_log, f"planc-{sweep.name}", planners, setup=setup, time_limit=timeout or 0, total_time=total
        )
    table = []
    for (w, m, _), value in keys:
        values = [w, m, sweep.param, value, *statistics_of(outcomes[((w, m, _), value)]), solver, seeds]
        table.append(cells(COLUMNS, values))
    os.makedirs(out_dir, exist_ok=True)
    csv_path = os.path.join(out_dir, f"{sweep.name}.csv")
    write_csv(csv_path, table, COLUMNS, ledger)
    plot_sweep(sweep, table, os.path.join(out_dir, f"{sweep.name}.png"))
    ledger.record(f"{sweep.name}.png")
    return csv_path


def plot_sweep(sweep: Sweep, table: list[dict[str, str]], path: str) -> None:
    """Reachable count and mean times against the swept parameter, a colour per row:
    solid (dotted, dash-dotted) lines the solver alone on the full encoding (the paper's
    measure), dashed planc end to end with its presolve."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    Curve = tuple[str, str, str]  # column, line style, label
    panels: list[tuple[str, list[Curve]]] = [("reachable benchmarks", [("reach_count", "-", "")])]
    if sweep.param == "N":
        panels += [
            ("time, reachable (s)", [("reach_time_full", "-", ""), ("reach_time", "--", " end to end")]),
            ("time, unreachable (s)", [("unreach_time_full", "-", "")]),
            ("time, all (s)", [("total_time_full", "-", ""), ("total_time", "--", " end to end")]),
        ]
    else:
        curves = [("total_time_full", "-", ": all"), ("reach_time_full", ":", ": reachable")]
        curves += [("unreach_time_full", "-.", ": unreachable"), ("total_time", "--", ": all, end to end")]
        panels += [("time (s)", curves)]
    from matplotlib.ticker import MaxNLocator

    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.6), squeeze=False)
    palette = plt.get_cmap("tab10" if len(sweep.rows) <= 10 else "tab20")  # a colour per row
    for ax, (label, panel) in zip(axes[0], panels, strict=True):
        for colour, row in enumerate(sweep.rows):
            mine = [r for r in table if (int(r["W"]), int(r["M"])) == row[:2]]
            xs = [int(r["value"]) for r in mine]
            for column, style, suffix in panel:
                ys = [float(r[column]) for r in mine]
                name = f"{row[0]}^3, M={row[1]}{suffix}"
                ax.plot(xs, ys, linestyle=style, color=palette(colour % palette.N), marker="o", markersize=2,
                        label=name)  # fmt: skip
        ax.set_xlabel(
            {"N": "path segments N", "d": "minimum separation d", "L": "path length L"}[sweep.param]
        )
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))  # N, d and L are whole numbers
        if label == "reachable benchmarks":  # a count: whole, from 0, at least up to 1
            ax.yaxis.set_major_locator(MaxNLocator(integer=True))
            ax.set_ylim(0, max(1.0, ax.get_ylim()[1]))
        else:
            ax.set_ylim(bottom=0)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    title = f"planc {sweep.name} ({sweep.figures} of the paper), solver {table[0]['solver']}"
    fig.suptitle(title + ": dashed end to end, the others solver only")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
