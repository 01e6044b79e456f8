"""Differential tests, the one place where solvers are held against the exact grid
planner: every way planc asks a solver (a process per script, a long-lived session,
in-process through yices' library or pysmt), on every encoding, gives the grid planner's
answer, and every path they return passes the validator (the runner checks it).

The budgets favour the cheap ways: a session or an in-process solver answers a scene in
about a millisecond, a process per script costs its start.  Thousands more scenes of
every kind go through `planc selftest` (docs/reliability.md; benchmarks/records)."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from helpers import examples
from hypothesis import given
from hypothesis import strategies as st
from strategies import small_scenes

from smtlib_planner.planner.runner import run
from smtlib_planner.scene.model import Scene
from smtlib_planner.smt.encode import EncodeOptions
from smtlib_planner.solvers.base import Adapter, Job
from smtlib_planner.solvers.grid import solve_grid
from smtlib_planner.solvers.registry import SPECS, batch_solver, get_solver

PIPE = ["yices", "z3", "cvc5"]  # cvc5: its binary, or its own API on the same text
SESSIONS = sorted(name for name, spec in SPECS.items() if spec.session is not None)
INPROCESS = ["yices-lib", "pysmt-yices", "pysmt-z3", "pysmt-cvc5"]
ENCODINGS = ("shared", "paper", "stair")
scenes = st.one_of(small_scenes("int"), small_scenes("real"))


def agree(scene: Scene, adapters: list[Adapter], encodings: tuple[str, ...] = ENCODINGS) -> None:
    """Each adapter on each encoding (stair only where planar) answers as the grid does."""
    expected = solve_grid(scene).status
    for encoding in encodings:
        if encoding == "stair" and scene.dim != 2:
            continue
        job = Job(scene, EncodeOptions(encoding))
        for adapter in adapters:
            result = run(scene, adapter, job, timeout=60, presolve=False)
            assert result.status == expected, (adapter.name, encoding, scene)
            assert (result.path is not None) == (expected == "sat")


def installed(make: Callable[[str], Adapter], names: list[str]) -> list[Adapter]:
    adapters = [make(name) for name in names]
    missing = [a.name for a in adapters if not a.available()]
    if missing:
        pytest.skip(f"not installed: {', '.join(missing)}")
    return adapters


@examples(80)
@given(scenes)
def test_pipe_solvers_agree_with_grid(scene: Scene) -> None:
    agree(scene, installed(get_solver, PIPE))


@examples(200)
@given(scenes)
def test_sessions_agree_with_grid(scene: Scene) -> None:
    agree(scene, installed(batch_solver, SESSIONS))


@examples(60)
@given(scenes)
def test_inprocess_solvers_agree_with_grid(scene: Scene) -> None:
    agree(scene, installed(get_solver, INPROCESS), ("shared", "stair"))


@examples(150)
@given(scenes)
def test_yices_lib_agrees_on_every_encoding(scene: Scene) -> None:
    agree(scene, installed(get_solver, ["yices-lib"]))
