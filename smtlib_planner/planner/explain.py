"""Why there is no path (`--explain`): an irreducible set of blocking obstacles, checked.

A set B of obstacles *blocks* when the scene with only B has no path within N (and L);
it is irreducible when without any one of its obstacles the scene has a path.  Found in
three steps, each question put to one solver:

1. **Grow** a blocking superset the way the lazy strategy does: ask with the obstacles
   the monotone routes meet, add every obstacle a candidate path hits (the `hit` policy),
   until unsat.  (A lazy solve's active set also blocks, and `start` takes it; but its
   `near` policy brings in more obstacles, and on the dense 3D scenes of
   `benchmarks/explain.py` the explanations grown from it came 1.5-2.0x later.)  The
   solver's unsat core (the assumptions its proof used) is the start of the next step;
   without cores, the whole set is.
2. **Shrink** it: `deletion` asks without one obstacle at a time and keeps it only when
   a path appears; an unsat answer's core drops every obstacle it did not use at once.
   `quickxplain` (Junker's divide and conquer) asks about halves first.  Either way each
   question is `check-sat-assuming` on activation literals: obstacle i's formula (5) is
   asserted once, as `act_b<i> => ...`, the first time a question holds it.
3. **Check** by a second method: the grid planner (else another SMT solver, one-shot on
   the whole formula) finds no path with only B; and for each obstacle of B a path seen
   along the way clears every other obstacle of B and enters that one's zone, checked by
   the validator (`path.violations`), which shares nothing with the encoder.  A set that
   fails is a `SolverError`: a solver that misled the search.

Solvers with an incremental form are asked through it (cores from yices, z3, cvc5 and
yices-lib); any other adapter (a `--solver-cmd` binary, the pysmt bridges, the grid
planner) answers each question as a new scene with only those obstacles, without cores.

When the grid planner can, the explanation also says whether N (or L) is the limit:
the fewest segments of any path, or that none exists at all (`benchmarks/explain.py`
measures the cost).
"""

from __future__ import annotations

import time
from collections.abc import Collection, Iterable
from contextlib import closing
from types import MappingProxyType
from typing import Any, NamedTuple, Protocol

from ..errors import GridTooLarge, SolverError, SolverUnavailable
from ..numbers import count, json_number
from ..scene.model import Point, Scene
from ..smt.encode import SHARED, EncodeOptions, scale_of, zone_assertions
from ..smt.formula import boolean, conj, implies
from ..solvers.base import Adapter, IncrementalForm, Job
from .lazy import Zones
from .path import answer_path, violations
from .refine import refine
from .reports import Blocking, Explained

SHRINKS = ("deletion", "quickxplain")
SHRINK = "deletion"  # by measurement: benchmarks/explain.py


class Probe(NamedTuple):
    """One question's answer: a checked path when sat; when unsat the obstacles its
    proof used, if the solver said (a subset of those asked)."""

    status: str
    path: list[Point] | None
    core: frozenset[int] | None


class Oracle(Protocol):
    name: str
    cores: bool
    checks: int

    def __call__(self, subset: Collection[int], timeout: float | None) -> Probe: ...

    def close(self) -> None: ...


def only(scene: Scene, subset: Iterable[int]) -> Scene:
    """`scene` with only the obstacles `subset` (indices into its list), in their order."""
    return scene._replace(obstacles=tuple(scene.obstacles[i] for i in sorted(subset)))


def _valid(scene: Scene, subset: Collection[int], path: list[Point], name: str) -> list[Point]:
    problems = violations(only(scene, subset), path)
    if problems:
        raise SolverError(f"solver {name} returned a path that fails the check: {problems[0]}")
    return path


def literal(i: int) -> str:
    return f"act_b{i}"


class IncrementalOracle:
    """Questions by assumptions on one incremental solver (see the module doc)."""

    cores = True

    def __init__(
        self, scene: Scene, form: IncrementalForm, timeout: float | None, options: EncodeOptions
    ) -> None:
        self.scene = scene
        self.name = form.name
        self.options = options._replace(scale=scale_of(scene))
        self.job = Job(scene._replace(obstacles=()), self.options)
        self.solver = form(self.job, timeout, cores=True)
        self.sent: set[int] = set()
        self.checks = 0

    def __call__(self, subset: Collection[int], timeout: float | None) -> Probe:
        new = sorted(set(subset) - self.sent)
        nodes = [
            implies(
                boolean(literal(i)),
                conj(zone_assertions(self.scene, [self.scene.obstacles[i]], self.options)),
            )
            for i in new
        ]
        assume = [literal(i) for i in sorted(subset)]
        answer = self.solver.ask([literal(i) for i in new], nodes, assume, timeout)
        self.sent.update(new)
        self.checks += 1
        if answer.status == "unsat":
            core = None if answer.core is None else frozenset(int(a[len("act_b") :]) for a in answer.core)
            return Probe("unsat", None, frozenset() if not subset else core)
        return Probe(
            "sat", _valid(self.scene, subset, answer_path(self.job.problem, answer), self.name), None
        )

    def close(self) -> None:
        self.solver.close()


