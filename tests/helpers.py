"""Shared helpers of the tests: running planc as a user does, locating solver binaries
(tests that need one skip without it), the Hypothesis profiles and budgets.  A plain
module, imported by name (`from helpers import planc`); `conftest.py` holds the hooks."""

from __future__ import annotations

import contextlib
import inspect
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, settings

# Hypothesis profiles, chosen by HYPOTHESIS_PROFILE: "ci" (the default) draws the same
# examples on every run (derandomized, no example database), so the suite passes or fails
# every time; "thorough" draws fresh random examples, 10 times as many, to hunt for new
# failures (a failure prints the seed that replays it: `--hypothesis-seed`).
SCALE = {"ci": 1.0, "thorough": 10.0}
_COMMON = {"deadline": None, "suppress_health_check": [HealthCheck.too_slow], "print_blob": True}
settings.register_profile("ci", derandomize=True, database=None, **_COMMON)
settings.register_profile("thorough", derandomize=False, **_COMMON)
PROFILE = os.environ.get("HYPOTHESIS_PROFILE", "ci")
settings.load_profile(PROFILE)


def examples(n: int) -> settings:
    """A property test's budget: `n` examples under the ci profile, scaled by the one in force."""
    return settings(max_examples=max(1, round(n * SCALE.get(PROFILE, 1.0))))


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


# A test that names a solver skips, saying which, when that solver is not installed here.
# It names one by `@pytest.mark.solvers("z3", ...)`, by a parameter `solver` (or `name`)
# that is a registry name, or in its own source as `get_solver("z3")`, `solver="z3"`,
# `"--solver", "z3"` or `batch_solver("z3")`.
NAMED = re.compile(r"""(?:get_solver\(|batch_solver\(|solver=|"--solver",\s*)"([a-z0-9-]+)\"""")


def solvers_named(item: Any, known: set[str]) -> set[str]:
    """The registry solvers `item` needs (see above)."""
    wanted = {n for mark in item.iter_markers("solvers") for n in mark.args}
    params = getattr(getattr(item, "callspec", None), "params", {})
    wanted |= {v for k, v in params.items() if k in ("solver", "name") and isinstance(v, str)}
    function = getattr(item, "function", None)
    if function is not None:
        with contextlib.suppress(OSError, TypeError):  # no source to read
            wanted |= set(NAMED.findall(inspect.getsource(function)))
    return {n for n in wanted if n in known}
