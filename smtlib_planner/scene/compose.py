"""YAML text -> located nodes, from the parser's events: no resolver, no constructor.

Only PyYAML's parser runs (its C version when present), so no tag can execute code: tags
are only recorded (and rejected by the reader), aliases share nodes.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from fractions import Fraction
from typing import Any

from ..errors import SceneError, SceneProblem

NULL = frozenset(("", "~", "null", "Null", "NULL"))


class YNode:
    """A composed YAML node: 'scalar' (str value), 'seq' (list) or 'map' (list of pairs)."""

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
        return self.kind == "scalar" and self.plain and self.value in NULL


def fail(source: str, line: int, col: int, field: str, message: str) -> SceneError:
    """A scene error of one problem."""
    return SceneError([SceneProblem(source, line, col, field, message)])


class _Composer:
    """Builds the node tree event by event; one document only."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.root: YNode | None = None
        self.stack: list[YNode] = []
        self.keys: list[YNode | None] = []  # per open mapping, the key waiting for its value
        self.anchors: dict[str, YNode] = {}
        self.documents = 0

    def attach(self, node: YNode) -> None:
        if not self.stack:
            self.root = node
            return
        parent = self.stack[-1]
        if parent.kind == "seq":
            parent.value.append(node)
        elif self.keys[-1] is None:
            self.keys[-1] = node
        else:
            parent.value.append((self.keys[-1], node))
            self.keys[-1] = None

    def event(self, event: Any) -> None:
        kind = type(event).__name__
        if kind == "ScalarEvent":
            node = YNode("scalar", event.value, event.tag, not event.style, event.start_mark)
        elif kind in ("SequenceStartEvent", "MappingStartEvent"):
            node = YNode("seq" if kind[0] == "S" else "map", [], event.tag, True, event.start_mark)
        elif kind in ("SequenceEndEvent", "MappingEndEvent"):
            self.stack.pop()
            self.keys.pop()
            return
        elif kind == "AliasEvent":
            if event.anchor not in self.anchors:
                mark = event.start_mark
                message = f"not valid YAML: unknown alias *{event.anchor}"
                raise fail(self.source, mark.line + 1, mark.column + 1, "", message)
            self.attach(self.anchors[event.anchor])
            return
        else:
            self.documents += kind == "DocumentStartEvent"
            return
        if getattr(event, "anchor", None):
            self.anchors[event.anchor] = node
        self.attach(node)
        if node.kind != "scalar":
            self.stack.append(node)
            self.keys.append(None)


# A long obstacle list in the flow style planc writes (`Scene.to_yaml`): its lines are
# read by these patterns, the rest of the file by YAML (`_fast_obstacles`).
_NUM = r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?"
_ITEM = re.compile(rf"( +)- (\{{)(lo): (\[{_NUM}(?:, {_NUM})*\]), (hi): (\[{_NUM}(?:, {_NUM})*\])\}}[ \t]*")
_NUMBER = re.compile(_NUM)
# The same line with integers in planc's own form (no sign but '-', no leading zero, no
# '-0'), and a name as `Scene.to_yaml` writes one (double-quoted, without an escape: its
# text is its value): read in one match, its nodes' positions known from the numbers alone.
_WHOLE = r"(?:0|-?[1-9][0-9]{0,29})"
_INT_ITEM = re.compile(
    rf"( +)- \{{lo: \[({_WHOLE}(?:, {_WHOLE})*)\], hi: \[({_WHOLE}(?:, {_WHOLE})*)\]"
    r'(?:, name: (?:"([^"\\]*)"|([A-Za-z0-9_][A-Za-z0-9_.+-]*)))?\}[ \t]*'
)


def obstacle_line(line: str, row: int, indent: str | None) -> tuple[YNode, str] | None:
    """The node of one obstacle line in planc's flow style (row 0-based) and its
    indentation, or None where YAML's reading may not be this one (another indentation
    than `indent`, an odd name, another form)."""
    whole = _INT_ITEM.fullmatch(line)
    if whole is not None and whole.lastindex != 3 and _odd_name(whole):  # 3: no name
        return None
    match = whole or _ITEM.fullmatch(line)
    if match is None or (indent is not None and match.group(1) != indent):
        return None
    return (IntLine(whole, row) if whole is not None else BoxLine(match, row)), match.group(1)


