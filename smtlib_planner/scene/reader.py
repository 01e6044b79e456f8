"""Located YAML nodes -> values: numbers parsed exactly, every problem recorded."""

from __future__ import annotations

import math
import re
from fractions import Fraction

from ..errors import SceneError, SceneProblem
from ..numbers import Num, exact
from .compose import YNode
from .model import Point

MAX_NUMBER_CHARS = 400
MAX_EXPONENT = 1000
MAX_MAGNITUDE: int = 10**300  # results, JSON and plots also carry numbers as doubles (1.8e308 at most)
MAX_KEPT = 1000  # problems kept as records; beyond, only counted

# no leading zero, as JSON: YAML 1.1 readers take `010` for octal 8, planc would take 10
_INT_RE = re.compile(r"[-+]?(?:0|[1-9][0-9]*)\Z")
_DEC_RE = re.compile(r"[-+]?(?:(?:0|[1-9][0-9]*)(?:\.[0-9]*)?|\.[0-9]+)(?:[eE]([-+]?[0-9]+))?\Z")
_LEADING_ZERO = re.compile(r"[-+]?0[0-9]")
BOOL = frozenset(
    w for b in ("yes", "no", "true", "false", "on", "off") for w in (b, b.capitalize(), b.upper())
)


def parse_number(text: str, integer: bool) -> Num:
    """Parse a decimal literal exactly; raise ValueError with the reason."""
    if len(text) > MAX_NUMBER_CHARS:
        raise ValueError(f"has more than {MAX_NUMBER_CHARS} characters")
    if _INT_RE.match(text):
        return _bounded(int(text))
    match = _DEC_RE.match(text)
    if match is None and _LEADING_ZERO.match(text):
        raise ValueError(f"a number has no leading zero (YAML 1.1 reads 010 as octal 8), got {text!r}")
    if match is None:
        raise ValueError(f"must be a number, got {text!r}")
    if integer:
        raise ValueError(f"must be an integer (domain: int), got {text!r}")
    if match.group(1) is not None and abs(int(match.group(1))) > MAX_EXPONENT:
        raise ValueError(f"exponent of {text!r} is beyond +-{MAX_EXPONENT}")
    return _bounded(exact(Fraction(text)))


def _bounded(value: Num) -> Num:
    if not -MAX_MAGNITUDE < value < MAX_MAGNITUDE:
        raise ValueError("must be less than 1e300 in magnitude (results carry numbers as doubles too)")
    return value


def _integers(items: list[YNode]) -> tuple[int, ...] | None:
    """The values of untagged plain integer scalars (or Python ints), what `number` would
    give them without its checks one by one; None when any item is something else."""
    out = []
    for item in items:
        value = item.value
        if item.kind != "scalar" or item.tag is not None or not item.plain:
            return None
        if type(value) is int and -MAX_MAGNITUDE < value < MAX_MAGNITUDE:
            out.append(value)
        elif type(value) is str and len(value) <= 30 and _INT_RE.match(value):
            out.append(int(value))
        else:
            return None
    return tuple(out)


class Reader:
    """Turns composed YAML nodes into values, recording located problems."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.problems: list[SceneProblem] = []
        self.omitted = 0

    def add(self, problem: SceneProblem) -> None:
        if len(self.problems) < MAX_KEPT:
            self.problems.append(problem)
        else:
            self.omitted += 1

    def fail(self, node: YNode | None, field: str, message: str) -> None:
        """A problem at `node` (at the file's start when None; no position for a flag)."""
        if node is None:
            line, col = (0, 0) if field.startswith("--") else (1, 1)
        else:
            line, col = node.line, node.col
        flag = line == 0 and field.startswith("--")
        self.add(SceneProblem("" if flag else self.source, line, col, field, message))

    def error(self) -> SceneError | None:
        """Every problem found, in the file's order (those with no line, from flags, first)."""
        if not self.problems:
            return None
        ordered = sorted(self.problems, key=lambda p: (p.line != 0, p.line, p.col))
        return SceneError(ordered, self.omitted)

    def check_tag(self, node: YNode, field: str) -> bool:
        if node.tag is not None:
            self.fail(node, field, f"YAML tags are not allowed (found {node.tag!r})")
            return False
        return True

    def number(self, node: YNode, field: str, integer: bool) -> Num | None:
        if not self.check_tag(node, field):
            return None
        if node.kind != "scalar" or not node.plain:
            kind = "a string" if node.kind == "scalar" else "a collection"
            self.fail(node, field, f"must be a number, not {kind}")
            return None
        if not isinstance(node.value, str):  # a Python value (`compose.from_value`)
            return self._python_number(node, field, node.value, integer)
        if node.value in BOOL:
            self.fail(node, field, f"must be a number, not the boolean {node.value!r}")
            return None
        try:
            return parse_number(node.value, integer)
        except ValueError as exc:
            self.fail(node, field, str(exc))
            return None

    def _python_number(self, node: YNode, field: str, value: object, integer: bool) -> Num | None:
        if isinstance(value, bool) or not isinstance(value, (int, float, Fraction)):
            self.fail(node, field, f"must be a number, not {value!r}")
            return None
        if isinstance(value, float):
            if not math.isfinite(value):
                self.fail(node, field, f"must be a finite number, got {value!r}")
                return None
            value = Fraction(repr(value))  # the decimal the float was written as
        try:
            number = _bounded(exact(value))
        except ValueError as exc:
            self.fail(node, field, str(exc))
            return None
        if integer and not isinstance(number, int):
            self.fail(node, field, f"must be an integer (domain: int), got {value}")
            return None
        return number

    def vector(self, node: YNode, field: str, integer: bool, dim: int | None) -> Point | None:
        if not self.check_tag(node, field):
            return None
        if node.kind != "seq":
            self.fail(node, field, "must be a list of numbers like [x, y] or [x, y, z]")
            return None
        items = node.value
        want = (2, 3) if dim is None else (dim,)
        if len(items) not in want:
            need = "2 or 3" if dim is None else str(dim)
            self.fail(node, field, f"must have {need} coordinates, got {len(items)}")
            return None
        fast = _integers(items)
        if fast is not None:
            return fast
        values = [self.number(item, f"{field}[{i}]", integer) for i, item in enumerate(items)]
        if any(v is None for v in values):
            return None
        return tuple(v for v in values if v is not None)

    def text(self, node: YNode, field: str) -> str | None:
        if not self.check_tag(node, field):
            return None
        if node.kind != "scalar":
            self.fail(node, field, "must be a plain string")
            return None
        return str(node.value)

    def mapping(self, node: YNode, field: str, keys: tuple[str, ...]) -> dict[str, YNode]:
        """Key -> value node, reporting unknown and duplicate keys; null values are absent."""
        out: dict[str, YNode] = {}
        seen = set()
        for key_node, value_node in node.value:
            key = key_node.value if key_node.kind == "scalar" else None
            if key not in keys:
                shown = key if key is not None else "a collection"
                self.fail(key_node, field, f"unknown key {shown!r} (allowed: {', '.join(keys)})")
            elif key in seen:
                self.fail(key_node, field, f"duplicate key {key!r}")
            else:
                seen.add(key)
                if not value_node.is_null or value_node.tag is not None:  # `key: !!tag` is a tag too
                    out[key] = value_node
        return out
