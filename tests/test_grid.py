from __future__ import annotations

from fractions import Fraction

import pytest
from bruteforce import shortest_within
from helpers import examples
from hypothesis import given
from strategies import tiny_int_scenes

from smtlib_planner.errors import GridTooLarge
from smtlib_planner.planner.path import length, violations
from smtlib_planner.scene.load import load_scene
from smtlib_planner.scene.model import Box, Scene
from smtlib_planner.solvers.grid import Grid, fewest_segments, shortest_layers, solve_grid


@examples(200)
@given(tiny_int_scenes())
def test_grid_matches_brute_force(scene: Scene) -> None:
    """Fewest segments and the shortest length within N agree with the integer search."""
    fewest, best = shortest_within(scene)
    grid = Grid(scene)
    assert fewest_segments(grid, scene.segments)[0] == fewest
    layers = shortest_layers(grid, scene.segments)
    goal = layers[-1][grid.index(scene.goal)]
    found = Fraction(int(goal), grid.scale) if goal < grid.inf else float("inf")
    assert found == best
    answer = solve_grid(scene)
    expected = fewest is not None and (scene.max_length is None or best <= scene.max_length)
    assert (answer.status == "sat") == expected
    if answer.path is not None:
        assert violations(scene, answer.path) == []
        if scene.max_length is not None:
            assert length(answer.path) == best


def test_real_scene_on_scaled_grid() -> None:
    scene = load_scene(
        "space: [3.5, 2]\nstart: [0, 0.25]\ngoal: [3.5, 0.25]\nsegments: 3\nclearance: 0.25\n"
        "domain: real\nobstacles: [[[1.5, 0], [2, 1.5]]]\n"
    )
    answer = solve_grid(scene)
    assert answer.status == "sat" and answer.segments == 3
    assert answer.path is not None and violations(scene, answer.path) == []
    assert any(v == Fraction(7, 4) for p in answer.path for v in p)  # the gap above 1.5 + 0.25


def test_too_large_is_refused_clearly() -> None:
    boxes = tuple(Box((i, i, i), (i + 1, i + 1, i + 1)) for i in range(0, 600, 3))
    scene = Scene(space=(640, 640, 640), start=(0, 0, 0), goal=(640, 640, 640), obstacles=boxes, segments=4)
    with pytest.raises(GridTooLarge, match="grid points, more than its limit"):
        solve_grid(scene, max_points=1000)


def test_huge_coordinates_stay_exact() -> None:
    """Beyond int64 the grid computes with Python integers; answers scale exactly."""
    big = 1 << 70
    base = load_scene(
        "space: [10, 10]\nstart: [0, 0]\ngoal: [10, 0]\nsegments: 3\nmax_length: 26\n"
        "obstacles: [[[4, 0], [6, 7]]]\n"
    )
    scaled = base._replace(
        space=tuple(v * big for v in base.space),
        goal=tuple(v * big for v in base.goal),
        obstacles=tuple(
            Box(tuple(v * big for v in b.lo), tuple(v * big for v in b.hi)) for b in base.obstacles
        ),
        clearance=big,
        max_length=26 * big,
    )
    small, large = solve_grid(base), solve_grid(scaled)
    assert Grid(scaled).dtype is object
    assert small.status == large.status == "sat"
    assert large.length == small.length * big
    assert solve_grid(scaled._replace(max_length=26 * big - 1)).status == "unsat"
