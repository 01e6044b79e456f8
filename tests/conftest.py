"""pytest's hooks for the suite; the shared helpers are in `helpers.py` (importing it
here loads the Hypothesis profile before any test is collected)."""

from __future__ import annotations

import functools
import os

import pytest
from helpers import ROOT, solvers_named


def pytest_configure(config: pytest.Config) -> None:
    """planc's bytecode compiled once, as `pip install` compiles it: each `python -m
    smtlib_planner` a test runs from the checkout then reads it instead of compiling the
    package again (these machines set PYTHONDONTWRITEBYTECODE: 0.30 s a run against 0.14 s)."""
    import compileall

    compileall.compile_dir(str(ROOT / "smtlib_planner"), quiet=1)
    config.addinivalue_line("markers", "solvers(*names): the registry solvers the test needs")


@functools.cache
def _installed(name: str) -> bool:
    """Whether solver `name` is installed here; PLANC_TEST_WITHOUT=cvc5,z3 pretends those
    are not (to see what the suite does on a machine without them)."""
    from smtlib_planner.solvers.registry import get_solver

    if name in os.environ.get("PLANC_TEST_WITHOUT", "").split(","):
        return False
    return bool(get_solver(name).available())


def pytest_runtest_setup(item: pytest.Item) -> None:
    """A test that names a solver (`helpers.solvers_named`) skips, saying which, when that
    solver is not installed here."""
    from smtlib_planner.solvers.registry import SPECS

    missing = sorted(n for n in solvers_named(item, set(SPECS)) if not _installed(n))
    if missing:
        pytest.skip(f"needs {', '.join(missing)}, not installed here")
