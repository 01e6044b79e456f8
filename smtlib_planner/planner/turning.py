"""Plans for a robot that turns (`poses:`): `core.solve` hands such scenes here.

1. The presolve: the start in pose 0's zones, or the goal in the zones of every pose it
   may end in, is unsat with the reason.
2. The strategy: `full` asks the formula of `smt.turning` (every pose's obstacles, every
   turn) at the scene's N; `lazy` (`auto` from `LAZY_FROM` boxes) starts without
   obstacles and adds the boxes each candidate plan meets (`_solve_lazy`).  `--minimize
   segments|length` bisects below the first plan's count or length (`_minimized`);
   `--solver all` compares every solver.
3. The plan (waypoints and a pose per segment) is tidied (segments of length 0 that turn
   nowhere dropped, runs in one pose and direction joined) and checked by
   `turning_violations`, which shares nothing with the encoder: each segment against its
   pose's boxes, each turn against its list and its boxes, by `path.hits`.
4. The import of a 3D robot that turns (`turning_scene`): the cover of each rotation set
   (`scene.rotations`), its N the fewest segments found (`fewest_segments`), the cell side
   halved while no set has a plan.
"""

from __future__ import annotations

import itertools
import time
from fractions import Fraction
from typing import TYPE_CHECKING, Any

from ..errors import OptionError, SolverError
from ..numbers import Num, count, exact, show_point
from ..progress import say
from ..scene.model import Box, Point, Scene, zones_of
from ..smt.encode import EncodeOptions, declared_logic
from ..smt.formula import Node
from ..smt.turning import Parts, all_parts, encode_turning, obstacle_nodes
from ..solvers.base import Adapter, IncrementalForm, Job
from .forms import incremental_for
from .options import PlanOptions
from .path import FloatIndex, hits, length
from .reports import Lazy
from .runner import PRESOLVE, Result, every_smt_solver
from .timings import Timings

if TYPE_CHECKING:
    from ..scene.mesh import WorldProblem

Plan = tuple[list[Point], list[int]]  # waypoints, and one pose per segment


def _zones(scene: Scene, boxes: tuple[Box, ...]) -> list[tuple[Point, Point]]:
    return zones_of(boxes, scene.clearance)


# the zones (and their float index) of the boxes last asked for, by the boxes' identity:
# the import's search for N asks one scene's thousands of boxes at every N
_KNOWN: dict[int, tuple[tuple[Box, ...], Num, list[tuple[Point, Point]], FloatIndex | None]] = {}
KEEP = 256  # sets of boxes kept


def _indexed(scene: Scene, boxes: tuple[Box, ...]) -> tuple[list[tuple[Point, Point]], FloatIndex | None]:
    """`boxes`' zones at the scene's clearance, and a float index of them when they are many."""
    kept = _KNOWN.get(id(boxes))
    if kept is not None and kept[0] is boxes and kept[1] == scene.clearance:
        return kept[2], kept[3]
    zones = _zones(scene, boxes)
    index = FloatIndex(zones) if len(zones) >= INDEX_FROM else None
    if len(_KNOWN) >= KEEP:
        _KNOWN.clear()
    _KNOWN[id(boxes)] = (boxes, scene.clearance, zones, index)
    return zones, index


INDEX_FROM = 256  # zones from which the lazy strategy's checks pick candidates by floats


def pose_boxes(scene: Scene, pose: int) -> tuple[Box, ...]:
    """The obstacles of `pose` (pose 0's are the scene's)."""
    return scene.obstacles if pose == 0 else scene.poses[pose].obstacles


def turn_boxes(scene: Scene) -> dict[tuple[int, int], tuple[Box, ...]]:
    """Each turn's obstacles, both ways round."""
    out = {}
    for turn in scene.turns:
        a, b = turn.between
        out[(a, b)] = out[(b, a)] = turn.obstacles
    return out


