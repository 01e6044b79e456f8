"""planc as a Python library: load a scene, plan a path (or prove there is none), compile
a scene to SMT-LIB2.  The command line is built on these functions.

What only minimising, smoothing or benchmark files need (the decider, the optimiser, the
smoother, the grid planner) is imported where it is used, so `planc --solve` starts
without them (`benchmarks/startup.py` counts the start-up).

Nothing here prints or exits: bad input raises `SceneError` (or `UsageError` for a bad
argument), a failing solver `SolverError`, all of them `PlancError`s.  A call changes no
module state that another call could see (the module-level caches are memos of pure
functions: the shape formulas of a layout, the last scene's zones), so calls may run in
several threads at once (each solver binary runs in its own process; yices' in-process
library is serialised, `process.YICES_LOCK`).
"""

from __future__ import annotations

import io
import math
import os
import time
from collections.abc import Mapping, Sequence
from typing import IO, TYPE_CHECKING, Any, NamedTuple

from .choices import CATEGORIES, ENCODINGS, STATUSES
from .errors import GridTooLarge, SolverError, SolverUnavailable, UsageError
from .files import one_run
from .planner.runner import Result, checked_path, confirmed_unsat, run
from .scene.load import checked, read_scene, scene_from_mapping
from .scene.model import Scene
from .smt.compile import emit, emit_file
from .smt.encode import ENCODING, SHARED, EncodeOptions, declared_logic, resolve_encoding
from .smt.printer import BenchmarkInfo
from .solvers.answer import parse_answer
from .solvers.base import Adapter, Job
from .solvers.process import check_command
from .solvers.registry import ALL, command_solver, default_solver, get_solver

if TYPE_CHECKING:
    from .planner.options import PlanOptions

SceneLike = Scene | str | os.PathLike[str] | Mapping[str, Any]


