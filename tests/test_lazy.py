"""The lazy strategy gives the full encoding's answers: held against the exact grid
planner on random scenes of every kind, with its paths checked against the whole scene."""

from __future__ import annotations

import itertools
import json
import random

import pytest
from helpers import planc

from smtlib_planner import api
from smtlib_planner.errors import UsageError
from smtlib_planner.experiments.selftest import random_case
from smtlib_planner.planner.lazy import POLICIES, ArrayZones, ListZones, Zones, routes, solve_lazy
from smtlib_planner.planner.path import hits, violations
from smtlib_planner.scene.generate import random_scene, small_boxes_scene
from smtlib_planner.scene.model import Box
from smtlib_planner.smt.encode import EncodeOptions
from smtlib_planner.solvers.grid import solve_grid


@pytest.mark.parametrize("solver", ["yices", "z3", "cvc5", "yices-lib"])
@pytest.mark.parametrize("encoding", ["shared", "stair"])
def test_lazy_answers_as_the_grid_planner_on_random_scenes(solver: str, encoding: str) -> None:
    rng = random.Random(20261216)
    count = 150 if solver == "yices" else 40
    statuses = set()
    for _ in range(count):
        scene = random_case(rng)  # 2D and 3D, int and real, d = 0, with and without L
        expected = solve_grid(scene).status
        options = EncodeOptions(encoding if scene.dim == 2 else "shared")
        result = solve_lazy(scene, solver, timeout=60, options=options)
        assert result.status == expected, scene
        if result.path is not None:
            assert violations(scene, result.path) == []
        statuses.add(result.status)
    assert statuses == {"sat", "unsat"}


@pytest.mark.parametrize(("budget", "share"), [(1, None), (2, None), (None, 0.05)])
def test_a_lazy_solve_past_its_budget_loads_every_obstacle_and_answers_as_the_grid(
    monkeypatch: pytest.MonkeyPatch, budget: int | None, share: float | None
) -> None:
    """Past `BUDGET` rounds (or `SHARE` of the obstacles joined) every obstacle left joins
    at once, in the same solver: the answers stay the grid planner's, paths checked."""
    from smtlib_planner.planner import lazy

    monkeypatch.setattr(lazy, "BUDGET", budget)
    monkeypatch.setattr(lazy, "SHARE", share)
    rng = random.Random(20261221)
    loaded_all = 0
    scenes = [random_case(rng) for _ in range(30)]  # every kind, sat and unsat
    scenes += [small_boxes_scene(160, 128, n, seed) for seed in range(3) for n in (8, 12)]  # many rounds
    for scene in scenes:
        result = solve_lazy(scene, "yices", timeout=60)
        assert result.status == solve_grid(scene).status, scene
        if result.path is not None:
            assert violations(scene, result.path) == []
        info = result.extra["lazy"]
        assert info["rounds"] <= (budget or 10**9) + 1 or share is not None
        loaded_all += info["obstacles"] == info["of"] and info["rounds"] > 1
    assert loaded_all > 0  # the fall-back happened


@pytest.mark.parametrize("policy", POLICIES)
def test_each_policy_adds_only_what_it_needs(policy: str) -> None:
    scene = small_boxes_scene(320, 512, 14, 1)
    result = solve_lazy(scene, "yices", policy=policy)
    full = api.plan(scene, solver="yices", strategy="full", presolve=False)
    assert result.status == full.status
    info = result.extra["lazy"]
    assert info["policy"] == (policy if policy != "auto" else "near")  # small boxes: near
    assert info["rounds"] >= 1 and info["of"] == 512
    assert info["obstacles"] < 512  # not every obstacle was needed


INDEXES = [ListZones, ArrayZones]


@pytest.mark.parametrize("index_class", INDEXES)
def test_the_zone_index_meets_what_the_validator_meets(index_class: type) -> None:
    """`Zones.hit` (plain Python or numpy, for the refinement) and `path.hits` (the
    validator's) agree, on the routes and on random paths."""
    rng = random.Random(7)
    for _ in range(60):
        scene = random_case(rng)
        index = index_class(scene, 1 if scene.domain == "int" else scene.denominator())
        zones = scene.zones()
        paths = [*routes(scene), *(_random_path(rng, scene) for _ in range(5))]
        for route in paths:
            expected = {j for p, q in itertools.pairwise(route) for j in hits(p, q, zones)}
            assert index.hit(route) == expected


