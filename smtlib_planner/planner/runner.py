"""Solve a scene with one solver (or all), decode and re-check the path: the result."""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from fractions import Fraction
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, NamedTuple

from ..errors import GridTooLarge, SolverError
from ..numbers import Num, count, exact, json_number
from ..progress import say
from ..scene.model import Point, Scene, drawing
from ..smt.encode import SHARED, EncodeOptions, declared_logic
from ..smt.formula import Problem
from ..solvers.base import Adapter, Answer, Job
from .path import answer_path, length, tidy, violations
from .presolve import presolve as presolve_scene
from .timings import Times

if TYPE_CHECKING:  # the reports' modules are imported by what makes or reads a report
    from .reports import Blocking, Explained, Lazy, Minimized, Pairs, RobotPlan
    from .smooth import Smoothed

PRESOLVE = "presolve"  # the result's `solver` when the presolve answered and no solver ran


# the result's reports, in the order the JSON result has always given them
REPORTS = (
    "minimize",
    "agreement",
    "skipped",
    "strategy",
    "chosen",
    "lazy",
    "pairs",
    "encoding",
    "blocking",
    "explain",
    "smooth",
    "cover",
    "unsat_checked",
)


class _Fields(NamedTuple):
    status: str
    solver: str
    logic: str | None
    path: list[tuple[Num, ...]] | None = None
    reason: str | None = None
    times: Times = Times()
    presolve: str | None = None  # "blocked", "direct" or "detour" when no solver was asked
    domain: str = "int"  # the scene's: a real scene's result also has exact coordinates
    strategy: str | None = None
    chosen: str | None = None  # why `auto` chose the strategy, when it did
    encoding: str | None = None
    lazy: Lazy | None = None
    minimize: Minimized | None = None
    agreement: Mapping[str, str] | None = None
    skipped: Mapping[str, str] | None = None
    blocking: tuple[Blocking, ...] | None = None
    explain: Explained | None = None
    smooth: Smoothed | None = None
    support: frozenset[int] | None = None
    unsat_checked: str | None = None  # an outside solver's unsat: "grid" (confirmed) or "none"
    scene: Scene | None = None  # what was planned (not printed): `path_world`, `cover`, `plot`
    robots: tuple[RobotPlan, ...] | None = None  # a scene with robots: each one's plan
    pairs: Pairs | None = None  # the lazy strategy of a scene with robots
    # a robot that turns (`poses:`): each segment's pose, its rotation (a unit quaternion
    # [w, x, y, z], when the poses have them) and the scene's rotation set
    poses: tuple[int, ...] | None = None
    rotations: tuple[Point, ...] | None = None
    rotation_set: str | None = None


