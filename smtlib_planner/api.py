"""planc as a Python library: load a scene, plan a path (or prove there is none), compile
a scene to SMT-LIB2.  The command line is built on these functions.

Nothing here prints or exits: bad input raises `SceneError` (or `UsageError` for a bad
argument), a failing solver `SolverError`, all of them `PlancError`s.  A call changes no
module state that another call could see, so calls may run in several threads at once
(each solver binary runs in its own process; yices' in-process library is serialised).
"""

from __future__ import annotations

import io
import os
import time
from collections.abc import Mapping, Sequence
from typing import Any

from .errors import SolverUnavailable, UsageError
from .numbers import json_number
from .planner.decider import Decider
from .planner.optimize import minimize as minimize_goals
from .planner.optimize import parse_goals
from .planner.runner import Result, run, run_all
from .planner.smooth import smooth as smooth_path
from .scene.load import checked, read_scene, scene_from_mapping
from .scene.model import Scene
from .smt.compile import emit
from .smt.encode import EncodeOptions
from .solvers.base import Adapter, Job
from .solvers.process import check_command
from .solvers.registry import ALL, command_solver, default_solver, get_solver, has_incremental, installed

SceneLike = Scene | str | os.PathLike[str] | Mapping[str, Any]
STRATEGIES = ("auto", "full")


def load_scene(source: SceneLike) -> Scene:
    """A validated scene from a scene file (a path; "-" reads stdin), a mapping of the
    file's fields, or a `Scene` built in code (checked like a file)."""
    if isinstance(source, Scene):
        return checked(source)
    if isinstance(source, Mapping):
        return scene_from_mapping(source)
    if isinstance(source, (str, os.PathLike)):
        return read_scene(os.fspath(source))
    raise UsageError(f"a scene is a Scene, a file path or a mapping, not {type(source).__name__}")


def solver_for(
    solver: str | Adapter | None = None, solver_cmd: str | None = None, memory: int | None = None
) -> Adapter | None:
    """The solver a plan asks, checked to be installed (`SolverUnavailable` otherwise):
    a registry name (default: the fastest installed), a command line of any SMT-LIB2
    binary, or an adapter.  None for "all" (every installed solver, compared)."""
    if solver is not None and solver_cmd is not None:
        raise UsageError("give a solver or a solver command, not both")
    if solver_cmd is not None:
        command = command_solver(solver_cmd, memory_mb=memory)
        check_command(command.name, command.argv)
        return command
    if solver is None:
        return default_solver(memory_mb=memory)
    if not isinstance(solver, str):
        return solver
    if solver.lower() == ALL:
        return None
    adapter = get_solver(solver, memory_mb=memory)
    if not adapter.available():
        raise SolverUnavailable(f"solver {adapter.name} is not installed")
    return adapter


def plan(
    scene: SceneLike,
    *,
    solver: str | Adapter | None = None,
    solver_cmd: str | None = None,
    segments: int | None = None,
    clearance: Any = None,
    max_length: Any = None,
    minimize: str | Sequence[str] | None = None,
    minimize_mode: str | None = None,
    smooth: bool = False,
    strategy: str = "auto",
    timeout: float | None = None,
    memory: int | None = None,
    encoding: str = "shared",
    presolve: bool = True,
) -> Result:
    """Plan a path for `scene` (a `Scene`, a file path or a mapping) and check it.

    `segments`, `clearance`, `max_length` override the scene's N, d and L.  `solver` names
    the solver (see `solver_for`; "all" asks every installed one and fails when they
    disagree).  `minimize`: "segments", "length" or both in order, each optimum proved by
    an unsat answer just below it (`minimize_mode`: "incremental", the default where the
    solver has one, or "fresh").  `smooth`: turns as arcs, reported in `Result.smooth`.
    `timeout` bounds each solver call, `memory` (MB) a solver binary's address space.
    `presolve=False` always asks the solver.  The result's `time["total"]` is the whole
    call, every solve of a minimisation included."""
    t0 = time.perf_counter()
    goals = _goals(minimize)
    options = _options(encoding, strategy, minimize_mode, goals, solver)
    adapter = solver_for(solver, solver_cmd, memory)  # a named solver is checked before anything else
    chosen = load_scene(scene)
    limits = {"segments": segments, "clearance": clearance, "max_length": max_length}
    changes = {k: v for k, v in limits.items() if v is not None}
    if changes:
        chosen = checked(chosen, **changes)
    return plan_loaded(
        chosen, adapter, goals, options, timeout=timeout, smooth=smooth, presolve=presolve,
        incremental=solver_cmd is None and minimize_mode != "fresh", started=t0,
    )  # fmt: skip