def _random_path(rng: random.Random, scene: object) -> list[tuple]:
    """Axis-parallel segments from the start, at grid points and halves of the space."""
    point = list(scene.start)  # type: ignore[attr-defined]
    path = [tuple(point)]
    for _ in range(rng.randint(1, 6)):
        axis = rng.randrange(len(point))
        point[axis] = rng.randint(0, 2 * int(scene.space[axis])) / 2  # type: ignore[attr-defined]
        path.append(tuple(point))
    return path


def test_strategy_on_the_api_and_the_command_line() -> None:
    scene = random_scene((40, 40, 40), 32, 12, 3)
    lazy = api.plan(scene, solver="yices", strategy="lazy", presolve=False)
    full = api.plan(scene, solver="yices", strategy="full", presolve=False)
    assert lazy.status == full.status
    assert lazy.to_dict()["strategy"] == "lazy" and full.to_dict()["strategy"] == "full"
    auto = api.plan(scene, solver="yices", presolve=False)  # 32 obstacles: auto is full
    assert auto.to_dict()["strategy"] == "full"
    many = small_boxes_scene(640, 512, 18, 0)
    assert api.plan(many, solver="yices", presolve=False).to_dict()["strategy"] == "lazy"
    with pytest.raises(UsageError, match="incremental form"):
        api.plan(scene, solver="grid", strategy="lazy")
    with pytest.raises(UsageError, match="choose auto, full, lazy"):
        api.plan(scene, strategy="eager")


def test_the_minimize_searches_load_obstacles_lazily_too() -> None:
    many = small_boxes_scene(640, 512, 18, 0)
    auto = api.plan(many, solver="yices", minimize="segments", presolve=False)
    full = api.plan(many, solver="yices", minimize="segments", strategy="full", presolve=False)
    assert auto.extra["strategy"] == "lazy" and full.extra["strategy"] == "full"
    assert (
        auto.extra["lazy"]["obstacles"] < 512
        and auto.extra["lazy"]["rounds"] >= auto.minimize["segments"]["solves"]
    )
    assert auto.segments == full.segments == auto.minimize["segments"]["value"]
    assert auto.path is not None and violations(many, auto.path) == []
    with pytest.raises(UsageError, match="minimize_mode fresh"):
        api.plan(many, solver="yices", minimize="segments", minimize_mode="fresh", strategy="lazy")


def test_strategy_on_the_command_line() -> None:
    done = planc("--solve", "scenes/maze.yaml", "--solver", "yices", "--strategy", "lazy", "--format", "json")
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert out["strategy"] == "lazy" and out["lazy"]["rounds"] >= 1
    unsat = planc("--solve", "scenes/maze.yaml", "--strategy", "lazy", "--segments", "7")
    assert unsat.returncode == 1, unsat.stderr
    bad = planc("--solve", "scenes/maze.yaml", "--solver", "grid", "--strategy", "lazy")
    assert bad.returncode == 2 and "incremental form" in bad.stderr


@pytest.mark.parametrize("solver", ["yices", "cvc5"])
def test_a_path_between_the_scenes_grid_points_is_refined_too(solver: str) -> None:
    """selftest seed 0, scene 101: cvc5's candidate ran at z = 1/20 inside a zone whose
    faces are multiples of 1/10; the zone index once rounded 1/20 down to 0 and missed it."""
    from smtlib_planner.api import load_scene

    scene = load_scene(
        {
            "space": [0.4, 0.1, 0.3], "start": [0.2, 0.1, 0], "goal": [0.4, 0.1, 0],
            "obstacles": [{"lo": [-0.1, 0, 0], "hi": [0.4, 0.2, 0.1]}],
            "clearance": 0, "segments": 4, "domain": "real",
        }
    )  # fmt: skip
    index = Zones(scene, 10)
    assert index.hit([(0.25, 0.1, 0), (0.25, 0.1, 0.05)]) == {0}
    result = solve_lazy(scene, solver)
    assert result.status == solve_grid(scene).status == "sat"
    assert result.path is not None and violations(scene, result.path) == []