class OneShotOracle:
    """Each question a new scene with only those obstacles, to any adapter (no cores)."""

    cores = False

    def __init__(self, scene: Scene, adapter: Adapter, options: EncodeOptions) -> None:
        self.scene = scene
        self.adapter = adapter
        self.name = adapter.name
        self.options = options
        self.checks = 0

    def __call__(self, subset: Collection[int], timeout: float | None) -> Probe:
        part = only(self.scene, subset)
        job = Job(part, self.options)
        self.adapter.prepare(job)
        answer = self.adapter.check(job, timeout)
        self.checks += 1
        if answer.status != "sat":
            return Probe(answer.status, None, None)
        return Probe("sat", _valid(self.scene, subset, answer_path(job.problem, answer), self.name), None)

    def close(self) -> None:
        pass


class Clock:
    def __init__(self, timeout: float | None) -> None:
        self.deadline = None if timeout is None else time.perf_counter() + timeout
        self.timeout = timeout

    def left(self) -> float | None:
        if self.deadline is None:
            return None
        left = self.deadline - time.perf_counter()
        if left <= 0:
            raise SolverError(f"explain timed out after {self.timeout:g} s")
        return left


class Search:
    """The questions of one explanation, and every path they found (the witnesses)."""

    def __init__(self, oracle: Oracle, zones: Zones, clock: Clock) -> None:
        self.oracle = oracle
        self.zones = zones
        self.clock = clock
        self.paths: list[tuple[list[Point], frozenset[int]]] = []  # a path and the zones it hits

    def ask(self, subset: Collection[int]) -> Probe:
        probe = self.oracle(subset, self.clock.left())
        if probe.status not in ("sat", "unsat"):
            raise SolverError(f"solver {self.oracle.name} answered {probe.status}")
        if probe.path is not None:
            self.paths.append((probe.path, frozenset(self.zones.hit(probe.path))))
        return probe

    def grow(self, start: set[int]) -> frozenset[int] | None:
        """A blocking set (the last answer's core, when given), or None: a path clears
        every obstacle of the scene."""
        active = frozenset(start)

        def more(probe: Probe) -> frozenset[int] | None:
            nonlocal active
            new = self.paths[-1][1] - active  # the zones its path hits (`ask`)
            if not new:
                return None
            active |= new
            return active

        probe, _ = refine(self.ask, more, active)
        if probe.status == "unsat":
            return probe.core if probe.core is not None else frozenset(active)
        return None

    def deletion(self, blocking: frozenset[int]) -> frozenset[int]:
        kept = set(blocking)
        for i in sorted(blocking):
            if i not in kept or self.witness(i, kept) is not None:
                continue
            trial = kept - {i}
            probe = self.ask(trial)
            if probe.status == "unsat":
                kept = set(probe.core & trial) if probe.core is not None else trial
        return frozenset(kept)

    def quickxplain(self, blocking: frozenset[int]) -> frozenset[int]:
        def blocks(subset: set[int]) -> bool:
            return self.ask(subset).status == "unsat"

        def qx(base: set[int], added: bool, candidates: list[int]) -> list[int]:
            if added and blocks(base):
                return []
            if len(candidates) == 1:
                return candidates
            half = len(candidates) // 2
            first, second = candidates[:half], candidates[half:]
            d2 = qx(base | set(first), bool(first), second)
            d1 = qx(base | set(d2), bool(d2), first)
            return d1 + d2

        if not blocking or blocks(set()):
            return frozenset()
        return frozenset(qx(set(), False, sorted(blocking)))

    def witness(self, i: int, blocking: Collection[int]) -> list[Point] | None:
        """A path found so far that, of `blocking`, enters obstacle i's zone alone."""
        others = set(blocking) - {i}
        for path, hit in self.paths:
            if i in hit and not hit & others:
                return path
        return None


def explain(
    scene: Scene,
    adapter: Adapter,
    *,
    form: IncrementalForm | None = None,
    timeout: float | None = None,
    options: EncodeOptions = SHARED,
    start: Collection[int] | None = None,
    shrink: str = SHRINK,
) -> tuple[tuple[Blocking, ...], Explained] | None:
    """The result's `blocking` and `explain` reports for an unsat scene (None when a path
    clears every obstacle: the scene was not unsat).  `form`: `adapter`'s incremental
    form, when it can refine (the plan's, `options.incremental_for`), else one-shot
    solves; `start`: obstacles known to block (a lazy solve's active set); `timeout`
    bounds the whole explanation."""
    if shrink not in SHRINKS:
        raise ValueError(f"shrink {shrink!r}: choose {' or '.join(SHRINKS)}")
    clock = Clock(timeout)
    oracle: Oracle
    if form is not None:
        oracle = IncrementalOracle(scene, form, timeout, options)
    else:
        oracle = OneShotOracle(scene, adapter, options)
    zones = Zones(scene, scale_of(scene))
    with closing(oracle):
        found = _blocking_set(Search(oracle, zones, clock), scene, start, shrink)
    if found is None:
        return None
    grown, blocking, witnesses = found
    checks = oracle.checks
    checked = verify(scene, blocking, witnesses, adapter.name, clock)
    method = ("unsat cores, then " if oracle.cores else "") + shrink
    info = Explained(method, checked, checks, len(grown), MappingProxyType(limits(scene)))
    return tuple(entry(scene, i) for i in sorted(blocking)), info


