"""Scene frontend: YAML text -> validated, immutable `Scene`.

Only PyYAML's composer runs (C version when present): no constructor, so no tag can
execute code.  Every problem is collected with its ``file:line:col`` and field and raised
as one `SceneError`.
"""

from __future__ import annotations

import math
import re
import sys
from collections.abc import Iterator, Mapping
from fractions import Fraction
from typing import Any, Literal, NamedTuple

import yaml

from .errors import SceneError

Num = int | Fraction
Point = tuple[Num, ...]
Domain = Literal["int", "real"]

KEYS = (
    "name",
    "space",
    "start",
    "goal",
    "obstacles",
    "clearance",
    "segments",
    "max_length",
    "domain",
)
OBSTACLE_KEYS = ("lo", "hi", "name")
MAX_SEGMENTS = 10_000
MAX_NUMBER_CHARS = 400
MAX_EXPONENT = 1000
MAX_PROBLEMS = 25

_INT_RE = re.compile(r"[-+]?[0-9]+\Z")
_DEC_RE = re.compile(r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE]([-+]?[0-9]+))?\Z")
_Loader: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


# NamedTuple rather than dataclass: immutable all the same, and `dataclasses` (through
# `inspect`) would add ~13 ms to every start of planc.
class Box(NamedTuple):
    """An axis-aligned obstacle [lo, hi] (closed; its clearance zone is open)."""

    lo: Point
    hi: Point
    name: str | None = None
    line: int = 0

    def label(self, index: int) -> str:
        """Human name of obstacle `index` (0-based) for messages."""
        where = f" at line {self.line}" if self.line else ""
        named = f" ({self.name})" if self.name else ""
        return f"obstacle {index + 1}{named}{where}"


class Scene(NamedTuple):
    """A validated planning problem; coordinates are int (domain int) or Fraction."""

    space: Point
    start: Point
    goal: Point
    obstacles: tuple[Box, ...]
    segments: int
    clearance: Num = 1
    max_length: Num | None = None
    domain: Domain = "int"
    name: str | None = None
    source: str = "<scene>"

    @property
    def dim(self) -> int:
        return len(self.space)

    def denominator(self) -> int:
        """The common denominator of every number of the scene (1 for int scenes)."""
        numbers: list[Num] = [*self.space, *self.start, *self.goal, self.clearance]
        for box in self.obstacles:
            numbers += [*box.lo, *box.hi]
        return math.lcm(*(Fraction(v).denominator for v in numbers))


# ---------------------------------------------------------------- YAML without a constructor

_NULL = frozenset(("", "~", "null", "Null", "NULL"))
_BOOL = frozenset(
    w for b in ("yes", "no", "true", "false", "on", "off") for w in (b, b.capitalize(), b.upper())
)


class YNode:
    """A composed YAML node: 'scalar' (str value), 'seq' (list) or 'map' (list of pairs).

    Built from the parser's events by `_compose`, so no PyYAML resolver or constructor
    runs: tags are only recorded (and rejected by the reader), aliases share nodes.
    """

    __slots__ = ("col", "kind", "line", "plain", "tag", "value")

    def __init__(self, kind: str, value: Any, tag: str | None, plain: bool, mark: Any) -> None:
        self.kind = kind
        self.value = value
        self.tag = tag if tag not in (None, "!") else None
        self.plain = plain
        self.line = mark.line + 1
        self.col = mark.column + 1

    @property
    def is_null(self) -> bool:
        return self.kind == "scalar" and self.plain and self.value in _NULL


def _where(source: str, node: YNode | None) -> str:
    return f"{source}:1:1" if node is None else f"{source}:{node.line}:{node.col}"


def parse_number(text: str, integer: bool) -> Num:
    """Parse a decimal literal exactly; raise ValueError with the reason."""
    if len(text) > MAX_NUMBER_CHARS:
        raise ValueError(f"has more than {MAX_NUMBER_CHARS} characters")
    if _INT_RE.match(text):
        return int(text)
    match = _DEC_RE.match(text)
    if match is None:
        raise ValueError(f"must be a number, got {text!r}")
    if integer:
        raise ValueError(f"must be an integer (domain: int), got {text!r}")
    if match.group(1) is not None and abs(int(match.group(1))) > MAX_EXPONENT:
        raise ValueError(f"exponent of {text!r} is beyond +-{MAX_EXPONENT}")
    value = Fraction(text)
    return value.numerator if value.denominator == 1 else value