def presolve(scene: Scene) -> str | None:
    """Why no plan can exist before any solving, or None."""
    if hits(scene.start, scene.start, _zones(scene, scene.obstacles)):
        return f"the start {show_point(scene.start)} lies in a clearance zone of pose 0 (the start's)"
    ends = range(len(scene.poses)) if scene.goal_pose is None else [scene.goal_pose]
    if all(hits(scene.goal, scene.goal, _zones(scene, pose_boxes(scene, p))) for p in ends):
        which = "of every pose" if scene.goal_pose is None else f"of pose {scene.goal_pose} (the goal's)"
        return f"the goal {show_point(scene.goal)} lies in a clearance zone {which}"
    return None


def decoded(problem: Any, values: Any, count: int) -> Plan:
    """The waypoints and each segment's pose of a model."""
    origin, k = values[problem.origin], problem.scale
    points = [tuple(exact(Fraction(values[v] - origin) / k) for v in vertex) for vertex in problem.vertices]
    poses = []
    for name in problem.poses:
        value = Fraction(values[name] - origin)
        if value.denominator != 1 or not 0 <= value < count:
            raise SolverError(
                f"the model gives segment {name[1:]} the pose {value}, not one of 0..{count - 1}"
            )
        poses.append(int(value))
    return points, poses


def tidied(plan: Plan) -> Plan:
    """The same motion in fewer segments: a segment of length 0 in the pose before it (or,
    first, in pose 0) or after it is dropped; two segments in one pose that run on in one
    direction are joined."""
    points, poses = plan
    segs = [(p, q, r) for (p, q), r in zip(itertools.pairwise(points), poses, strict=True)]
    kept: list[tuple[Point, Point, int]] = []
    for i, (p, q, r) in enumerate(segs):
        before = kept[-1][2] if kept else 0
        after = segs[i + 1][2] if i + 1 < len(segs) else None
        if tuple(p) == tuple(q) and r in (before, after):
            continue
        if kept and kept[-1][2] == r and _on(kept[-1][0], kept[-1][1], q):
            kept[-1] = (kept[-1][0], q, r)
            continue
        kept.append((p, q, r))
    if not kept:  # start = goal in pose 0
        return [points[0]], []
    return [kept[0][0], *(q for _, q, _ in kept)], [r for _, _, r in kept]


def _on(a: Point, b: Point, c: Point) -> bool:
    """Whether a -> b -> c runs along one axis in one direction (a != b)."""
    if tuple(a) == tuple(b):
        return False
    moved = [i for i in range(len(a)) if a[i] != b[i] or b[i] != c[i]]
    return len(moved) == 1 and (b[moved[0]] - a[moved[0]]) * (c[moved[0]] - b[moved[0]]) >= 0


def turning_violations(scene: Scene, plan: Plan) -> list[str]:
    """Every way a plan breaks the scene (empty when it is a valid plan)."""
    points, poses = plan
    problems = []
    if not points or tuple(points[0]) != tuple(scene.start) or tuple(points[-1]) != tuple(scene.goal):
        return ["the plan does not run from the start to the goal"]
    if len(poses) != len(points) - 1:
        return [f"{len(poses)} poses for {len(points) - 1} segments"]
    if len(poses) > scene.segments:
        problems.append(f"{len(poses)} segments, more than N = {scene.segments}")
    for p in points:
        if any(not 0 <= v <= w for v, w in zip(p, scene.space, strict=True)):
            problems.append(f"vertex {list(p)} lies outside the space")
        if scene.domain == "int" and any(Fraction(v).denominator != 1 for v in p):
            problems.append(f"vertex {list(p)} is not on the integer grid")
    turns = turn_boxes(scene)
    zones = {r: _indexed(scene, pose_boxes(scene, r)) for r in set(poses) | {0}}
    for i, ((p, q), r) in enumerate(zip(itertools.pairwise(points), poses, strict=True), 1):
        if sum(a != b for a, b in zip(p, q, strict=True)) > 1:
            problems.append(f"segment {i} {list(p)} -> {list(q)} is not axis-parallel")
            continue
        for j in hits(p, q, *zones[r]):
            label = pose_boxes(scene, r)[j].label(j)
            problems.append(f"segment {i} {list(p)} -> {list(q)} in pose {r} enters the clearance of {label}")
    if not poses and hits(scene.start, scene.start, *zones[0]):
        problems.append("the start lies in a clearance zone of pose 0")
    ends = [0, *poses, *([] if scene.goal_pose is None else [scene.goal_pose])]
    for i, (a, b) in enumerate(itertools.pairwise(ends)):  # turn i is at waypoint i
        if a == b:
            continue
        point = points[i]
        if (a, b) not in turns:
            problems.append(f"the turn at {list(point)} from pose {a} to {b} is not one of the scene's turns")
        elif hits(point, point, *_indexed(scene, turns[(a, b)])):
            problems.append(f"the turn at {list(point)} from pose {a} to {b} meets its turn's obstacles")
    if scene.max_length is not None and length(points) > scene.max_length:
        problems.append(f"length {length(points)} exceeds L = {scene.max_length}")
    return problems


