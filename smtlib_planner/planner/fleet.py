"""Plans for scenes with robots (`robots:`): `core.solve` hands them here.

1. The presolve: a robot's start or goal in a clearance zone, or two robots whose starts
   (or goals) overlap, is unsat with the reason.
2. The strategy: `full` (the default, `auto`) asks for the whole formula (`smt.fleet`,
   every pair of two robots' pieces kept apart); `lazy` starts with none of the pairs,
   and adds the pairs a candidate plan has meet (its pieces neither apart in time nor
   in space) until a plan keeps every pair apart, or unsat: CBS's idea, inside one
   incremental solver.  Both answer the same question.
3. `--minimize makespan`: a bisection between the longest robot's own least time (its
   L1 distance) and the first plan's makespan, each question under an assumption on one
   incremental solver (fresh solves without one); the optimum is proved by an unsat one
   below it, or by the lower bound itself.  In a real scene the optimum is any rational:
   "strictly below the best plan's?" until unsat proves it exactly, with halvings and
   the simplest fraction of the gap asked between (`_real_least`).
4. Every plan is checked by `fleet_check`, which shares nothing with the encoder.
"""

from __future__ import annotations

import itertools
import time
from contextlib import closing
from fractions import Fraction
from typing import Any

from ..errors import OptionError, SolverError
from ..numbers import Num, exact, show_point, simplest_between
from ..progress import say
from ..scene.model import Point, Scene
from ..smt import fleet as encoding
from ..smt.encode import ORIGIN, EncodeOptions, declared_logic, scale_of
from ..smt.formula import Node, Problem, boolean, implies, lin
from ..solvers.base import Adapter, Answer, Incremental, Job
from .fleet_check import plan_violations
from .options import PlanOptions, incremental_for
from .path import blocked_reason, hits, length
from .reports import Goal, Minimized, Pairs, RobotPlan
from .runner import PRESOLVE, Result, every_smt_solver
from .timings import Timings

# lazy: every pair of pieces of two robots that met joins at once (False: only the pieces that
# met): 0.72 s against 92 s on 8 agents of maze-32-32-4 (docs/decisions.md)
WHOLE_PAIRS = True
# lazy: obstacles join each robot's formula as its candidate paths hit them, too
LAZY_OBSTACLES = False  # measured worse: 3.80x full in total, against 1.73x without (docs/decisions.md)
Raw = list[tuple[list[Point], list[Num]]]  # per robot: its N+1 waypoints and times, as solved


def fleet_job(
    scene: Scene,
    together: bool,
    bound: Num | None = None,
    counts: bool = False,
    obstacles: bool = True,
    strict: bool = False,
    layout: str = "shared",
) -> Job:
    """A job whose formula is the scene's with robots (`smt.fleet.encode_fleet`) in the
    encoding `layout`."""
    job = Job(scene, EncodeOptions(layout))
    t0 = time.perf_counter()
    job._problem = encoding.encode_fleet(
        scene, together=together, bound=bound, counts=counts, obstacles=obstacles, strict=strict,
        encoding=layout,
    )  # fmt: skip
    job.compile_seconds = time.perf_counter() - t0
    return job


def presolve(scene: Scene) -> str | None:
    """Why no joint plan can exist before any solving, or None."""
    for robot in scene.robots:
        reason = blocked_reason(encoding.robot_scene(scene, robot))
        if reason is not None:
            return f"{robot.name}: {reason}"
    if scene.max_makespan is not None:
        for robot in scene.robots:
            if length([robot.start, robot.goal]) > scene.max_makespan:
                return (
                    f"{robot.name} is {length([robot.start, robot.goal])} from its goal, "
                    f"more than the makespan bound {scene.max_makespan}"
                )
    for end in ("start", "goal"):
        for ra, rb in itertools.combinations(scene.robots, 2):
            p, q = getattr(ra, end), getattr(rb, end)
            sums = [Fraction(a) + Fraction(b) for a, b in zip(ra.size, rb.size, strict=True)]
            if all(abs(Fraction(x) - Fraction(y)) < s for x, y, s in zip(p, q, sums, strict=True)):
                return (
                    f"the {end}s of {ra.name} {show_point(p)} and {rb.name} {show_point(q)} overlap "
                    f"(their sizes keep them {show_point(tuple(exact(s) for s in sums))} apart)"
                )
    return None