def _odd_name(match: re.Match[str]) -> bool:
    """A name the patterns do not read as YAML does: a control character or a line
    separator in a quoted one, or a plain `null` (YAML: no name at all)."""
    quoted, plain = match.group(4), match.group(5)
    return (quoted is not None and not quoted.isprintable()) or (plain is not None and plain in NULL)


_BLOCK = re.compile(r"^( *)obstacles:[ \t]*\n", re.MULTILINE)
_BLANK_INSIDE = re.compile(r"[ \t]*\n ")
FAST_FROM = 200  # obstacle lines from which the patterns read them (the YAML parser: ~5 us per number)


def _fast_obstacles(text: str) -> tuple[str, list[tuple[int, YNode]]] | None:
    """Every `obstacles:` key (at the top, or nested: a turning robot's poses and turns)
    whose block is FAST_FROM or more lines all of the form `- {lo: [numbers], hi:
    [numbers]}` (one indentation, deeper than the key's): the text with those lines blanked
    (so every other line keeps its number), and per block the 0-based line of its key and
    the nodes YAML would compose for it (values, positions, plain scalars); None when
    there is none."""
    out: list[tuple[int, YNode]] = []
    pieces: list[str] = []
    done = 0
    for found in _BLOCK.finditer(text):
        if found.start() < done:
            continue
        read = _block(text, found)
        if read is None:
            continue
        at, count, line, block = read
        pieces += [text[done : found.end()], "\n" * count]
        done = at
        out.append((line, block))
    if not out:
        return None
    return "".join(pieces) + text[done:], out


def _block(text: str, found: re.Match[str]) -> tuple[int, int, int, YNode] | None:
    """The block of the `obstacles:` key `found`: where it ends, its line count, the key's
    0-based line and the block's node; None where the patterns may not read it as YAML."""
    key_indent = len(found.group(1))
    first = text.count("\n", 0, found.start()) + 1  # 0-based line of the first item
    start = found.end()
    items: list[YNode] = []
    indent = None
    at = start
    while at < len(text):  # the lines indented deeper than the key
        end = text.find("\n", at)
        end = len(text) if end < 0 else end
        line = text[at:end]
        if len(line) - len(line.lstrip(" ")) <= key_indent:
            break
        item = obstacle_line(line, first + len(items), indent)
        if item is None:
            return None
        indent = item[1]
        items.append(item[0])
        at = end + 1
    if len(items) < FAST_FROM or _BLANK_INSIDE.match(text, at):
        return None  # a blank line inside the block: YAML's reading is not ours
    at = min(at, len(text))
    block = _node("seq", items, first + 1, len(indent or "") + 1)
    return at, len(items), first - 1, block


class BoxLine(YNode):
    """One obstacle line read by `_ITEM`: `ints` holds (lo, hi) when every number is an
    integer (the loader reads them from there); its `value`, the nodes YAML would
    compose for the line, is built only when something asks for it."""

    __slots__ = ("_match", "decimals", "ints")

    def __init__(self, match: re.Match[str], line: int) -> None:  # line: 0-based
        self.kind, self.tag, self.plain, self.line, self.col = "map", None, True, line + 1, match.start(2) + 1
        self._match = match
        lo, hi = match.group(4)[1:-1].split(", "), match.group(6)[1:-1].split(", ")
        whole = all(_INT.fullmatch(v) for v in (*lo, *hi))
        self.ints = (tuple(map(int, lo)), tuple(map(int, hi))) if whole else None
        # every number an integer or a plain decimal (as `Scene.to_yaml` writes a real
        # scene's): their exact values, which a real scene reads from here (`load._obstacle`)
        self.decimals = None
        if not whole:
            values = [_plain(v) for v in (*lo, *hi)]
            if all(v is not None for v in values):  # by identity: `in` would ask Fraction.__eq__
                self.decimals = (tuple(values[: len(lo)]), tuple(values[len(lo) :]))

    @property
    def value(self) -> list[tuple[YNode, YNode]]:
        match, row, pairs = self._match, self.line, []
        for key, vector in ((3, 4), (5, 6)):
            at = match.start(vector) + 1
            numbers = [
                _node("scalar", m.group(), row, at + m.start()) for m in _NUMBER.finditer(match.group(vector))
            ]
            pairs.append(
                (_node("scalar", match.group(key), row, match.start(key) + 1), _node("seq", numbers, row, at))
            )
        return pairs


