"""Several robots (`robots:`): the scene's fields, the joint plans and their proofs.

The reference is an exact joint breadth-first search over the robots' cells and unit time
steps on small grids (`joint_search`), written here and sharing nothing with planc: at
each step every robot stays or moves to a free neighbour, and no two robots' cells at the
step's two ends meet (no vertex, swap or following conflict).  A plan in planc's scene of
such a grid, with sizes 1/2, is exactly such a walk when every robot has as many segments
as steps (`smt.fleet`'s module doc), so the least makespans must agree.
"""

from __future__ import annotations

import itertools
import math
import random
import re
from collections import deque
from fractions import Fraction
from pathlib import Path

import pytest
from helpers import SOLVER_CMDS, examples, planc, run_solver
from hypothesis import given
from hypothesis import strategies as st

import smtlib_planner as api
from smtlib_planner.cli.importer import AGENT_MARGIN
from smtlib_planner.errors import PlancError, SceneError
from smtlib_planner.planner.fleet_check import collision, plan_violations
from smtlib_planner.scene.load import load_scene
from smtlib_planner.smt.fleet import robot_scene

ROOT = Path(__file__).resolve().parent.parent

SWAP = """name: {name}
space: [6, 1]
robots:
  - {{name: east, start: [0, 0], goal: [6, 0], size: 0.5}}
  - {{name: west, start: [6, 0], goal: [0, 0], size: 0.5}}
obstacles:
  - [[0, 1], [2, 1]]
  - [[{right}, 1], [6, 1]]
clearance: 1
segments: 6
"""


def grid_scene(rows: list[str], robots: list[tuple[tuple[int, int], tuple[int, int]]], segments: int) -> str:
    """A scene of a grid ('#' blocked, one obstacle per blocked cell, clearance 1) with
    robots of size 1/2, as `planc import --agents` makes them."""
    lines = [f"space: [{len(rows[0]) - 1}, {len(rows) - 1}]", "robots:"]
    for i, (s, g) in enumerate(robots):
        lines.append(f"  - {{name: r{i}, start: [{s[0]}, {s[1]}], goal: [{g[0]}, {g[1]}], size: 0.5}}")
    cells = [(c, r) for r, row in enumerate(rows) for c, ch in enumerate(row) if ch == "#"]
    lines.append("obstacles:" + ("" if cells else " []"))
    lines += [f"  - [[{c}, {r}], [{c}, {r}]]" for c, r in cells]
    lines += ["clearance: 1", f"segments: {segments}"]
    return "\n".join(lines) + "\n"


def joint_search(
    rows: list[str], robots: list[tuple[tuple[int, int], tuple[int, int]]], horizon: int
) -> int | None:
    """The least makespan of a joint walk on the grid (module doc), or None within `horizon`."""
    free = {(c, r) for r, row in enumerate(rows) for c, ch in enumerate(row) if ch != "#"}

    def moves(p: tuple[int, int]) -> list[tuple[int, int]]:
        c, r = p
        return [q for q in [(c, r), (c + 1, r), (c - 1, r), (c, r + 1), (c, r - 1)] if q in free]

    start = tuple(s for s, _ in robots)
    goal = tuple(g for _, g in robots)
    seen = {start}
    frontier = deque([(start, 0)])
    while frontier:
        state, t = frontier.popleft()
        if state == goal:
            return t
        if t == horizon:
            continue
        for step in itertools.product(*(moves(p) for p in state)):
            spans = [{p, q} for p, q in zip(state, step, strict=True)]
            if any(a & b for a, b in itertools.combinations(spans, 2)):
                continue
            if step not in seen:
                seen.add(step)
                frontier.append((step, t + 1))
    return None