def chosen_options(scene: Scene, options: EncodeOptions) -> EncodeOptions:
    """`options` with the encoding `auto` resolved for `scene` (`encode.resolve_encoding`)."""
    return options._replace(encoding=resolve_encoding(scene, options.encoding))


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
    solver: str | Adapter | PlanOptions | None = None,
    solver_cmd: str | None = None,
    memory: int | None = None,
) -> Adapter | None:
    """The solver a plan asks, checked to be installed (`SolverUnavailable` otherwise):
    a registry name (default: the fastest installed), a command line of any SMT-LIB2
    binary, or an adapter; or those of a `PlanOptions`.  None for "all" (every installed
    solver, compared)."""
    from .planner.options import PlanOptions  # only where a plan is made

    # the three alone are checked as options are (one rule: not both, memory >= 1)
    given = solver if isinstance(solver, PlanOptions) else PlanOptions(solver, solver_cmd, memory=memory)
    solver, solver_cmd, memory = given.solver, given.solver_cmd, given.memory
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
    max_makespan: Any = None,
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
    `presolve=False` always asks the solver.  A scene with robots (`robots:`) gives a joint
    plan (`Result.robots`, `Result.makespan`; `docs/several-robots.md`): `minimize`
    "makespan", `max_makespan` bounds it.  The result's `time["total"]` is the whole
    call, every solve of a minimisation included.  The options are checked before
    anything runs (`planner.options.PlanOptions`); the plan is `planner.core.solve`."""
    from .planner.options import PlanOptions

    t0 = time.perf_counter()
    options = PlanOptions.make(
        minimize, solver=solver, solver_cmd=solver_cmd, minimize_mode=minimize_mode, smooth=smooth,
        strategy=strategy, explain=explain, timeout=timeout, memory=memory, encoding=encoding,
        presolve=presolve, max_makespan=max_makespan,
    )  # fmt: skip
    adapter = solver_for(options)  # a named solver is checked before anything else
    limits = {"segments": segments, "clearance": clearance, "max_length": max_length}
    changes = {k: v for k, v in limits.items() if v is not None}
    if isinstance(scene, Scene):  # checked once, with the changes (it may leave N to them)
        chosen = checked(scene, **changes)
    elif isinstance(scene, Mapping):
        chosen = scene_from_mapping({**scene, **changes})
    else:
        chosen = load_scene(scene)
        chosen = checked(chosen, **changes) if changes else chosen
    from .planner.core import solve  # the planner's modules: only where a plan is made

    return solve(chosen, options, adapter, started=t0)


def compile_scene(
    scene: SceneLike,
    *,
    encoding: str = "shared",
    benchmark: bool = False,
    status: str | None = None,
    category: str = "crafted",
    timeout: float | None = 60,
    output: str | IO[str] | None = None,
    validated: bool = False,
) -> str:
    """The SMT-LIB2 script planc emits for `scene` (`planc SCENE` prints the same;
    `encoding` "auto" is what `plan` solves by default).  With `benchmark`, an SMT-LIB
    benchmark file: `status` as given, else decided by solving (`benchmark_status`);
    `category` crafted, random or industrial.  Returns the text; with `output` (a path,
    written whole or not at all, or a stream) the text goes there as it is printed, and
    the logic is returned instead.  `validated`: `scene` is a `Scene` that planc's loader
    returned (`load_scene`, `read_scene`), used as it is, not checked again."""
    with one_run():  # the scene file read here is not the output written here
        chosen = scene if validated and isinstance(scene, Scene) else load_scene(scene)
        options = EncodeOptions(resolve_encoding(chosen, encoding))
        info = benchmark_info(chosen, status, category, timeout, options) if benchmark else None
        if isinstance(output, str):
            return emit_file(chosen, output, options, info)
    if output is not None:
        return emit(chosen, output, options, info)
    out = io.StringIO()
    emit(chosen, out, options, info)
    return out.getvalue()


def decode(scene: SceneLike, answer: str, *, encoding: str | None = None, source: str = "answer") -> Result:
    """The result of what a solver printed for `planc SCENE` (sat and the get-value list,
    or unsat), the path checked against the scene, as `plan` gives it (with the encoding
    it was read in, and the time it took).  `encoding` None: the one whose variables the
    answer gives (shared, then stair, then paper; an unsat answer names none, and reads
    as shared).  A missing value (its message names the encoding the answer is for, when
    another one fits), an unreadable answer or a path that fails the check is a
    `SolverError`."""
    t0 = time.perf_counter()
    chosen = load_scene(scene)
    if chosen.robots:
        from .planner.fleet import decode_fleet

        return decode_fleet(chosen, answer, source)
    if chosen.poses:
        from .planner.turning import decode_turning

        return decode_turning(chosen, answer, source)
    tried = (
        [encoding]
        if encoding is not None
        else [e for e in ENCODINGS if not (ENCODING[e].planar_only and chosen.dim != 2)]
    )
    jobs = [Job(chosen, EncodeOptions(resolve_encoding(chosen, e))) for e in tried]
    failure: SolverError | None = None
    for job in jobs:
        try:
            found = parse_answer(source, answer, "", 0, job.problem.names())
            break
        except SolverError as exc:
            failure = failure or exc
    else:
        assert failure is not None
        raise _for_encoding(chosen, source, answer, failure, tried) from None
    problem, options = job.problem, job.options
    path = checked_path(chosen, source, problem, found)
    times = {"compile": job.compile_seconds, "total": time.perf_counter() - t0}
    logic = declared_logic(chosen)
    result = Result(
        found.status,
        "decode",
        logic,
        path,
        times=times,
        domain=chosen.domain,
        encoding=options.encoding,
        scene=chosen,
    )
    if result.status == "unsat":  # any solver's word: checked where the grid planner can
        result = confirmed_unsat(result, chosen, who=source)
        result = result.timed(total=time.perf_counter() - t0)
    return result


class Fewest(NamedTuple):
    """The fewest segments a path needs (`fewest_segments`): `segments` None where the
    grid planner cannot tell, and `why` in words either way."""

    segments: int | None
    why: str
    walled: bool = False  # the grid planner proved no path at any N (of this scene's cover)


def fewest_segments(scene: SceneLike, timeout: float = 30.0) -> Fewest:
    """The fewest segments with which `scene` has a path (its own N aside), by the exact
    grid planner searched to its fixpoint; None with the reason when the scene is too large
    for it, it runs past `timeout` seconds, or no path exists at any N.  What `planc import`
    sets N to."""
    from .scene.load import MAX_SEGMENTS
    from .solvers.grid import solve_grid

    chosen = load_scene(scene) if not isinstance(scene, Scene) else scene
    try:
        answer = solve_grid(chosen._replace(segments=MAX_SEGMENTS), timeout=timeout)
    except GridTooLarge:
        return Fewest(None, "too large for the grid planner to find the fewest")
    except SolverError:
        return Fewest(None, f"the grid planner found no fewest within {timeout:g} s")
    if answer.segments is None:
        return Fewest(None, "no path at any N (planc's grid planner): the goal is walled off", walled=True)
    return Fewest(max(answer.segments, 1), "the fewest with which a path exists (planc's grid planner)")


def _for_encoding(
    scene: Scene, source: str, answer: str, failure: SolverError, tried: list[str]
) -> SolverError:
    """`failure` with the encoding the answer is for, when one that was not tried fits."""
    if "gave no value" not in failure.message:
        return failure
    for other in ENCODINGS:
        if other in tried or (ENCODING[other].planar_only and scene.dim != 2):
            continue
        try:
            parse_answer(source, answer, "", 0, Job(scene, EncodeOptions(other)).problem.names())
        except SolverError:
            continue
        return SolverError(f"{failure.message}: this answer is for the {other} encoding (--encoding {other})")
    return failure


STATUS_SOLVERS = ("yices", "z3")  # two SMT solvers must agree; the grid planner too where cheap
STATUS_FALLBACK = "cvc5"  # asked too when one of them runs out of time


def benchmark_info(
    scene: Scene,
    status: str | None,
    category: str,
    timeout: float | None = 60,
    options: EncodeOptions = SHARED,
) -> BenchmarkInfo:
    """The header of `scene`'s benchmark file; its status decided by solving, and a status
    given is checked the same way: a sat or unsat the solvers contradict is a `UsageError`
    (one they cannot decide in `timeout` stays as given, and the file names no solver that
    checked it; `unknown` may always be given)."""
    if category not in CATEGORIES:
        raise UsageError(f"category {category!r}: choose {', '.join(CATEGORIES)}")
    if status is not None and status not in STATUSES:
        raise UsageError(f"status {status!r}: choose {', '.join(STATUSES)}")
    decided, seconds = benchmark_status(scene, timeout, options)
    if status in ("sat", "unsat") and decided != "unknown" and status != decided:
        raise UsageError(f"status {status}: the solvers ({', '.join(seconds)}) say {decided}")
    checked = tuple(k for k, v in seconds.items() if not math.isinf(v)) if decided != "unknown" else ()
    from .smt.benchmark import source

    return BenchmarkInfo(status or decided, category, source(scene, options.encoding, checked, timeout))


def benchmark_status(
    scene: Scene, timeout: float | None = 60, options: EncodeOptions = SHARED
) -> tuple[str, dict[str, float]]:
    """sat or unsat when two methods agree and none disagrees: the SMT solvers of
    `STATUS_SOLVERS` (each on the full formula, no presolve; a path is checked), cvc5 as
    well when one of them runs out of `timeout`, and the grid planner (exact) where its
    grid is small enough; unknown when fewer than two answer in time.  A disagreement is
    a `SolverError`.  Also each SMT solver's seconds (inf: it ran out of time)."""
    answers: dict[str, str] = {}
    seconds: dict[str, float] = {}
    job = Job(scene, options)
    timed_out: list[str] = []
    for name in (*STATUS_SOLVERS, STATUS_FALLBACK):
        if name == STATUS_FALLBACK and not timed_out:
            break
        adapter = get_solver(name)
        if not adapter.available():
            continue
        try:
            if scene.robots:  # the whole joint formula, each plan checked (`planner.fleet`)
                result = plan(scene, solver=adapter, strategy="full", presolve=False, timeout=timeout)
            else:
                result = run(scene, adapter, job, timeout, presolve=False)
        except SolverError as exc:
            if "timed out" not in exc.message:
                raise
            timed_out.append(name)
            seconds[name] = math.inf  # ran out of time: the manifest says so
            continue
        answers[name], seconds[name] = result.status, result.times["total"]
    from .solvers.grid import solve_grid

    try:
        if not scene.robots:  # the grid planner plans one robot
            answers["grid"] = solve_grid(scene, timeout=timeout).status
    except GridTooLarge:
        pass
    except SolverError:  # the grid planner's own time limit: not a verdict
        pass
    if len(set(answers.values())) > 1:
        shown = ", ".join(f"{k} {v}" for k, v in answers.items())
        raise SolverError(f"solvers disagree on {scene.name or scene.source}: {shown}")
    if len(answers) >= 2:
        return next(iter(answers.values())), seconds
    if timed_out:
        return "unknown", seconds
    raise SolverUnavailable("a benchmark's status needs two solvers that agree: install yices and z3")
