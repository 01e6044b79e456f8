"""OMPL's benchmark log format, so planc's runs sit beside OMPL's planners in Planner Arena.

`ompl_benchmark_statistics.py` (the `ompl` wheel: `ompl._benchmark_statistics`) reads
these files into the SQLite database that Planner Arena shows.  One experiment per
command, one planner per solver (or peer), one run per instance; a proved `unsat` is
OMPL's `INFEASIBLE` status, which no sampling-based planner can give.
"""

from __future__ import annotations

import datetime
import os
import platform
import socket
from collections.abc import Mapping, Sequence
from typing import NamedTuple

from ..version import __version__

# ompl::base::PlannerStatus, in its order (the values are the indices)
STATUS = (
    "Unknown status",
    "Invalid start",
    "Invalid goal",
    "Unrecognized goal type",
    "Timeout",
    "Approximate solution",
    "Exact solution",
    "Crash",
    "Abort",
    "Infeasible",
)
TIMEOUT, APPROXIMATE, EXACT, ABORT, INFEASIBLE = 4, 5, 6, 8, 9
# the measured properties of a run (OMPL's own names first), and the instance's parameters
PROPERTIES = (
    ("time", "REAL"),
    ("solved", "BOOLEAN"),
    ("status", "ENUM"),
    ("solution segments", "INTEGER"),
    ("solution length", "REAL"),
    ("W", "INTEGER"),
    ("M", "INTEGER"),
    ("N", "INTEGER"),
    ("d", "INTEGER"),
    ("L", "INTEGER"),
    ("seed", "INTEGER"),
)


class Run(NamedTuple):
    """One instance solved by one planner: seconds, the outcome, and the instance."""

    time: float
    status: int  # an index of STATUS
    segments: int | None = None
    length: float | None = None
    instance: tuple[int | None, ...] = ()  # W, M, N, d, L, seed

    @property
    def solved(self) -> bool:
        return self.status == EXACT


def status_of(planc_status: str) -> int:
    """planc's answer as OMPL's status: a path is exact, a proof is infeasible."""
    return {"sat": EXACT, "unsat": INFEASIBLE}.get(planc_status, TIMEOUT)


def write_log(
    path: str,
    experiment: str,
    planners: Mapping[str, Sequence[Run]],
    *,
    setup: str,
    time_limit: float,
    total_time: float,
) -> None:
    """Write the log of `experiment` (one word): each planner's runs, in OMPL's format."""
    if not experiment or len(experiment.split()) != 1:
        raise ValueError(f"OMPL's parser reads one word as the experiment's name, not {experiment!r}")
    lines = [f"planc version {__version__}", f"Experiment {experiment}"]
    lines += [
        f"Running on {socket.gethostname()}",
        f"Starting at {datetime.datetime.now():%Y-%m-%d %H:%M:%S}",
    ]
    lines += [
        "<<<|",
        *setup.splitlines(),
        "|>>>",
        "<<<|",
        f"{platform.platform()}, {os.cpu_count()} cores",
        "|>>>",
    ]
    counts = {len(runs) for runs in planners.values()}
    lines += ["0 is the random seed", f"{time_limit:g} seconds per run", "0 MB per run"]
    if len(counts) == 1:
        lines.append(f"{counts.pop()} runs per planner")
    lines += [
        f"{total_time:.6f} seconds spent to collect the data",
        "1 enum types",
        "|".join(("status", *STATUS)),
    ]
    lines.append(f"{len(planners)} planners")
    for name, runs in planners.items():
        lines += [name, "0 common properties", f"{len(PROPERTIES)} properties for each run"]
        lines += [f"{prop} {kind}" for prop, kind in PROPERTIES]
        lines.append(f"{len(runs)} runs")
        lines += [_values(run) for run in runs]
        lines.append(".")
    from ..files import output

    with output(path) as f:
        f.write("\n".join(lines) + "\n")


def _values(run: Run) -> str:
    """One run's line: every value followed by "; " (empty for none), as OMPL writes it."""
    values: list[object] = [f"{run.time:.6f}", int(run.solved), run.status, run.segments, run.length]
    values += list(run.instance) + [None] * (len(PROPERTIES) - 5 - len(run.instance))
    return "".join(f"{'' if v is None else v}; " for v in values)
