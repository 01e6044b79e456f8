from __future__ import annotations

from fractions import Fraction

import pytest

from smtlib_planner.planner.path import blocked_reason, decode, length, simplify, tidy, violations
from smtlib_planner.scene.model import Box, Scene
from smtlib_planner.smt.formula import Problem

WALL = Box((4, 0), (6, 7), name="wall", line=9)
SCENE = Scene(space=(10, 10), start=(0, 0), goal=(10, 0), obstacles=(WALL,), segments=3, clearance=1)


def test_valid_path_has_no_violations() -> None:
    # the zone of the wall is the open box (3, 7) x (-1, 8): y = 8 touches its boundary
    assert violations(SCENE, [(0, 0), (0, 8), (10, 8), (10, 0)]) == []


@pytest.mark.parametrize(
    ("path", "phrase"),
    [
        pytest.param(
            [(0, 0), (10, 0)], "enters the clearance of obstacle 1 (wall) at line 9", id="through-wall"
        ),
        pytest.param([(0, 0), (0, 7), (10, 7), (10, 0)], "enters the clearance", id="grazing-inside"),
        pytest.param([(0, 0), (0, 8), (10, 8)], "not start to goal", id="wrong-end"),
        pytest.param([(0, 0), (0, 11), (10, 11), (10, 0)], "outside the space", id="outside"),
        pytest.param([(0, 0), (0, 8), (10, 8), (10, 0), (10, 0)], "not axis-parallel", id="repeat"),
        pytest.param([(0, 0), (5, 8), (10, 0)], "not axis-parallel", id="diagonal"),
        pytest.param([(0, 0), (0, 8), (5, 8), (10, 8), (10, 0)], "more than N = 3", id="too-many"),
        pytest.param(
            [(0, 0), (0, Fraction(17, 2)), (10, Fraction(17, 2)), (10, 0)],
            "not on the integer grid",
            id="fraction",
        ),
        pytest.param([], "empty", id="empty"),
    ],
)
def test_violations_are_found(path: list[tuple[int | Fraction, ...]], phrase: str) -> None:
    problems = violations(SCENE, path)
    assert any(phrase in p for p in problems), problems


def test_length_limit_is_checked() -> None:
    limited = SCENE._replace(max_length=25)
    assert any("exceeds L = 25" in p for p in violations(limited, [(0, 0), (0, 8), (10, 8), (10, 0)]))
    assert violations(limited._replace(max_length=26), [(0, 0), (0, 8), (10, 8), (10, 0)]) == []


def test_start_equal_goal_inside_zone_is_invalid() -> None:
    trapped = SCENE._replace(start=(5, 5), goal=(5, 5))
    assert violations(trapped, [(5, 5)]) != []
    assert (
        blocked_reason(trapped)
        == "the start [5, 5] lies in the clearance zone of obstacle 1 (wall) at line 9"
    )


def test_flat_box_without_clearance_blocks_nothing() -> None:
    flat = SCENE._replace(obstacles=(Box((5, 0), (5, 10)),), clearance=0, start=(0, 5), goal=(10, 5))
    assert violations(flat, [(0, 5), (10, 5)]) == []  # crossing the flat wall mid-way


def test_simplify_and_tidy() -> None:
    assert simplify([(0, 0), (0, 0), (0, 3), (0, 8), (10, 8)]) == [(0, 0), (0, 8), (10, 8)]
    assert simplify([(0, 0), (0, 8), (0, 3)]) == [(0, 0), (0, 8), (0, 3)]  # a turn back stays
    detour = [(0, 0), (0, 8), (2, 8), (2, 9), (10, 9), (10, 8), (10, 0)]
    tidied = tidy(SCENE, detour)
    assert violations(SCENE, tidied) == []
    assert len(tidied) <= len(detour) and length(tidied) <= length(detour)
    assert tidy(SCENE, [(0, 0), (0, 8), (10, 8), (10, 0)]) == [(0, 0), (0, 8), (10, 8), (10, 0)]


def test_decode_subtracts_the_origin() -> None:
    problem = Problem(
        sort="Int", origin="o", variables=["o", "x0", "y0", "x1", "y1"], vertices=[("x0", "y0"), ("x1", "y1")]
    )
    values = {
        "o": Fraction(-10),
        "x0": Fraction(-10),
        "y0": Fraction(-10),
        "x1": Fraction(0),
        "y1": Fraction(-10),
    }
    assert decode(problem, values) == [(0, 0), (10, 0)]