def decoded(scene: Scene, problem: Problem, values: Any, layout: str = "shared") -> Raw:
    """Every robot's waypoints and times from a model."""
    out: Raw = []
    for move in encoding.motions(scene, layout):
        path = [encoding.point_of(values, v, ORIGIN, problem.scale) for v in move.vertices]
        times = [encoding.point_of(values, (t,), ORIGIN, problem.scale)[0] for t in move.times]
        out.append((path, times))
    return out


def tidied(raw: Raw) -> list[tuple[list[Point], list[Num]]]:
    """Each robot's plan without waypoints that repeat the one before at the same time, nor
    waits at its goal after its last move (it stays there all the same)."""
    out = []
    for path, times in raw:
        keep_p, keep_t = [path[0]], [times[0]]
        for p, t in zip(path[1:], times[1:], strict=True):
            if tuple(p) == tuple(keep_p[-1]) and t == keep_t[-1]:
                continue
            keep_p.append(p)
            keep_t.append(t)
        while len(keep_p) > 1 and tuple(keep_p[-1]) == tuple(keep_p[-2]):  # a wait at the goal: the hold
            keep_p.pop()
            keep_t.pop()
        out.append((keep_p, keep_t))
    return out


def meetings(scene: Scene, raw: Raw, layout: str = "shared") -> list[tuple[int, int, int, int]]:
    """The pairs (a, j, b, k) whose pieces the candidate plan has neither apart in time nor
    in space (what `smt.fleet.separation` asks of them)."""

    def piece(r: int, j: int) -> tuple[Fraction, Fraction | None, list[tuple[Fraction, Fraction]]]:
        path, times = raw[r]
        if j == encoding.HOLD:
            p = q = path[-1]
            start, end = Fraction(times[-1]), None
        else:
            p, q = path[j - 1], path[j]
            start, end = Fraction(times[j - 1]), Fraction(times[j])
        return start, end, [tuple(sorted((Fraction(a), Fraction(b)))) for a, b in zip(p, q, strict=True)]  # type: ignore[misc]

    found = []
    moves = encoding.motions(scene, layout)
    for a, b in itertools.combinations(range(len(scene.robots)), 2):
        if not encoding.meets(scene, a, b):
            continue
        gap = encoding.gap(scene, a, b, 1)  # the sizes' sum, in the scene's units (an int scene's rounded up)
        for j, k in itertools.product(moves[a].pieces(), moves[b].pieces()):
            sa, ea, box_a = piece(a, j)
            sb, eb, box_b = piece(b, k)
            if (ea is not None and ea <= sb) or (eb is not None and eb <= sa):
                continue
            apart = any(
                ha + g <= lb or hb + g <= la for (la, ha), (lb, hb), g in zip(box_a, box_b, gap, strict=True)
            )
            if not apart:
                found.append((a, j, b, k))
    return found


