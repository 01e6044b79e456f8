"""The YAML text of a result, written without PyYAML where that gives the same bytes.

Importing PyYAML costs a `planc --solve` 19 ms (its resolvers compile their patterns), a
quarter of a small scene's whole run.  `dump(value)` writes what
`yaml.safe_dump(value, sort_keys=False, default_flow_style=None, width=100)` writes for the
values a result holds (mappings, lists, strings, numbers, booleans, None), or returns None
where it cannot be sure of the same text (a string YAML might quote otherwise, a float it
might spell otherwise, a line near the width where YAML folds): the caller then asks
PyYAML.  `tests/test_text_yaml.py` holds it to PyYAML's text on every recorded result and
on random values.

The style is PyYAML's with `default_flow_style=None`: a collection of scalars alone is
written in flow style (`[2, 2]`, `{compile: 0.1}`), any other in block style, a list in
a mapping not indented.
"""

from __future__ import annotations

import math
import re
from typing import Any

WIDTH = 100  # PyYAML's line width as planc asks for it
SAFE_WIDTH = WIDTH  # PyYAML folds a line only past its width: a longer one is left to it

# Words PyYAML reads as booleans, null, a merge or a value: a string of one of them is quoted
_WORDS = frozenset(
    [
        "y",
        "Y",
        "yes",
        "Yes",
        "YES",
        "n",
        "N",
        "no",
        "No",
        "NO",
        "true",
        "True",
        "TRUE",
        "false",
        "False",
        "FALSE",
        "on",
        "On",
        "ON",
        "off",
        "Off",
        "OFF",
        "null",
        "Null",
        "NULL",
        "~",
        "<<",
        "=",
    ]
)
_FRACTION = re.compile(r"-?[0-9]+/[0-9]+").fullmatch
_START = set(",[]{}#&*!|>'\"%@`")  # indicators wherever they start a scalar
_FLOW = set(",?[]{}:")


class _Unsure(Exception):
    """A value whose text only PyYAML can say."""


def dump(value: Any) -> str | None:
    """`value`'s YAML text as PyYAML writes it for planc, or None (see the module doc)."""
    try:
        if not isinstance(value, dict) or not value:
            return None
        lines = [_flow(value)] if _is_flow(value) else _block(value, 0)
    except _Unsure:
        return None
    if lines is None or any(len(line) > SAFE_WIDTH for line in lines):
        return None
    return "\n".join(lines) + "\n"


def _block(value: dict[str, Any] | list[Any], indent: int) -> list[str]:
    """The lines of a block collection at `indent`."""
    pad = " " * indent
    lines: list[str] = []
    if isinstance(value, dict):
        for key, item in value.items():
            head = f"{pad}{_scalar(key, flow=False)}:"
            if _is_flow(item):
                lines.append(f"{head} {_flow(item)}")
            elif isinstance(item, dict):
                lines.append(head)
                lines += _block(item, indent + 2)
            else:  # a list in a mapping: not indented
                lines.append(head)
                lines += _block(item, indent)
        return lines
    for item in value:
        if _is_flow(item):
            lines.append(f"{pad}- {_flow(item)}")
        elif isinstance(item, dict):
            inner = _block(item, indent + 2)
            lines.append(f"{pad}- {inner[0][indent + 2 :]}")
            lines += inner[1:]
        else:
            raise _Unsure  # a list of lists of collections: not in a result
    return lines


def _is_flow(value: Any) -> bool:
    """Whether PyYAML writes `value` in flow style: a scalar, an empty collection, or a
    collection of scalars alone."""
    if isinstance(value, dict):
        return all(not isinstance(v, (dict, list)) for v in value.values())
    if isinstance(value, list):
        return all(not isinstance(v, (dict, list)) for v in value)
    return True


def _flow(value: Any) -> str:
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_scalar(k, True)}: {_scalar(v, True)}" for k, v in value.items()) + "}"
    if isinstance(value, list):
        return "[" + ", ".join(_scalar(v, True) for v in value) + "]"
    return _scalar(value, flow=False)


def _scalar(value: Any, flow: bool) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return _float(value)
    if isinstance(value, str):
        return _string(value, flow)
    raise _Unsure


def _float(value: float) -> str:
    """PyYAML's `represent_float` for a finite float; the rest left to it."""
    if not math.isfinite(value):
        raise _Unsure
    text = repr(value).lower()
    if "." not in text and "e" in text:
        text = text.replace("e", ".0e", 1)
    return text


def _resolves(text: str) -> bool | None:
    """Whether PyYAML's resolvers read `text` as something other than a string (True),
    surely not (False), or perhaps (None: a number, a date, a sexagesimal, a special
    float, which only PyYAML's own patterns say)."""
    if text in _WORDS:
        return True
    if text[0] in "-+.0123456789~<=":
        if " " not in text:
            digits = text.lstrip("+-")
            if (
                digits.isdigit()
                and (digits == "0" or digits[0] != "0")
                and text[:2].count("-") + text[:2].count("+") <= 1
            ):
                return True  # an integer: 12, -3
            if _FRACTION(text):
                return False  # an exact fraction, `path_exact`'s 27/10: no pattern of PyYAML's
            return None  # another token that starts as a number does: 1_000, 1:20, .inf, 2026-12-21
        if text[:4].isdigit() and text[4:5] == "-":
            return None  # a date and time, written with a space
    return False


def _string(text: str, flow: bool) -> str:
    """Plain where PyYAML writes it plain, else single-quoted; unsure otherwise."""
    if not text or not text.isascii() or not text.isprintable():
        raise _Unsure  # empty, non-ASCII or control characters: PyYAML's own choice
    resolves = _resolves(text)
    if resolves is None:
        raise _Unsure
    plain = not (
        resolves
        or text[0] in _START
        or (text[0] in "?:-" and text[1:2] in ("", " "))  # an indicator before a space or the end
        or (flow and text[0] in "?:")
        or text[0] == " "
        or text[-1] in " :"
        or ": " in text
        or " #" in text
        or (flow and any(c in _FLOW for c in text))
    )
    return text if plain else "'" + text.replace("'", "''") + "'"