def _plan_fields(scene: Scene, name: str, problem: Any, values: Any, discard: Any = None) -> dict[str, Any]:
    """A sat answer's plan, checked, tidied and checked again, as the result's fields; a
    plan that fails the check is a `SolverError` from solver `name` (`discard()` called)."""
    plan = decoded(problem, values, len(scene.poses))
    problems = turning_violations(scene, plan)
    if problems:
        if discard is not None:
            discard()
        raise SolverError(f"solver {name} returned a plan that fails the check: {problems[0]}")
    plan = tidied(plan)
    problems = turning_violations(scene, plan)
    if problems:  # pragma: no cover - tidying keeps every check
        raise AssertionError(f"tidying broke a valid plan: {problems[0]}")
    fields: dict[str, Any] = {"path": plan[0], "poses": tuple(plan[1])}
    rotations = [scene.poses[r].rotation for r in plan[1]]
    if all(q is not None for q in rotations):
        fields["rotations"] = tuple(q for q in rotations if q is not None)
    return fields


def decode_turning(scene: Scene, answer: str, source: str = "answer") -> Result:
    """What a solver printed for `planc SCENE` of a robot that turns, its plan checked
    (`api.decode`); an unsat is the solver's word (`unsat_checked: none`)."""
    from ..solvers.answer import parse_answer

    t0 = time.perf_counter()
    problem = encode_turning(scene)
    found = parse_answer(source, answer, "", 0, problem.names())
    fields = _plan_fields(scene, source, problem, found.values) if found.status == "sat" else {}
    if found.status == "unsat":
        fields["unsat_checked"] = "none"
        fields["reason"] = unsat_reason(scene)
    times = {"compile": time.perf_counter() - t0, "total": time.perf_counter() - t0}
    return Result(
        found.status, "decode", declared_logic(scene), times=times, domain=scene.domain, encoding="shared",
        scene=scene, rotation_set=scene.rotation_set, **fields,
    )  # fmt: skip


def unsat_reason(scene: Scene) -> str:
    """What an unsat answer proves for a robot that turns: no plan in N segments with these
    poses and turns (and, for an imported scene, about its cover)."""
    poses = count(len(scene.poses), "pose")
    if scene.rotation_set:
        poses += f" of the rotation set {scene.rotation_set}"
    about = "; a proof about the cover (conservative)" if scene.cover else ""
    within = count(scene.segments, "segment")
    return f"no plan within {within} with {poses} and {count(len(scene.turns), 'turn')}{about}"


def _refuse(options: PlanOptions, adapter: Adapter | None) -> None:
    """What a robot that turns does not take (yet), said before any work."""
    if adapter is not None and not adapter.uses_smt:
        raise OptionError(
            f"{{}} {adapter.name} plans translations only; a robot that turns takes an SMT solver", "solver"
        )
    if adapter is None and options.minimize:
        raise OptionError("{} takes one solver", "minimize")
    if options.smooth:
        raise OptionError("{} is not there yet for a robot that turns (poses:)", "smooth")
    if adapter is None and options.explain:
        raise OptionError("{} takes one solver", "explain")
    if options.strategy not in ("auto", "full", "lazy"):
        raise OptionError(f"{{}} {options.strategy}: a robot that turns is planned full or lazy", "strategy")
    if options.strategy == "lazy" and adapter is not None and incremental_for(adapter) is None:
        raise OptionError("{} lazy needs a solver with an incremental form", "strategy")


