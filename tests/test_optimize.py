"""--minimize equals the exact answers of the grid planner, on random scenes."""

from __future__ import annotations

from fractions import Fraction

import pytest
from helpers import examples
from hypothesis import given
from hypothesis import strategies as st
from strategies import small_scenes

from smtlib_planner.errors import UsageError
from smtlib_planner.planner.decider import Decider
from smtlib_planner.planner.optimize import minimize
from smtlib_planner.planner.options import goals_of
from smtlib_planner.planner.path import length, violations
from smtlib_planner.planner.runner import Result, run
from smtlib_planner.scene.model import Scene
from smtlib_planner.smt.encode import EncodeOptions
from smtlib_planner.solvers.base import Job
from smtlib_planner.solvers.grid import Grid, fewest_segments, shortest_layers
from smtlib_planner.solvers.registry import get_solver

YICES = get_solver("yices")


def has_form(name: str) -> bool:
    form = get_solver(name).incremental
    return form is not None and form.available()


def decide(scene: Scene) -> Result:
    return run(scene, YICES, Job(scene), timeout=60)


def _exact(scene: Scene) -> tuple[int | None, Fraction | None]:
    """Fewest segments (within L) and shortest length within N, by the grid planner."""
    grid = Grid(scene._replace(max_length=None))
    best = shortest_layers(grid, scene.segments)[-1][grid.index(scene.goal)]
    shortest = Fraction(int(best), grid.scale) if best < grid.inf else None
    if scene.max_length is None:
        fewest, _ = fewest_segments(grid, scene.segments)
    else:  # fewest k whose shortest path within k segments meets L
        layers = shortest_layers(grid, scene.segments)
        goal = grid.index(scene.goal)
        ok = [
            k for k, layer in enumerate(layers) if Fraction(int(layer[goal]), grid.scale) <= scene.max_length
        ]
        fewest = ok[0] if ok else None
    return fewest, shortest


scenes = st.one_of(small_scenes("int"), small_scenes("real"))
# fresh solves, or one incremental solver answering by check-sat-assuming (with "-lazy",
# its obstacles loaded as candidate paths hit them; with "-stair", the stair encoding on
# planar scenes)
MODES = st.sampled_from(
    [
        "fresh", "yices", "yices-lib", "z3", "cvc5", "yices-lazy", "yices-lib-lazy", "z3-lazy",
        "yices-stair", "yices-lib-stair", "cvc5-stair", "yices-stair-lazy", "z3-stair-lazy",
    ]
)  # fmt: skip


def optimum(scene: Scene, goals: list[str], mode: str) -> Result:
    if mode == "fresh":
        return minimize(scene, goals, decide)
    name = mode.removesuffix("-lazy").removesuffix("-stair")
    if not has_form(name):
        pytest.skip(f"{name} has no incremental form here")
    options = EncodeOptions("stair" if "-stair" in mode and scene.dim == 2 else "shared")
    form = get_solver(name).incremental
    assert form is not None
    with Decider(scene, goals, form, timeout=60, lazy=mode.endswith("-lazy"), options=options) as incremental:
        return minimize(scene, goals, incremental)


@examples(120)
@given(scenes, MODES)
def test_fewest_segments_is_exact(scene: Scene, mode: str) -> None:
    result = optimum(scene, ["segments"], mode)
    fewest, _ = _exact(scene)
    if fewest is None or fewest > scene.segments:
        assert result.status == "unsat"
        return
    assert result.status == "sat" and result.path is not None
    assert result.extra["minimize"]["segments"]["value"] == len(result.path) - 1 == fewest
    assert violations(scene, result.path) == []


@examples(120)
@given(scenes, MODES)
def test_shortest_length_is_exact(scene: Scene, mode: str) -> None:
    scene = scene._replace(max_length=None)
    result = optimum(scene, ["length"], mode)
    _, shortest = _exact(scene)
    if shortest is None:
        assert result.status == "unsat"
        return
    assert result.status == "sat" and result.path is not None
    assert Fraction(length(result.path)) == shortest == Fraction(result.extra["minimize"]["length"]["value"])


def test_goals() -> None:
    assert goals_of("segments,length") == ("segments", "length") == goals_of(["segments", "length"])
    assert goals_of(None) == ()
    wanted = r"minimize: .* must be segments, length or \(robots\) makespan, or several"
    for bad in ("speed", "length,length", ""):
        with pytest.raises(UsageError, match=wanted):
            goals_of(bad)


@examples(60)
@given(scenes, MODES)
def test_segments_then_length_is_exact(scene: Scene, mode: str) -> None:
    """Fewest segments, then the shortest path among those: the grid's layer at that count."""
    scene = scene._replace(max_length=None)
    result = optimum(scene, ["segments", "length"], mode)
    fewest, _ = _exact(scene)
    if fewest is None or fewest > scene.segments:
        assert result.status == "unsat"
        return
    grid = Grid(scene)
    best = shortest_layers(grid, fewest)[-1][grid.index(scene.goal)]
    assert result.path is not None and len(result.path) - 1 == fewest
    assert Fraction(length(result.path)) == Fraction(int(best), grid.scale)


def test_cli_modes_agree() -> None:
    import json
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    values = {}
    for mode in ("incremental", "fresh"):
        argv = [sys.executable, "-m", "smtlib_planner", "--solve", "scenes/maze.yaml", "--format", "json"]
        argv += ["--minimize", "segments,length", "--minimize-mode", mode]
        done = subprocess.run(argv, capture_output=True, text=True, cwd=root, timeout=300)
        assert done.returncode == 0, done.stderr
        report = json.loads(done.stdout)["minimize"]
        expected_mode = mode if has_form("yices") or mode == "fresh" else "fresh"
        assert report["mode"] == expected_mode
        values[mode] = (report["segments"]["value"], report["length"]["value"])
    assert values["incremental"] == values["fresh"]


@examples(60)
@given(scenes, st.sampled_from([None, "low", "high"]))
def test_shortest_length_whatever_the_hint(scene: Scene, hint_kind: str | None) -> None:
    """Without the grid's hint, or with a wrong one, the search still finds the optimum."""
    from smtlib_planner.planner.optimize import shortest_length

    scene = scene._replace(max_length=None)
    first = decide(scene)
    _, shortest = _exact(scene)
    if first.status != "sat" or shortest is None:
        return
    hint = {None: None, "low": shortest / 2, "high": shortest + 3}[hint_kind]
    best, info = shortest_length(scene, first, decide, hint)
    assert best.path is not None and Fraction(length(best.path)) == shortest == Fraction(info["value"])
