"""scenes/*.yaml -> smt2_out/*.smt2 stays current; every solver accepts every file."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from helpers import SOLVER_CMDS, first_word, run_solver

from smtlib_planner.smt.check import check_text

ROOT = Path(__file__).resolve().parent.parent
SCENES = sorted((ROOT / "scenes").glob("*.yaml"))
EXPECTED = {
    "corridor-swap": "sat",  # two robots (robots:), QF_LIA
    "turning-gate": "sat",  # a robot that turns (poses:), QF_IDL
    "drone-building": "sat",
    "gridless": "sat",
    "length-limited": "unsat",
    "maze": "sat",
    "maze-32-32-4-1": "sat",  # planc import of a Moving AI maze, at the fewest segments
    "office-floor": "sat",
    "paper-figure1": "sat",
    "sealed-room": "unsat",
    "start-blocked": "unsat",
    "walled-in": "unsat",
    "warehouse-aisles": "sat",
}


def test_golden_files_are_current() -> None:
    done = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "regen_smt2.py"), "--check"], capture_output=True, text=True
    )
    assert done.returncode == 0, done.stdout + done.stderr + "  (run: python scripts/regen_smt2.py)"


def test_every_scene_has_an_expectation() -> None:
    assert {s.stem for s in SCENES} == set(EXPECTED)
    assert len(SCENES) >= 8


@pytest.mark.parametrize("smt2", sorted((ROOT / "smt2_out").glob("*.smt2")), ids=lambda p: p.stem)
@pytest.mark.parametrize("solver", sorted(SOLVER_CMDS))
def test_solvers_accept_golden(smt2: Path, solver: str) -> None:
    text = smt2.read_text()
    assert check_text(text) == []
    assert first_word(run_solver(SOLVER_CMDS[solver], text)) == EXPECTED[smt2.stem]


@pytest.mark.parametrize("smt2", sorted((ROOT / "smt2_out").glob("*.smt2")), ids=lambda p: p.stem)
def test_cvc5_api_accepts_golden(smt2: Path) -> None:
    cvc5 = pytest.importorskip("cvc5")
    tm = cvc5.TermManager()
    solver = cvc5.Solver(tm)
    symbols = cvc5.SymbolManager(tm)
    parser = cvc5.InputParser(solver, symbols)
    parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, smt2.read_text(), smt2.name)
    outputs = []
    while not (command := parser.nextCommand()).isNull():
        outputs.append(command.invoke(solver, symbols))
    answers = [o.strip() for o in outputs if o.strip()]
    assert answers[0] == EXPECTED[smt2.stem]
    errors = [o for o in answers[1:] if o.startswith("(error")]
    assert not errors or answers[0] == "unsat"  # get-value after unsat is an error everywhere
