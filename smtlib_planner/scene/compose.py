"""YAML text -> located nodes, from the parser's events: no resolver, no constructor.

Only PyYAML's parser runs (its C version when present), so no tag can execute code: tags
are only recorded (and rejected by the reader), aliases share nodes.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import yaml

from ..errors import SceneError, SceneProblem

_Loader: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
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


def compose(text: str, source: str) -> YNode:
    """The single document of `text` as a mapping node; a `SceneError` otherwise."""
    composer = _Composer(source)
    try:
        for event in yaml.parse(text, Loader=_Loader):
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


def from_value(value: Any, source: str) -> YNode:
    """A node tree for a Python value (a scene given as a mapping, or a `Scene` taken
    apart), so it is validated by the same reader as a file.  Numbers stay Python numbers
    (the reader takes int, Fraction and finite float exactly); bools stay bools, which the
    reader rejects as numbers; strings are quoted scalars."""
    if isinstance(value, Mapping):
        pairs = [(from_value(str(k), source), from_value(v, source)) for k, v in value.items()]
        return YNode("map", pairs, None, True, _Nowhere)
    if isinstance(value, (list, tuple)):
        return YNode("seq", [from_value(v, source) for v in value], None, True, _Nowhere)
    if value is None:
        return YNode("scalar", "", None, True, _Nowhere)
    if isinstance(value, str):
        return YNode("scalar", value, None, False, _Nowhere)
    return YNode("scalar", value, None, True, _Nowhere)