_INT = re.compile(r"[-+]?(?:0|[1-9][0-9]{0,29})")  # no leading zero: YAML 1.1 reads 010 as octal
# a decimal as planc writes one: a sign, at most 30 digits before the point, at least one after
_PLAIN_DECIMAL = re.compile(r"(-?)(0|[1-9][0-9]{0,29})\.([0-9]{1,30})")


_PLAIN: dict[str, int | Fraction] = {}  # the values of plain numbers read (an import's repeat)
PLAIN_KEPT = 1 << 16


def _plain(text: str) -> int | Fraction | None:
    """`decimal_value(text)` when `_INT` or `_PLAIN_DECIMAL` matches it, else None; the values
    kept by text (a real scene's 200,000 boxes have a few thousand numbers)."""
    value = _PLAIN.get(text)
    if value is None:
        if not (_INT.fullmatch(text) or _PLAIN_DECIMAL.fullmatch(text)):
            return None
        value = decimal_value(text)
        if len(_PLAIN) < PLAIN_KEPT:
            _PLAIN[text] = value
    return value


def decimal_value(text: str) -> int | Fraction:
    """The exact value of an integer or a decimal that `_INT` or `_PLAIN_DECIMAL` matched, as the
    reader's `parse_number` gives it (an int when whole)."""
    match = _PLAIN_DECIMAL.fullmatch(text)
    if match is None:
        return int(text)
    sign, whole, digits = match.groups()
    value = Fraction(int(whole + digits), 10 ** len(digits))
    if value.denominator == 1:
        return int(value) * (-1 if sign else 1)
    return -value if sign else value


class IntLine(YNode):
    """An obstacle line of integers in planc's own form (`_INT_ITEM`): only its (lo, hi)
    is kept (no match object, no text: 10^6 boxes are read in a third of the memory); the
    nodes YAML would compose are rebuilt from the numbers when something asks for them."""

    __slots__ = ("ints", "name", "name_plain")

    def __init__(self, match: re.Match[str], line: int) -> None:  # line: 0-based
        indent = len(match.group(1))
        self.kind, self.tag, self.plain, self.line, self.col = "map", None, True, line + 1, indent + 3
        lo, hi = match.group(2).split(", "), match.group(3).split(", ")
        self.ints = (tuple(map(int, lo)), tuple(map(int, hi)))
        last = match.lastindex or 3  # 3: no name, 4: quoted, 5: plain (`name: wall-1`)
        self.name_plain = last == 5
        self.name: str | None = match.group(last) if last != 3 else None

    @property
    def value(self) -> list[tuple[YNode, YNode]]:
        lo, hi = self.ints
        row, at = self.line, self.col + 1  # `{`, then `lo: [`
        pairs = []
        for key, vector in (("lo", lo), ("hi", hi)):
            start = at + len(key) + 2  # the `[`
            numbers, col = [], start + 1
            for v in vector:
                numbers.append(_node("scalar", str(v), row, col))
                col += len(str(v)) + 2
            pairs.append((_node("scalar", key, row, at), _node("seq", numbers, row, start)))
            at = col + 1  # past `], `
        if self.name is not None:
            named = _node("scalar", self.name, row, at + len("name") + 2)
            named.plain = self.name_plain  # quoted: never null, a number or a bool
            pairs.append((_node("scalar", "name", row, at), named))
        return pairs


class IntBox(YNode):
    """A `Box` of Python ints given in code, unnamed: its (lo, hi) in `ints`, read by the
    loader as is; the nodes `from_value` would build for it, built only if asked for."""

    __slots__ = ("ints",)

    def __init__(self, lo: tuple[int, ...], hi: tuple[int, ...]) -> None:
        self.kind, self.tag, self.plain, self.line, self.col = "map", None, True, 0, 0
        self.ints = (lo, hi)

    @property
    def value(self) -> list[tuple[YNode, YNode]]:
        lo, hi = self.ints
        built: list[tuple[YNode, YNode]] = from_value({"lo": lo, "hi": hi}, "").value
        return built


