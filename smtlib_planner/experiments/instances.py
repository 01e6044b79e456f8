"""The paper-style instances: seed `seed` of a `Spec` (Section IV of the paper), solved as
`planc --solve` runs it (`instance`) and again on the full encoding without the presolve
(`solver_only`) when the presolve answered it: the figure to hold against the paper's.
`measure` runs both passes on the task runner; `statistics_of` gives a Table I row.
"""

from __future__ import annotations

import collections
import statistics
import time
from collections.abc import Iterator, Sequence
from typing import NamedTuple

from ..errors import SolverError
from ..planner.runner import run
from ..scene.generate import random_scene
from ..scene.model import Scene
from ..smt.printer import Shapes
from ..solvers.base import Job
from ..solvers.registry import batch_solver
from ..tasks import run_tasks
from . import ompl_log


class Spec(NamedTuple):
    """A row of scenes: W = L = H, M boxes, N segments, clearance d, length limit L."""

    width: int
    obstacles: int
    segments: int
    clearance: int = 1
    max_length: int | None = None


class Task(NamedTuple):
    key: object  # what the outcomes are grouped by (a Table I row, a sweep's point)
    spec: Spec
    seed: int
    solver: str
    timeout: float | None


class Solved(NamedTuple):
    """A task as planc runs it (`instance`) or solver only (`solver_only`, presolved False),
    with the path's segments and L1 length when it found one."""

    key: object
    seed: int
    status: str
    seconds: float
    presolved: bool
    segments: int | None = None
    length: float | None = None


class Outcome(NamedTuple):
    status: str
    seconds: float  # end to end
    presolved: bool
    full: float | None  # solver-only seconds on the full encoding, when presolved


def scene_of(task: Task) -> Scene:
    w, m, n, d, limit = task.spec
    return random_scene((w, w, w), m, n, task.seed, clearance=d, max_length=limit)


# A worker's memo of shape formulas (`printer.Shapes`): the scenes of a Table I row share
# formulas (1)-(3), printed once per worker; the harness owns it, not the library.
SHAPES: Shapes = {}


def instance(task: Task) -> Solved:
    """The task as `planc --solve` runs it, end to end (presolve, compile, solve, check)."""
    adapter, scene = batch_solver(task.solver), scene_of(task)
    t0 = time.perf_counter()
    result = run(scene, adapter, Job(scene, shapes=SHAPES), timeout=task.timeout, direct=True)
    seconds = time.perf_counter() - t0
    length = None if result.length is None else float(result.length)
    return Solved(
        task.key, task.seed, result.status, seconds, result.presolve is not None, result.segments, length
    )


def solver_only(task: Task) -> Solved:
    """The same instance solved on the full encoding, no presolve."""
    adapter, scene = batch_solver(task.solver), scene_of(task)
    t0 = time.perf_counter()
    status = run(scene, adapter, Job(scene, shapes=SHAPES), timeout=task.timeout, presolve=False).status
    return Solved(task.key, task.seed, status, time.perf_counter() - t0, False)


def measure(
    tasks: list[Task],
    jobs: int,
    scheduler: str | None = None,
    clock: dict[str, float] | None = None,
    runs: list[tuple[Task, Solved]] | None = None,
    progress: bool = True,
) -> Iterator[tuple[object, list[Outcome]]]:
    """Every task as planc runs it, then each presolved one again, solver only (two
    passes, so no end-to-end time is taken while another worker's solver-only run holds
    a core); yields each key with its outcomes once both passes are done for it.  The
    wall seconds of each pass go into `clock` ("planc", "solver only"); each task with
    its first pass's outcome into `runs` (for `ompl_log`)."""
    clock = {} if clock is None else clock
    first: dict[tuple[object, int], Solved] = {}
    solver = tasks[0].solver if tasks else None
    t0 = time.perf_counter()
    for done in run_tasks(tasks, instance, jobs=jobs, scheduler=scheduler, solver=solver, progress=progress):
        first[(done.key, done.seed)] = done
    clock["planc"] = time.perf_counter() - t0
    if runs is not None:
        runs.extend((t, first[(t.key, t.seed)]) for t in tasks)
    again = [t for t in tasks if first[(t.key, t.seed)].presolved]
    pending = collections.Counter(t.key for t in again)
    seeds: dict[object, list[int]] = collections.defaultdict(list)
    for task in tasks:
        seeds[task.key].append(task.seed)
    full: dict[tuple[object, int], float] = {}

    def outcomes(key: object) -> list[Outcome]:
        return [Outcome(*first[(key, s)][2:5], full.get((key, s))) for s in seeds[key]]

    for key in seeds:
        if not pending[key]:
            yield key, outcomes(key)
    t1 = time.perf_counter()
    for done in run_tasks(
        again, solver_only, jobs=jobs, scheduler=scheduler, solver=solver, progress=progress
    ):
        planc = first[(done.key, done.seed)]
        if done.status != planc.status:
            raise SolverError(
                f"seed {done.seed} of {done.key}: presolve {planc.status}, solver {done.status}"
            )
        full[(done.key, done.seed)] = done.seconds
        pending[done.key] -= 1
        if not pending[done.key]:
            yield done.key, outcomes(done.key)
    clock["solver only"] = time.perf_counter() - t1


def _mean(values: Sequence[float]) -> float:
    return statistics.mean(values) if values else 0.0


def statistics_of(outcomes: list[Outcome]) -> list[object]:
    """reach count and mean time, unreach count and time, total, presolved; unreach,
    reach and total time on the full encoding (no presolve)."""
    reach = [o.seconds for o in outcomes if o.status == "sat"]
    unreach = [o.seconds for o in outcomes if o.status != "sat"]
    reach_full = [o.seconds if o.full is None else o.full for o in outcomes if o.status == "sat"]
    unreach_full = [o.seconds if o.full is None else o.full for o in outcomes if o.status != "sat"]
    every = [o.seconds for o in outcomes]
    values: list[object] = [len(reach), _mean(reach), len(unreach), _mean(unreach), len(every), _mean(every)]
    full_total = _mean([*reach_full, *unreach_full])
    return [*values, sum(o.presolved for o in outcomes), _mean(unreach_full), _mean(reach_full), full_total]


def cells(columns: list[str], values: list[object]) -> dict[str, str]:
    return {k: (f"{v:.5f}" if isinstance(v, float) else str(v)) for k, v in zip(columns, values, strict=True)}


def ompl_runs(runs: list[tuple[Task, Solved]]) -> list[ompl_log.Run]:
    """The first pass's runs (planc end to end) as OMPL's benchmark log has them."""
    out = []
    for task, done in runs:
        w, m, n, d, limit = task.spec
        instance = (w, m, n, d, limit, task.seed)
        out.append(
            ompl_log.Run(done.seconds, ompl_log.status_of(done.status), done.segments, done.length, instance)
        )
    return out