def solve_turning(
    scene: Scene, options: PlanOptions, adapter: Adapter | None, started: float | None = None
) -> Result:
    """The plan of a robot that turns, checked (module doc)."""
    timings = Timings(started)
    _refuse(options, adapter)
    if adapter is None:
        return _every_solver(scene, options).timed(total=timings.since())
    if options.minimize:
        return _minimized(scene, options, adapter).timed(total=timings.since())
    logic = declared_logic(scene)
    reason = presolve(scene) if options.presolve else None
    if reason is not None:
        result = Result("unsat", PRESOLVE, logic, reason=reason, presolve="blocked", domain=scene.domain)
        return result._replace(scene=scene, rotation_set=scene.rotation_set).timed(
            compile=0.0, solve=0.0, total=timings.since()
        )
    lazy = _lazy_chosen(scene, options, adapter)
    if lazy is not None:
        return _solve_lazy(scene, lazy, options, logic)[0].timed(total=timings.since())
    job = Job(scene, EncodeOptions("shared"))
    t0 = time.perf_counter()
    job._problem = encode_turning(scene)
    job.compile_seconds = time.perf_counter() - t0
    adapter.prepare(job)
    say(f"asking {adapter.name}: N = {scene.segments}, {len(scene.poses)} poses, {len(scene.turns)} turns")
    t1 = time.perf_counter()
    answer = adapter.check(job, options.timeout)
    solve = time.perf_counter() - t1
    if answer.status not in ("sat", "unsat", "unknown"):
        raise SolverError(f"solver {adapter.name} answered {answer.status!r}")
    fields = (
        _plan_fields(scene, adapter.name, job.problem, answer.values, adapter.discard)
        if answer.status == "sat"
        else {}
    )
    if answer.status == "unsat":
        fields["reason"] = unsat_reason(scene)
        if adapter.foreign:  # no second method plans turns yet
            fields["unsat_checked"] = "none"
    result = Result(
        answer.status, adapter.name, logic, times={"compile": job.compile_seconds, "solve": solve},
        domain=scene.domain, strategy="full", encoding="shared", scene=scene,
        rotation_set=scene.rotation_set, **fields,
    )  # fmt: skip
    return result.timed(total=timings.since())


def _every_solver(scene: Scene, options: PlanOptions) -> Result:
    """`--solver all`: each installed SMT solver plans the scene on its own (every plan
    checked), their statuses compared (`runner.every_smt_solver`)."""
    return every_smt_solver(lambda adapter: solve_turning(scene, options, adapter))


def _minimized(scene: Scene, options: PlanOptions, adapter: Adapter) -> Result:
    """`--minimize segments|length` (or both, in order): a plan at the scene's N, then
    `optimize.minimize`'s bisections, each question a fresh solve of this planner (full or
    lazy, every plan checked); each least value is proved by an unsat just below it.  The
    length is the path's (a turn in place adds none), its least a multiple of one over the
    scene's denominator (every pose's and turn's numbers count in it), as for one robot."""
    from .optimize import minimize
    from .reports import Minimized

    once = options._replace(minimize=())
    t0 = time.perf_counter()

    def decide(asked: Scene) -> Result:
        return solve_turning(asked, once, adapter)

    best = minimize(scene, list(options.minimize), decide, hints=False)
    if best.minimize is None:
        return best
    goals = list(best.minimize.goals)
    first, goal = goals[0]
    goals[0] = (first, goal._replace(solves=goal.solves + 1))  # the first plan's solve too
    return best._replace(minimize=Minimized(tuple(goals), time.perf_counter() - t0, "fresh"))


# `auto` takes the lazy strategy from this many boxes in all (every pose's and turn's), where
# the solver has an incremental form: benchmarks/records/turning.md
LAZY_FROM = 200


def _lazy_chosen(scene: Scene, options: PlanOptions, adapter: Adapter) -> IncrementalForm | None:
    """The incremental form to plan lazily with, or None for the full formula."""
    if options.strategy == "full":
        return None
    form = incremental_for(adapter)
    if options.strategy == "lazy":
        return form
    boxes = sum(len(b) for b in all_parts(scene)[0].values()) + sum(len(t.obstacles) for t in scene.turns)
    return form if boxes >= LAZY_FROM else None