def plan_loaded(
    scene: Scene,
    adapter: Adapter | None,
    goals: list[str],
    options: EncodeOptions,
    *,
    timeout: float | None = None,
    smooth: bool = False,
    presolve: bool = True,
    incremental: bool = True,
    started: float | None = None,
) -> Result:
    """`plan` for a scene planc's loader returned and a solver `solver_for` returned
    (None: every installed solver): what the command line runs."""
    t0 = time.perf_counter() if started is None else started
    if adapter is None:
        result = run_all(scene, installed(), timeout, options, presolve)
    elif goals:
        result = _minimized(scene, goals, adapter, options, timeout, incremental)
    else:
        result = run(scene, adapter, Job(scene, options), timeout, presolve, direct=presolve)
    if smooth and result.path is not None:
        result.extra["smooth"] = smooth_path(scene, result.path).to_dict(json_number)
    result.domain = scene.domain
    result.times["total"] = time.perf_counter() - t0
    return result


def _goals(minimize: str | Sequence[str] | None) -> list[str]:
    if minimize is None:
        return []
    return parse_goals(minimize if isinstance(minimize, str) else ",".join(minimize))


def _options(
    encoding: str, strategy: str, mode: str | None, goals: list[str], solver: object
) -> EncodeOptions:
    if strategy not in STRATEGIES:
        hint = "; the lazy strategy is not built yet" if strategy == "lazy" else ""
        raise UsageError(f"strategy {strategy!r}: choose {' or '.join(STRATEGIES)}{hint}")
    if mode is not None and mode not in ("incremental", "fresh"):
        raise UsageError(f"minimize mode {mode!r}: choose incremental or fresh")
    if mode is not None and not goals:
        raise UsageError("a minimize mode needs minimize")
    if goals and isinstance(solver, str) and solver.lower() == ALL:
        raise UsageError("minimize works with one solver, not all")
    if encoding not in ("shared", "paper"):
        raise UsageError(f"encoding {encoding!r}: choose shared or paper")
    return EncodeOptions(encoding)


def _minimized(
    scene: Scene,
    goals: list[str],
    adapter: Adapter,
    options: EncodeOptions,
    timeout: float | None,
    incremental: bool,
) -> Result:
    """The optimum for `goals`, by one incremental solver where it has one (and the
    shared encoding), else by fresh solves; the times of every solve summed."""
    spent = {"compile": 0.0, "solve": 0.0}

    def counted(result: Result) -> Result:
        for key in spent:
            spent[key] += result.times.get(key, 0.0)
        return result

    def fresh(variant: Scene) -> Result:
        return counted(run(variant, adapter, Job(variant, options), timeout))

    t0 = time.perf_counter()
    decider = None
    if incremental and options.encoding == "shared" and has_incremental(adapter.name):
        decider = Decider(scene, goals, adapter.name, timeout)
        spent["compile"] += decider.job.compile_seconds  # the base formula, built once
    try:
        decide = (lambda variant: counted(decider(variant))) if decider is not None else fresh
        result = minimize_goals(scene, goals, decide)
    finally:
        if decider is not None:
            decider.close()
    result.times.update(spent)
    if "minimize" in result.extra:
        result.extra["minimize"]["seconds"] = round(time.perf_counter() - t0, 6)
        result.extra["minimize"]["mode"] = "incremental" if decider is not None else "fresh"
    return result


def compile_scene(scene: SceneLike, *, encoding: str = "shared", benchmark: bool = False) -> str:
    """The SMT-LIB2 script planc emits for `scene` (`planc SCENE` prints the same)."""
    if benchmark:
        raise UsageError("SMT-LIB benchmark files (benchmark=True) are not built yet")
    out = io.StringIO()
    emit(load_scene(scene), out, _options(encoding, "auto", None, [], None))
    return out.getvalue()
