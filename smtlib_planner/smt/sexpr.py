"""A small s-expression reader for SMT-LIB2 text and solver answers."""

from __future__ import annotations

import re
from fractions import Fraction

from ..errors import SExprError
from ..numbers import Num, exact

SExpr = str | list["SExpr"]

MAX_DEPTH = 200  # nesting read from a solver (its models nest 3 deep; planc's text 10)
MAX_DIGITS = 4000  # digits of a numeral (Python's int() refuses past 4300)
_TOKEN = re.compile(r"""\(|\)|\|[^|]*\||"(?:[^"]|"")*"|;[^\n]*|[^\s()";|]+""")
_BLANK = re.compile(r"\s*")


def parse_all(text: str) -> list[SExpr]:
    """Every top-level s-expression of `text`, atoms kept as their source text."""
    tokens = _TOKEN.findall(text)
    rest = _TOKEN.sub(" ", text)
    if not _BLANK.fullmatch(rest):  # an unterminated |symbol| or "string"
        bad = next(c for c in rest if not c.isspace())
        raise SExprError(f"unexpected character {bad!r} at offset {_offset(text, bad)}")
    stack: list[list[SExpr]] = []
    top: list[SExpr] = []
    for token in tokens:
        if token == "(":
            if len(stack) == MAX_DEPTH:
                raise SExprError(f"nested deeper than {MAX_DEPTH} levels")
            stack.append(top)
            top = []
        elif token == ")":
            if not stack:
                raise SExprError("unbalanced ')'")
            done, top = top, stack.pop()
            top.append(done)
        elif token[0] != ";":
            top.append(token)
    if stack:
        raise SExprError("unbalanced '(' at end of text")
    return top


def _offset(text: str, char: str) -> int:
    """Where an unmatched quote starts: the first one that no token covers."""
    pos = 0
    while pos < len(text):
        m = _TOKEN.search(text, pos)
        if m is None or text.find(char, pos, m.start()) >= 0:
            return text.find(char, pos)
        pos = m.end()
    return text.find(char)


_NUMERAL = re.compile(r"[0-9]+\Z")
_DECIMAL = re.compile(r"[0-9]+\.[0-9]+\Z")


def is_numeral(e: SExpr) -> bool:
    return isinstance(e, str) and _NUMERAL.match(e) is not None


def to_number(e: SExpr) -> Num:
    """Value of a constant term: 5, 5.0, (- n), (/ a b), and z3's (- (/ 7.0 2.0)); an int
    when it is whole (models are mostly integers, and ints are cheaper to decode)."""
    if isinstance(e, str):
        if len(e) > MAX_DIGITS and e[:1].isdigit():
            raise SExprError(f"a numeral of {len(e)} digits (at most {MAX_DIGITS} are read)")
        if e.isascii() and e.isdigit():
            return int(e)
        if _DECIMAL.match(e):
            return exact(Fraction(e))
        raise SExprError(f"not a number: {e!r}")
    if len(e) == 2 and e[0] == "-":
        return -to_number(e[1])
    if len(e) == 3 and e[0] == "/":
        den = to_number(e[2])
        if den == 0:
            raise SExprError("division by zero in a model value")
        return exact(Fraction(to_number(e[1])) / den)
    raise SExprError(f"not a number: {e!r}")


def show(e: SExpr, limit: int = 200) -> str:
    """An s-expression as text again (for messages), at most `limit` characters."""
    text = e if isinstance(e, str) else "(" + " ".join(show(a, limit) for a in e) + ")"
    return text[:limit]