def hit_parts(scene: Scene, plan: Plan, loaded: Parts) -> Parts:
    """The boxes not yet `loaded` that the plan's segments (in their poses), its turns, or
    its standing at the start (pose 0) and goal (the goal pose) meet."""
    points, poses = plan
    found_poses: dict[int, set[int]] = {}
    found_turns: dict[tuple[int, int], set[int]] = {}
    own = {turn.between: turn.obstacles for turn in scene.turns}

    def hit(p: Point, q: Point, pose: int) -> None:
        zones, index = _indexed(scene, pose_boxes(scene, pose))
        found_poses.setdefault(pose, set()).update(hits(p, q, zones, index))

    for (p, q), r in zip(itertools.pairwise(points), poses, strict=True):
        hit(p, q, r)
    hit(points[0], points[0], 0)
    if scene.goal_pose is not None:
        hit(points[-1], points[-1], scene.goal_pose)
    order = [0, *poses, *([] if scene.goal_pose is None else [scene.goal_pose])]
    for i, (a, b) in enumerate(itertools.pairwise(order)):
        key = (a, b) if (a, b) in own else (b, a)
        if a != b and key in own:
            zones, index = _indexed(scene, own[key])
            found_turns.setdefault(key, set()).update(hits(points[i], points[i], zones, index))

    def new(boxes: tuple[Box, ...], found: set[int], held: tuple[Box, ...]) -> tuple[Box, ...]:
        kept = set(held)
        return tuple(box for j, box in enumerate(boxes) if j in found and box not in kept)

    poses_new = {
        r: new(pose_boxes(scene, r), found, loaded[0].get(r, ())) for r, found in found_poses.items()
    }
    turns_new = {t: new(own[t], found, loaded[1].get(t, ())) for t, found in found_turns.items()}
    return {r: b for r, b in poses_new.items() if b}, {t: b for t, b in turns_new.items() if b}


def _solve_lazy(
    scene: Scene, form: IncrementalForm, options: PlanOptions, logic: str, start: Parts | None = None
) -> tuple[Result, Parts]:
    """The lazy strategy: the formula with the boxes of `start` (default: none), then, round
    by round, the boxes that the last candidate plan meets (each pose's, each turn's) added
    to the same incremental solver, until a plan meets none (it is then checked in full) or
    unsat (a subset of the obstacles already leaves no plan).  Also returns the boxes it
    loaded, for the next question on the same obstacles (`fewest_segments`)."""
    loaded: Parts = ({}, {}) if start is None else (dict(start[0]), dict(start[1]))
    job = Job(scene, EncodeOptions("shared"))
    t0 = time.perf_counter()
    problem = encode_turning(scene, loaded)
    job._problem = problem
    job.compile_seconds = time.perf_counter() - t0
    solver = form(job, options.timeout)
    rounds, nodes = 0, list[Node]()
    solve = 0.0
    fields: dict[str, Any] = {}
    try:
        while True:
            rounds += 1
            t1 = time.perf_counter()
            answer = solver.ask([], nodes, [], options.timeout)
            solve += time.perf_counter() - t1
            if answer.status != "sat":
                break
            plan = decoded(problem, answer.values, len(scene.poses))
            new = hit_parts(scene, plan, loaded)
            if not new[0] and not new[1]:
                fields = _plan_fields(scene, form.name, problem, answer.values)
                break
            for r, boxes in new[0].items():
                loaded[0][r] = (*loaded[0].get(r, ()), *boxes)
            for t, boxes in new[1].items():
                loaded[1][t] = (*loaded[1].get(t, ()), *boxes)
            added = sum(map(len, new[0].values())) + sum(map(len, new[1].values()))
            say(f"lazy round {rounds}: {added} boxes more")
            t2 = time.perf_counter()
            nodes = [node for _, node in obstacle_nodes(scene, problem, new)]
            job.compile_seconds += time.perf_counter() - t2
    finally:
        solver.close()
    if answer.status not in ("sat", "unsat", "unknown"):
        raise SolverError(f"solver {form.name} answered {answer.status!r}")
    if answer.status == "unsat":
        fields["reason"] = unsat_reason(scene)
    total = sum(map(len, all_parts(scene)[0].values())) + sum(len(t.obstacles) for t in scene.turns)
    held = sum(map(len, loaded[0].values())) + sum(map(len, loaded[1].values()))
    result = Result(
        answer.status, form.name, logic, times={"compile": job.compile_seconds, "solve": solve},
        domain=scene.domain, strategy="lazy", encoding="shared", scene=scene, rotation_set=scene.rotation_set,
        lazy=Lazy(rounds, held, total, "hits"), **fields,
    )  # fmt: skip
    return result, loaded