class Asker:
    """Answers "a joint plan with makespan <= bound?" for one scene and solver: on one
    incremental solver (lazy: its pairs added as plans meet), else by fresh solves."""

    def __init__(
        self,
        scene: Scene,
        adapter: Adapter,
        lazy: bool,
        timeout: float | None,
        counts: bool = False,
        layout: str = "shared",
    ) -> None:
        self.scene = scene
        self.layout = layout
        self.counts = counts
        self.adapter = adapter
        self.timeout = timeout
        self.lazy = lazy
        self.scale = scale_of(scene)
        self.form = incremental_for(adapter)
        self.solver: Incremental | None = None
        self.job: Job | None = None
        self.rounds = 0
        self.added: set[tuple[int, int, int, int]] = set()
        self.limits: set[str] = set()  # the activation literals declared (each limit once)
        self.loaded: dict[int, set[int]] = {}  # per robot, the obstacles in the formula (lazy)
        self.compile = 0.0
        self.solve = 0.0
        self.name = adapter.name

    def close(self) -> None:
        if self.solver is not None:
            self.solver.close()
            self.solver = None

    def __call__(
        self, bound: Num | None, total: Num | None = None, segments: int | None = None, below: str = ""
    ) -> tuple[str, Raw | None]:
        """A plan with makespan <= `bound` (and, with `total`, the robots' lengths summed
        at most it: the scene needs length variables, a `max_length`; with `segments`, at
        most that many segments that move or wait, all robots': made with `counts`), or
        unsat.  `below` "makespan" or "length": that limit is strict (< `bound`, < `total`)."""
        if self.form is None:
            if total is not None or segments is not None:
                raise OptionError(
                    "{} length or segments of several robots needs a solver with an incremental form",
                    "minimize",
                )
            return self._fresh(bound, below == "makespan")
        job = self._started()
        limits = self._limits(job, bound, total, segments, below)
        new = {name: node for name, node in limits.items() if name not in self.limits}
        self.limits.update(new)  # a limit asked again (a later goal's) is assumed, not declared again
        bools, nodes, assume = list(new), list(new.values()), list(limits)
        while True:
            self.rounds += 1
            answer = self._ask(bools, nodes, assume)
            bools, nodes = [], []
            if answer.status != "sat":
                return answer.status, None
            raw = decoded(self.scene, job.problem, answer.values, self.layout)
            met = []
            if self.lazy:
                met = [m for m in meetings(self.scene, raw, self.layout) if m not in self.added]
            hit = self._hit(raw) if self.lazy and LAZY_OBSTACLES else {}
            if not met and not hit:
                return "sat", raw
            nodes = [
                node
                for r, boxes in hit.items()
                for node in encoding.obstacle_nodes(self.scene, r, boxes, self.layout)
            ]
            if not met:
                continue
            if not self.lazy:  # pragma: no cover - the whole formula keeps every pair apart
                raise SolverError(f"solver {self.name} returned a plan whose robots meet")
            if WHOLE_PAIRS:  # every piece of two robots that met, against every piece of the other
                robots = {(a, b) for a, _, b, _ in met}
                met = [
                    p
                    for p in encoding.pairs(self.scene, self.layout)
                    if (p[0], p[2]) in robots and p not in self.added
                ]
            self.added.update(met)
            nodes += encoding.separations(self.scene, self.scale, met, self.layout)

    def _hit(self, raw: Raw) -> dict[int, list[Any]]:
        """Per robot, the obstacles not yet in the formula whose zones its candidate path
        enters; they join it for good (`LAZY_OBSTACLES`)."""
        out: dict[int, list[Any]] = {}
        for r, ((path, _), robot) in enumerate(zip(raw, self.scene.robots, strict=True)):
            zones = [box.zone(robot.clearance) for box in self.scene.obstacles]
            loaded = self.loaded.setdefault(r, set())
            found = {j for p, q in itertools.pairwise(path) for j in hits(p, q, zones)} - loaded
            if found:
                loaded.update(found)
                out[r] = [self.scene.obstacles[j] for j in sorted(found)]
        return out

    def _started(self) -> Job:
        """The job, and its incremental solver, made at the first question."""
        assert self.form is not None  # `__call__` asks fresh solves without one
        if self.solver is None:
            obstacles = not (self.lazy and LAZY_OBSTACLES)
            self.job = fleet_job(
                self.scene, not self.lazy, counts=self.counts, obstacles=obstacles, layout=self.layout
            )
            t0 = time.perf_counter()
            self.solver = self.form(self.job, self.timeout)
            self.name = self.form.name
            self.compile += self.job.compile_seconds
            self.solve += time.perf_counter() - t0
        assert self.job is not None
        return self.job

    def _limits(
        self, job: Job, bound: Num | None, total: Num | None, segments: int | None, below: str = ""
    ) -> dict[str, Node]:
        """Each limit of a question as an activation literal and what it implies (`below`:
        the goal whose limit is strict, its literal ``mklt...`` or ``lnlt...``)."""
        out: dict[str, Node] = {}
        if bound is not None:
            strict = below == "makespan"
            name = f"mk{'lt' if strict else ''}{self._tag(bound)}"
            out[name] = encoding.makespan_bound(self.scene, bound, self.scale, strict, self.layout)
        if total is not None:
            terms = tuple((1, name) for name in job.problem.lengths)
            op, lt = ("<", "lt") if below == "length" else ("<=", "")
            out[f"ln{lt}{self._tag(total)}"] = lin(op, terms, exact(Fraction(total) * self.scale))
        if segments is not None:
            names = [u for r, move in enumerate(encoding.motions(self.scene)) for u in encoding.used(move, r)]
            terms = (*((1, u) for u in names), (-len(names), ORIGIN))
            out[f"sg{segments}"] = lin("<=", terms, segments * self.scale)
        return {literal: implies(boolean(literal), node) for literal, node in out.items()}

    def _ask(self, bools: list[str], nodes: list[Node], assume: list[str]) -> Answer:
        assert self.solver is not None
        t0 = time.perf_counter()
        try:
            return self.solver.ask(bools, nodes, assume, self.timeout)
        finally:
            self.solve += time.perf_counter() - t0

    def _tag(self, bound: Num) -> str:
        value = Fraction(bound) * self.scale
        return str(value.numerator) if value.denominator == 1 else f"{value.numerator}_{value.denominator}"

    def _fresh(self, bound: Num | None, strict: bool = False) -> tuple[str, Raw | None]:
        job = fleet_job(self.scene, together=True, bound=bound, strict=strict, layout=self.layout)
        self.adapter.prepare(job)
        t0 = time.perf_counter()
        answer = self.adapter.check(job, self.timeout)
        self.solve += time.perf_counter() - t0
        self.compile += job.compile_seconds
        self.rounds += 1
        if answer.status != "sat":
            return answer.status, None
        return "sat", decoded(self.scene, job.problem, answer.values, self.layout)


