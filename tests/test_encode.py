from __future__ import annotations

import io
from fractions import Fraction

import pytest
from bruteforce import feasible
from helpers import SOLVER_CMDS, examples, first_word, run_solver
from hypothesis import given
from hypothesis import strategies as st
from strategies import tiny_int_scenes

from smtlib_planner.scene.load import load_scene
from smtlib_planner.scene.model import Box, Scene
from smtlib_planner.smt.check import check_text
from smtlib_planner.smt.compile import emit
from smtlib_planner.smt.encode import EncodeOptions, encode
from smtlib_planner.smt.formula import logic_of
from smtlib_planner.smt.zones import SMALL_ZONE_COUNT, Zone, outermost, zones


def script(scene: Scene, encoding: str) -> str:
    out = io.StringIO()
    emit(scene, out, EncodeOptions(encoding))
    return out.getvalue()


@examples(150)
@given(tiny_int_scenes())
def test_sat_agrees_with_brute_force(scene: Scene) -> None:
    """Every encoding, every solver: sat exactly when an integer path exists."""
    expected = "sat" if feasible(scene) else "unsat"
    for encoding in ("shared", "paper", "stair")[: 3 if scene.dim == 2 else 2]:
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


def test_zones_inside_another_are_dropped() -> None:
    big, small, twin = Box((2, 2), (8, 8)), Box((4, 4), (5, 5)), Box((2, 2), (8, 8))
    scene = Scene(space=(10, 10), start=(0, 0), goal=(10, 10), obstacles=(small, big, twin), segments=3)
    assert zones(scene) == [((1, 1), (9, 9))]  # small lies inside big; twin equals big
    assert feasible(scene)  # the brute force sees every obstacle
    text = script(scene, "shared")
    assert "(- x1 o) 3)" not in text and "(- x1 o) 6)" not in text  # nothing of small's zone


@st.composite
def zone_lists(draw: st.DrawFn) -> list[Zone]:
    """Zones on a small grid in 2D or 3D (so many nest or repeat), some fractional."""
    dim = draw(st.sampled_from([2, 3]))
    coordinate = st.sampled_from([0, 1, 2, 3, 4, Fraction(5, 2), -1])
    out = []
    for _ in range(draw(st.integers(0, 90))):
        spans = [sorted(draw(st.lists(coordinate, min_size=2, max_size=2, unique=True))) for _ in range(dim)]
        out.append((tuple(a for a, _ in spans), tuple(b for _, b in spans)))
    return out


def _inside(inner: Zone, outer: Zone) -> bool:
    return all(o <= i for o, i in zip(outer[0], inner[0], strict=True)) and all(
        i <= o for o, i in zip(outer[1], inner[1], strict=True)
    )


@examples(300)
@given(zone_lists())
def test_outermost_keeps_exactly_the_zones_inside_no_other(zone_list: list[Zone]) -> None:
    """By definition, pair by pair; the numpy path (beyond SMALL_ZONE_COUNT zones) as well."""
    expected = [
        z
        for i, z in enumerate(zone_list)
        if not any(_inside(z, w) and (w != z or j < i) for j, w in enumerate(zone_list) if j != i)
    ]
    assert outermost(zone_list) == expected
    other = 0 if len(zone_list) <= SMALL_ZONE_COUNT else 10**9  # the other path on the same list
    assert outermost(zone_list, small=other) == expected


@pytest.mark.parametrize(
    ("domain", "length", "logic"),
    [("int", None, "QF_IDL"), ("int", 40, "QF_LIA"), ("real", None, "QF_RDL"), ("real", 40, "QF_LRA")],
)
def test_logic_follows_the_contract_table(domain: str, length: int | None, logic: str) -> None:
    text = f"space: [10, 10]\nstart: [0, 0]\ngoal: [10, 10]\nsegments: 3\ndomain: {domain}\n"
    if length is not None:
        text += f"max_length: {length}\n"
    scene = load_scene(text)
    for encoding in ("shared", "paper", "stair"):
        assert logic_of(encode(scene, EncodeOptions(encoding))) == logic
        emitted = script(scene, encoding)
        assert f"(set-logic {logic})" in emitted
        assert check_text(emitted) == []


