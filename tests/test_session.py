"""Long-lived solver sessions: one process answers many scripts; any doubt (error,
crash, hang, garbage, a lie) is a solver error and the next script gets a new process."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from fakes import fake

from smtlib_planner.errors import SolverError
from smtlib_planner.experiments.selftest import case
from smtlib_planner.planner.runner import run
from smtlib_planner.scene.generate import random_scene
from smtlib_planner.solvers.grid import solve_grid
from smtlib_planner.solvers.registry import SPECS, batch_solver
from smtlib_planner.solvers.session import SessionSolver, session

BATCH = sorted(name for name, spec in SPECS.items() if spec.session is not None)

MESSAGES = {
    "crash": "ended without answering (signal 11)",
    "hang": "timed out after 1 s",
    "garbage": "printed 'hello, I am not a solver' instead of an answer",
    "error-then-sat": "reported an error before answering",
    "unknown": "answered unknown",
    "sat-no-model": "answered sat but gave no model",
    "sat-lying": "returned a path that fails the check",
    "unbalanced": "unreadable output",
    "silent": "gave no answer",
    "exit-after-sat": "ended before its answer was complete",
}
SAT_SCENE = next(s for s in (case(5, i) for i in range(200)) if solve_grid(s).status == "sat" and s.obstacles)


@pytest.mark.parametrize("behaviour", sorted(MESSAGES))
def test_failing_session_solver_is_never_believed(tmp_path: Path, behaviour: str) -> None:
    adapter = SessionSolver(f"fake-{behaviour}", fake(tmp_path, behaviour))
    with pytest.raises(SolverError, match=MESSAGES[behaviour].replace("(", r"\(").replace(")", r"\)")):
        run(SAT_SCENE, adapter, timeout=1, presolve=False)
    assert session(adapter.name, adapter.argv).proc is None  # killed and reaped


def test_after_a_failure_the_next_script_gets_a_new_process(tmp_path: Path) -> None:
    """A fake that answers its first script with an error, then proxies to yices."""
    yices = batch_solver("yices")
    if not isinstance(yices, SessionSolver):
        pytest.skip("yices-smt2 is not installed")
    script = tmp_path / "flaky.py"
    marker = tmp_path / "started-once"
    script.write_text(
        "import os, subprocess, sys\n"
        f"if not os.path.exists({str(marker)!r}):\n"
        f"    open({str(marker)!r}, 'w').close()\n"
        "    sys.stdin.readline(); print('(error \"flaky\")', flush=True); sys.exit(0)\n"
        f"sys.exit(subprocess.run({yices.argv!r}).returncode)\n"
    )
    adapter = SessionSolver("flaky", [sys.executable, str(script)], yices.preamble)
    with pytest.raises(SolverError):
        run(SAT_SCENE, adapter, timeout=30, presolve=False)
    assert run(SAT_SCENE, adapter, timeout=30, presolve=False).status == "sat"


@pytest.mark.parametrize("name", BATCH)
def test_one_process_answers_many_scenes(name: str) -> None:
    adapter = batch_solver(name)
    if not isinstance(adapter, SessionSolver):
        pytest.skip(f"{name}'s binary is not installed")
    pids = set()
    for i in range(30):  # sat and unsat interleaved: get-value after unsat is an error, not a failure
        scene = case(9, i)
        assert run(scene, adapter, timeout=60, presolve=False).status == solve_grid(scene).status
        proc = session(adapter.name, adapter.argv).proc
        assert proc is not None
        pids.add(proc.pid)
    assert len(pids) == 1


def test_a_solver_that_never_reads_is_timed_out(tmp_path: Path) -> None:
    """It neither reads its input nor answers: the deadline kills it, also mid-write."""
    script = tmp_path / "deaf.py"
    script.write_text("import time\ntime.sleep(60)\n")
    adapter = SessionSolver("deaf", [sys.executable, str(script)])
    big = random_scene((160, 160, 160), 64, 20, 0)  # 0.3 MB of script: more than a pipe holds
    with pytest.raises(SolverError, match="timed out after 1 s"):
        run(big, adapter, timeout=1, presolve=False)
    assert session(adapter.name, adapter.argv).proc is None