def random_grid(rng: random.Random) -> tuple[list[str], list[tuple[tuple[int, int], tuple[int, int]]]]:
    w, h = rng.randint(2, 4), rng.randint(2, 4)
    cells = [(c, r) for r in range(h) for c in range(w)]
    blocked = set(rng.sample(cells, rng.randint(0, len(cells) // 3)))
    free = [p for p in cells if p not in blocked]
    k = rng.choice([2, 2, 3]) if len(free) >= 3 else 2
    if len(free) < k:
        return random_grid(rng)
    starts, goals = rng.sample(free, k), rng.sample(free, k)
    rows = ["".join("#" if (c, r) in blocked else "." for c in range(w)) for r in range(h)]
    return rows, list(zip(starts, goals, strict=True))


HORIZON = 7


@examples(40)
@given(st.integers(0, 10**6), st.sampled_from(["full", "lazy", "lazy-obstacles"]), st.booleans())
def test_least_makespan_agrees_with_the_joint_search(seed: int, strategy: str, padding_last: bool) -> None:
    """... also with `fleet.PADDING_LAST`'s symmetry breaking and the lazy strategy's
    obstacles loaded as paths hit them (`planner.fleet.LAZY_OBSTACLES`), both off by default."""
    from smtlib_planner.planner import fleet as planner
    from smtlib_planner.smt import fleet

    was = fleet.PADDING_LAST, planner.LAZY_OBSTACLES
    fleet.PADDING_LAST, planner.LAZY_OBSTACLES = padding_last, strategy == "lazy-obstacles"
    try:
        _agrees(seed, strategy.removesuffix("-obstacles"))
    finally:
        fleet.PADDING_LAST, planner.LAZY_OBSTACLES = was


def _agrees(seed: int, strategy: str) -> None:
    rows, robots = random_grid(random.Random(seed))
    best = joint_search(rows, robots, HORIZON)
    text = grid_scene(rows, robots, HORIZON)
    scene = load_scene(text, "<grid>")
    if best is None:  # none within the horizon: none with HORIZON segments and makespan HORIZON
        result = _plan(scene, strategy, bound=HORIZON)
        assert result.status == "unsat", (rows, robots)
        return
    result = api.plan(scene, minimize="makespan", strategy=strategy)
    assert result.status == "sat", (rows, robots)
    assert result.makespan == best, (rows, robots, result.robots)
    assert not plan_violations(scene, [(p.path, p.times) for p in result.robots])


@examples(25)
@given(st.integers(0, 10**6))
def test_explain_finds_the_robots_and_obstacles_that_block_as_the_joint_search_says(seed: int) -> None:
    """`--explain` on a grid with no joint plan (HORIZON segments, makespan HORIZON): the
    joint search finds no walk with only the blocking robots and cells, and finds one
    without any one of them (irreducible), sharing nothing with planc."""
    rng = random.Random(seed)
    rows, robots = random_grid(rng)
    while joint_search(rows, robots, HORIZON) is not None:
        rows, robots = random_grid(rng)
    scene = load_scene(grid_scene(rows, robots, HORIZON) + f"max_makespan: {HORIZON}\n", "<grid>")
    result = api.plan(scene, explain=True)
    assert result.status == "unsat" and result.blocking is not None and result.explain is not None
    cells = [(c, r) for r, row in enumerate(rows) for c, ch in enumerate(row) if ch == "#"]
    names = [robot.name for robot in scene.robots]
    kept = [names.index(name) for name in result.explain.limits["robots"]]
    blocking = {entry.index for entry in result.blocking}
    assert all(scene.obstacles[i].lo == cells[i] for i in blocking)

    def search(robot_set: list[int], obstacle_set: set[int]) -> int | None:
        closed = {cells[i] for i in obstacle_set}
        grid = [
            "".join("#" if (c, r) in closed else "." for c in range(len(rows[0]))) for r in range(len(rows))
        ]
        return joint_search(grid, [robots[k] for k in robot_set], HORIZON)

    assert search(kept, blocking) is None, (rows, robots, kept, blocking)
    for k in kept:
        assert search([j for j in kept if j != k], blocking) is not None, (rows, robots, kept, k)
    for i in blocking:
        assert search(kept, blocking - {i}) is not None, (rows, robots, blocking, i)


def _plan(scene, strategy, bound):
    from smtlib_planner.planner.fleet import Asker
    from smtlib_planner.solvers.registry import get_solver

    ask = Asker(scene, get_solver("yices"), strategy == "lazy", None)
    try:
        status, _ = ask(bound)
    finally:
        ask.close()
    return type("R", (), {"status": status})


def walled_pair(rng: random.Random) -> dict:
    """A real scene split by a full-height wall: robot a left of it, robot b right of it,
    each crossing bars (with a gap at the top or the bottom) from its start to its goal,
    sizes small enough that the wall keeps them apart (coordinates multiples of 1/4 or
    1/10; starts and goals clear)."""
    q = rng.choice([Fraction(1, 4), Fraction(1, 10)])
    w, h = rng.randint(10, 16), rng.randint(5, 10)  # each half's width and the height, in q
    c = q * rng.randint(0, 1)  # clearance
    wall = (w * q, (w + 2) * q)
    boxes = [{"lo": [wall[0], 0], "hi": [wall[1], h * q], "name": "wall"}]
    for x0 in (0, w + 2):
        for x in rng.sample(range(x0 + 3, x0 + w - 3), rng.randint(1, 3)):
            gap = rng.randint(2, 4)
            y0, y1 = (0, h - gap) if rng.random() < 0.5 else (gap, h)
            boxes.append({"lo": [x * q, y0 * q], "hi": [(x + 1) * q, y1 * q]})

    def clear(p: list[Fraction]) -> bool:
        return not any(all(b["lo"][i] - c < p[i] < b["hi"][i] + c for i in (0, 1)) for b in boxes)

    def point(x0: int, x1: int) -> list[Fraction]:
        while True:
            p = [rng.randint(x0, x1) * q, rng.randint(0, h) * q]
            if clear(p):
                return p

    gap = wall[1] - wall[0] + 2 * c  # how far apart the two robots' points always are
    robots = [
        {"name": name, "start": point(x0, x0 + 2), "goal": point(x0 + w - 2, x0 + w),
         "size": gap / 2 * rng.choice([Fraction(1, 2), 1])}
        for name, x0 in (("a", 0), ("b", w + 2))
    ]  # fmt: skip
    if rng.random() < 0.5:  # b the other way
        robots[1]["start"], robots[1]["goal"] = robots[1]["goal"], robots[1]["start"]
    space = [(2 * w + 2) * q, h * q]
    return {"space": space, "robots": robots, "obstacles": boxes, "clearance": c,
            "segments": rng.randint(3, 7), "domain": "real"}  # fmt: skip


@examples(30)
@given(st.integers(0, 10**6))
def test_the_least_makespan_of_a_real_scene_is_the_grid_planners_shortest_path(seed: int) -> None:
    """Two robots a wall keeps apart: in a real scene the least makespan is any rational,
    and it must be the longer of the two robots' shortest paths within N segments, by the
    exact grid planner (`solvers.grid`), which shares nothing with the encoder."""
    from smtlib_planner.solvers.grid import solve_grid

    scene = api.load_scene(walled_pair(random.Random(seed)))
    shortest = []
    for robot in scene.robots:
        alone = robot_scene(scene, robot)._replace(max_length=10**6)
        answer = solve_grid(alone)
        shortest.append(answer.length if answer.status == "sat" else None)
    result = api.plan(scene, minimize="makespan")
    if None in shortest:
        assert result.status == "unsat"
        return
    assert result.status == "sat"
    assert Fraction(result.makespan) == max(shortest), (seed, shortest)
    assert not plan_violations(scene, [(p.path, p.times) for p in result.robots])
    proof = result.minimize.makespan.proof
    assert proof == f"unsat with makespan < {result.makespan}" or proof.startswith("lower bound")


@examples(300)
@given(
    st.fractions(min_value=0, max_value=50, max_denominator=12),
    st.fractions(min_value=Fraction(1, 40), max_value=30, max_denominator=40),
    st.booleans(),
    st.booleans(),
)
def test_the_simplest_fraction_between_two_ends_is_the_first_one_a_count_of_denominators_finds(
    low: Fraction, width: Fraction, low_open: bool, high_open: bool
) -> None:
    """`numbers.simplest_between` (the real search's question) against a plain search: the
    least denominator with a fraction inside, and the least such fraction."""
    from smtlib_planner.numbers import simplest_between

    high = low + width

    def inside(x: Fraction) -> bool:
        return (x > low if low_open else x >= low) and (x < high if high_open else x <= high)

    got = simplest_between(low, high, low_open, high_open)
    assert inside(got)
    for d in range(1, got.denominator + 1):
        found = [
            Fraction(n, d)
            for n in range(math.floor(low * d), math.ceil(high * d) + 1)
            if inside(Fraction(n, d))
        ]
        if found:
            assert found[0] == got, (low, high, low_open, high_open)
            return
    raise AssertionError("no fraction inside up to the answer's denominator")


def swap_with_bay(f: Fraction) -> dict:
    """The swap with a bay of `SWAP` as a real scene, every length times `f`."""
    return {
        "space": [6 * f, f],
        "robots": [
            {"name": "east", "start": [0, 0], "goal": [6 * f, 0], "size": f / 2},
            {"name": "west", "start": [6 * f, 0], "goal": [0, 0], "size": f / 2},
        ],
        "obstacles": [{"lo": [0, f], "hi": [2 * f, f]}, {"lo": [4 * f, f], "hi": [6 * f, f]}],
        "clearance": f, "segments": 6, "domain": "real",
    }  # fmt: skip


def test_a_real_swap_takes_its_least_makespan_at_any_scale() -> None:
    """The swap with a bay as a real scene: its least makespan and then its least total
    length are proved with strict bounds ("< 10": any rational below is refuted); the
    scene at a third of the size takes a third of each."""
    for f, makespan, total in ((Fraction(1), 10, 14), (Fraction(1, 3), Fraction(10, 3), Fraction(14, 3))):
        scene = api.load_scene(swap_with_bay(f))
        result = api.plan(scene, minimize="makespan,length")
        assert result.status == "sat"
        assert (Fraction(result.makespan), Fraction(result.minimize.length.value)) == (makespan, total)
        assert result.minimize.makespan.proof == f"unsat with makespan < {makespan}"
        assert result.minimize.length.proof == f"unsat with total length < {total}, makespan {makespan}"
        assert not plan_violations(scene, [(p.path, p.times) for p in result.robots])


def test_a_swap_in_a_corridor_needs_the_bay() -> None:
    with_bay = load_scene(SWAP.format(name="bay", right=4), "<bay>")
    result = api.plan(with_bay, minimize="makespan")
    assert result.status == "sat"
    search = joint_search([".......", "###.###"], [((0, 0), (6, 0)), ((6, 0), (0, 0))], 20)
    assert result.makespan == search
    without = load_scene(SWAP.format(name="no bay", right=3), "<no bay>")
    for strategy in ("full", "lazy"):
        assert api.plan(without, strategy=strategy).status == "unsat"


def test_every_solver_plans_the_swap_and_they_must_agree(monkeypatch: pytest.MonkeyPatch) -> None:
    """--solver all: each installed SMT solver plans the scene (each plan checked); the
    statuses agree (sat with the bay, unsat without), or it is a solver failure."""
    from smtlib_planner.errors import SolverError
    from smtlib_planner.planner import fleet as planner

    with_bay = load_scene(SWAP.format(name="bay", right=4), "<bay>")
    result = api.plan(with_bay, solver="all")
    assert result.status == "sat" and set(result.agreement.values()) == {"sat"}
    assert {"yices", "z3"} <= set(result.agreement)
    assert not plan_violations(with_bay, [(p.path, p.times) for p in result.robots])
    without = load_scene(SWAP.format(name="no bay", right=3), "<no bay>")
    assert set(api.plan(without, solver="all").agreement.values()) == {"unsat"}
    solve = planner.solve_fleet

    def lying(scene, options, adapter, started=None):  # z3 says unsat where the others plan
        result = solve(scene, options, adapter, started)
        return result._replace(status="unsat", robots=None) if adapter.name == "z3" else result

    monkeypatch.setattr(planner, "solve_fleet", lying)
    with pytest.raises(SolverError, match="solvers disagree: yices sat, z3 unsat"):
        planner._every_solver(with_bay, planner.PlanOptions())


def test_a_crossroads_is_crossed_in_turn() -> None:
    rows = ["#.#", "...", "#.#"]
    robots = [((0, 1), (2, 1)), ((1, 0), (1, 2))]
    scene = load_scene(grid_scene(rows, robots, 4), "<cross>")
    result = api.plan(scene, minimize="makespan")
    assert result.status == "sat"
    assert result.makespan == joint_search(rows, robots, 10) == 4  # no following: B enters as A leaves


def test_a_dodge_along_one_axis_is_no_stair_plan_and_the_shared_encoding_finds_it() -> None:
    """r1 stands in r0's column: it steps aside along x, waits, and steps back along x, three
    pieces whose moves do not alternate axes.  Within N = 3 and makespan 4 (the least, by
    the joint search) the stair encoding has no plan; `auto` then asks the shared one."""
    rows = ["..", "..", "..", ".."]
    robots = [((1, 0), (1, 3)), ((1, 1), (1, 1))]
    assert joint_search(rows, robots, 10) == 4
    scene = load_scene(grid_scene(rows, robots, 3), "<dodge>")
    stair = api.plan(scene, encoding="stair", max_makespan=4)
    assert stair.status == "unsat" and stair.encoding == "stair" and "not a proof" in (stair.reason or "")
    both = api.plan(scene, max_makespan=4)
    assert both.status == "sat" and both.encoding == "shared" and "stair first" in (both.chosen or "")
    assert not plan_violations(scene, [(p.path, p.times) for p in both.robots], 4)
    below = api.plan(scene, max_makespan=3)
    assert below.status == "unsat" and below.encoding == "shared"


def test_a_stair_question_left_unknown_goes_to_the_shared_encoding(monkeypatch: pytest.MonkeyPatch) -> None:
    """A timeout of the stair encoding's question (unknown) is no answer: the shared one
    is asked, and answers."""
    from smtlib_planner.planner import fleet as planner

    asked = []

    class Timid(planner.Asker):
        def __call__(self, bound, *args, **kwargs):
            asked.append(self.layout)
            return ("unknown", None) if self.layout == "stair" else super().__call__(bound, *args, **kwargs)

    monkeypatch.setattr(planner, "Asker", Timid)
    result = api.plan(load_scene(SWAP.format(name="bay", right=4), "<bay>"))
    assert asked == ["stair", "shared"] and result.status == "sat" and result.encoding == "shared"


@examples(30)
@given(st.integers(0, 10**6), st.sampled_from(["full", "lazy"]))
def test_stair_plans_are_plans_of_n_pieces_and_auto_agrees_with_the_search(seed: int, strategy: str) -> None:
    """At the least makespan (the joint search's), `auto` (stair first) has a plan, and at
    one less none; a plan of the stair encoding alone passes the checker (its N pieces,
    its makespan)."""
    rows, robots = random_grid(random.Random(seed))
    best = joint_search(rows, robots, HORIZON)
    scene = load_scene(grid_scene(rows, robots, HORIZON), "<grid>")
    if best is None:
        return  # the unsat side: `test_least_makespan_agrees_with_the_joint_search`
    result = api.plan(scene, max_makespan=best, strategy=strategy)
    assert result.status == "sat", (rows, robots)
    assert not plan_violations(scene, [(p.path, p.times) for p in result.robots], best)
    stair = api.plan(scene, encoding="stair", max_makespan=best, strategy=strategy)
    if stair.status == "sat":
        assert not plan_violations(scene, [(p.path, p.times) for p in stair.robots], best)
    if best > 0:
        assert api.plan(scene, max_makespan=best - 1, strategy=strategy).status == "unsat", (rows, robots)


def test_the_result_reads_back(tmp_path) -> None:
    path = tmp_path / "bay.yaml"
    path.write_text(SWAP.format(name="bay", right=4))
    out = planc("--solve", str(path), "--format", "json")
    assert out.returncode == 0, out.stderr
    import json

    data = json.loads(out.stdout)
    assert [r["name"] for r in data["robots"]] == ["east", "west"]
    assert data["makespan"] == max(r["times"][-1] for r in data["robots"])
    again = api.Result.from_dict(data)
    assert again.to_dict() == data | {"time": again.to_dict()["time"]}


def test_the_checker_finds_meetings_in_continuous_time() -> None:
    half = (Fraction(1, 2), Fraction(1, 2))
    # head on along one row: they meet at time 1.5, between waypoints
    assert collision(half, ([(0, 0), (3, 0)], [0, 3]), half, ([(3, 0), (0, 0)], [0, 3])) is not None
    # following one cell behind at unit speed: never nearer than 1
    assert collision(half, ([(0, 0), (3, 0)], [0, 3]), half, ([(1, 0), (4, 0)], [0, 3])) is None
    # a crossing, in turn and at once
    assert collision(half, ([(0, 1), (2, 1)], [0, 2]), half, ([(1, 0), (1, 0), (1, 2)], [0, 2, 4])) is None
    assert collision(half, ([(0, 1), (2, 1)], [0, 2]), half, ([(1, 0), (1, 2)], [0, 2])) == 1
    # a robot waiting at a waypoint (two waypoints at one place) is there all along
    assert (
        collision(half, ([(1, 1), (1, 1)], [0, 5]), half, ([(0, 1), (0, 1), (2, 1)], [0, 3, 5])) is not None
    )


def test_scene_fields_are_checked_and_located() -> None:
    text = """space: [4, 2]
start: [0, 0]
robots:
  - {name: a, start: [0, 1], goal: [5, 1]}
  - {name: b, start: [4, 1], size: -1}
  - {name: a, start: [1, 1], goal: [1, 1]}
  - [1, 2]
segments: 6
"""
    with pytest.raises(SceneError) as caught:
        load_scene(text, "s.yaml")
    shown = str(caught.value)
    for expected in (
        "s.yaml:2:8: start: give start and goal, or robots, not both",
        "s.yaml:4:36: robots[0].goal: [5, 1] lies outside the space",
        "s.yaml:5:5: robots[1].goal: missing",
        "robots[1].size: every half-extent must be >= 0",
        "robots[2].name: 'a' names robots[0] too",
        "s.yaml:7:5: robots[3]: must be a mapping",
    ):
        assert expected in shown, shown


def test_overlapping_starts_are_a_presolved_unsat() -> None:
    text = grid_scene(["....", "...."], [((0, 0), (3, 0)), ((0, 0), (2, 0))], 3)
    result = api.plan(load_scene(text, "<s>"))
    assert result.status == "unsat" and result.presolve == "blocked"
    assert "starts of r0 [0, 0] and r1 [0, 0] overlap" in result.reason


def test_a_start_in_a_zone_names_the_robot() -> None:
    text = grid_scene(["..#.", "...."], [((0, 0), (3, 0)), ((1, 0), (2, 0))], 3)
    result = api.plan(load_scene(text, "<s>"))
    assert result.status == "unsat" and result.reason.startswith("r1: the goal [2, 0]")


def test_explain_names_both_robots_and_both_walls_of_a_corridor_without_a_bay() -> None:
    without = load_scene(SWAP.format(name="no bay", right=3), "<no bay>")
    result = api.plan(without, explain=True)
    assert result.status == "unsat" and result.explain is not None and result.blocking is not None
    assert result.explain.limits["robots"] == ["east", "west"]
    assert [(b.index, b.lo, b.hi) for b in result.blocking] == [(0, (0, 1), (2, 1)), (1, (3, 1), (6, 1))]
    assert "no joint plan of the 2 robots and 2 obstacles alone; 4 plans checked" in result.explain.checked
    data = result.to_dict()
    assert data["explain"]["robots"] == ["east", "west"] and len(data["blocking"]) == 2
    walled = grid_scene([".#.", "##.", "..."], [((0, 0), (2, 2)), ((2, 0), (0, 2))], 6)
    lone = load_scene(walled, "<walled in>")
    found = api.plan(lone, explain=True)  # r0 is walled in at its start: it alone, with the two cells
    assert found.explain.limits["robots"] == ["r0"] and {b.lo for b in found.blocking} == {(1, 0), (0, 1)}
    with pytest.raises(PlancError, match="needs a solver with an incremental form"):
        api.plan(without, explain=True, solver_cmd="yices-smt2")
    bay = load_scene(SWAP.format(name="bay", right=4), "<bay>")  # least makespan 10; each alone takes 6
    late = api.plan(bay, explain=True, max_makespan=9)  # the bound given as a flag is explained too
    assert late.status == "unsat" and late.explain.limits["robots"] == ["east", "west"]
    assert found.explain.checked.startswith("robot r0 alone: grid planner")  # found alone, by the grid


def test_what_a_scene_with_robots_does_not_take() -> None:
    scene = load_scene(SWAP.format(name="bay", right=4), "<bay>")
    for option in (
        {"smooth": True},
        {"solver": "grid"},
        {"encoding": "paper"},
        {"encoding": "stair", "minimize": "makespan"},
    ):
        with pytest.raises(PlancError):
            api.plan(scene, **option)
    one = load_scene("space: [2, 2]\nstart: [0, 0]\ngoal: [2, 2]\nsegments: 2\n", "<one>")
    with pytest.raises(PlancError, match="makespan is for a scene with robots"):
        api.plan(one, minimize="makespan")
    cube = load_scene(
        "space: [4, 4, 4]\nrobots:\n  - {name: a, start: [0, 0, 0], goal: [4, 4, 4], size: 0.5}\n"
        "segments: 3\n",
        "<cube>",
    )
    with pytest.raises(PlancError, match="stair is for planar scenes, not 3D ones"):
        api.plan(cube, encoding="stair")


def test_a_mapf_scenario_imports_as_robots(tmp_path) -> None:
    out = tmp_path / "agents.yaml"
    done = planc(
        "import", str(ROOT / "scenes" / "maps" / "maze-32-32-4.map"), "--agents", "4", "-o", str(out)
    )
    assert done.returncode == 0, done.stderr
    scene = api.load_scene(out)
    assert [r.name for r in scene.robots] == ["agent0", "agent1", "agent2", "agent3"]
    alone = [api.fewest_segments(robot_scene(scene, r)).segments for r in scene.robots]
    assert [r.segments for r in scene.robots] == [n + AGENT_MARGIN for n in alone]
    assert all(r.size == (Fraction(1, 2),) * 2 for r in scene.robots)
    assert "per robot: each robot's own: the fewest it needs alone + 2" in out.read_text()
    result = api.plan(scene)
    assert result.status == "sat"
    assert not plan_violations(scene, [(p.path, p.times) for p in result.robots])
    bad = planc(
        "import", str(ROOT / "scenes" / "maps" / "maze-32-32-4.map"), "--agents", "4", "--start", "1,1"
    )
    assert bad.returncode == 2 and "--agents takes its robots from a scenario" in bad.stderr


def test_a_robot_may_have_its_own_segments() -> None:
    text = SWAP.format(name="own", right=4).replace(
        "goal: [0, 0], size: 0.5}", "goal: [0, 0], size: 0.5, segments: 2}"
    )
    scene = load_scene(text, "<own>")
    assert [r.segments for r in scene.robots] == [0, 2]
    assert load_scene(scene.to_yaml(), "<again>").robots[1].segments == 2
    result = api.plan(scene)  # west may not wait in 2 segments: east waits in the bay
    assert result.status == "sat" and len(result.robots[1].path) <= 3
    assert load_scene(text, "<own>", {"segments": "6"}).robots[1].segments == 0  # --segments: every robot's
    with pytest.raises(SceneError, match=r"robots\[1\].segments: must be between 1"):
        load_scene(text.replace("segments: 2}", "segments: 0}"), "<zero>")


def test_a_joint_result_is_drawn_robot_by_robot(tmp_path) -> None:
    scene = load_scene(SWAP.format(name="bay", right=4), "<bay>")
    result = api.plan(scene)
    fig = result.plot()
    labels = fig.axes[0].get_legend_handles_labels()[1]
    assert labels[-2:] == ["east", "west"]
    assert "2 robots, makespan" in fig._suptitle.get_text()
    saved = tmp_path / "bay.json"
    saved.write_text(planc("--solve", str(ROOT / "scenes" / "corridor-swap.yaml"), "--format", "json").stdout)
    redrawn = tmp_path / "again.png"  # planc plot of a saved joint result
    done = planc("plot", str(ROOT / "scenes" / "corridor-swap.yaml"), str(saved), "-o", str(redrawn))
    assert done.returncode == 0 and redrawn.read_bytes()[:4] == b"\x89PNG", done.stderr
    target = tmp_path / "bay.png"
    assert (
        planc("--solve", str(ROOT / "scenes" / "corridor-swap.yaml"), "--plot", str(target)).returncode == 0
    )
    assert target.read_bytes()[:4] == b"\x89PNG"


def test_a_makespan_bound_is_kept_or_refuted() -> None:
    path = str(ROOT / "scenes" / "corridor-swap.yaml")
    assert planc("--solve", path, "--max-makespan", "9").returncode == 1  # the least is 10
    fast = api.plan(path, max_makespan=10)
    assert fast.status == "sat" and fast.makespan <= 10
    assert planc("--solve", str(ROOT / "scenes" / "maze.yaml"), "--max-makespan", "3").returncode == 2


@pytest.mark.parametrize("solver", sorted(SOLVER_CMDS))
def test_a_solvers_answer_to_the_text_decodes_to_a_checked_joint_plan(tmp_path, solver: str) -> None:
    """`planc SCENE | z3 -in | planc decode SCENE -`: the joint plan, checked; a lying
    answer (robot r0 at waypoint 2 at time 0: faster than unit speed) is exit 3."""
    scene_path = ROOT / "scenes" / "corridor-swap.yaml"
    answer = run_solver(SOLVER_CMDS[solver], api.compile_scene(str(scene_path)))
    result = api.decode(str(scene_path), answer)
    assert result.status == "sat" and [p.name for p in result.robots] == ["east", "west"]
    assert not plan_violations(result.scene, [(p.path, p.times) for p in result.robots])
    lie = tmp_path / "lie.txt"
    o = re.search(r"\(o (\(- \d+\)|\d+)\)", answer)
    assert o is not None
    lie.write_text(re.sub(r"\(r0t2 [^()]*(\([^()]*\))?[^()]*\)", f"(r0t2 {o.group(1)})", answer))
    told = planc("decode", str(scene_path), str(lie))
    assert told.returncode == 3 and "fails the check" in told.stderr, told.stderr


def test_the_least_total_length_is_proved() -> None:
    """--minimize length: the robots' lengths summed, least within their N's: the swap needs
    the straight 6 + 6 and one robot's step into the bay and back, 14 (13 is unsat)."""
    result = api.plan(str(ROOT / "scenes" / "corridor-swap.yaml"), minimize="length")
    assert result.status == "sat"
    total = sum(
        api.Result(status="sat", solver="", logic=None, path=list(p.path)).length for p in result.robots
    )
    assert total == result.minimize.length.value == 14
    assert result.minimize.length.proof == "unsat with total length <= 13"


def least_moves(rows: list[str], robots: list[tuple[tuple[int, int], tuple[int, int]]], horizon: int) -> int:
    """The fewest unit moves in all (waits are free) of a joint walk that ends with every
    robot at its goal by time `horizon`, by the joint search's steps, layer by layer."""
    free = {(c, r) for r, row in enumerate(rows) for c, ch in enumerate(row) if ch != "#"}

    def moves(p: tuple[int, int]) -> list[tuple[int, int]]:
        c, r = p
        return [q for q in [(c, r), (c + 1, r), (c - 1, r), (c, r + 1), (c, r - 1)] if q in free]

    layer = {tuple(s for s, _ in robots): 0}
    for _ in range(horizon):
        following: dict[tuple, int] = {}
        for state, cost in layer.items():
            for step in itertools.product(*(moves(p) for p in state)):
                spans = [{p, q} for p, q in zip(state, step, strict=True)]
                if any(a & b for a, b in itertools.combinations(spans, 2)):
                    continue
                moved = cost + sum(p != q for p, q in zip(state, step, strict=True))
                if moved < following.get(step, moved + 1):
                    following[step] = moved
        layer = following
    return layer[tuple(g for _, g in robots)]


@examples(15)
@given(st.integers(0, 10**6))
def test_makespan_then_length_is_the_least_length_at_the_least_makespan(seed: int) -> None:
    """--minimize makespan,length: the least makespan, then, kept, the least total length:
    both as the joint search finds them (its fewest moves by that time)."""
    rows, robots = random_grid(random.Random(seed))
    best = joint_search(rows, robots, HORIZON)
    if best is None:
        return
    scene = load_scene(grid_scene(rows, robots, HORIZON), "<grid>")
    result = api.plan(scene, minimize="makespan,length")
    assert result.status == "sat", (rows, robots)
    fewest = least_moves(rows, robots, best)
    assert (result.makespan, result.minimize.length.value) == (best, fewest), (rows, robots)
    total = sum(
        api.Result(status="sat", solver="", logic=None, path=list(p.path)).length for p in result.robots
    )
    assert total == fewest
    assert not plan_violations(scene, [(p.path, p.times) for p in result.robots])
    if fewest > sum(abs(a - c) + abs(b - d) for (a, b), (c, d) in robots):
        assert result.minimize.length.proof == f"unsat with total length <= {fewest - 1}, makespan {best}"


def test_the_fewest_segments_in_all_are_proved() -> None:
    """--minimize segments: the segments that move or wait, all robots' summed: the swap
    needs 7 (east waits, then goes; west goes to the bay, steps in, waits, steps out, goes)."""
    result = api.plan(str(ROOT / "scenes" / "corridor-swap.yaml"), minimize="segments")
    assert result.status == "sat"
    assert sum(len(p.path) - 1 for p in result.robots) == result.minimize.segments.value == 7
    assert result.minimize.segments.proof == "unsat with segments in all <= 6"


def test_segments_given_to_plan_are_every_robot_s_as_the_flag() -> None:
    text = SWAP.format(name="own", right=4).replace("size: 0.5}", "size: 0.5, segments: 2}")
    scene = load_scene(text, "<own>")
    assert [r.segments for r in scene.robots] == [2, 2]
    from smtlib_planner.scene.load import checked

    assert [r.segments for r in checked(scene, segments=6).robots] == [0, 0]
    assert api.plan(scene).status == "unsat"  # two segments each: no one can wait in the bay
    assert api.plan(scene, segments=6).status == "sat"


def test_bad_robot_flags_are_usage_errors(tmp_path) -> None:
    maze = str(ROOT / "scenes" / "maps" / "maze-32-32-4.map")
    for flags, says in (
        (["import", maze, "--agents", "0"], "--agents must be >= 1"),
        (["import", maze, "--agents", "100000"], "has problems 0 to"),
        (["--solve", str(ROOT / "scenes" / "corridor-swap.yaml"), "--max-makespan", "-1"], "must be >= 0"),
        (["--solve", str(ROOT / "scenes" / "corridor-swap.yaml"), "--max-makespan", "1.5"], "whole number"),
        (
            ["--solve", str(ROOT / "scenes" / "corridor-swap.yaml"), "--ompl-path", str(tmp_path / "p")],
            "one robot",
        ),
    ):
        done = planc(*flags)
        assert done.returncode == 2 and says in done.stderr and done.stderr.count("\n") == 1, (
            flags,
            done.stderr,
        )
    assert not (tmp_path / "p").exists()
