"""A small s-expression reader for SMT-LIB2 text and solver answers."""

from __future__ import annotations

import re
from fractions import Fraction

SExpr = str | list["SExpr"]

_TOKEN = re.compile(
    r"""\s+|;[^\n]*|(?P<open>\()|(?P<close>\))|(?P<atom>\|[^|]*\||"(?:[^"]|"")*"|[^\s()";|]+)"""
)


class SExprError(ValueError):
    """Text that is not a sequence of balanced s-expressions."""


def parse_all(text: str) -> list[SExpr]:
    """Every top-level s-expression of `text`, atoms kept as their source text."""
    stack: list[list[SExpr]] = [[]]
    pos = 0
    end = len(text)
    match = _TOKEN.match
    while pos < end:
        m = match(text, pos)
        if m is None:
            raise SExprError(f"unexpected character {text[pos]!r} at offset {pos}")
        pos = m.end()
        if m.group("open"):
            stack.append([])
        elif m.group("close"):
            if len(stack) == 1:
                raise SExprError(f"unbalanced ')' at offset {m.start()}")
            done = stack.pop()
            stack[-1].append(done)
        elif m.group("atom"):
            stack[-1].append(m.group("atom"))
    if len(stack) != 1:
        raise SExprError("unbalanced '(' at end of text")
    return stack[0]


_NUMERAL = re.compile(r"[0-9]+\Z")
_DECIMAL = re.compile(r"[0-9]+\.[0-9]+\Z")


def is_numeral(e: SExpr) -> bool:
    return isinstance(e, str) and _NUMERAL.match(e) is not None


def to_number(e: SExpr) -> Fraction:
    """Value of a constant term: 5, 5.0, (- n), (/ a b), and z3's (- (/ 7.0 2.0))."""
    if isinstance(e, str):
        if _NUMERAL.match(e) or _DECIMAL.match(e):
            return Fraction(e)
        raise SExprError(f"not a number: {e!r}")
    if len(e) == 2 and e[0] == "-":
        return -to_number(e[1])
    if len(e) == 3 and e[0] == "/":
        den = to_number(e[2])
        if den == 0:
            raise SExprError("division by zero in a model value")
        return to_number(e[1]) / den
    raise SExprError(f"not a number: {e!r}")
