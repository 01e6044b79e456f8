"""`--explain`: the blocking set is held against the brute-force planner (which shares no
code with planc) on many random unsat scenes: no path with it alone, a path without any
one of its obstacles."""

from __future__ import annotations

import functools
import json
import random

import pytest
from bruteforce import feasible
from helpers import ROOT, planc

from smtlib_planner import api
from smtlib_planner.errors import SolverError, UsageError
from smtlib_planner.planner.explain import SHRINKS, explain, only
from smtlib_planner.planner.options import incremental_for
from smtlib_planner.scene.generate import small_boxes_scene
from smtlib_planner.scene.model import Box, Scene
from smtlib_planner.solvers.answer import parse_answer
from smtlib_planner.solvers.base import Answer, Job
from smtlib_planner.solvers.grid import solve_grid
from smtlib_planner.solvers.registry import get_solver

SEALED = str(ROOT / "scenes" / "sealed-room.yaml")


@functools.cache
def unsat_scenes(seed: int, count: int) -> list[Scene]:
    """Small int scenes, 2D and 3D, some with L, that have no path, though they have one
    without obstacles (so every blocking set is not empty); start and goal outside zones.
    The grid planner picks them (it is fast); the brute force confirms each."""
    rng = random.Random(seed)
    out: list[Scene] = []
    while len(out) < count:
        dim = rng.choice([2, 2, 3])
        space = tuple(rng.randint(3, 12 if dim == 2 else 5) for _ in range(dim))
        start, goal = (tuple(rng.randint(0, w) for w in space) for _ in range(2))
        d = rng.randint(0, 1)
        boxes = []
        for _ in range(rng.randint(3, 14)):
            lo = [rng.randint(-1, w) for w in space]
            hi = [v + rng.choice([0, 0, 1, 1, 2, 3, 6]) for v in lo]
            if not any(
                all(a - d < p < b + d for p, a, b in zip(q, lo, hi, strict=True)) for q in (start, goal)
            ):
                boxes.append(Box(tuple(lo), tuple(hi)))
        limit = rng.randint(0, 3 * sum(space)) if rng.random() < 0.3 else None
        scene = Scene(
            space=space, start=start, goal=goal, obstacles=tuple(boxes), segments=rng.randint(1, 6),
            clearance=d, max_length=limit, domain="int",
        )  # fmt: skip
        if solve_grid(scene).status == "unsat" and solve_grid(scene._replace(obstacles=())).status == "sat":
            assert not feasible(scene) and feasible(scene._replace(obstacles=())), scene
            out.append(scene)
    return out


def assert_irreducible(scene: Scene, blocking: list[dict]) -> None:
    indices = [b["index"] for b in blocking]
    assert indices == sorted(set(indices)) and indices
    for b in blocking:
        box = scene.obstacles[b["index"]]
        assert (tuple(b["lo"]), tuple(b["hi"])) == (box.lo, box.hi)
    assert not feasible(only(scene, indices)), scene
    for i in indices:
        assert feasible(only(scene, set(indices) - {i})), (scene, indices, i)


@pytest.mark.parametrize(
    ("solver", "count"),
    [("yices", 120), ("z3", 25), ("cvc5", 25), ("yices-lib", 40), ("grid", 40), ("pysmt-z3", 10)],
)
def test_the_blocking_set_is_irreducible_on_random_unsat_scenes(solver: str, count: int) -> None:
    sizes = set()
    for scene in unsat_scenes(1216, 120)[:count]:
        result = api.plan(scene, solver=solver, explain=True)
        assert result.status == "unsat"
        assert result.blocking is not None
        assert_irreducible(scene, result.blocking)
        sizes.add(len(result.blocking))
        info = result.to_dict()["explain"]
        assert info["checks"] >= len(result.blocking) and "validated" in info["checked"]
    assert max(sizes) >= 3  # not only single obstacles


@pytest.mark.parametrize("shrink", SHRINKS)
def test_each_shrink_finds_an_irreducible_set(shrink: str) -> None:
    for scene in unsat_scenes(77, 40):
        yices = get_solver("yices")
        found = explain(scene, yices, form=incremental_for(yices), shrink=shrink)
        assert found is not None
        blocking, explained = found
        assert found is not None
        assert_irreducible(scene, blocking)
        assert explained.method.endswith(shrink)


def test_the_sealed_room_is_blocked_by_its_four_walls() -> None:
    out = planc("--solve", "--explain", "--format", "json", SEALED)
    assert out.returncode == 1, out.stderr
    result = json.loads(out.stdout)
    names = [b["name"] for b in result["blocking"]]
    assert names == ["south-wall", "north-wall", "west-wall", "east-wall"]
    assert [b["index"] for b in result["blocking"]] == [0, 1, 2, 3]
    assert result["explain"]["fewest_segments"] is None
    assert result["explain"]["note"] == "no path exists with any number of segments"
    assert result["explain"]["checked"].startswith("grid planner: no path with the 4 obstacles alone")


def test_the_walled_in_goal_is_blamed_on_its_ring_alone() -> None:
    result = api.plan(ROOT / "scenes" / "walled-in.yaml", solver="yices-lib", explain=True)
    names = {b.get("name", "") for b in result.blocking or []}
    assert len(names) == 7 and all(n.startswith("ring-") for n in names)


