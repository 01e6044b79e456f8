"""Reading what a solver printed for `check-sat` + `get-value`: anything doubtful is a
`SolverError`, never an answer, and it carries the solver's own words."""

from __future__ import annotations

from collections.abc import Sequence

from ..choices import STATUSES
from ..errors import SExprError, SolverError
from ..numbers import Num
from ..smt.sexpr import SExpr, parse_all, show, to_number
from .base import Answer

DETAIL_LINES = 20
DETAIL_CHARS = 2000


def last_line(text: str) -> str:
    """': <the last non-blank line>' of a solver's output, for messages ('' if none)."""
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    return f": {lines[-1][:200]}" if lines else ""


def bounded(*texts: str) -> str:
    """What a solver said (several streams, in order): at most `DETAIL_LINES` non-blank
    lines and `DETAIL_CHARS` characters, then how many lines were left out."""
    lines = [line.rstrip() for text in texts for line in text.splitlines() if line.strip()]
    kept: list[str] = []
    room = DETAIL_CHARS
    for line in lines:
        if len(kept) == DETAIL_LINES or room <= 0:
            break
        kept.append(line[:room])
        room -= len(kept[-1])
    if len(lines) > len(kept):
        kept.append(f"... ({len(lines) - len(kept)} more lines)")
    return "\n".join(kept)


def _is_error(item: SExpr) -> bool:
    return isinstance(item, list) and bool(item) and item[0] == "error"


def parse_answer(
    name: str, out: str, err: str, returncode: int, names: Sequence[str], assumed: Sequence[str] | None = None
) -> Answer:
    """The answer in `out` with the values of `names` when sat.  With `assumed` (the
    literals of a check-sat-assuming followed by get-unsat-assumptions), an unsat answer
    carries the core the solver printed after it: the first list after any errors (the
    get-value before it fails after unsat), None when it printed none."""
    if returncode < 0:
        raise SolverError(f"solver {name} crashed (signal {-returncode}){last_line(err)}", bounded(err))
    try:
        items = parse_all(out)
    except SExprError as exc:
        message = f"solver {name} printed unreadable output ({exc}){last_line(out)}"
        raise SolverError(message, bounded(out, err)) from None
    at = None
    for i, item in enumerate(items):
        if _is_error(item):
            errors = "\n".join(show(e, DETAIL_CHARS) for e in items[i:] if _is_error(e))
            message = f"solver {name} reported an error before answering: {show(item)}"
            raise SolverError(message, bounded(errors, err))
        if item in STATUSES:
            at = i
            break
        if item != "success":
            first = next(line for line in out.splitlines() if line.strip())
            message = f"solver {name} printed {first.strip()[:120]!r} instead of an answer"
            raise SolverError(message, bounded(out, err))
    if at is None:
        message = f"solver {name} gave no answer (exit code {returncode}){last_line(err or out)}"
        raise SolverError(message, bounded(err, out))
    return _verdict(name, items[at:], err, returncode, names, assumed)


def _verdict(
    name: str,
    items: list[SExpr],
    err: str,
    returncode: int,
    names: Sequence[str],
    assumed: Sequence[str] | None,
) -> Answer:
    """`items` starts with sat, unsat or unknown; the model follows a sat."""
    if items[0] == "unknown":
        raise SolverError(f"solver {name} answered unknown", bounded(err))
    again = next((item for item in items[1:] if item in STATUSES), None)
    if again is not None:  # one check-sat, two answers: neither is believed
        raise SolverError(f"solver {name} answered {items[0]}, then {again}: two answers to one question")
    if items[0] == "unsat":
        return Answer("unsat", core=None if assumed is None else _core(name, items[1:], assumed))
    rest = items[1:]
    if not rest or _is_error(rest[0]):
        detail = show(rest[0]) if rest else "nothing after sat"
        raise SolverError(f"solver {name} answered sat but gave no model ({detail})", bounded(err))
    if returncode != 0:
        message = f"solver {name} answered sat but exited with code {returncode}{last_line(err)}"
        raise SolverError(message, bounded(err))
    return Answer("sat", _model(name, rest[0], names))


def _core(name: str, items: list[SExpr], assumed: Sequence[str]) -> list[str] | None:
    """The unsat assumptions in `items`: a list of literals that were assumed."""
    listed = next((item for item in items if isinstance(item, list) and not _is_error(item)), None)
    if listed is None:
        return None
    known = set(assumed)
    if not all(isinstance(a, str) and a in known for a in listed):
        raise SolverError(f"solver {name} named unsat assumptions it was not given: {show(listed)[:200]}")
    return [str(a) for a in listed]


def _model(name: str, response: SExpr, names: Sequence[str]) -> dict[str, Num]:
    values: dict[str, Num] = {}
    try:
        if not isinstance(response, list):
            raise SExprError("not a list of pairs")
        for pair in response:
            if not (isinstance(pair, list) and len(pair) == 2 and isinstance(pair[0], str)):
                raise SExprError(f"not a (name value) pair: {show(pair)}")
            values[pair[0]] = to_number(pair[1])
    except SExprError as exc:
        raise SolverError(f"solver {name} gave an unreadable model: {exc}") from None
    missing = [n for n in names if n not in values]
    if missing:
        raise SolverError(f"solver {name} gave no value for {', '.join(missing[:3])}")
    return values