def solve_fleet(
    scene: Scene, options: PlanOptions, adapter: Adapter | None, started: float | None = None
) -> Result:
    """The joint plan of a scene with robots, checked (module doc); `adapter` None: every
    installed SMT solver plans it, and their answers must agree (`_every_solver`)."""
    timings = Timings(started)
    _refuse(options, adapter)
    if adapter is None:
        return _every_solver(scene, options).timed(total=timings.since())
    if options.max_makespan is not None:  # the flag's bound, as the scene's (its scale counted)
        if scene.domain == "int" and Fraction(options.max_makespan).denominator != 1:
            raise OptionError(
                f"{{}} must be a whole number in an int scene, got {options.max_makespan}", "max_makespan"
            )
        scene = scene._replace(max_makespan=options.max_makespan)
    logic = declared_logic(scene)
    if options.presolve:
        reason = presolve(scene)
        if reason is not None:
            result = Result("unsat", PRESOLVE, logic, reason=reason, presolve="blocked", domain=scene.domain)
            return result._replace(scene=scene).timed(compile=0.0, solve=0.0, total=timings.since())
    # `auto` is full: to a first plan on 5 maps x 8 and 16 agents, lazy took 1.73x full's
    # time in total and up to 3.2x on one scene, gaining at most 1.7x (0.24 s against 0.42)
    # (benchmarks/records/fleet-strategy.md)
    lazy = options.strategy == "lazy"
    if lazy and incremental_for(adapter) is None:
        raise OptionError("{} lazy needs a solver with an incremental form", "strategy")
    asked = scene
    if (
        "length" in options.minimize and scene.max_length is None
    ):  # length variables, a bound every plan keeps
        most = max(robot.segments or scene.segments for robot in scene.robots)
        asked = scene._replace(max_length=most * max(scene.space))
    counts = "segments" in options.minimize
    layouts = _layouts(scene, options)
    spent = {"compile": 0.0, "solve": 0.0}
    bound = scene.max_makespan
    for layout in layouts:
        with closing(Asker(asked, adapter, lazy, options.timeout, counts, layout)) as ask:
            if options.minimize:
                status, raw, report = _least(scene, ask, options.minimize, bound)
            else:
                (status, raw), report = ask(bound), None
        spent["compile"] += ask.compile
        spent["solve"] += ask.solve
        if status == "sat":  # unsat, or unknown (a timeout): the next encoding answers
            break
        if layout != layouts[-1]:
            say(f"no plan in the {layout} encoding: the {layouts[-1]} one asked")
    if status not in ("sat", "unsat"):
        raise SolverError(f"solver {ask.name} answered {status!r}")
    plans = None
    if raw is not None:
        plans = _checked(scene, ask.name, raw, bound)
    chosen = [
        "several robots: full (lazy on request)" if options.strategy == "auto" else "",
        STAIR_FIRST if layouts == ("stair", "shared") else "",
    ]
    reason = STAIR_ONLY if status == "unsat" and layout == "stair" else None
    result = Result(
        status, ask.name, logic, times=spent, domain=scene.domain,
        strategy="lazy" if lazy else "full", encoding=layout, chosen="; ".join(filter(None, chosen)) or None,
        minimize=report, robots=plans, scene=scene, reason=reason,
        pairs=Pairs(ask.rounds, len(ask.added), _pair_count(scene, layout)) if lazy else None,
    )  # fmt: skip
    return result.timed(total=timings.since())