TURNING_MOST = 64  # `fewest_segments` stops here


def turning_scene(
    problem: WorldProblem,
    rotations: str,
    resolution: float | None,
    up: int,
    segments: int | None = None,
    steps: Any = None,
) -> tuple[Scene, list[str], float]:
    """The scene of a robot that turns through the set `rotations` (`auto`: the sets of
    `rotations.AUTO`), its N the fewest segments the SMT search finds (`fewest_segments`).

    Round by round, each set still open is asked on the cover as it is, in order; the first
    with a plan is taken.  A set's "no plan" rests on the boxes its search loaded last (the
    lazy strategy's; every box without it): the pieces of the world under them
    (`scene.pieces`, one set of pieces shared by all the sets) are cut finer after the
    round, and a set whose proof rests on final pieces only (R / 16, or too large to cut)
    is closed: no plan, proved of a cover fine where the proof rests.  Returns the scene,
    what each set gave, and the cell side R."""
    import numpy as np

    from ..scene.mesh import default_resolution
    from ..scene.rotations import AUTO, TurningCover, has_orientation, orientations

    say = steps or (lambda step, done=None: None)
    if resolution is None:
        resolution = default_resolution(problem.world, problem.bounds)
    order = AUTO if rotations == "auto" else (rotations,)
    names = list(order)
    words: dict[str, str] = {}  # every set's last word
    if rotations == "auto" and problem.goal_orientation is not None:  # the sets that can end as asked
        start = problem.robot.start
        for name in AUTO:
            if has_orientation(orientations(name, up, start), problem.goal_orientation) is None:
                words[name] = f"{name}: the goal's orientation is not one of its poses"
        names = [name for name in AUTO if name not in words]
        if not names:
            from ..scene.mesh import fail

            sets = ", ".join(AUTO)
            raise fail(
                problem.world.source, "goal.theta", f"the goal's orientation is in no set auto tries ({sets})"
            )
    covers: dict[str, TurningCover] = {}
    closed: set[str] = set()  # the sets whose "no plan" rests on final pieces only
    cut = 0
    for rounds in itertools.count():
        under = []
        for name in [n for n in names if n not in closed]:
            if name not in covers:
                say(f"covering the world for the rotation set {name} at cell side {resolution:g}")
                shared = next(iter(covers.values())).pieces if covers else None
                covers[name] = TurningCover(
                    problem.world, problem.robot, resolution, name, up, (problem.start, problem.goal),
                    problem.bounds, problem.name, report=steps, pieces=shared,
                )  # fmt: skip
            cover = covers[name]
            scene, sources = cover.scene()
            scene = goal_pose(scene, problem.goal_orientation, name)
            if rounds == 0:
                _ends_clear(scene)  # a finer cover only shrinks
            say(f"finding the fewest segments with {name}")
            carried: Parts = ({}, {})
            n, how, found = fewest_segments(scene, segments, carried)
            finer = f", {cut} pieces of the cover cut finer in {rounds} rounds" if rounds else ""
            if found:
                before = [words[other] for other in order[: order.index(name)] if other in words]
                tried = [*before, f"{name} at cell side {resolution:g}{finer}: {how}"]
                return joined(scene._replace(segments=n)), tried, resolution
            which = cover.under(scene, sources, carried)
            if cover.pieces.final(which).all():
                closed.add(name)
                words[name] = f"{name} at cell side {resolution:g}{finer}: {how}; {cover.tightness(which)}"
            else:
                under.append(which)
                words[name] = f"{name} at cell side {resolution:g}{finer}: {how} (on pieces not all final)"
            last = (scene, n)
        if len(closed) == len(names):
            break
        done = covers[names[0]].refine(np.concatenate(under))
        cut += done
        say(f"no plan yet: {done} pieces of the cover cut finer")
    scene, n = last
    return joined(scene._replace(segments=n)), [words[name] for name in order if name in words], resolution