def test_when_n_is_the_limit_the_explanation_says_so() -> None:
    # a wall with a gap at its top: around it takes 3 segments (up, across, down)
    scene = api.load_scene(
        {"space": [10, 10], "start": [1, 1], "goal": [9, 1], "segments": 2, "clearance": 0,
         "obstacles": [{"lo": [5, -1], "hi": [6, 8], "name": "wall"}]}
    )  # fmt: skip
    result = api.plan(scene, solver="yices", explain=True)
    assert result.status == "unsat"
    assert [b["name"] for b in result.blocking or []] == ["wall"]
    info = result.extra["explain"]
    assert info["fewest_segments"] == 3
    assert info["note"] == "N = 2 is the limit: a path exists with 3 segments"
    assert api.plan(scene, solver="yices", segments=3).status == "sat"


def test_a_length_limit_that_is_the_limit_is_named() -> None:
    scene = api.load_scene(
        {"space": [10, 10], "start": [1, 1], "goal": [9, 1], "segments": 3, "clearance": 0, "max_length": 12,
         "obstacles": [{"lo": [5, -1], "hi": [6, 8]}]}
    )  # fmt: skip
    result = api.plan(scene, solver="z3", explain=True)
    info = result.extra["explain"]
    assert info["shortest_length"] == 22 and info["note"].startswith("L = 12 is the limit")
    assert [b["index"] for b in result.blocking or []] == [0]


def test_no_obstacle_is_to_blame_when_n_alone_is_too_small() -> None:
    scene = api.load_scene({"space": [10, 10], "start": [1, 1], "goal": [9, 9], "segments": 1,
                            "obstacles": [{"lo": [4, 4], "hi": [5, 5]}]})  # fmt: skip
    result = api.plan(scene, solver="yices", explain=True)
    assert result.status == "unsat" and result.blocking == ()
    assert result.extra["explain"]["fewest_segments"] == 2


def test_a_start_inside_a_zone_is_blamed_on_that_obstacle() -> None:
    out = planc("--solve", "--explain", "--format", "json", str(ROOT / "scenes" / "start-blocked.yaml"))
    result = json.loads(out.stdout)
    assert out.returncode == 1 and result["presolve"] == "blocked"
    assert len(result["blocking"]) == 1


def test_a_lazy_solves_active_set_can_be_the_start() -> None:
    scene = small_boxes_scene(320, 512, 14, 1)._replace(segments=2)
    result = api.plan(scene, solver="yices", strategy="lazy", presolve=False)
    assert result.status == "unsat" and result.extra["strategy"] == "lazy"
    assert result.support is not None and len(result.support) < 512
    yices = get_solver("yices")
    found = explain(scene, yices, form=incremental_for(yices), start=result.support)
    assert found is not None and found[1].candidates <= len(result.support)
    blocking = [b.index for b in found[0]]
    assert set(blocking) <= result.support
    assert api.plan(only(scene, blocking), solver="grid").status == "unsat"
    for i in blocking:
        assert api.plan(only(scene, set(blocking) - {i}), solver="grid").status == "sat"


class AlwaysUnsat:
    """A solver that says no path, whatever it is asked."""

    name = "liar"
    uses_smt = True
    foreign = False  # a solver planc ships and tests (its unsat is not re-checked)

    def available(self) -> bool:
        return True

    def prepare(self, job: Job) -> None:
        pass

    def discard(self) -> None:
        pass

    def check(self, job: Job, timeout: float | None) -> Answer:
        return Answer("unsat")


def test_a_lying_unsat_is_caught_by_the_check() -> None:
    with pytest.raises(SolverError, match="is not blocking: grid planner found a path"):
        api.plan(SEALED, solver=AlwaysUnsat(), explain=True)


def test_explain_on_the_command_line() -> None:
    out = planc("--solve", "--explain", "--solver", "all", SEALED)
    assert out.returncode == 2 and "--explain works with one solver" in out.stderr
    out = planc("--explain", SEALED)
    assert out.returncode == 2 and "--explain needs --solve" in out.stderr
    out = planc("--solve", "--explain", "--format", "json", str(ROOT / "scenes" / "maze.yaml"))
    assert out.returncode == 0 and "blocking" not in json.loads(out.stdout)
    with pytest.raises(UsageError, match="one solver"):
        api.plan(SEALED, solver="all", explain=True)


def test_unsat_assumptions_are_read_and_held_to_what_was_assumed() -> None:
    out = 'unsat\n(error "the context is unsatisfiable")\n(act_b1 act_b4)\n'
    answer = parse_answer("yices", out, "", 0, ["x"], ["act_b1", "act_b2", "act_b4"])
    assert answer.status == "unsat" and answer.core == ["act_b1", "act_b4"]
    assert parse_answer("yices", 'unsat\n(error "no")\n', "", 0, ["x"], ["act_b1"]).core is None
    with pytest.raises(SolverError, match="not given"):
        parse_answer("yices", "unsat\n(act_b9)\n", "", 0, ["x"], ["act_b1"])


def test_an_explanation_past_its_timeout_is_a_solver_failure() -> None:
    scene = api.load_scene(SEALED)
    with pytest.raises(SolverError, match="timed out"):
        explain(scene, get_solver("yices"), form=incremental_for(get_solver("yices")), timeout=1e-9)