# `--encoding auto` with robots on a planar scene, no --minimize: the stair encoding first
# (its plans are plans of N pieces, checked like any), the shared one when it has none
# (a plan whose pieces do not alternate x and y, or one more slot than N, is not a stair
# plan): 1.82x faster to a first plan on 5 maps x 8 and 16 agents, 0.56-2.42x per scene
# (benchmarks/records/fleet-stair.md)
STAIR_FIRST = "stair first (the shared encoding when it has no plan)"
STAIR_ONLY = (
    "no plan of the stair encoding's form (N+1 slots alternating x and y, one of the end ones "
    "empty): not a proof for every plan of N pieces, which --encoding shared gives"
)


def _layouts(scene: Scene, options: PlanOptions) -> tuple[str, ...]:
    """The encodings asked in turn (`STAIR_FIRST`); `--encoding stair`: it alone, planar
    scenes and no --minimize (a least value needs every plan's)."""
    if options.encoding == "shared" or scene.dim != 2:
        if options.encoding == "stair":
            raise OptionError(f"{{}} stair is for planar scenes, not {scene.dim}D ones", "encoding")
        return ("shared",)
    if options.minimize:
        if options.encoding == "stair":
            raise OptionError("{} stair does not take --minimize with robots (shared does)", "encoding")
        return ("shared",)
    return ("stair",) if options.encoding == "stair" else ("stair", "shared")


def _every_solver(scene: Scene, options: PlanOptions) -> Result:
    """`--solver all`: each installed SMT solver plans the scene on its own (every plan
    checked), their statuses compared (`runner.every_smt_solver`).  (`--minimize` takes
    one solver.)"""
    return every_smt_solver(lambda adapter: solve_fleet(scene, options, adapter))


def _refuse(options: PlanOptions, adapter: Adapter | None) -> None:
    """What a scene with robots does not take (yet), as option errors."""
    if adapter is not None and not adapter.uses_smt:
        raise OptionError(
            f"{{}} {adapter.name} plans one robot; a scene with robots needs an SMT solver", "solver"
        )
    if options.smooth:
        raise OptionError("{} is for one robot; a scene with robots does not take it", "smooth")
    if options.encoding not in ("auto", "shared", "stair"):
        raise OptionError("{} a scene with robots takes the shared or the stair encoding", "encoding")


def _pair_count(scene: Scene, layout: str = "shared") -> int:
    return sum(1 for _ in encoding.pairs(scene, layout))


def _checked(scene: Scene, name: str, raw: Raw, bound: Num | None) -> tuple[RobotPlan, ...]:
    plans = tidied(raw)
    problems = plan_violations(scene, plans, bound)
    if problems:
        raise SolverError(f"solver {name} returned a joint plan that fails the check: {problems[0]}")
    return tuple(
        RobotPlan(robot.name, tuple(map(tuple, path)), tuple(times))
        for robot, (path, times) in zip(scene.robots, plans, strict=True)
    )