class _Reader:
    """Turns composed YAML nodes into values, recording located problems."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.problems: list[str] = []

    def fail(self, node: YNode | None, field: str, message: str) -> None:
        if len(self.problems) < MAX_PROBLEMS:
            self.problems.append(f"{_where(self.source, node)}: {field}: {message}")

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
        if node.value in _BOOL:
            self.fail(node, field, f"must be a number, not the boolean {node.value!r}")
            return None
        try:
            return parse_number(node.value, integer)
        except ValueError as exc:
            self.fail(node, field, str(exc))
            return None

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
                if not value_node.is_null:
                    out[key] = value_node
        return out


# ---------------------------------------------------------------- the scene


def _compose(text: str, source: str) -> YNode:
    """The single document of `text` as YNodes, from the (C) parser's events."""
    root: YNode | None = None
    stack: list[YNode] = []
    keys: list[YNode | None] = []  # per open mapping, the key waiting for its value
    anchors: dict[str, YNode] = {}
    documents = 0

    def attach(node: YNode) -> None:
        nonlocal root
        if not stack:
            root = node
            return
        parent = stack[-1]
        if parent.kind == "seq":
            parent.value.append(node)
        elif keys[-1] is None:
            keys[-1] = node
        else:
            parent.value.append((keys[-1], node))
            keys[-1] = None

    events: Iterator[Any] = yaml.parse(text, Loader=_Loader)
    try:
        for event in events:
            kind = type(event).__name__
            if kind == "ScalarEvent":
                node = YNode("scalar", event.value, event.tag, not event.style, event.start_mark)
            elif kind in ("SequenceStartEvent", "MappingStartEvent"):
                node = YNode("seq" if kind[0] == "S" else "map", [], event.tag, True, event.start_mark)
            elif kind in ("SequenceEndEvent", "MappingEndEvent"):
                stack.pop()
                keys.pop()
                continue
            elif kind == "AliasEvent":
                if event.anchor not in anchors:
                    mark = event.start_mark
                    raise SceneError(
                        [
                            f"{source}:{mark.line + 1}:{mark.column + 1}: not valid YAML: "
                            f"unknown alias *{event.anchor}"
                        ]
                    )
                attach(anchors[event.anchor])
                continue
            else:
                documents += kind == "DocumentStartEvent"
                continue
            if getattr(event, "anchor", None):
                anchors[event.anchor] = node
            attach(node)
            if node.kind != "scalar":
                stack.append(node)
                keys.append(None)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"{source}:{mark.line + 1}:{mark.column + 1}" if mark else f"{source}:1:1"
        raise SceneError([f"{where}: not valid YAML: {exc.problem or exc.context}"]) from None
    except yaml.reader.ReaderError as exc:  # a character YAML forbids, e.g. NUL
        line = text.count("\n", 0, exc.position) + 1
        col = exc.position - (text.rfind("\n", 0, exc.position) + 1) + 1
        char = exc.character if isinstance(exc.character, str) else chr(exc.character)
        where = f"{source}:{line}:{col}"
        raise SceneError([f"{where}: not valid YAML: character #x{ord(char):04x} is not allowed"]) from None
    except yaml.YAMLError as exc:
        message = " ".join(str(exc).split())
        raise SceneError([f"{source}:1:1: not valid YAML: {message}"]) from None
    if documents > 1:
        raise SceneError([f"{source}:1:1: scene: the file holds {documents} YAML documents, not one"])
    if root is None or root.is_null:
        raise SceneError([f"{source}:1:1: scene: the file is empty"])
    if root.kind != "map" or root.tag is not None:
        raise SceneError([f"{_where(source, root)}: scene: must be a mapping of scene fields"])
    return root


def _obstacle(r: _Reader, node: YNode, field: str, integer: bool, dim: int) -> Box | None:
    if not r.check_tag(node, field):
        return None
    name = None
    if node.kind == "map":
        fields = r.mapping(node, field, OBSTACLE_KEYS)
        for key in ("lo", "hi"):
            if key not in fields:
                r.fail(node, field, f"missing {key!r}")
        lo = r.vector(fields["lo"], f"{field}.lo", integer, dim) if "lo" in fields else None
        hi = r.vector(fields["hi"], f"{field}.hi", integer, dim) if "hi" in fields else None
        if "name" in fields:
            name = r.text(fields["name"], f"{field}.name")
    elif node.kind == "seq" and len(node.value) == 2:
        lo = r.vector(node.value[0], f"{field}[0]", integer, dim)
        hi = r.vector(node.value[1], f"{field}[1]", integer, dim)
    else:
        r.fail(node, field, "must be {lo: [...], hi: [...]} or [[lo...], [hi...]]")
        return None
    if lo is None or hi is None:
        return None
    bad = [i for i in range(dim) if lo[i] > hi[i]]
    if bad:
        r.fail(node, field, f"lo > hi on axis {'xyz'[bad[0]]} ({lo[bad[0]]} > {hi[bad[0]]})")
        return None
    return Box(lo, hi, name, node.line)