def int_box(lo: Any, hi: Any) -> IntBox | None:
    """An `IntBox` when both corners are tuples of ints (not bools), else None."""
    if type(lo) is tuple and type(hi) is tuple and all(type(v) is int for v in (*lo, *hi)):
        return IntBox(lo, hi)
    return None


def _node(kind: str, value: Any, line: int, col: int) -> YNode:
    """An untagged plain node at `line`, `col` (1-based), without a mark to read."""
    node = YNode.__new__(YNode)
    node.kind, node.value, node.tag, node.plain, node.line, node.col = kind, value, None, True, line, col
    return node


_DECIMAL = r"-?[0-9]+(?:\.[0-9]+)?"
_WORD = r"[A-Za-z0-9_.+][A-Za-z0-9_.+-]*|-[A-Za-z0-9_.+][A-Za-z0-9_.+-]*"  # a plain scalar of one token
_VECTOR = rf"\[(?:{_DECIMAL}(?:, {_DECIMAL})*)?\]"
_FIELD = rf"([a-z_]+): ({_VECTOR}|{_WORD})"  # an item of a flow mapping: `origin: [0, 0]`
_KEY_LINE = re.compile(
    rf"([a-z_]+):(?: (?:({_VECTOR})|\"([^\"\\]*)\"|({_WORD})|(\{{{_FIELD}(?:, {_FIELD})*\}})))?"
)
_FIELDS = re.compile(_FIELD)
_VECTOR_ITEM = re.compile(_DECIMAL)


def _vector_node(text: str, line: int, col: int) -> YNode:
    """`[1, 2.5]` at `line`, `col` (1-based) as YAML composes it."""
    items = [_node("scalar", m.group(), line, col + m.start()) for m in _VECTOR_ITEM.finditer(text)]
    return _node("seq", items, line, col)


def simple_document(text: str) -> YNode | None:
    """The document's nodes, as YAML composes them, when it is in the simple form planc
    writes (`Scene.to_yaml`, `planc import`): comment lines, `key: value` lines at the
    margin (a number, a plain word, a double-quoted name without escapes, a list of
    numbers), and `obstacles:` with its lines of `_INT_ITEM` or `_ITEM`; else None (YAML
    reads it).  Read without PyYAML, whose import costs a small scene's solve a quarter
    of its time; `tests/test_compose.py` holds the nodes to YAML's."""
    if "\r" in text or "\t" in text or text.startswith("\ufeff"):
        return None
    lines = text.split("\n")
    pairs: list[tuple[YNode, YNode]] = []
    root: YNode | None = None
    k = 0
    while k < len(lines):
        line = lines[k]
        k += 1
        if not line or (line[0] == "#" and line.isprintable()):
            continue
        match = _KEY_LINE.fullmatch(line)
        if match is None or not line.isprintable():
            return None
        key = _node("scalar", match.group(1), k, 1)
        root = root or _node("map", pairs, k, 1)
        vector, quoted, word, fields = match.group(2, 3, 4, 5)
        if vector is not None:
            value = _vector_node(vector, k, match.start(2) + 1)
        elif fields is not None:  # `{origin: [0, 0], y_axis: down}`
            at = match.start(5)
            members = []
            for m in _FIELDS.finditer(fields):
                name = _node("scalar", m.group(1), k, at + m.start(1) + 1)
                text, col = m.group(2), at + m.start(2) + 1
                members.append(
                    (name, _vector_node(text, k, col) if text[0] == "[" else _node("scalar", text, k, col))
                )
            value = _node("map", members, k, at + 1)
        elif quoted is not None or word is not None:
            group = 3 if word is None else 4
            col = match.start(group) + (word is not None)  # a quoted one's is its `"`
            value = _node("scalar", match.group(group), k, col)
            value.plain = word is not None
        else:  # `key:` and the block of obstacle lines under it
            items: list[YNode] = []
            indent = None
            while k < len(lines) and lines[k].startswith(" "):
                whole = _INT_ITEM.fullmatch(lines[k])  # the common line first, inline: 10^6 of them
                last = whole.lastindex if whole is not None else 0
                if (
                    whole is not None
                    and (last == 3 or (last == 4 and whole.group(4).isprintable()))
                    and (whole.group(1) == indent)
                ):
                    items.append(IntLine(whole, k))
                else:
                    item = obstacle_line(lines[k], k, indent)
                    if item is None:
                        return None
                    items.append(item[0])
                    indent = item[1]
                k += 1
            if not items:
                return None  # a null value, or a block YAML reads otherwise
            value = _node("seq", items, k - len(items) + 1, len(indent or "") + 1)
        pairs.append((key, value))
    return root


