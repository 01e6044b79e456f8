from __future__ import annotations

from fractions import Fraction

import pytest
from helpers import ROOT

from smtlib_planner.errors import SExprError
from smtlib_planner.smt.check import check_text
from smtlib_planner.smt.formula import FALSE, TRUE, clear, conj, diff, disj, expand_clear
from smtlib_planner.smt.printer import Printer, const
from smtlib_planner.smt.sexpr import parse_all, to_number


@pytest.mark.parametrize(
    ("value", "text"),
    [
        (5, "5"),
        (0, "0"),
        (-5, "(- 5)"),
        (Fraction(7, 2), "(/ 7 2)"),
        (Fraction(-7, 2), "(/ (- 7) 2)"),
        (Fraction(4, 2), "2"),
    ],
)
def test_constants(value: int | Fraction, text: str) -> None:
    assert const(value) == text


def test_atom_shapes() -> None:
    p = Printer()
    assert p(diff("<=", "x1", "o", -3)) == "(<= (- x1 o) (- 3))"
    assert p(diff(">=", "x1", "o", 0)) == "(>= x1 o)"
    assert p(("lin", "<=", ((1, "x1"), (-1, "x0"), (-1, "len1")), 0)) == "(<= x1 (+ x0 len1))"
    assert p(("lin", "<=", ((1, "len1"), (1, "len2")), 12)) == "(<= (+ len1 len2) 12)"


@pytest.mark.parametrize(
    ("lo", "hi"),
    [
        pytest.param((2, 3, 4), (7, 8, 9), id="int"),
        pytest.param((0, 3, -1), (7, 0, 9), id="zero-and-negative"),
        pytest.param((Fraction(1, 2), 3, 4), (Fraction(-7, 2), 8, 9), id="fractions"),
    ],
)
def test_clear_template_prints_its_expansion(lo: tuple[object, ...], hi: tuple[object, ...]) -> None:
    node = clear(("x1", "y1", "z1"), ("x2", "y2", "z2"), "o", lo, hi)  # type: ignore[arg-type]
    by_template, generic = Printer(), Printer()
    assert by_template(node) == generic(expand_clear(node))
    assert by_template(node) == by_template(node)  # from the memo
    text = Printer()(clear(("x1",), ("x2",), "o", (5,), (9,)))
    assert text == "(or (and (<= (- x1 o) 5) (<= (- x2 o) 5)) (and (>= (- x1 o) 9) (>= (- x2 o) 9)))"
    kept = clear(("x1", "y2", "z1"), ("x1", "y3", "z1"), "o", lo, hi)  # type: ignore[arg-type]
    assert Printer()(kept) == Printer()(expand_clear(kept))  # one atom a side on x and z
    planar = Printer()(clear(("x1", "y2"), ("x1", "y3"), "o", (0, 5), (4, 9)))
    assert planar.startswith("(or (<= x1 o) (>= (- x1 o) 4) (and (<= (- y2 o) 5)")


def test_builders_fold_constants() -> None:
    a = diff("=", "x", "y", 0)
    assert conj([TRUE, a]) == a
    assert conj([a, FALSE]) == FALSE
    assert disj([a, TRUE]) == TRUE
    assert disj([]) == FALSE
    assert conj([conj([a, a]), a]) == ("and", a, a, a)


def _script(logic: str, sort: str, body: str) -> str:
    return (
        f"(set-option :produce-models true)\n(set-logic {logic})\n"
        f"(declare-fun x () {sort})\n(declare-fun y () {sort})\n(declare-fun b () Bool)\n"
        f"{body}\n(check-sat)\n(get-value (x y))\n"
    )


@pytest.mark.parametrize(
    ("logic", "sort", "body"),
    [
        pytest.param("QF_IDL", "Int", "(assert (<= (- x y) 3))", id="idl-diff"),
        pytest.param("QF_IDL", "Int", "(assert (or b (> (- x y) (- 3)) (= x y)))", id="idl-mixed"),
        pytest.param("QF_RDL", "Real", "(assert (< (- x y) (- 7)))", id="rdl-numeral"),
        pytest.param("QF_LIA", "Int", "(assert (<= (+ x (* 2 y)) 3))", id="lia"),
        pytest.param("QF_LRA", "Real", "(assert (<= (+ x y) 3))", id="lra"),
    ],
)
def test_checker_accepts(logic: str, sort: str, body: str) -> None:
    assert check_text(_script(logic, sort, body)) == []


