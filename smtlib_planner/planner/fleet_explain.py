"""Why there is no joint plan (`--explain` on a scene with robots): an irreducible set of
robots and obstacles, checked.

Robots R and obstacles B *block* when the scene with only the robots of R and only the
obstacles of B has no joint plan within the robots' N's (and the makespan bound); the pair
is irreducible when without any one robot of R, or any one obstacle of B, it has one.  A
robot whose own path is blocked is such an R alone; two robots that cannot pass each other
in a corridor are R with the corridor's walls as B.

One incremental solver answers every question by assumptions:
- robot r's own formula (`smt.fleet.own_nodes`) and its makespan bound, under ``act_r<r>``;
- obstacle i's formula (5) for robot r, under ``act_b<i>`` and ``act_r<r>``, asserted the
  first time a candidate plan of r enters its zone (the lazy strategy's idea);
- the separation of two robots' pieces, under both robots' literals, asserted the first
  time a candidate plan has them meet (the lazy pairs).

A question assumes the literals of R and B: each sat answer is a candidate, completed as
above until it is a plan of (R, B), and each unsat answer's core (the literals its proof
used) drops every robot and obstacle it did not use.  Deletion from every robot and
obstacle: robots first, then obstacles, each asked without and kept when a plan appears
(its witness: fewer robots or obstacles only remove constraints, so the witness stays one
for every smaller set).  The pair is then checked by a second method: each witness passes
`fleet_check` (which shares nothing with the encoder) on its own part of the scene, and
another SMT solver (else the same one), on the whole formula of the scene with only R and
B, must say unsat.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Collection
from contextlib import closing
from types import MappingProxyType
from typing import Any

from ..errors import OptionError, SolverError
from ..numbers import count
from ..scene.model import Scene
from ..smt import fleet as encoding
from ..smt.encode import EncodeOptions, scale_of
from ..smt.formula import Node, boolean, conj, implies
from ..solvers.base import Adapter, IncrementalForm, Job, incremental_form
from .explain import entry, second_solver
from .fleet import Raw, decoded, meetings, tidied
from .fleet_check import plan_violations
from .path import hits
from .reports import Blocking, Explained
from .runner import Result


def robot_literal(r: int) -> str:
    return f"act_r{r}"


def obstacle_literal(i: int) -> str:
    return f"act_b{i}"


def part(scene: Scene, robots: Collection[int], obstacles: Collection[int]) -> Scene:
    """`scene` with only `robots` and `obstacles` (indices), in their order."""
    return scene._replace(
        robots=tuple(scene.robots[r] for r in sorted(robots)),
        obstacles=tuple(scene.obstacles[i] for i in sorted(obstacles)),
    )


def restricted(raw: Raw, robots: Collection[int]) -> list[tuple[Any, Any]]:
    return [raw[r] for r in sorted(robots)]


class Oracle:
    """Questions "a joint plan of robots R among obstacles B?" on one incremental solver
    (module doc)."""

    def __init__(self, scene: Scene, form: IncrementalForm, timeout: float | None) -> None:
        self.scene = scene
        self.name = form.name
        self.timeout = timeout
        self.scale = scale_of(scene)
        self.job = Job(scene, EncodeOptions("shared"))
        problem = encoding.encode_fleet(scene, together=False, obstacles=False, bound=None)
        problem.assertions = []  # every part of it comes under a literal (`_start`)
        self.job._problem = problem
        self.solver = form(self.job, timeout, cores=True)
        self.pending = self._start()
        self.loaded: set[tuple[int, int]] = set()  # (robot, obstacle) formulas asserted
        self.pairs: set[tuple[int, int, int, int]] = set()
        self.zones = [[box.zone(robot.clearance) for box in scene.obstacles] for robot in scene.robots]
        self.checks = 0

    def _start(self) -> tuple[list[str], list[Node]]:
        """Every literal, and each robot's own formula under its own."""
        bound = self.scene.max_makespan
        bools = [obstacle_literal(i) for i in range(len(self.scene.obstacles))]
        nodes = []
        for r in range(len(self.scene.robots)):
            own = encoding.own_nodes(self.scene, r)
            if bound is not None:
                own.append(encoding.arrival_bound(self.scene, r, bound, self.scale))
            bools.append(robot_literal(r))
            nodes.append(implies(boolean(robot_literal(r)), conj(own)))
        return bools, nodes

    def __call__(self, robots: set[int], obstacles: set[int]) -> tuple[Raw | None, set[int], set[int]]:
        """A plan of `robots` among `obstacles` (None when there is none) and, when there is
        none, the robots and obstacles the proof used (all asked, without a core)."""
        assume = [robot_literal(r) for r in sorted(robots)] + [obstacle_literal(i) for i in sorted(obstacles)]
        while True:
            bools, nodes = self.pending
            self.pending = ([], [])
            self.checks += 1
            answer = self.solver.ask(bools, nodes, assume, self.timeout)
            if answer.status == "unsat":
                if answer.core is None:
                    return None, set(robots), set(obstacles)
                core = set(answer.core)
                return (
                    None,
                    {r for r in robots if robot_literal(r) in core},
                    {i for i in obstacles if obstacle_literal(i) in core},
                )
            if answer.status != "sat":
                raise SolverError(f"solver {self.name} answered {answer.status!r}")
            raw = decoded(self.scene, self.job.problem, answer.values)
            if not self._complete(raw, robots, obstacles):
                return raw, set(), set()

    def _complete(self, raw: Raw, robots: set[int], obstacles: set[int]) -> bool:
        """Queue the formulas the candidate `raw` breaks (obstacles entered, pieces met);
        False when it breaks none: it is a plan of (robots, obstacles)."""
        nodes: list[Node] = []
        for r in sorted(robots):
            path = raw[r][0]
            entered = {j for p, q in itertools.pairwise(path) for j in hits(p, q, self.zones[r])}
            for i in sorted(entered & obstacles):
                if (r, i) in self.loaded:
                    raise SolverError(f"solver {self.name} returned a path through an obstacle it was given")
                self.loaded.add((r, i))
                guard = conj([boolean(obstacle_literal(i)), boolean(robot_literal(r))])
                nodes.append(
                    implies(guard, conj(encoding.obstacle_nodes(self.scene, r, [self.scene.obstacles[i]])))
                )
        met = [m for m in meetings(self.scene, raw) if m[0] in robots and m[2] in robots]
        new = [m for m in met if m not in self.pairs]
        if met and not new:
            raise SolverError(f"solver {self.name} returned a plan whose robots meet")
        for a, j, b, k in new:
            self.pairs.add((a, j, b, k))
            guard = conj([boolean(robot_literal(a)), boolean(robot_literal(b))])
            (separation,) = encoding.separations(self.scene, self.scale, [(a, j, b, k)])
            nodes.append(implies(guard, separation))
        self.pending = ([], nodes)
        return bool(nodes)

    def close(self) -> None:
        self.solver.close()


