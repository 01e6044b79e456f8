"""A test that names a solver skips without it (conftest's `solvers_named`): the names it
finds in a test's marks, parameters and source."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import pytest
from helpers import solvers_named

KNOWN = {"yices", "z3", "cvc5", "yices-lib", "grid"}


def _item(function: Any, params: dict[str, Any] | None = None, marks: tuple[str, ...] = ()) -> Any:
    mark = SimpleNamespace(args=marks)
    return SimpleNamespace(
        function=function,
        callspec=SimpleNamespace(params=params or {}),
        iter_markers=lambda name: [mark] if name == "solvers" and marks else [],
    )


def _names_cvc5_in_its_source() -> None:
    from smtlib_planner.solvers.registry import get_solver

    get_solver("cvc5")


def _passes_z3_as_a_flag() -> None:
    print(["--solve", "x.yaml", "--solver", "z3"], "solver='not-this'")


def _names_none() -> None:
    print("yices is mentioned, but not asked for")


@pytest.mark.parametrize(
    ("item", "wanted"),
    [
        (_item(_names_cvc5_in_its_source), {"cvc5"}),
        (_item(_passes_z3_as_a_flag), {"z3"}),
        (_item(_names_none), set()),
        (_item(_names_none, {"solver": "yices-lib"}), {"yices-lib"}),
        (_item(_names_none, {"solver": "not-a-solver", "name": "z3"}), {"z3"}),
        (_item(_names_none, marks=("cvc5", "z3")), {"cvc5", "z3"}),
    ],
)
def test_the_solvers_a_test_needs_are_found(item: Any, wanted: set[str]) -> None:
    assert solvers_named(item, KNOWN) == wanted