@pytest.mark.parametrize("index_class", INDEXES)
def test_the_near_zones_are_those_a_plain_search_finds(index_class: type) -> None:
    """`Zones.near` (a slab along x, then exact tests) against every zone tested by hand:
    narrow and wide zones, flat ones, numbers past int64 (object arrays)."""
    rng = random.Random(4)
    for big in (0, 1 << 70):
        for _ in range(30):
            dim = rng.choice([2, 3])
            boxes = []
            for _ in range(rng.randint(1, 80)):
                lo = [big + rng.randint(0, 100) for _ in range(dim)]
                size = rng.choice([0, 1, 3, 5, 40, 100])
                boxes.append(Box(tuple(lo), tuple(v + rng.randint(0, size) for v in lo)))
            scene = small_boxes_scene(100, 1, 4, 0)._replace(
                space=(big + 100,) * dim, start=(big,) * dim, goal=(big + 100,) * dim,
                obstacles=tuple(boxes), clearance=rng.choice([0, 1]),
            )  # fmt: skip
            index = index_class(scene, 1)
            zones = scene.zones()
            picked = set(rng.sample(range(len(boxes)), rng.randint(1, len(boxes))))
            reach = rng.choice([0, 2, 10])

            def meets(z, lo, hi):
                return all(a < b for a, b in zip(*z, strict=True)) and all(
                    zh > l and zl < h for zl, zh, l, h in zip(z[0], z[1], lo, hi, strict=True)
                )

            expected = {
                j for j, z in enumerate(zones) for i in picked
                if meets(z, [v - reach for v in zones[i][0]], [v + reach for v in zones[i][1]])
            }  # fmt: skip
            assert index.near(picked, reach) == expected


def test_auto_takes_hit_where_zones_pile_up_and_near_among_small_boxes() -> None:
    from smtlib_planner.planner.lazy import DENSE, Loader
    from smtlib_planner.smt.encode import SHARED

    piled = random_scene((160, 160, 160), 64, 14, 0)  # the paper's large boxes: 2.7 times over
    boxes = small_boxes_scene(640, 512, 18, 0)  # 0.06
    for index in INDEXES:
        assert index(piled, 1).cover(piled) >= DENSE > index(boxes, 1).cover(boxes)
        assert index(boxes, 1).cover(boxes) == pytest.approx(ArrayZones(boxes, 1).cover(boxes))
        empty = boxes._replace(obstacles=())
        assert index(empty, 1).cover(empty) == 0
    assert Loader(piled, SHARED).policy == "hit" and Loader(boxes, SHARED).policy == "near"


def test_the_index_is_plain_python_below_arrays_from_and_numpy_from_there() -> None:
    from smtlib_planner.planner.lazy import ARRAYS_FROM

    small, large = small_boxes_scene(640, ARRAYS_FROM - 1, 8, 0), small_boxes_scene(640, ARRAYS_FROM, 8, 0)
    assert type(Zones(small, 1)) is ListZones and type(Zones(large, 1)) is ArrayZones


def test_the_first_round_is_what_the_loader_loads_first_and_the_run_after_it_is_the_same() -> None:
    """`first_round` gives the policy and the share of obstacles `Loader.first` loads (the
    routes' zones, grown by the policy), and a lazy run that reuses what it found (its
    zones and first round) loads, asks and answers exactly as one that finds them itself."""
    from smtlib_planner.planner import lazy
    from smtlib_planner.smt.encode import SHARED

    rng = random.Random(7)
    scenes = [random_case(rng) for _ in range(25)]
    scenes += [small_boxes_scene(160, 128, 10, seed) for seed in range(2)]
    scenes += [random_scene((320, 320, 320), 64, 14, seed) for seed in range(3)]  # large boxes
    for scene in (s for s in scenes if s.obstacles):
        lazy._LAST_START[0] = None
        fresh = lazy.Loader(scene, SHARED)
        fresh.first()
        loaded = set(fresh.active)
        plain = solve_lazy(scene, "yices", timeout=60)
        lazy._LAST_START[0] = None
        policy, share = lazy.first_round(scene)
        assert (policy, share) == (fresh.policy, len(loaded) / len(scene.obstacles))
        known = lazy.Loader(scene, SHARED)
        assert known.known_first == loaded and known.policy == fresh.policy
        known.first()
        assert known.active == loaded
        again = solve_lazy(scene, "yices", timeout=60)  # reuses the kept start
        assert (again.status, again.path, again.lazy) == (plain.status, plain.path, plain.lazy)
    other = scenes[0]._replace(goal=scenes[0].start)  # another scene's start is not reused
    lazy.first_round(scenes[1])
    assert lazy.Loader(other, SHARED).known_first is None