class Result(_Fields):
    """What `planc --solve` reports (the contract's JSON result is `to_dict()`, read back by
    `from_dict`); immutable, a new one is made for every change (`_replace`, `timed`).

    `status` is "sat" (with `path`), "unsat" (no path within the limits) or "unknown";
    `path` the checked vertices from start to goal; `solver` what answered ("presolve"
    when no solver ran); `times` seconds: compile, solve and the whole run (`total`).
    The reports (`planner.reports`, frozen): `strategy` and `encoding` (how an SMT solver
    was asked; `chosen`: why, when `auto` chose), `lazy`, `minimize`, `agreement` and
    `skipped` (`--solver all`), `blocking` and `explain`, `smooth`; `support` (not
    printed): on unsat, obstacles known to have no path alone."""

    __slots__ = ()

    def __new__(cls, *args: Any, **given: Any) -> Result:
        self = super().__new__(cls, *args, **given)
        if not isinstance(self.times, Times):
            self = self._replace(times=Times(self.times))
        return self

    @property
    def cover(self) -> str | None:
        """The scene's: "conservative" when its boxes cover a world (a mesh import)."""
        return None if self.scene is None else self.scene.cover

    @property
    def exit_code(self) -> int:
        return 0 if self.status == "sat" else 1

    @property
    def segments(self) -> int | None:
        return None if self.path is None else len(self.path) - 1

    @property
    def length(self) -> Num | None:
        """The path's L1 length, exact."""
        return None if self.path is None else length(self.path)

    @property
    def makespan(self) -> Num | None:
        """A joint plan's: when its last robot arrives."""
        return None if not self.robots else max(plan.makespan for plan in self.robots)

    @property
    def time(self) -> dict[str, float]:
        return dict(self.times)

    @property
    def extra(self) -> dict[str, Any]:
        """The reports that are there, by name, in the JSON result's order."""
        reports = ((key, getattr(self, key)) for key in REPORTS)
        return {key: value for key, value in reports if value is not None}

    def timed(self, **times: float) -> Result:
        """This result with `times` added (or replaced)."""
        return self._replace(times=self.times.added(**times))

    def plot(self, ax: Any = None) -> Any:
        """The result on its scene as a matplotlib Figure (on `ax` when given; `plot.figure`)."""
        if self.scene is None:
            raise ValueError("this result carries no scene to draw it on")
        return drawing().figure(self.scene, self, ax)

    def _repr_png_(self) -> bytes | None:
        if self.scene is None:
            return None
        return drawing().png(self.scene, self)

    def __repr__(self) -> str:
        return f"Result(status={self.status!r}, solver={self.solver!r}, segments={self.segments})"

    def to_dict(self, exact: bool | None = None) -> dict[str, Any]:
        """The JSON result of `planc --solve --format json` (`exact`: also `path_exact`,
        by default for real scenes)."""
        exact = self.domain == "real" if exact is None else exact
        out: dict[str, Any] = {"status": self.status, "solver": self.solver, "logic": self.logic}
        if self.path is not None:
            out["path"] = [[json_number(v) for v in p] for p in self.path]
            if exact:
                out["path_exact"] = [[str(v) for v in p] for p in self.path]
            frame = None if self.scene is None else self.scene.frame
            if frame is not None:  # world coordinates
                out["path_world"] = [[json_number(v) for v in frame.world(p)] for p in self.path]
            out["segments"] = len(self.path) - 1
            out["length"] = json_number(length(self.path))
        if self.poses is not None:
            out["poses"] = list(self.poses)
            if self.rotations is not None:
                out["rotations"] = [[json_number(v) for v in q] for q in self.rotations]
            if self.rotation_set is not None:
                out["rotation_set"] = self.rotation_set
        if self.robots is not None:
            frame = None if self.scene is None else self.scene.frame
            out["robots"] = [plan.to_dict(exact, frame) for plan in self.robots]
            out["makespan"] = json_number(max(plan.makespan for plan in self.robots))
        if self.reason:
            out["reason"] = self.reason
        if self.presolve:
            out["presolve"] = self.presolve
        out.update((key, _json(value)) for key, value in self.extra.items())
        out["time"] = self.times.to_dict()
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], scene: Scene | None = None) -> Result:
        """The result that `to_dict` printed as `data` (a `--format json` result read back,
        exact where `path_exact` is given); `scene`: the scene it is a result of.  Fields
        of the wrong kind are a `TypeError` or `ValueError`."""
        if not isinstance(data, Mapping) or not isinstance(data.get("status"), str):
            raise ValueError("not a planc result (no 'status')")
        raw = data.get("path_exact") or data.get("path")
        path = None if raw is None else [tuple(exact(Fraction(str(v))) for v in p) for p in raw]
        reports: dict[str, Any] = {}
        for key, read in _readers().items():
            if data.get(key) is not None:
                reports[key] = read(data[key])
        times = {str(k): float(v) for k, v in (data.get("time") or {}).items()}
        if data.get("robots") is not None:
            from .reports import RobotPlan

            reports["robots"] = tuple(RobotPlan.from_dict(plan) for plan in data["robots"])
        if data.get("poses") is not None:
            reports["poses"] = tuple(int(p) for p in data["poses"])
            if data.get("rotations") is not None:
                quaternions = data["rotations"]
                reports["rotations"] = tuple(tuple(exact(Fraction(str(v))) for v in q) for q in quaternions)
            if data.get("rotation_set") is not None:
                reports["rotation_set"] = str(data["rotation_set"])
        exact_given = "path_exact" in data or any("path_exact" in p for p in data.get("robots") or ())
        domain = "real" if exact_given else "int" if scene is None else scene.domain
        return cls(
            data["status"], str(data.get("solver", "")), data.get("logic"), path, data.get("reason"),
            Times(times), data.get("presolve"), domain, scene=scene, **reports,
        )  # fmt: skip