def compose(text: str, source: str) -> YNode:
    """The single document of `text` as a mapping node; a `SceneError` otherwise."""
    simple = simple_document(text)
    if simple is not None:
        return simple
    fast = _fast_obstacles(text)
    root = _compose(fast[0] if fast else text, source)
    if fast is not None:
        blocks = dict(fast[1])
        _graft(root, blocks)
        if blocks:  # a block did not end where YAML's does (a comment at column 0, then items)
            root = _compose(text, source)
    return root


def _graft(node: YNode, blocks: dict[int, YNode]) -> None:
    """Each block read by the patterns in place of the empty value of its `obstacles:` key
    (by the key's line); the blocks grafted are taken out of `blocks`."""
    if node.kind == "map":
        for k, (key, value) in enumerate(node.value):
            line = key.line - 1
            if key.kind == "scalar" and key.value == "obstacles" and line in blocks and value.is_null:
                node.value[k] = (key, blocks.pop(line))
            else:
                _graft(value, blocks)
    elif node.kind == "seq":
        for item in node.value:
            if not isinstance(item, (IntLine, BoxLine)):
                _graft(item, blocks)


def _compose(text: str, source: str) -> YNode:
    import yaml  # here: the simple form needs none (its import: 19 ms)

    composer = _Composer(source)
    try:
        for event in yaml.parse(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
            composer.event(event)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        raise fail(source, line, col, "", f"not valid YAML: {exc.problem or exc.context}") from None
    except yaml.reader.ReaderError as exc:  # a character YAML forbids, e.g. NUL
        line = text.count("\n", 0, exc.position) + 1
        col = exc.position - (text.rfind("\n", 0, exc.position) + 1) + 1
        char = exc.character if isinstance(exc.character, str) else chr(exc.character)
        raise fail(
            source, line, col, "", f"not valid YAML: character #x{ord(char):04x} is not allowed"
        ) from None
    except yaml.YAMLError as exc:
        raise fail(source, 1, 1, "", f"not valid YAML: {' '.join(str(exc).split())}") from None
    root = composer.root
    if composer.documents > 1:
        raise fail(source, 1, 1, "scene", f"the file holds {composer.documents} YAML documents, not one")
    if root is None or root.is_null:
        raise fail(source, 1, 1, "scene", "the file is empty")
    if root.kind != "map" or root.tag is not None:
        raise fail(source, root.line, root.col, "scene", "must be a mapping of scene fields")
    return root


class _Nowhere:
    """The position of a node built from a Python value: none (line 0)."""

    line = column = -1


MAX_VALUE_DEPTH = 64  # a scene given as a value nests 4 deep; a list that holds itself never ends


def from_value(value: Any, source: str, depth: int = 0) -> YNode:
    """A node tree for a Python value (a scene given as a mapping, or a `Scene` taken
    apart), so it is validated by the same reader as a file.  Numbers stay Python numbers
    (the reader takes int, Fraction and finite float exactly); bools stay bools, which the
    reader rejects as numbers; strings are quoted scalars; a node is itself (`IntBox`)."""
    if isinstance(value, YNode):
        return value
    if depth == MAX_VALUE_DEPTH and isinstance(value, (Mapping, list, tuple)):
        message = f"nested deeper than {MAX_VALUE_DEPTH} levels (a list or mapping that holds itself?)"
        raise SceneError([SceneProblem(source, 0, 0, "scene", message)])
    if isinstance(value, Mapping):
        pairs = [(from_value(str(k), source), from_value(v, source, depth + 1)) for k, v in value.items()]
        return YNode("map", pairs, None, True, _Nowhere)
    if isinstance(value, (list, tuple)):
        return YNode("seq", [from_value(v, source, depth + 1) for v in value], None, True, _Nowhere)
    if value is None:
        return YNode("scalar", "", None, True, _Nowhere)
    if isinstance(value, str):
        return YNode("scalar", value, None, False, _Nowhere)
    return YNode("scalar", value, None, True, _Nowhere)
