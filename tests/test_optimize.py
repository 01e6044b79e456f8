"""--minimize equals the exact answers of the grid planner, on random scenes."""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from strategies import small_scenes

from smtlib_planner.errors import UsageError
from smtlib_planner.grid import Grid, fewest_segments, shortest_layers
from smtlib_planner.optimize import minimize, parse_goals
from smtlib_planner.path import length, violations
from smtlib_planner.runner import Result, run
from smtlib_planner.scene import Scene
from smtlib_planner.solvers import Job, get_solver

YICES = get_solver("yices")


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


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenes)
def test_fewest_segments_is_exact(scene: Scene) -> None:
    result = minimize(scene, ["segments"], decide)
    fewest, _ = _exact(scene)
    if fewest is None or fewest > scene.segments:
        assert result.status == "unsat"
        return
    assert result.status == "sat" and result.path is not None
    assert result.extra["minimize"]["segments"]["value"] == len(result.path) - 1 == fewest
    assert violations(scene, result.path) == []


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenes)
def test_shortest_length_is_exact(scene: Scene) -> None:
    scene = scene._replace(max_length=None)
    result = minimize(scene, ["length"], decide)
    _, shortest = _exact(scene)
    if shortest is None:
        assert result.status == "unsat"
        return
    assert result.status == "sat" and result.path is not None
    assert Fraction(length(result.path)) == shortest == Fraction(result.extra["minimize"]["length"]["value"])


def test_goals() -> None:
    assert parse_goals("segments,length") == ["segments", "length"]
    for bad in ("speed", "length,length", ""):
        with pytest.raises(UsageError, match="--minimize"):
            parse_goals(bad)