def _scalar_field(
    r: _Reader, fields: dict[str, YNode], overrides: Mapping[str, str], key: str, integer: bool
) -> tuple[Num | None, str, YNode | None]:
    """A number from --key (wins) or the file; returns (value, where-name, node)."""
    if key in overrides:
        flag = "--" + key.replace("_", "-")
        try:
            return parse_number(str(overrides[key]), integer), flag, None
        except ValueError as exc:
            r.problems.append(f"{flag}: {exc}")
            return None, flag, None
    if key not in fields:
        return None, key, None
    return r.number(fields[key], key, integer), key, fields[key]


def _within(point: Point, space: Point) -> bool:
    return all(0 <= p <= w for p, w in zip(point, space, strict=True))


def load_scene(text: str, source: str = "<scene>", overrides: Mapping[str, str] | None = None) -> Scene:
    """Validate a scene; `overrides` maps segments/clearance/max_length to CLI text."""
    overrides = overrides or {}
    root = _compose(text, source)
    r = _Reader(source)
    fields = r.mapping(root, "scene", KEYS)

    domain: Domain = "int"
    if "domain" in fields:
        value = r.text(fields["domain"], "domain")
        if value in ("int", "real"):
            domain = "int" if value == "int" else "real"
        elif value is not None:
            r.fail(fields["domain"], "domain", f"must be 'int' or 'real', got {value!r}")
    integer = domain == "int"

    for key in ("space", "start", "goal"):
        if key not in fields:
            r.fail(root, key, "missing (required)")
    space = r.vector(fields["space"], "space", integer, None) if "space" in fields else None
    dim = len(space) if space else None
    if space is not None and any(w <= 0 for w in space):
        r.fail(fields["space"], "space", "every size must be > 0")
    ends = {}
    for key in ("start", "goal"):
        if key in fields:
            ends[key] = point = r.vector(fields[key], key, integer, dim)
            if point is not None and space is not None and not _within(point, space):
                r.fail(fields[key], key, f"{list(point)} lies outside the space {list(space)}")

    obstacles: list[Box] = []
    node = fields.get("obstacles")
    if node is not None and r.check_tag(node, "obstacles"):
        if node.kind != "seq":
            r.fail(node, "obstacles", "must be a list")
        elif dim is not None:
            for i, item in enumerate(node.value):
                box = _obstacle(r, item, f"obstacles[{i}]", integer, dim)
                if box is not None:
                    obstacles.append(box)

    segments, seg_field, seg_node = _scalar_field(r, fields, overrides, "segments", True)
    if segments is None and seg_field == "segments" and "segments" not in fields:
        r.fail(root, "segments", "missing (required; or give --segments N)")
    elif segments is not None and not 1 <= segments <= MAX_SEGMENTS:
        _fail_at(r, seg_node, seg_field, f"must be between 1 and {MAX_SEGMENTS}, got {segments}")
    clearance, cl_field, cl_node = _scalar_field(r, fields, overrides, "clearance", integer)
    if clearance is not None and clearance < 0:
        _fail_at(r, cl_node, cl_field, f"must be >= 0, got {clearance}")
    max_length, ml_field, ml_node = _scalar_field(r, fields, overrides, "max_length", integer)
    if max_length is not None and max_length < 0:
        _fail_at(r, ml_node, ml_field, f"must be >= 0, got {max_length}")
    name = r.text(fields["name"], "name") if "name" in fields else None

    if r.problems:
        raise SceneError(r.problems)
    assert space is not None and segments is not None
    return Scene(
        space=space,
        start=ends["start"] or (),
        goal=ends["goal"] or (),
        obstacles=tuple(obstacles),
        segments=int(segments),
        clearance=1 if clearance is None else clearance,
        max_length=max_length,
        domain=domain,
        name=name,
        source=source,
    )


def _fail_at(r: _Reader, node: YNode | None, field: str, message: str) -> None:
    if node is None:
        r.problems.append(f"{field}: {message}")
    else:
        r.fail(node, field, message)


def read_scene(path: str, overrides: Mapping[str, str] | None = None) -> Scene:
    """Load a scene file; '-' reads standard input."""
    if path == "-":
        data, source = sys.stdin.buffer.read(), "<stdin>"
    else:
        source = path
        try:
            with open(path, "rb") as f:
                data = f.read()
        except OSError as exc:
            raise SceneError([f"{path}: cannot read: {exc.strerror or exc}"]) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SceneError([f"{source}:1:1: not UTF-8 text (byte {exc.start})"]) from None
    return load_scene(text, source, overrides)