def lower_bound(scene: Scene) -> Num:
    """No robot arrives before its L1 distance from start to goal."""
    return max(length([robot.start, robot.goal]) for robot in scene.robots)


REAL_ROUNDS = 64  # a real scene's makespan or length: rounds of its search at most (`_real_least`)


def _least(
    scene: Scene, ask: Asker, goals: tuple[str, ...], bound: Num | None
) -> tuple[str, Raw | None, Minimized | None]:
    """The least makespan, the least sum of the robots' lengths, or the fewest segments in
    all (within the makespan `bound`), each by bisection on integers between a lower bound
    and the best plan's, or in a real scene for makespan and length by `_real_least`; with
    several goals, in their order, each kept at its least while the next is minimised
    (lexicographic)."""
    t0 = time.perf_counter()
    status, best = ask(bound)
    if best is None:
        return status, None, None
    limits: dict[str, Num | None] = {"makespan": bound, "length": None, "segments": None}
    entries: list[tuple[str, Goal]] = []
    kept = ""  # the goals already at their least, for the proofs of the next
    for goal in goals:
        named = {"makespan": "makespan", "length": "total length", "segments": "segments in all"}[goal]
        search = _real_least if scene.domain != "int" and goal != "segments" else _whole_least
        best, high, what, solves = search(scene, _Question(ask, limits, goal), named, best, kept)
        limits[goal] = high
        kept += f", {named} {high}"
        entries.append((goal, Goal(high, solves + (0 if entries else 1), what)))
    seconds = round(time.perf_counter() - t0, 6)
    return "sat", best, Minimized(tuple(entries), seconds, "incremental" if ask.form else "fresh")


class _Question:
    """ "A plan with `goal` at most `value` (below it, `strict`), the goals before it kept
    at their least (`limits`)?", put to `ask`; raises on an answer that is neither."""

    def __init__(self, ask: Asker, limits: dict[str, Num | None], goal: str) -> None:
        self.ask, self.limits, self.goal = ask, limits, goal

    def __call__(self, value: Num, strict: bool = False) -> Raw | None:
        asked = {**self.limits, self.goal: value}
        segments = asked["segments"]
        status, raw = self.ask(
            asked["makespan"],
            total=asked["length"],
            segments=None if segments is None else int(segments),
            below=self.goal if strict else "",
        )
        if status == "sat" and raw is not None:
            return raw
        if status != "unsat":
            raise SolverError(f"solver {self.ask.name} answered {status!r}")
        return None


class _Bracket:
    """One goal's search: the best plan and its value (`high`), the bound below which every
    value is refuted (`low`) and what refuted it (`what`), the solves asked."""

    def __init__(self, scene: Scene, question: _Question, named: str, best: Raw, kept: str) -> None:
        self.question, self.named, self.kept = question, named, kept
        self.low, self.what = _lower(scene, question.goal)
        self.best, self.high = best, _measure(question.goal, best)
        self.solves = 0

    def at_most(self, value: Num, refuted: Num, low_word: str = "at least") -> bool:
        """Ask for a plan of at most `value`: sat makes it the best (True); unsat makes
        `refuted` the low end (False)."""
        say(f"the least {self.named}: {low_word} {self.low}, at most {self.high}; asking {value}")
        raw = self.question(value)
        self.solves += 1
        if raw is not None:
            self.best, self.high = raw, _measure(self.question.goal, raw)
            return True
        self.low, self.what = refuted, f"unsat with {self.named} <= {value}{self.kept}"
        return False

    def found(self) -> tuple[Raw, Num, str, int]:
        return self.best, self.high, self.what, self.solves


def _whole_least(
    scene: Scene, question: _Question, named: str, best: Raw, kept: str
) -> tuple[Raw, Num, str, int]:
    """The least value of an integer goal by bisection: the best plan, the value, its proof
    and the solves."""
    bracket = _Bracket(scene, question, named, best, kept)
    while bracket.low < bracket.high:
        middle = (bracket.low + bracket.high) // 2
        bracket.at_most(middle, middle + 1)
    return bracket.found()