def explain_fleet(
    scene: Scene, adapter: Adapter, timeout: float | None = None
) -> tuple[tuple[Blocking, ...], Explained] | None:
    """The irreducible blocking robots and obstacles of a scene with robots that has no
    joint plan, checked (module doc): the obstacles as `blocking`, the robots named in
    `explain.robots`; None when the search finds a joint plan after all."""
    form = incremental_form(adapter)
    if form is None:
        raise OptionError("{} of a scene with robots needs a solver with an incremental form", "explain")
    lone = _alone(scene, adapter, form, timeout)
    if lone is not None:
        return lone
    with closing(Oracle(scene, form, timeout)) as ask:
        robots, obstacles = set(range(len(scene.robots))), set(range(len(scene.obstacles)))
        plan, robots, obstacles = ask(robots, obstacles)
        if plan is not None:
            return None
        candidates = len(robots) + len(obstacles)
        witnesses: dict[tuple[str, int], Raw] = {}
        for kind in ("robot", "obstacle"):
            for x in sorted(robots if kind == "robot" else obstacles):
                without = (robots - {x}, obstacles) if kind == "robot" else (robots, obstacles - {x})
                plan, used_robots, used_obstacles = ask(*without)
                if plan is None:
                    robots, obstacles = used_robots, used_obstacles
                else:
                    witnesses[kind, x] = plan
        checks = ask.checks
        name = ask.name
    dropped = [key for key in witnesses if key[1] not in (robots if key[0] == "robot" else obstacles)]
    if dropped:
        kind, x = dropped[0]
        raise SolverError(f"solver {name}: an unsat core dropped {kind} {x}, which a plan showed needed")
    checked = _verify(scene, robots, obstacles, witnesses, name, timeout)
    names = [scene.robots[r].name for r in sorted(robots)]
    report = Explained("deletion", checked, checks, candidates, MappingProxyType({"robots": names}))
    return tuple(entry(scene, i) for i in sorted(obstacles)), report