def test_auto_is_full_where_zones_do_not_pile_up_and_the_first_lazy_round_loads_a_large_share() -> None:
    """From LAZY_FROM obstacles `auto` is lazy, unless the zones do not pile up (the lazy
    loop's `near` policy) and its first round would load FIRST_SHARE of them or more: a
    rooms map (walls about the routes) against a space of many small boxes (few of them
    near the routes), and a map whose rectangles pile up (`hit`: lazy whatever the share)."""
    from smtlib_planner.choices import FIRST_SHARE, LAZY_FROM
    from smtlib_planner.planner import lazy
    from smtlib_planner.planner.options import choose_strategy
    from smtlib_planner.scene.generate import MAP_MAKERS, map_problems
    from smtlib_planner.scene.maps import GridMap, to_scene

    grid = GridMap(MAP_MAKERS["rooms"](192, 2), "<rooms>", "movingai")
    rooms = [to_scene(grid, p, 20)[0] for p in map_problems(grid, 2)]
    crowded = next(s for s in rooms if lazy.first_round(s) >= ("near", 2 * FIRST_SHARE))
    sparse = small_boxes_scene(640, 512, 18, 0)
    assert len(crowded.obstacles) >= LAZY_FROM and len(sparse.obstacles) >= LAZY_FROM
    strategy, why = choose_strategy(crowded)
    assert strategy == "full" and f"full from {FIRST_SHARE:.0%}" in why, why
    assert lazy.first_round(sparse)[1] < FIRST_SHARE
    assert choose_strategy(sparse) == ("lazy", f"3D, 512 obstacles (lazy from {LAZY_FROM})")
    result = api.plan(crowded, solver="yices", presolve=False)
    assert result.strategy == "full" and result.chosen == why
    piled = next(
        s for seed in range(40)
        if lazy.first_round(s := random_scene((320, 320, 320), 64, 14, seed)) >= ("hit", FIRST_SHARE)
    )  # fmt: skip
    assert choose_strategy(piled)[0] == "lazy"


@pytest.mark.parametrize("tty", [True, False])
def test_a_solve_shows_its_steps_on_a_terminal_only(
    tmp_path, monkeypatch: pytest.MonkeyPatch, tty: bool
) -> None:
    """On a terminal, `planc --solve` says what it is doing on one stderr line (each lazy
    round with its obstacles, each question of a minimize search), wiped before the
    result; in a log or a pipe nothing but the result."""
    import sys

    from test_mesh import Terminal

    from smtlib_planner.cli import main

    scene = tmp_path / "boxes.yaml"
    scene.write_text(small_boxes_scene(160, 128, 10, 1).to_yaml())
    terminal = Terminal(tty)
    monkeypatch.setattr(sys, "stderr", terminal)
    code = main(["--solve", "--solver", "yices", "--strategy", "lazy", "--no-presolve",
                 "--minimize", "segments", str(scene)])  # fmt: skip
    assert code == 0
    steps = [part.strip() for part in terminal.parts if part.startswith("\r") and part.strip()]
    if not tty:
        assert terminal.text() == ""
        return
    rounds = [step for step in steps if step.startswith("planc: lazy: round ")]
    assert rounds and all(step.endswith(" of 128 obstacles ...") for step in rounds), steps
    assert any(step.startswith("planc: the fewest segments: more than 0, at most ") for step in steps), steps
    assert terminal.text().endswith("\r"), "wiped before the result"
