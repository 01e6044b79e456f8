"""pytest's hooks for the suite; the shared helpers are in `helpers.py` (importing it
here loads the Hypothesis profile before any test is collected)."""

from __future__ import annotations

import pytest
from helpers import ROOT


def pytest_configure(config: pytest.Config) -> None:
    """planc's bytecode compiled once, as `pip install` compiles it: each `python -m
    smtlib_planner` a test runs from the checkout then reads it instead of compiling the
    package again (these machines set PYTHONDONTWRITEBYTECODE: 0.30 s a run against 0.14 s)."""
    import compileall

    compileall.compile_dir(str(ROOT / "smtlib_planner"), quiet=1)
