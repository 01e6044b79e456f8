"""planc as a Python library: load a scene, plan a path (or prove there is none), compile
a scene to SMT-LIB2.  The command line is built on these functions.

What only minimising, smoothing or benchmark files need (the decider, the optimiser, the
smoother, the grid planner) is imported where it is used, so `planc --solve` starts
without them (`benchmarks/startup.py` counts the start-up).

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

from .errors import GridTooLarge, SolverError, SolverUnavailable, UsageError
from .numbers import json_number
from .planner.runner import Result, checked_path, presolved, run, run_all
from .scene.load import checked, read_scene, scene_from_mapping
from .scene.model import Scene
from .smt.compile import emit
from .smt.encode import SHARED, EncodeOptions, declared_logic
from .smt.printer import BenchmarkInfo
from .solvers.answer import parse_answer
from .solvers.base import Adapter, Job
from .solvers.process import check_command
from .solvers.registry import ALL, command_solver, default_solver, get_solver, has_incremental, installed
from .version import __version__

SceneLike = Scene | str | os.PathLike[str] | Mapping[str, Any]
STRATEGIES = ("auto", "full", "lazy")
ENCODINGS = ("auto", "shared", "paper", "stair")  # auto: stair for planar scenes, else shared


def chosen_options(scene: Scene, options: EncodeOptions) -> EncodeOptions:
    """`options` with the encoding `auto` resolved for `scene` (stair where it is planar:
    2.7-4x faster to solve on maps, BENCHMARKS.md Decisions; shared in 3D); a `UsageError`
    for the stair encoding in 3D."""
    if options.encoding == "auto":
        return options._replace(encoding="stair" if scene.dim == 2 else "shared")
    if options.encoding == "stair" and scene.dim != 2:
        raise UsageError(f"the stair encoding is for planar scenes; this one is {scene.dim}D")
    return options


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
    explain: bool = False,
    timeout: float | None = None,
    memory: int | None = None,
    encoding: str = "auto",
    presolve: bool = True,
) -> Result:
    """Plan a path for `scene` (a `Scene`, a file path or a mapping) and check it.

    `segments`, `clearance`, `max_length` override the scene's N, d and L.  `solver` names
    the solver (see `solver_for`; "all" asks every installed one and fails when they
    disagree).  `minimize`: "segments", "length" or both in order, each optimum proved by
    an unsat answer just below it (`minimize_mode`: "incremental", the default where the
    solver has one, or "fresh").  `smooth`: turns as arcs, reported in `Result.smooth`.
    `explain`: an unsat result also names an irreducible set of blocking obstacles,
    checked by a second method (`Result.blocking`, `planner.explain`).
    `timeout` bounds each solver call, `memory` (MB) a solver binary's address space.
    `encoding`: "shared", "paper", "stair" (planar scenes) or "auto" (stair where planar,
    else shared; the result's `extra["encoding"]` says which ran).
    `presolve=False` always asks the solver.  The result's `time["total"]` is the whole
    call, every solve of a minimisation included."""
    t0 = time.perf_counter()
    _check_limits(timeout, memory)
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
        incremental=solver_cmd is None and minimize_mode != "fresh", started=t0, strategy=strategy,
        explain=explain,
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
    strategy: str = "auto",
    explain: bool = False,
) -> Result:
    """`plan` for a scene planc's loader returned and a solver `solver_for` returned
    (None: every installed solver): what the command line runs."""
    t0 = time.perf_counter() if started is None else started
    if explain and adapter is None:
        raise UsageError("--explain works with one solver, not all")
    options = chosen_options(scene, options)
    lazy = _lazy(scene, adapter, strategy, options, incremental)
    if adapter is None:
        result = run_all(scene, installed(), timeout, options, presolve)
    elif goals:
        result = _minimized(scene, goals, adapter, options, timeout, incremental, lazy)
    elif lazy:
        from .planner.lazy import solve_lazy

        answered = presolved(scene, adapter, direct=presolve) if presolve else None
        result = answered or solve_lazy(scene, adapter.name, timeout, options=options)
    else:
        result = run(scene, adapter, Job(scene, options), timeout, presolve, direct=presolve)
        if adapter.uses_smt and result.presolve is None:
            result.extra["strategy"] = "full"
    if "strategy" in result.extra or (adapter is None and result.presolve is None):  # SMT solvers ran
        result.extra["encoding"] = options.encoding
    if explain and result.status == "unsat":
        assert adapter is not None
        _explained(result, scene, adapter, options, timeout, incremental)
    if smooth and result.path is not None:
        from .planner.smooth import smooth as smooth_path

        result.extra["smooth"] = smooth_path(scene, result.path).to_dict(json_number)
    result.domain = scene.domain
    result.times["total"] = time.perf_counter() - t0
    return result


def _explained(
    result: Result,
    scene: Scene,
    adapter: Adapter,
    options: EncodeOptions,
    timeout: float | None,
    incremental: bool,
) -> None:
    """`blocking` and `explain` added to an unsat result (see `planner.explain`)."""
    from .planner.explain import explain

    t0 = time.perf_counter()
    # not from a lazy solve's active set (`result.support`): grown afresh by hits alone, the
    # sets came 1.5-2.0x sooner, and smaller on two scenes of three (benchmarks/records/explain.md)
    found = explain(scene, adapter, incremental=incremental, timeout=timeout, options=options)
    if found is None:
        raise SolverError(
            f"{result.solver} found no path, but a search for why found one that clears every obstacle"
        )
    result.extra.update(found)
    result.times["explain"] = time.perf_counter() - t0


LAZY_FROM = 400  # obstacles from which `auto` is lazy: a first guess, not measured yet


def _lazy(
    scene: Scene, adapter: Adapter | None, strategy: str, options: EncodeOptions, incremental: bool
) -> bool:
    """Whether the lazy strategy runs: asked for, or `auto` on a scene with many
    obstacles and a solver with an incremental form (the lazy strategy's need)."""
    if strategy == "full" or adapter is None:
        if strategy == "lazy":
            raise UsageError("--strategy lazy works with one solver, not all")
        return False
    able = adapter.uses_smt and incremental and options.encoding != "paper" and has_incremental(adapter.name)
    if strategy == "lazy" and not able:
        raise UsageError(
            f"--strategy lazy needs one solver with an incremental form (yices, z3, cvc5, yices-lib), "
            f"the shared or stair encoding and no --minimize-mode fresh; {adapter.name} here has not"
        )
    return able and (strategy == "lazy" or len(scene.obstacles) >= LAZY_FROM)


def _check_limits(timeout: object, memory: object) -> None:
    """A timeout is a positive, finite number of seconds; memory a whole number of MB >= 1."""
    if timeout is not None:
        number = isinstance(timeout, (int, float)) and not isinstance(timeout, bool)
        if not (number and 0 < timeout < float("inf")):  # type: ignore[operator]
            raise UsageError(f"timeout must be a positive number of seconds, got {timeout!r}")
    if memory is not None and (isinstance(memory, bool) or not isinstance(memory, int) or memory < 1):
        raise UsageError(f"memory must be a whole number of megabytes, at least 1, got {memory!r}")


def _goals(minimize: str | Sequence[str] | None) -> list[str]:
    if minimize is None:
        return []
    from .planner.optimize import parse_goals

    return parse_goals(minimize if isinstance(minimize, str) else ",".join(minimize))


def _options(
    encoding: str, strategy: str, mode: str | None, goals: list[str], solver: object
) -> EncodeOptions:
    if strategy not in STRATEGIES:
        raise UsageError(f"strategy {strategy!r}: choose {', '.join(STRATEGIES)}")
    if mode is not None and mode not in ("incremental", "fresh"):
        raise UsageError(f"minimize mode {mode!r}: choose incremental or fresh")
    if mode is not None and not goals:
        raise UsageError("a minimize mode needs minimize")
    if goals and isinstance(solver, str) and solver.lower() == ALL:
        raise UsageError("minimize works with one solver, not all")
    if encoding not in ENCODINGS:
        raise UsageError(f"encoding {encoding!r}: choose {', '.join(ENCODINGS)}")
    return EncodeOptions(encoding)


def _minimized(
    scene: Scene,
    goals: list[str],
    adapter: Adapter,
    options: EncodeOptions,
    timeout: float | None,
    incremental: bool,
    lazy: bool = False,
) -> Result:
    """The optimum for `goals`, by one incremental solver where it has one (and the
    shared or stair encoding; with `lazy`, its obstacles loaded as paths hit them), else
    by fresh solves; the times of every solve summed."""
    from .planner.decider import Decider
    from .planner.optimize import minimize as minimize_goals

    spent = {"compile": 0.0, "solve": 0.0}

    def counted(result: Result) -> Result:
        for key in spent:
            spent[key] += result.times.get(key, 0.0)
        return result

    def fresh(variant: Scene) -> Result:
        return counted(run(variant, adapter, Job(variant, options), timeout))

    t0 = time.perf_counter()
    decider = None
    if incremental and options.encoding != "paper" and has_incremental(adapter.name):
        decider = Decider(scene, goals, adapter.name, timeout, lazy=lazy, options=options)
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
    result.extra["strategy"] = "lazy" if lazy else "full"
    if decider is not None and decider.loader is not None:
        result.extra["lazy"] = decider.loader.report(decider.rounds)
    return result


def compile_scene(
    scene: SceneLike,
    *,
    encoding: str = "shared",
    benchmark: bool = False,
    status: str | None = None,
    category: str = "crafted",
    timeout: float | None = 60,
) -> str:
    """The SMT-LIB2 script planc emits for `scene` (`planc SCENE` prints the same;
    `encoding` "auto" is what `plan` solves by default).  With `benchmark`, an SMT-LIB
    benchmark file: `status` as given, else decided by solving (`benchmark_status`);
    `category` crafted, random or industrial."""
    chosen = load_scene(scene)
    options = chosen_options(chosen, _options(encoding, "auto", None, [], None))
    info = benchmark_info(chosen, status, category, timeout, options) if benchmark else None
    out = io.StringIO()
    emit(chosen, out, options, info)
    return out.getvalue()


def decode(scene: SceneLike, answer: str, *, encoding: str = "shared", source: str = "answer") -> Result:
    """The result of what a solver printed for `planc SCENE` (sat and the get-value list,
    or unsat), the path checked against the scene, as `plan` gives it.  A missing value,
    an unreadable answer or a path that fails the check is a `SolverError`."""
    chosen = load_scene(scene)
    options = chosen_options(chosen, _options(encoding, "auto", None, [], None))
    problem = Job(chosen, options).problem
    found = parse_answer(source, answer, "", 0, problem.names())
    path = checked_path(chosen, source, problem, found)
    result = Result(found.status, "decode", declared_logic(chosen), path)
    result.domain = chosen.domain
    return result


STATUSES = ("sat", "unsat", "unknown")
CATEGORIES = ("crafted", "random", "industrial")
STATUS_SOLVERS = ("yices", "z3")  # two SMT solvers must agree; the grid planner too where cheap


def benchmark_info(
    scene: Scene,
    status: str | None,
    category: str,
    timeout: float | None = 60,
    options: EncodeOptions = SHARED,
) -> BenchmarkInfo:
    """The header of `scene`'s benchmark file; its status decided by solving unless given."""
    if category not in CATEGORIES:
        raise UsageError(f"category {category!r}: choose {', '.join(CATEGORIES)}")
    if status is None:
        status = benchmark_status(scene, timeout, options)[0]
    elif status not in STATUSES:
        raise UsageError(f"status {status!r}: choose {', '.join(STATUSES)}")
    return BenchmarkInfo(status, category, benchmark_source(scene, options.encoding))


def benchmark_status(
    scene: Scene, timeout: float | None = 60, options: EncodeOptions = SHARED
) -> tuple[str, dict[str, float]]:
    """sat or unsat when the SMT solvers of `STATUS_SOLVERS` agree (each on the full
    formula, no presolve; a path is checked) and so does the grid planner where its grid
    is small enough; unknown when one runs out of time.  A disagreement is a
    `SolverError`.  Also each solver's seconds."""
    answers: dict[str, str] = {}
    seconds: dict[str, float] = {}
    job = Job(scene, options)
    for name in STATUS_SOLVERS:
        adapter = get_solver(name)
        if not adapter.available():
            continue
        try:
            result = run(scene, adapter, job, timeout, presolve=False)
        except SolverError as exc:
            if "timed out" not in exc.message:
                raise
            return "unknown", seconds
        answers[name], seconds[name] = result.status, result.times["total"]
    from .solvers.grid import solve_grid

    try:
        answers["grid"] = solve_grid(scene, timeout=timeout).status
    except GridTooLarge:
        pass
    except SolverError:  # the grid planner's own time limit: not a verdict
        pass
    smt = [v for k, v in answers.items() if k != "grid"]
    if len(set(answers.values())) > 1:
        shown = ", ".join(f"{k} {v}" for k, v in answers.items())
        raise SolverError(f"solvers disagree on {scene.name or scene.source}: {shown}")
    if len(answers) < 2 or not smt:
        raise SolverUnavailable("a benchmark's status needs two solvers that agree: install yices and z3")
    return smt[0], seconds


def benchmark_source(scene: Scene, encoding: str = "shared") -> tuple[str, ...]:
    """The benchmark's :source text: who made it, from what (and the encoding, when it is
    not the default one)."""
    import datetime

    size = " x ".join(map(str, scene.space))
    limit = f"L = {scene.max_length}" if scene.max_length is not None else "no length limit"
    return (
        f"Generated by: planc {__version__}",
        f"Generated on: {datetime.date.today():%Y-%m-%d}",
        "Application: motion planning among box obstacles (Hung et al., Motion Planning with SMT)",
        "Target solver: yices, z3, cvc5",
        f"Scene: {scene.name or '(unnamed)'}, {size}, {len(scene.obstacles)} obstacles, "
        f"N = {scene.segments}, d = {scene.clearance}, {limit}",
    ) + ((f"Encoding: {encoding} (README, The encodings)",) if encoding != "shared" else ())