def _real_least(
    scene: Scene, question: _Question, named: str, best: Raw, kept: str
) -> tuple[Raw, Num, str, int]:
    """The least makespan or total length of a real scene, exactly (any rational).  The
    least lies in the bracket (low, high]: high the best plan's value, low the lower bound
    (closed until a question below it is unsat).  Each round asks "below high?" (unsat:
    high is the least, proved), then "at most the simplest fraction inside?" and "at most
    the middle?", each answer narrowing the bracket.  Asked only "below high?", a solver
    answers with plans that approach the least and never reach it (a model of a strict
    bound lies inside the gap); the halvings narrow the bracket until the least, a
    fraction of bounded denominator, is its simplest fraction, which is then asked
    (`numbers.simplest_between`).  REAL_ROUNDS bounds the rounds."""
    bracket = _Bracket(scene, question, named, best, kept)
    low_open = False  # True once "at most low" was unsat
    for _ in range(REAL_ROUNDS):
        if bracket.high == bracket.low and not low_open:
            return bracket.found()  # the lower bound itself
        high = bracket.high
        say(f"the least {named}: above {bracket.low}, at most {high}; asking below {high}")
        raw = question(high, strict=True)
        bracket.solves += 1
        if raw is None:
            bracket.what = f"unsat with {named} < {high}{kept}"
            return bracket.found()
        better = _measure(question.goal, raw)
        if better >= high:
            raise SolverError(
                f"solver {question.ask.name} gave a plan of {named} {better} when asked below {high}"
            )
        bracket.best, bracket.high = raw, better
        for pick in (simplest_between, None):
            if bracket.high != bracket.low or low_open:
                low, high = Fraction(bracket.low), Fraction(bracket.high)
                value = exact(pick(low, high, low_open, True) if pick else (low + high) / 2)
                low_open |= not bracket.at_most(value, value, "above" if low_open else "at least")
    raise SolverError(
        f"solver {question.ask.name}: the least {named} not found in {REAL_ROUNDS} rounds "
        f"(above {bracket.low}, at most {bracket.high}): stopped"
    )


def _lower(scene: Scene, goal: str) -> tuple[Num, str]:
    """A bound no plan beats (a plan may reach it), and why."""
    if goal == "makespan":
        return lower_bound(scene), "lower bound: the longest robot's own distance"
    if goal == "length":
        return exact(
            sum((Fraction(length([r.start, r.goal])) for r in scene.robots), Fraction(0))
        ), "lower bound: the robots' own distances"
    moves = sum(sum(a != b for a, b in zip(r.start, r.goal, strict=True)) for r in scene.robots)
    return moves, "lower bound: a segment per axis each robot must move along"


def _measure(goal: str, raw: Raw) -> Num:
    """A plan's makespan, its robots' lengths summed, or its segments in all (as tidied:
    the plan that is reported), exact."""
    if goal == "makespan":
        return exact(Fraction(max(times[-1] for _, times in raw)))
    if goal == "length":
        return exact(sum((Fraction(length(path)) for path, _ in raw), Fraction(0)))
    return sum(len(path) - 1 for path, _ in tidied(raw))


def decode_fleet(scene: Scene, answer: str, source: str = "answer") -> Result:
    """What a solver printed for `planc SCENE` of a scene with robots, its joint plan checked
    (`api.decode`); an unsat is the solver's word (`unsat_checked: none`: no second method
    plans several robots yet)."""
    from ..solvers.answer import parse_answer

    t0 = time.perf_counter()
    job = fleet_job(scene, together=True)
    found = parse_answer(source, answer, "", 0, job.problem.names())
    plans = None
    if found.status == "sat":
        plans = _checked(scene, source, decoded(scene, job.problem, found.values), scene.max_makespan)
    times = {"compile": job.compile_seconds, "total": time.perf_counter() - t0}
    return Result(
        found.status, "decode", declared_logic(scene), times=times, domain=scene.domain, encoding="shared",
        robots=plans, scene=scene, unsat_checked="none" if found.status == "unsat" else None,
    )  # fmt: skip
