"""Shared helpers: running planc, locating solver binaries (tests that need one skip
without it)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BIN_PATH = os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", "")


def planc(*args: str, stdin: str | None = None, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    """planc as a user runs it, from the repository's top folder."""
    argv = [sys.executable, "-m", "smtlib_planner", *args]
    return subprocess.run(argv, input=stdin, capture_output=True, text=True, cwd=ROOT, timeout=timeout)


def solver_binary(name: str) -> str | None:
    return shutil.which(name, path=BIN_PATH)


def run_solver(cmd: list[str], text: str, timeout: float = 60) -> str:
    """Run an SMT-LIB2 binary on `text`; fail the test on any (error ...) line."""
    exe = solver_binary(cmd[0])
    if exe is None:
        pytest.skip(f"{cmd[0]} is not installed")
    done = subprocess.run([exe, *cmd[1:]], input=text, capture_output=True, text=True, timeout=timeout)
    errors = [line for line in done.stdout.splitlines() if line.startswith("(error")]
    # get-value after unsat is an error for every solver: only that one is expected
    if done.stdout.startswith("unsat"):
        errors = errors[1:]
    assert not errors, f"{cmd[0]} reported {errors[:3]}"
    return done.stdout


SOLVER_CMDS = {"z3": ["z3", "-in"], "yices": ["yices-smt2"]}


def first_word(output: str) -> str:
    return output.split(None, 1)[0] if output.strip() else ""