def _alone(
    scene: Scene, adapter: Adapter, form: IncrementalForm, timeout: float | None
) -> tuple[tuple[Blocking, ...], Explained] | None:
    """The first robot that has no plan even alone, by the exact grid planner, explained as
    one robot's scene (`planner.explain`): at unit speed, "at its goal by the makespan
    bound T" is "a path at most T long".  Proofs of such a bound take the joint formula
    seconds a question (the maze of 4 agents: 6-14 s), the grid planner milliseconds.
    None when every robot has a plan alone (or the grid is too large to say)."""
    from ..errors import GridTooLarge
    from ..solvers.grid import solve_grid
    from .explain import explain

    for robot in scene.robots:
        alone = encoding.robot_scene(scene, robot)
        if scene.max_makespan is not None:
            bounds = [v for v in (alone.max_length, scene.max_makespan) if v is not None]
            alone = alone._replace(max_length=min(bounds))
        try:
            if solve_grid(alone, timeout=timeout).status != "unsat":
                continue
        except GridTooLarge:
            return None
        found = explain(alone, adapter, form=form, timeout=timeout)
        if found is None:
            raise SolverError(
                f"the grid planner found no path for robot {robot.name} alone, but {adapter.name} did"
            )
        blocking, report = found
        said = dict(report.limits)
        shortest = said.get("shortest_length")
        if scene.max_makespan is not None and shortest is not None and shortest > scene.max_makespan:
            said["note"] = (
                f"robot {robot.name}: the makespan bound {scene.max_makespan} is the limit: "
                f"its shortest path within N is {shortest} long"
            )
        limits = MappingProxyType({**said, "robots": [robot.name]})
        return blocking, report._replace(checked=f"robot {robot.name} alone: {report.checked}", limits=limits)
    return None


def _verify(
    scene: Scene,
    robots: set[int],
    obstacles: set[int],
    witnesses: dict[tuple[str, int], Raw],
    name: str,
    timeout: float | None,
) -> str:
    """Each witness is a plan of its part of the scene (`fleet_check`), a witness without an
    obstacle enters it, and a second solver finds no plan of (robots, obstacles); how."""
    bound = scene.max_makespan
    for (kind, x), raw in witnesses.items():
        keep = robots - {x} if kind == "robot" else robots
        among = obstacles if kind == "robot" else obstacles - {x}
        plans = restricted(tidied(raw), keep)
        problems = plan_violations(part(scene, keep, among), plans, bound)
        if kind == "obstacle" and not problems and not plan_violations(part(scene, keep, [x]), plans, bound):
            problems = [f"it keeps clear of obstacle {x} too"]
        if problems:
            raise SolverError(
                f"solver {name}: the witness plan without {kind} {x} fails the check: {problems[0]}"
            )
    status, how = _second_opinion(part(scene, robots, obstacles), name, timeout)
    if status != "unsat":
        raise SolverError(f"the blocking set of solver {name} is not blocking: {how} found a joint plan")
    who = count(len(robots), "robot") + " and " + count(len(obstacles), "obstacle")
    return (
        f"{how}: no joint plan of the {who} alone; {count(len(witnesses), 'plan')} checked, one without each"
    )


def _second_opinion(sub: Scene, name: str, timeout: float | None) -> tuple[str, str]:
    """The status of `sub` (the whole formula, every pair kept apart) by an SMT solver other
    than `name`, else by `name` itself; and who said it."""
    from .fleet import Asker

    adapter = second_solver(name)
    with closing(Asker(sub, adapter, False, timeout)) as ask:
        status, _ = ask(sub.max_makespan)
    return status, f"{adapter.name}, the whole formula"


def explained(result: Result, scene: Scene, adapter: Adapter, timeout: float | None) -> Result:
    """An unsat joint result with `blocking` and `explain` (`explain_fleet`), its time
    counted in `explain` and `total`."""
    t0 = time.perf_counter()
    found = explain_fleet(scene, adapter, timeout)
    if found is None:
        raise SolverError(
            f"{result.solver} found no joint plan, but the search for why found one with every robot"
        )
    blocking, report = found
    spent = time.perf_counter() - t0
    return result._replace(blocking=blocking, explain=report).timed(
        explain=spent, total=result.time["total"] + spent
    )