@pytest.mark.parametrize(
    ("logic", "sort", "body", "phrase"),
    [
        pytest.param("QF_IDL", "Int", "(assert (<= (+ x y) 3))", "breaks QF_IDL", id="idl-sum"),
        pytest.param("QF_IDL", "Int", "(assert (<= x 3))", "breaks QF_IDL", id="idl-bare-bound"),
        pytest.param("QF_IDL", "Int", "(assert (<= (- x y) -3))", "breaks QF_IDL", id="idl-negative-literal"),
        pytest.param("QF_IDL", "Int", "(assert (<= (- x y) (/ 1 2)))", "breaks QF_IDL", id="idl-fraction"),
        pytest.param(
            "QF_RDL", "Real", "(assert (<= (- x y) (- (/ 1 2))))", "breaks QF_RDL", id="rdl-neg-frac"
        ),
        pytest.param("QF_RDL", "Real", "(assert (<= (- x y) 0.5))", "breaks QF_RDL", id="rdl-decimal"),
        # numerals only: fractions are in QF_RDL's extensions, not its core (planc scales instead)
        pytest.param(
            "QF_RDL", "Real", "(assert (< (- x y) (/ (- 7) 2)))", "breaks QF_RDL", id="rdl-fraction"
        ),
        pytest.param("QF_LRA", "Real", "(assert (<= (+ x y) (/ 1 3)))", "breaks QF_LRA", id="lra-fraction"),
        pytest.param("QF_IDL", "Real", "(assert (<= (- x y) 3))", "breaks QF_IDL", id="idl-real-sort"),
        pytest.param("QF_LIA", "Int", "(assert (<= (* x y) 3))", "breaks QF_LIA", id="lia-nonlinear"),
        pytest.param("QF_IDL", "Int", "(assert (ite b (= x y) b))", "not allowed", id="ite"),
        pytest.param("QF_IDL", "Int", "(assert (<= (- x z) 3))", "breaks", id="undeclared"),
    ],
)
def test_checker_rejects(logic: str, sort: str, body: str, phrase: str) -> None:
    problems = check_text(_script(logic, sort, body))
    assert any(phrase in p for p in problems), problems


def test_checker_wants_models_first_and_the_ending() -> None:
    text = "(set-logic QF_IDL)\n(set-option :produce-models true)\n(declare-fun x () Int)\n(check-sat)\n"
    problems = check_text(text)
    assert any("before set-logic" in p for p in problems)
    assert any("must end with" in p for p in problems)


def test_sexpr_numbers() -> None:
    assert to_number("5") == 5
    assert to_number("2.50") == Fraction(5, 2)
    (neg,) = parse_all("(- (/ 7.0 2.0))")
    assert to_number(neg) == Fraction(-7, 2)
    (yices,) = parse_all("(/ (- 1) 2)")
    assert to_number(yices) == Fraction(-1, 2)
    with pytest.raises(SExprError):
        to_number(parse_all("(+ 1 2)")[0])
    with pytest.raises(SExprError):
        parse_all("(a (b)")
    assert parse_all('; comment\n(a |quoted sym| "str")') == [["a", "|quoted sym|", '"str"']]


def test_a_status_survives_one_solver_running_out_of_time(monkeypatch: pytest.MonkeyPatch) -> None:
    """A time-out is no verdict: the others (cvc5 then, and the grid planner) still decide."""
    from smtlib_planner import api as planc_api
    from smtlib_planner.errors import SolverError
    from smtlib_planner.planner import runner

    real = runner.run
    asked: list[str] = []

    def slow_yices(scene, adapter, job, timeout, presolve=True):  # type: ignore[no-untyped-def]
        asked.append(adapter.name)
        if adapter.name == "yices":
            raise SolverError("solver yices timed out after 1 s")
        return real(scene, adapter, job, timeout, presolve=presolve)

    monkeypatch.setattr(planc_api, "run", slow_yices)
    scene = planc_api.load_scene(ROOT / "scenes" / "sealed-room.yaml")
    status, seconds = planc_api.benchmark_status(scene, timeout=30)
    assert status == "unsat" and seconds["yices"] == float("inf") and asked == ["yices", "z3", "cvc5"]
