"""`planc bench peers`: planc beside what a user might pick instead, on the same scenes.

Per Table I row and seed: planc (yices, a proof either way), the exact grid planner
(no SMT), and OMPL's RRTConnect with a time budget (when the ompl extra is installed).
RRTConnect plans straight segments in any direction with no limit on their number, so
it may find a path where planc proves none within N axis-parallel segments (counted
apart), and when it finds nothing it has proved nothing: the budget is what it spends.

Output: DIR/peers.csv and DIR/peers.md.
"""

from __future__ import annotations

import csv
import itertools
import math
import statistics
import time
from typing import Any, NamedTuple

from ..errors import GridTooLarge, SolverError
from ..files import Ledger, folder_output
from ..planner.path import length as path_length
from ..planner.runner import run
from ..scene.generate import random_scene
from ..scene.paper import Row
from ..solvers.grid import solve_grid
from ..solvers.registry import batch_solver
from ..tasks import run_tasks
from . import ompl_peer
from .ompl_log import ABORT, APPROXIMATE, EXACT, Run, status_of, write_log

COLUMNS = [
    "W", "M", "N", "seeds", "planc_reach", "planc_time", "grid_time",
    "ompl_found_reach", "ompl_time_found", "ompl_time_missed", "ompl_found_unreach",
    "ompl_invalid", "ompl_segments", "budget",
]  # fmt: skip


class PeerTask(NamedTuple):
    row: Row
    seed: int
    budget: float  # OMPL's seconds per scene
    with_ompl: bool
    solver: str = "yices"  # planc's solver (`--solver`)
    timeout: float | None = None  # on each of planc's solves (`--timeout`): past it, unknown


def peer_instance(task: PeerTask) -> dict[str, Any]:
    (w, m, n), seed, budget, with_ompl, solver, timeout = task
    scene = random_scene((w, w, w), m, n, seed, clearance=1)
    t0 = time.perf_counter()
    try:
        result = run(scene, batch_solver(solver), timeout=timeout)
        status, path = (
            result.status,
            (result.segments, None if result.length is None else float(result.length)),
        )
    except SolverError as exc:
        if "timed out" not in exc.message:
            raise
        status, path = "unknown", (None, None)
    out: dict[str, Any] = {
        "row": (w, m, n),
        "seed": seed,
        "status": status,
        "planc": time.perf_counter() - t0,
        "solver": solver,
    }
    out["planc_path"] = path
    t0 = time.perf_counter()
    try:
        answer = solve_grid(scene)
        if status != "unknown" and answer.status != status:
            raise AssertionError(f"grid and planc disagree on {scene.name}")
        out["grid"] = time.perf_counter() - t0
        out["grid_path"] = (
            (len(answer.path) - 1, float(path_length(answer.path))) if answer.path else (None, None)
        )
    except GridTooLarge:
        out["grid"] = math.nan
    if with_ompl:
        found = ompl_peer.plan(scene, budget, seed=seed + 1)
        out.update(found=found.found, ompl=found.seconds, valid=found.valid, ompl_status=found.status)
        out["segments"] = len(found.path) - 1 if found.path else None
        out["ompl_length"] = (
            sum(math.dist(p, q) for p, q in itertools.pairwise(found.path)) if found.path else None
        )
    return out


def log_runs(outs: list[dict[str, Any]], with_ompl: bool) -> dict[str, list[Run]]:
    """Each instance's outcome per planner, as OMPL's benchmark log has runs."""
    name = f"planc_{outs[0]['solver']}" if outs else "planc_yices"
    planners: dict[str, list[Run]] = {name: [], "grid": []}
    if with_ompl:
        planners["geometric_RRTConnect"] = []
    for o in outs:
        (w, m, n), seed = o["row"], o["seed"]
        instance = (w, m, n, 1, None, seed)
        status = status_of(o["status"])
        segments, length = o["planc_path"]
        planners[name].append(Run(o["planc"], status, segments, length, instance))
        grid = status if not math.isnan(o["grid"]) else ABORT
        segments, length = o.get("grid_path", (None, None))
        planners["grid"].append(Run(o["grid"], grid, segments, length, instance))
        if with_ompl:
            found = (EXACT if o["valid"] else APPROXIMATE) if o["found"] else o["ompl_status"]
            planners["geometric_RRTConnect"].append(
                Run(o["ompl"], found, o["segments"], o["ompl_length"], instance)
            )
    return planners