def _json(value: Any) -> Any:
    """A report's JSON form."""
    if hasattr(value, "to_dict"):
        return value.to_dict()
    if isinstance(value, tuple):
        return [item.to_dict() for item in value]
    if isinstance(value, Mapping):
        return dict(value)
    return value


def _mapping(value: Any) -> Mapping[str, str]:
    return MappingProxyType({str(k): str(v) for k, v in value.items()})


def _readers() -> dict[str, Any]:
    """Each report read back from its JSON form."""
    from .reports import Blocking, Explained, Lazy, Minimized, Pairs
    from .smooth import Smoothed

    return {
        "pairs": Pairs.from_dict,
        "strategy": str, "chosen": str, "encoding": str, "unsat_checked": str,
        "lazy": Lazy.from_dict, "minimize": Minimized.from_dict, "explain": Explained.from_dict,
        "agreement": _mapping, "skipped": _mapping, "smooth": Smoothed.from_dict,
        "blocking": lambda items: tuple(Blocking.from_dict(b) for b in items),
    }  # fmt: skip


def run(
    scene: Scene,
    adapter: Adapter,
    job: Job | None = None,
    timeout: float | None = None,
    presolve: bool = True,
    direct: bool = False,
) -> Result:
    """Solve with one adapter; the path it returns is validated before it is reported.

    The presolve answers `unsat` without a solver when the start or goal lies in a
    clearance zone; `presolve=False` asks the solver all the same (differential tests).
    With `direct` (and `presolve`), a clear direct path, or one with a detour
    (`presolve.presolve`), is the answer when there is one."""
    t0 = time.perf_counter()
    if presolve:
        answered = presolved(scene, adapter, direct)
        if answered is not None:
            return answered
    job = job or Job(scene)
    adapter.prepare(job)  # compile what the adapter reads, so the solve time is the solver's
    compiled = job.compile_seconds
    t1 = time.perf_counter()
    say(f"asking {adapter.name}: N = {scene.segments}, {count(len(scene.obstacles), 'obstacle')}")
    answer = adapter.check(job, timeout)
    solve = time.perf_counter() - t1 - (job.compile_seconds - compiled)  # minus in-process conversion
    path = checked_path(scene, adapter.name, job.problem, answer, adapter.discard)
    times = {"compile": job.compile_seconds, "solve": solve, "total": time.perf_counter() - t0}
    return Result(answer.status, adapter.name, _logic(adapter, scene), path, times=times)


# The grid planner confirms an outside solver's unsat within this many grid points and
# seconds: 3.7M points (3D) took 0.27 s, orz900d's 0.6M 0.24 s (benchmarks/records/unsat-check.txt)
CONFIRM_POINTS = 1 << 22
CONFIRM_SECONDS = 10.0


def confirmed_unsat(result: Result, scene: Scene, timeout: float | None = None, who: str = "") -> Result:
    """An unsat `result` from a solver planc does not ship (`--solver-cmd`, `decode`),
    checked by the exact grid planner where it fits its budget: `unsat_checked` "grid",
    or "none" where it does not fit; a path it finds is a `SolverError` (the solver lied)."""
    from ..errors import GridTooLarge
    from ..solvers.grid import solve_grid

    limit = min(timeout or CONFIRM_SECONDS, CONFIRM_SECONDS)
    try:
        answer = solve_grid(scene, max_points=CONFIRM_POINTS, timeout=limit)
    except (GridTooLarge, SolverError):  # too large for the budget, or past its time
        return result._replace(unsat_checked="none")
    if answer.status == "sat" and answer.path is not None and not violations(scene, answer.path):
        shown = [[json_number(v) for v in p] for p in answer.path]
        said = who or f"solver {result.solver}"
        found = f"{str(shown)[:300]} (the grid planner's, checked)"
        raise SolverError(f"{said} said unsat, but a path exists: {found}")
    return result._replace(unsat_checked="grid")