def _blocking_set(
    search: Search, scene: Scene, start: Collection[int] | None, shrink: str
) -> tuple[frozenset[int], frozenset[int], dict[int, list[Point]]] | None:
    """The candidates grown until no path is left, the irreducible set shrunk from them,
    and a witness path without each of its obstacles (None: a path clears them all)."""
    first = set(start) if start is not None else search.zones.on_routes(scene)
    grown = search.grow(first)
    if grown is None:
        return None
    blocking = search.deletion(grown) if shrink == "deletion" else search.quickxplain(grown)
    witnesses = {}
    for i in sorted(blocking):
        path = search.witness(i, blocking)
        if path is None:  # quickxplain, or a core that left no path behind: ask
            probe = search.ask(blocking - {i})
            if probe.status == "unsat":
                raise SolverError(
                    f"solver {search.oracle.name}: the blocking set is not irreducible (obstacle {i})"
                )
            assert probe.path is not None
            path = probe.path
        witnesses[i] = path
    return grown, blocking, witnesses


def entry(scene: Scene, i: int) -> Blocking:
    box = scene.obstacles[i]
    return Blocking(i, box.lo, box.hi, box.name or None)


def verify(
    scene: Scene, blocking: frozenset[int], witnesses: dict[int, list[Point]], name: str, clock: Clock
) -> str:
    """Check the set by a second method (see the module doc); say how it was checked."""
    for i, path in witnesses.items():
        if violations(only(scene, blocking - {i}), path) or not violations(only(scene, [i]), path):
            raise SolverError(f"solver {name}: the witness path for obstacle {i} fails the check")
    part = only(scene, blocking)
    status, how = second_opinion(part, name, clock)
    if status != "unsat":
        raise SolverError(
            f"the blocking set of solver {name} is not blocking: {how} found a path with it alone"
        )
    alone = "the obstacle" if len(blocking) == 1 else f"the {len(blocking)} obstacles"
    paths = count(len(witnesses), "path")
    return f"{how}: no path with {alone} alone; {paths} validated, one without each of them"


def second_opinion(part: Scene, name: str, clock: Clock) -> tuple[str, str]:
    """The status of `part` by the grid planner, else by an SMT solver other than `name`
    (else `name` itself, one-shot on the whole formula); and who said it."""
    from ..solvers.grid import solve_grid

    if name != "grid":
        try:
            return solve_grid(part, timeout=clock.left()).status, "grid planner"
        except GridTooLarge:
            pass
    from .runner import run

    adapter = second_solver(name)
    result = run(part, adapter, Job(part), clock.left(), presolve=False)
    return result.status, f"{adapter.name}, the whole formula"


def second_solver(name: str) -> Adapter:
    """The installed SMT solver to check `name`'s blocking set: another one, fastest first,
    else `name` itself (a default solver)."""
    from ..solvers.registry import default_names, get_solver

    others = [n for n in default_names() if n != name] + ([name] if name in default_names() else [])
    for other in others:
        adapter = get_solver(other)
        if adapter.available():
            return adapter
    raise SolverUnavailable("no SMT solver is installed to check the blocking set")


def limits(scene: Scene) -> dict[str, Any]:
    """Whether N (or L) is what stops every path, when the grid planner can say: the
    fewest segments of any path (None: no path at any N), and with L the shortest path
    within N.  Empty when the scene is too large for the grid planner."""
    from ..solvers.grid import Grid, fewest_segments, solve_grid

    try:
        if scene.max_length is None:
            fewest, _ = fewest_segments(Grid(scene))
            out: dict[str, Any] = {"fewest_segments": fewest}
        else:
            answer = solve_grid(scene)
            out = {"fewest_segments": answer.segments}
            if answer.length is not None:
                out["shortest_length"] = json_number(answer.length)
    except GridTooLarge:
        return {}
    fewest = out["fewest_segments"]
    if fewest is None:
        out["note"] = "no path exists with any number of segments"
    elif fewest > scene.segments:
        out["note"] = f"N = {scene.segments} is the limit: a path exists with {fewest} segments"
    elif "shortest_length" in out:
        shortest = out["shortest_length"]
        out["note"] = f"L = {scene.max_length} is the limit: the shortest path within N is {shortest} long"
    return out