def _mean(values: list[float]) -> float:
    values = [v for v in values if not math.isnan(v)]
    return statistics.mean(values) if values else math.nan


def summarise(row: Row, outs: list[dict[str, Any]], budget: float, with_ompl: bool) -> dict[str, str]:
    reach = [o for o in outs if o["status"] == "sat"]
    values: dict[str, Any] = {
        "W": row[0], "M": row[1], "N": row[2], "seeds": len(outs), "planc_reach": len(reach),
        "planc_time": _mean([o["planc"] for o in outs]), "grid_time": _mean([o["grid"] for o in outs]),
    }  # fmt: skip
    if with_ompl:
        found = [o for o in outs if o["found"]]
        values.update(
            ompl_found_reach=sum(1 for o in reach if o["found"]),
            ompl_time_found=_mean([o["ompl"] for o in found]),
            ompl_time_missed=_mean([o["ompl"] for o in outs if not o["found"]]),
            ompl_found_unreach=sum(1 for o in found if o["status"] != "sat"),
            ompl_invalid=sum(1 for o in found if not o["valid"]),
            ompl_segments=_mean([float(o["segments"]) for o in found]),
            budget=budget,
        )
    return {k: (f"{v:.5f}" if isinstance(v, float) else str(v)) for k, v in values.items()}


def peers(
    rows: list[Row],
    out_dir: str,
    *,
    seeds: int = 100,
    budget: float = 1.0,
    jobs: int = 1,
    scheduler: str | None = None,
    progress: bool = True,
    ompl_log: str | None = None,
    solver: str = "yices",
    timeout: float | None = None,
) -> list[dict[str, str]]:
    """planc (with `solver`, each solve bounded by `timeout`: past it, unknown), the grid
    planner and RRTConnect on the same scenes: DIR/peers.csv and .md, and with `ompl_log`
    every run of the three in OMPL's benchmark log format."""
    ledger = Ledger(out_dir)
    for written in ("peers.csv", "peers.md"):
        ledger.claim(written)  # before any work: a user's own peers.csv is not planc's to replace
    with_ompl = ompl_peer.available()
    tasks = [PeerTask(r, seed, budget, with_ompl, solver, timeout) for r in rows for seed in range(seeds)]
    outs: dict[Row, list[dict[str, Any]]] = {r: [] for r in rows}
    t0 = time.perf_counter()
    for out in run_tasks(tasks, peer_instance, jobs=jobs, scheduler=scheduler, progress=progress):
        outs[out["row"]].append(out)
    if ompl_log is not None:
        every = [o for r in rows for o in sorted(outs[r], key=lambda o: o["seed"])]
        shown = ",".join(f"{w}:{m}:{n}" for w, m, n in rows)
        setup = f"planc bench peers: Table I rows (W:M:N) {shown}, {seeds} seeds, RRTConnect {budget:g} s"
        planners = log_runs(every, with_ompl)
        write_log(
            ompl_log,
            "planc-peers",
            planners,
            setup=setup,
            time_limit=budget,
            total_time=time.perf_counter() - t0,
        )
    results = [summarise(r, outs[r], budget, with_ompl) for r in rows]
    with folder_output(ledger, "peers.csv", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, restval="")
        writer.writeheader()
        writer.writerows(results)
    with folder_output(ledger, "peers.md") as f:
        f.write(markdown(results, with_ompl))
    return results


def markdown(results: list[dict[str, str]], with_ompl: bool) -> str:
    head = "| W=L=H | M | N | planc reachable (proved) | planc s | grid s |"
    rule = "|---|---|---|---|---|---|"
    if with_ompl:
        head += " RRTConnect found / reachable | s when found | s when not |"
        head += " found where planc proves none within N |"
        rule += "---|---|---|---|"
    lines = [head, rule]
    for r in results:
        cells = [
            r["W"],
            r["M"],
            r["N"],
            f"{r['planc_reach']}/{r['seeds']}",
            _s(r["planc_time"]),
            _s(r["grid_time"]),
        ]
        if with_ompl:
            invalid = f" ({r['ompl_invalid']} failed the exact check)" if r["ompl_invalid"] != "0" else ""
            cells += [f"{r['ompl_found_reach']}/{r['planc_reach']}{invalid}", _s(r["ompl_time_found"])]
            cells += [_s(r["ompl_time_missed"]), r["ompl_found_unreach"]]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _s(text: str) -> str:
    value = float(text)
    return "-" if math.isnan(value) else f"{value:.4f}"