def presolved(scene: Scene, adapter: Adapter, direct: bool) -> Result | None:
    """The presolve's answer, if it has one (nothing is encoded for it)."""
    t0 = time.perf_counter()
    answered = presolve_scene(scene, direct)
    if answered is None:
        return None
    if answered.path is not None:
        problems = violations(scene, answered.path)
        if problems:  # pragma: no cover - the presolve only joins checked-clear segments
            raise AssertionError(f"the {answered.kind} path fails the check: {problems[0]}")
    logic = _logic(adapter, scene)
    times = {"compile": 0.0, "solve": 0.0, "total": time.perf_counter() - t0}
    return Result(answered.status, PRESOLVE, logic, answered.path, answered.reason, times, answered.kind)


def checked_path(
    scene: Scene,
    name: str,
    problem: Problem,
    answer: Answer,
    discard: Any = None,
    path: list[Point] | None = None,
) -> list[Point] | None:
    """The path of a sat answer, validated against `scene`, detours shortcut, validated
    again; a path that fails is a `SolverError` from solver `name` (and `discard()` is
    called: a long-lived solver that lied once is not asked again)."""
    if answer.status != "sat":
        return None
    path = answer_path(problem, answer) if path is None else path  # `path`: decoded already
    problems = violations(scene, path)
    if problems:
        if discard is not None:
            discard()
        raise SolverError(f"solver {name} returned a path that fails the check: {problems[0]}")
    tidied = tidy(scene, path)
    if tidied != path:  # shortcuts taken: checked again
        problems = violations(scene, tidied)
        if problems:  # pragma: no cover - tidy only joins checked-clear segments
            raise AssertionError(f"tidy broke a valid path: {problems[0]}")
    return tidied


def _logic(adapter: Adapter, scene: Scene) -> str | None:
    """The SMT logic the adapter was given (none for a planner without SMT); the
    streamed printer checks that the formula is in it."""
    return declared_logic(scene) if adapter.uses_smt else None


def run_all(
    scene: Scene,
    adapters: list[Adapter],
    timeout: float | None = None,
    options: EncodeOptions = SHARED,
    presolve: bool = True,
) -> Result:
    """Every solver on the same compiled job; any disagreement is a solver failure."""
    job = Job(scene, options)
    results: dict[str, Result] = {}
    skipped: dict[str, str] = {}
    job.text  # noqa: B018 - printed once, fed to every pipe solver
    for adapter in adapters:
        try:
            results[adapter.name] = run(scene, adapter, job, timeout, presolve)
        except GridTooLarge as exc:
            skipped[adapter.name] = str(exc)
    if not results:
        raise SolverError("no solver could answer: " + "; ".join(skipped.values()))
    statuses = {name: r.status for name, r in results.items()}
    if len(set(statuses.values())) > 1:
        shown = ", ".join(f"{n} {s}" for n, s in statuses.items())
        raise SolverError(f"solvers disagree: {shown}")
    first = next(iter(results.values()))
    return first._replace(
        agreement=MappingProxyType(statuses), skipped=MappingProxyType(skipped) if skipped else None
    )


def every_smt_solver(plan: Callable[[Adapter], Result]) -> Result:
    """`--solver all` for a planner that takes one adapter (several robots, a robot that
    turns): each installed SMT solver plans the scene on its own (`plan` checks its plan);
    their statuses must agree, or it is a solver failure.  The first solver's result, with
    `agreement`."""
    from ..solvers.registry import installed

    results = {adapter.name: plan(adapter) for adapter in installed() if adapter.uses_smt}
    if not results:
        raise SolverError("no SMT solver is installed")
    statuses = {name: r.status for name, r in results.items()}
    if len(set(statuses.values())) > 1:
        raise SolverError("solvers disagree: " + ", ".join(f"{n} {s}" for n, s in statuses.items()))
    return next(iter(results.values()))._replace(agreement=MappingProxyType(statuses))
