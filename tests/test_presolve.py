from __future__ import annotations

import itertools
import json
from pathlib import Path

from helpers import examples, planc
from hypothesis import given
from strategies import small_scenes

from smtlib_planner.planner.path import length, violations
from smtlib_planner.planner.presolve import Presolved, direct_path, presolve
from smtlib_planner.planner.runner import run
from smtlib_planner.scene.model import Box, Scene
from smtlib_planner.solvers.base import Answer, Job
from smtlib_planner.solvers.grid import solve_grid
from smtlib_planner.solvers.registry import get_solver

WALL = Scene(space=(10, 10), start=(0, 0), goal=(10, 10), obstacles=(Box((3, -1), (6, 6)),), segments=4)


def test_direct_path_takes_the_clear_order() -> None:
    # x first runs into the wall at y = 0; y first passes above it
    assert direct_path(WALL) == [(0, 0), (0, 10), (10, 10)]


def test_direct_path_respects_n_and_l() -> None:
    assert direct_path(WALL._replace(segments=1)) is None  # two axes differ
    assert direct_path(WALL._replace(max_length=19)) is None  # L1 distance is 20
    assert direct_path(WALL._replace(max_length=20)) == [(0, 0), (0, 10), (10, 10)]


def test_no_direct_path_when_every_order_is_blocked() -> None:
    boxed = WALL._replace(obstacles=(Box((3, -1), (6, 6)), Box((-1, 5), (1, 8))))
    assert direct_path(boxed) is None
    assert solve_grid(boxed).path == [(0, 0), (2, 0), (2, 10), (10, 10)]  # not a direct path


def test_one_detour_when_no_direct_path() -> None:
    boxed = WALL._replace(obstacles=(Box((3, -1), (6, 6)), Box((-1, 5), (1, 8))))
    assert presolve(boxed) == Presolved("sat", "detour", path=[(0, 0), (2, 0), (2, 10), (10, 10)])
    assert presolve(boxed._replace(segments=2)) is None  # the detour needs 3 segments
    assert presolve(boxed._replace(max_length=19)) is None  # and is 24 long (L1 distance 20)
    assert presolve(boxed, direct=False) is None
    result = run(boxed, NeverAsked(), direct=True)
    assert result.presolve == "detour" and result.path == [(0, 0), (2, 0), (2, 10), (10, 10)]


@examples(300)
@given(small_scenes(max_boxes=6))
def test_presolve_answers_only_what_is_true(scene: Scene) -> None:
    """blocked: no path at all; a path: valid, and the grid planner agrees."""
    answer = presolve(scene)
    if answer is None:
        return
    status, kind = answer.status, answer.kind
    assert status == solve_grid(scene).status
    if kind == "blocked":
        assert answer.reason and answer.path is None and status == "unsat"
    else:
        found = answer.path
        assert found is not None and answer.reason is None and not violations(scene, found)
        assert len(found) - 1 <= scene.dim + (kind == "detour")


def _orders_by_hand(scene: Scene) -> list[list[tuple[object, ...]]]:
    """Every path with one move per differing axis, each axis order: the candidates."""
    start, goal = list(scene.start), list(scene.goal)
    moving = [k for k in range(scene.dim) if start[k] != goal[k]]
    paths = []
    for order in itertools.permutations(moving):
        point, path = list(start), [tuple(start)]
        for k in order:
            point[k] = goal[k]
            path.append(tuple(point))
        paths.append(path)
    return paths


@examples(300)
@given(small_scenes(max_boxes=6))
def test_direct_path_is_valid_shortest_and_found_whenever_one_exists(scene: Scene) -> None:
    path = direct_path(scene)
    valid = [p for p in _orders_by_hand(scene) if not violations(scene, p)]
    assert (path is None) == (not valid)
    if path is not None:
        assert not violations(scene, path) and path in valid
        assert length(path) == length([scene.start, scene.goal])  # no path is shorter
        assert solve_grid(scene).status == "sat"


class NeverAsked:
    name = "never-asked"
    uses_smt = True
    foreign = False  # a solver planc ships and tests (its unsat is not re-checked)

    def discard(self) -> None:
        pass

    def available(self) -> bool:
        return True

    def prepare(self, job: Job) -> None:
        raise AssertionError("the presolve answered: no solver should be prepared")

    def check(self, job: Job, timeout: float | None) -> Answer:
        raise AssertionError("the presolve answered: no solver should be asked")


def test_run_answers_direct_paths_without_a_solver_only_when_asked() -> None:
    result = run(WALL, NeverAsked(), direct=True)
    assert (
        result.status == "sat"
        and result.presolve == "direct"
        and result.to_dict(False)["presolve"] == "direct"
    )
    assert result.path == [(0, 0), (0, 10), (10, 10)] and result.times["solve"] == 0.0
    solved = run(WALL, get_solver("yices"), timeout=60)  # direct=False: the solver is asked
    assert solved.status == "sat" and solved.presolve is None


def test_cli_reports_the_presolve_and_no_presolve_asks_the_solver(tmp_path: Path) -> None:
    scene = tmp_path / "wall.yaml"
    scene.write_text(
        "space: [10, 10]\nstart: [0, 0]\ngoal: [10, 10]\nobstacles: [[[3, -1], [6, 6]]]\nsegments: 4\n"
    )
    direct = json.loads(planc("--solve", str(scene), "--format", "json").stdout)
    assert direct["presolve"] == "direct" and direct["path"] == [[0, 0], [0, 10], [10, 10]]
    asked = json.loads(planc("--solve", str(scene), "--format", "json", "--no-presolve").stdout)
    assert asked["status"] == "sat" and "presolve" not in asked and asked["time"]["solve"] > 0
