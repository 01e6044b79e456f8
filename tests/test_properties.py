"""Differential tests: every SMT solver and encoding agrees with the exact grid planner,
and every path they return passes the validator (the runner checks it)."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from strategies import small_scenes

from smtlib_planner.planner.runner import run
from smtlib_planner.scene.model import Scene
from smtlib_planner.smt.encode import EncodeOptions
from smtlib_planner.solvers.base import Job
from smtlib_planner.solvers.grid import solve_grid
from smtlib_planner.solvers.registry import get_solver

PIPE = ["yices", "z3", "cvc5"]  # cvc5: its binary, or its own API on the same text
INPROCESS = ["pysmt-yices", "pysmt-z3", "pysmt-cvc5"]
scenes = st.one_of(small_scenes("int"), small_scenes("real"))


def _agree(scene: Scene, names: list[str], encodings: tuple[str, ...]) -> None:
    expected = solve_grid(scene).status
    for encoding in encodings:
        if encoding == "stair" and scene.dim != 2:
            continue
        job = Job(scene, EncodeOptions(encoding))
        for name in names:
            adapter = get_solver(name)
            if not adapter.available():
                pytest.skip(f"{name} is not installed")
            result = run(scene, adapter, job, timeout=60)
            assert result.status == expected, (name, encoding, scene)
            assert (result.path is not None) == (expected == "sat")


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenes)
def test_pipe_solvers_agree_with_grid(scene: Scene) -> None:
    _agree(scene, PIPE, ("shared", "paper", "stair"))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenes)
def test_inprocess_solvers_agree_with_grid(scene: Scene) -> None:
    _agree(scene, INPROCESS, ("shared", "stair"))
