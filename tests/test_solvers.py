"""The runner never mistakes a failing solver for an answer; the registry helps users."""

from __future__ import annotations

import json
import shlex
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest
from fakes import fake
from helpers import planc, solver_binary

from smtlib_planner.errors import SolverError, SolverUnavailable
from smtlib_planner.solvers.answer import parse_answer
from smtlib_planner.solvers.pysmt_bridge import load_yices_library
from smtlib_planner.solvers.registry import default_solver, get_solver

ROOT = Path(__file__).resolve().parent.parent
MAZE = str(ROOT / "scenes" / "maze.yaml")

MESSAGES = {
    "crash": "crashed (signal 11)",
    "hang": "timed out after 1 s",
    "garbage": "printed 'hello, I am not a solver' instead of an answer",
    "error-then-sat": "reported an error before answering",
    "unknown": "answered unknown",
    "sat-no-model": "answered sat but gave no model",
    "sat-error-model": "answered sat but gave no model",
    "sat-lying": "returned a path that fails the check",
    "unbalanced": "unreadable output",
    "silent": "gave no answer",
    "exit-1-sat": "answered sat but exited with code 1",
}


@pytest.mark.parametrize("behaviour", sorted(MESSAGES))
def test_failing_solver_exits_3(tmp_path: Path, behaviour: str) -> None:
    done = planc(
        "--solve",
        MAZE,
        "--solver-cmd",
        shlex.join(fake(tmp_path, behaviour)),
        "--timeout",
        "1",
        "--format",
        "json",
    )
    assert done.returncode == 3, done.stdout + done.stderr
    assert MESSAGES[behaviour] in done.stderr, done.stderr
    assert json.loads(done.stdout)["status"] == "unknown"
    assert "Traceback" not in done.stderr  # a hang is cut by --timeout 1 (the run's guard is 120 s)


def test_missing_binary_exits_3() -> None:
    done = planc("--solve", MAZE, "--solver-cmd", "no-such-solver-binary --flag")
    assert done.returncode == 3
    assert "command 'no-such-solver-binary' not found" in done.stderr


def test_honest_fake_solver_is_believed(tmp_path: Path) -> None:
    """A fake that prints a real model: the contract's pipe protocol is all planc needs."""
    script = tmp_path / "proxy.py"
    z3 = solver_binary("z3")
    if z3 is None:
        pytest.skip("z3 is not installed")
    script.write_text(f"import subprocess, sys\nsys.exit(subprocess.run([{z3!r}, '-in']).returncode)\n")
    done = planc("--solve", MAZE, "--solver-cmd", f"{sys.executable} {script}", "--format", "json")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["segments"] <= 8


@pytest.mark.parametrize(
    ("out", "status", "values"),
    [
        ("sat\n((o 0) (x0 (- 3)))\n", "sat", {"o": 0, "x0": -3}),
        ("sat\n((o (- (/ 7.0 2.0))) (x0 2.5))\n", "sat", {"o": Fraction(-7, 2), "x0": Fraction(5, 2)}),
        ("sat\n((o (/ (- 1) 2)) (x0 0.0))\n", "sat", {"o": Fraction(-1, 2), "x0": 0}),
        ('unsat\n(error "line 40 column 10: model is not available")\n', "unsat", {}),
    ],
)
def test_parse_answer(out: str, status: str, values: dict[str, Fraction]) -> None:
    answer = parse_answer("test", out, "", 1 if status == "unsat" else 0, ["o", "x0"] if values else [])
    assert answer.status == status
    assert answer.values == values


def test_parse_answer_wants_every_value() -> None:
    with pytest.raises(SolverError, match="no value for x1"):
        parse_answer("test", "sat\n((o 0) (x0 1))\n", "", 0, ["o", "x0", "x1"])


def test_registry_names_and_typos() -> None:
    assert get_solver("yices-smt2").name == "yices"
    assert get_solver("Z3").name == "z3"
    with pytest.raises(SolverUnavailable, match="did you mean 'yices'"):
        get_solver("yicse")
    with pytest.raises(SolverUnavailable, match="unknown solver 'gurobi'"):
        get_solver("gurobi")


def test_default_is_the_fastest_installed() -> None:
    assert default_solver().name == "yices"  # benchmarks/solvers.py measures the order


def test_yices_library_loads_for_pysmt() -> None:
    assert load_yices_library()
    assert get_solver("pysmt-yices").available()


def test_no_shell_is_involved(tmp_path: Path) -> None:
    """Shell syntax in --solver-cmd is passed as arguments, never interpreted."""
    done = subprocess.run(
        [sys.executable, "-m", "smtlib_planner", "--solve", MAZE, "--solver-cmd", "echo sat; touch owned"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert done.returncode == 3
    assert not (tmp_path / "owned").exists()


@pytest.mark.parametrize("key", ["solver", "solver_cmd", "output", "command"])
def test_a_scene_cannot_choose_programs_or_paths(tmp_path: Path, key: str) -> None:
    scene = tmp_path / "s.yaml"
    scene.write_text((ROOT / "scenes" / "maze.yaml").read_text() + f"{key}: /bin/sh\n")
    done = planc("--solve", str(scene))
    assert done.returncode == 2
    assert f"unknown key '{key}'" in done.stderr


def test_grid_honours_the_timeout() -> None:
    from smtlib_planner.planner.runner import run
    from smtlib_planner.scene.generate import small_boxes_scene
    from smtlib_planner.solvers.grid import GridSolver

    scene = small_boxes_scene(200, 120, 16, seed=1)
    with pytest.raises(SolverError, match=r"grid timed out after 0\.001 s"):
        run(scene, GridSolver(), timeout=0.001)


def test_pipe_solver_sends_its_preamble_first(tmp_path: Path) -> None:
    """z3 gets `tactic.default_tactic smt` before planc's text; the text itself stays pure."""
    from smtlib_planner.scene.load import read_scene
    from smtlib_planner.solvers.base import Job
    from smtlib_planner.solvers.registry import Z3_OPTIONS, PipeSolver

    seen = tmp_path / "stdin.txt"
    script = tmp_path / "record.py"
    script.write_text(f"import sys\nopen({str(seen)!r}, 'w').write(sys.stdin.read())\nprint('unsat')\n")
    job = Job(read_scene(MAZE))
    answer = PipeSolver("recorder", [sys.executable, str(script)], Z3_OPTIONS).check(job, timeout=30)
    assert answer.status == "unsat"
    assert seen.read_text() == Z3_OPTIONS + job.text and "tactic" not in job.text