def test_paper_encoding_keeps_formula_3() -> None:
    scene = load_scene("space: [4, 4, 4]\nstart: [0, 0, 0]\ngoal: [4, 4, 4]\nsegments: 3\n")
    labels = [label for label, _ in encode(scene, EncodeOptions("paper")).assertions]
    assert labels.count("3") == 2  # segments 2 and 3 start where the previous one ends
    assert "3" not in [label for label, _ in encode(scene, EncodeOptions("shared")).assertions]


@pytest.mark.parametrize("small", [2000, 0])  # the pure-Python tables, then numpy's for all
def test_a_whole_zone_table_prints_as_its_zones_one_by_one(
    monkeypatch: pytest.MonkeyPatch, small: int
) -> None:
    """`clears` / `clears1` nodes print line for line what their `clear` and folded
    nodes print one at a time: ints, faces at 0, negative bounds, numbers past 2^62."""
    import random

    from smtlib_planner.experiments.selftest import random_case
    from smtlib_planner.smt import printer as printing
    from smtlib_planner.smt.formula import clears_of, pinned_clears_of

    monkeypatch.setattr(printing, "SMALL_TABLE", small)
    rng = random.Random(3)
    scenes = [random_case(rng) for _ in range(150)]
    huge = 1 << 70
    boxes = tuple(Box((rng.randrange(huge), 0), (huge - 5, rng.randrange(1, huge))) for _ in range(9))
    scenes.append(
        Scene(
            space=(huge, huge),
            start=(1, 1),
            goal=(huge - 1, huge - 1),
            segments=4,
            clearance=1,
            obstacles=boxes,
        )
    )
    seen = set()
    for scene in scenes:
        for encoding in ("shared", "paper", "stair")[: 3 if scene.dim == 2 else 2]:
            for _, node in encode(scene, EncodeOptions(encoding)).assertions:
                if node[0] in ("clears", "clears1"):
                    seen.add(node[0])
                    parts = clears_of(node) if node[0] == "clears" else pinned_clears_of(node)
                    one_by_one = [f"(assert {printing.Printer()(part)})" for part in parts]
                    assert printing.Printer().clear_lines(node, "(assert ", ")") == one_by_one
                    pieces = list(printing.Printer().clear_pieces(node, "(assert ", ")", 3))
                    assert "\n".join(p for p, _ in pieces) == "\n".join(one_by_one)
                    assert sum(k for _, k in pieces) == len(one_by_one)
    assert seen == {"clears", "clears1"}


def test_stair_encoding_alternates_axes_with_one_new_variable_per_slot() -> None:
    """N+1 slots, x first: vertex j renames x (odd j) or y (even j); slot 1 or slot N+1
    is empty; one length variable per slot; model names once each."""
    from smtlib_planner.smt.encode import empty_slots

    text = "space: [10, 10]\nstart: [1, 2]\ngoal: [9, 8]\nsegments: 3\nmax_length: 30\n"
    problem = encode(load_scene(text), EncodeOptions("stair"))
    assert problem.vertices == [("x0", "y0"), ("x1", "y0"), ("x1", "y2"), ("x3", "y2"), ("x3", "y4")]
    assert problem.names() == ["o", "x0", "y0", "x1", "y2", "x3", "y4"]
    assert problem.lengths == ("len1", "len2", "len3", "len4")
    emitted = script(load_scene(text), "stair")
    assert "(assert (or (= x0 x1) (= y2 y4)))" in emitted
    assert check_text(emitted) == []
    # at most s segments: act_e1 .. act_e3 imply slot k+1 empty and (slot 1 or slot k empty)
    assert len(empty_slots(problem, "stair")) == 3
    with pytest.raises(ValueError, match="planar"):
        cube = load_scene("space: [4, 4, 4]\nstart: [0, 0, 0]\ngoal: [4, 4, 4]\nsegments: 2\n")
        encode(cube, EncodeOptions("stair"))
