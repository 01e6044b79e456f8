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


def test_hits_is_the_open_zone_meeting_the_closed_box() -> None:
    """`hits` (unrolled for 2D and 3D, a loop otherwise) against its definition, stated
    here once: the closed box spanned by p and q meets the open zone (lo, hi) exactly when
    on every axis lo < hi, min(p, q) < hi and max(p, q) > lo.  Flat zones, faces touched,
    Fractions, 1 to 4 dimensions."""
    import random
    from fractions import Fraction

    from smtlib_planner.planner.path import hits

    rng = random.Random(5)

    def num():
        return rng.randint(0, 8) if rng.random() < 0.6 else Fraction(rng.randint(0, 32), 4)

    for _ in range(200):
        dim = rng.randint(1, 4)
        zones = []
        for _ in range(12):
            a, b = [num() for _ in range(dim)], [num() for _ in range(dim)]
            zones.append((tuple(map(min, a, b)), tuple(map(max, a, b))))
        p = tuple(num() for _ in range(dim))
        q = tuple(num() if rng.random() < 0.5 else v for v in p)
        expected = [
            j
            for j, (lo, hi) in enumerate(zones)
            if all(lo[k] < hi[k] and min(p[k], q[k]) < hi[k] and max(p[k], q[k]) > lo[k] for k in range(dim))
        ]
        assert hits(p, q, zones) == expected


def test_the_float_index_misses_no_zone_a_segment_meets() -> None:
    """`hits` with a `FloatIndex` (its candidates, then the exact test) finds exactly the
    zones it finds without one: int and Fraction corners, flat zones, segments that run
    along a face or end on one, numbers past a float's precision."""
    import random
    from fractions import Fraction

    from smtlib_planner.planner.path import FloatIndex, hits

    rng = random.Random(11)
    big = 1 << 60

    def num(scale: int):
        kind = rng.random()
        if kind < 0.3:
            return rng.randint(0, 12)
        if kind < 0.6:
            return Fraction(rng.randint(0, 48), 4)
        return big + rng.randint(0, 3) if scale else Fraction(rng.randint(0, 10**6), 10**5 + 3)

    for _ in range(40):
        dim = rng.choice([2, 3])
        scale = rng.randint(0, 1)
        zones = []
        for _ in range(60):
            a, b = [num(scale) for _ in range(dim)], [num(scale) for _ in range(dim)]
            pairs = list(zip(a, b, strict=True))
            zones.append((tuple(min(x, y) for x, y in pairs), tuple(max(x, y) for x, y in pairs)))
        index = FloatIndex(zones)
        for _ in range(80):
            p = tuple(num(scale) for _ in range(dim))
            axis = rng.randrange(dim)
            q = tuple(num(scale) if k == axis else v for k, v in enumerate(p))
            if rng.random() < 0.3:  # a point on some zone's face
                lo, hi = rng.choice(zones)
                p = q = tuple(rng.choice((lo[k], hi[k])) for k in range(dim))
            assert hits(p, q, zones, index) == hits(p, q, zones)