def joined(scene: Scene) -> Scene:
    """The scene with each pose's and each turn's boxes joined where their zones make one
    box (`mesh.joined_boxes`: the same zones, so the same plans and proofs; about half as
    many boxes where pieces cut to different sides meet)."""
    from ..scene.mesh import joined_boxes

    poses = tuple(
        p._replace(obstacles=tuple(joined_boxes(p.obstacles, scene.clearance))) for p in scene.poses
    )
    turns = tuple(
        t._replace(obstacles=tuple(joined_boxes(t.obstacles, scene.clearance))) for t in scene.turns
    )
    return scene._replace(
        poses=poses, turns=turns, obstacles=poses[0].obstacles if poses else scene.obstacles
    )


def _ends_clear(scene: Scene) -> None:
    """Refuse an import whose start lies in pose 0's cover, or whose goal lies in the cover
    of every pose it may end in (exit 2, as for a robot that does not turn)."""
    from ..scene.mesh import fail

    reason = presolve(scene)
    if reason is not None:
        key = "--start" if reason.startswith("the start") else "--goal"
        raise fail(scene.source, key, f"{reason}: the robot there meets the world, or nearly")


def goal_pose(scene: Scene, goal: tuple[float, ...] | None, name: str) -> Scene:
    """An OMPL.app goal orientation as the pose the plan must end in (exit 2 when the set
    has no such pose)."""
    if goal is None:
        return scene
    from ..scene.rotations import has_orientation

    k = has_orientation([pose.rotation for pose in scene.poses if pose.rotation is not None], goal)
    if k is not None:
        return scene._replace(goal_pose=k)
    from ..scene.mesh import fail

    raise fail(scene.source, "goal.theta", f"the goal's orientation is not one of the rotation set {name}'s")


def fewest_segments(scene: Scene, given: int | None, carried: Parts | None = None) -> tuple[int, str, bool]:
    """N as given, or the fewest segments with which yices finds a plan (1, 2, 4, ... up to
    `TURNING_MOST`, then halving the gap to the last N without one): (N, how, found).
    Asking `TURNING_MOST` first settles a set without a plan in one question, but where
    there is a plan the solver's at 64 wanders: cube's 204,752 boxes took 35 s there
    against 9 s for the doubling's questions (benchmarks/records/turning.md)."""
    from ..solvers.registry import get_solver

    if given is not None:
        return given, "as given", True
    adapter = get_solver("yices")
    options = PlanOptions.make(solver="yices")
    form = _lazy_chosen(scene, options, adapter)
    if carried is None:  # what the lazy questions loaded, for the next one (and the caller)
        carried = ({}, {})

    def sat(n: int) -> bool:
        asked = scene._replace(segments=n)
        if form is None:  # the whole formula: an unsat rests on every box
            everything = all_parts(asked)
            carried[0].update(everything[0])
            carried[1].update(everything[1])
            return solve_turning(asked, options, adapter).status == "sat"
        result, loaded = _solve_lazy(asked, form, options, declared_logic(asked), carried)
        carried[0].update(loaded[0])
        carried[1].update(loaded[1])
        return result.status == "sat"

    low, n = 0, 1  # no plan with `low` segments
    while not sat(n):
        low = n
        if n >= TURNING_MOST:
            return TURNING_MOST, f"no plan within {TURNING_MOST} segments (yices: unsat)", False
        n = min(2 * n, TURNING_MOST)
    while n - low > 1:
        mid = (low + n) // 2
        if sat(mid):
            n = mid
        else:
            low = mid
    if n == 1:
        return 1, "the fewest with a plan, 1", True
    return n, f"the fewest with a plan, {n} (yices: unsat at {n - 1})", True
