from __future__ import annotations

import io

import pytest
from bruteforce import feasible
from conftest import SOLVER_CMDS, first_word, run_solver
from hypothesis import HealthCheck, given, settings
from strategies import tiny_int_scenes

from smtlib_planner.compile import emit
from smtlib_planner.encode import encode, zones
from smtlib_planner.formula import logic_of
from smtlib_planner.scene import Box, Scene, load_scene
from smtlib_planner.smtlib import check_text


def script(scene: Scene, encoding: str) -> str:
    out = io.StringIO()
    emit(scene, out, encoding)
    return out.getvalue()


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(tiny_int_scenes())
def test_sat_agrees_with_brute_force(scene: Scene) -> None:
    """Both encodings, both solvers: sat exactly when an integer path exists."""
    expected = "sat" if feasible(scene) else "unsat"
    for encoding in ("shared", "paper"):
        text = script(scene, encoding)
        assert check_text(text) == []
        for cmd in SOLVER_CMDS.values():
            assert first_word(run_solver(cmd, text)) == expected, (encoding, cmd[0], scene)


def test_flat_box_without_clearance_is_no_obstacle() -> None:
    wall = Box((5, 0), (5, 10))
    scene = Scene(space=(10, 10), start=(0, 5), goal=(10, 5), obstacles=(wall,), segments=1, clearance=0)
    assert zones(scene) == []
    assert feasible(scene)
    thick = Scene(space=(10, 10), start=(0, 5), goal=(10, 5), obstacles=(wall,), segments=1, clearance=1)
    assert zones(thick) == [((4, -1), (6, 11))]
    assert not feasible(thick)


@pytest.mark.parametrize(
    ("domain", "length", "logic"),
    [("int", None, "QF_IDL"), ("int", 40, "QF_LIA"), ("real", None, "QF_RDL"), ("real", 40, "QF_LRA")],
)
def test_logic_follows_the_contract_table(domain: str, length: int | None, logic: str) -> None:
    text = f"space: [10, 10]\nstart: [0, 0]\ngoal: [10, 10]\nsegments: 3\ndomain: {domain}\n"
    if length is not None:
        text += f"max_length: {length}\n"
    scene = load_scene(text)
    for encoding in ("shared", "paper"):
        assert logic_of(encode(scene, encoding)) == logic
        emitted = script(scene, encoding)
        assert f"(set-logic {logic})" in emitted
        assert check_text(emitted) == []


def test_paper_encoding_keeps_formula_3() -> None:
    scene = load_scene("space: [4, 4, 4]\nstart: [0, 0, 0]\ngoal: [4, 4, 4]\nsegments: 3\n")
    labels = [label for label, _ in encode(scene, "paper").assertions]
    assert labels.count("3") == 2  # segments 2 and 3 start where the previous one ends
    assert "3" not in [label for label, _ in encode(scene, "shared").assertions]
