"""The one formula representation shared by the SMT-LIB printer and the pysmt bridge.

Nodes are plain tuples (cheap to build by the hundred thousand, immutable, shareable):

- ``("diff", op, x, y, c)``: the difference atom ``x - y op c`` over variable names;
- ``("lin", op, ((k, v), ...), c)``: the linear atom ``sum k*v op c``;
- ``("and", a, b, ...)``, ``("or", a, b, ...)``, ``("not", a)``, ``("=>", a, b)``;
  ``("bool", name)``, a Boolean variable (the activation literals of incremental
  questions); `TRUE`, `FALSE`;
- ``("clear", a, b, o, lo, hi)``: formula (5) for the segment from vertex ``a`` to vertex
  ``b`` (tuples of variable names, one per axis) and the zone ``(lo, hi)``: both ends on
  one outer side of it, ``(or (and (<= (- a_x o) lo_x) (<= (- b_x o) lo_x)) (and (>= ...
  hi_x) ...) ...)``, axis by axis, below before above (`expand_clear`); on an axis where
  ``a`` and ``b`` name one variable (the stair encoding), one atom per side.  One node kind for
  the formula that makes most of a large problem lets the printer use one template per
  segment.
- ``("clears", a, b, o, zones)``: formula (5) for segment a -> b and every zone of the
  tuple ``zones`` of ``(lo, hi)`` pairs, the conjunction of their `clear` nodes
  (`clears_of`): one node for a whole obstacle array, which the printer writes as one
  assertion per zone, filling one template from a table of constants;
- ``("clears1", v, o, zones, point)``: the same for a segment between the known point
  ``point`` (the start or the goal, a tuple of numbers) and vertex ``v``, its atoms on
  ``point`` folded to constants (`pinned_clears_of`).

``op`` is one of ``<= < >= > =``.  Builders fold constants so callers need not.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any, Literal

from ..numbers import Num

Node = tuple[Any, ...]
Sort = Literal["Int", "Real"]

TRUE: Node = ("true",)
FALSE: Node = ("false",)
OPS = ("<=", "<", ">=", ">", "=")


def diff(op: str, x: str, y: str, c: Num) -> Node:
    """The difference atom ``x - y op c``."""
    return ("diff", op, x, y, c)


def lin(op: str, terms: Sequence[tuple[Num, str]], c: Num) -> Node:
    """The linear atom ``sum(k * v) op c``."""
    return ("lin", op, tuple(terms), c)


def conj(args: Iterable[Node]) -> Node:
    """Conjunction with constants folded and nested conjunctions flattened."""
    out: list[Node] = []
    for a in args:
        if a is FALSE or a == FALSE:
            return FALSE
        if a[0] == "and":
            out.extend(a[1:])
        elif a != TRUE:
            out.append(a)
    if not out:
        return TRUE
    return out[0] if len(out) == 1 else ("and", *out)


def disj(args: Iterable[Node]) -> Node:
    """Disjunction with constants folded and nested disjunctions flattened."""
    out: list[Node] = []
    for a in args:
        if a is TRUE or a == TRUE:
            return TRUE
        if a[0] == "or":
            out.extend(a[1:])
        elif a != FALSE:
            out.append(a)
    if not out:
        return FALSE
    return out[0] if len(out) == 1 else ("or", *out)


def boolean(name: str) -> Node:
    """The Boolean variable `name` (declared by whoever asserts it)."""
    return ("bool", name)


def implies(a: Node, b: Node) -> Node:
    """``a => b``."""
    return ("=>", a, b)


def clear(
    a: tuple[str, ...], b: tuple[str, ...], origin: str, lo: tuple[Num, ...], hi: tuple[Num, ...]
) -> Node:
    """Formula (5) for segment a -> b and the open zone (lo, hi) (see the module doc)."""
    return ("clear", a, b, origin, lo, hi)


def clears_of(node: Node) -> list[Node]:
    """A `clears` node's `clear` nodes, one per zone, in order."""
    _, a, b, o, zones = node
    return [("clear", a, b, o, lo, hi) for lo, hi in zones]


def pinned_clears_of(node: Node) -> list[Node]:
    """A `clears1` node's formulas, one per zone, in order: per axis, ``v`` below the
    zone where the point is (at or) below it, above where it is above; FALSE when the
    point lies inside the zone."""
    _, v, o, zones, point = node
    out = []
    for lo, hi in zones:
        atoms = []
        for name, p, low, high in zip(v, point, lo, hi, strict=True):
            if p <= low:
                atoms.append(diff("<=", name, o, low))
            if p >= high:
                atoms.append(diff(">=", name, o, high))
        out.append(disj(atoms))
    return out


def expand_clear(node: Node) -> Node:
    """A `clear` node in and/or/diff nodes, disjuncts in the order the printer writes."""
    _, a, b, o, lo, hi = node
    sides: list[Node] = []
    for x, y, low, high in zip(a, b, lo, hi, strict=True):
        if x == y:  # the segment keeps this coordinate (the stair encoding): one atom a side
            sides += [diff("<=", x, o, low), diff(">=", x, o, high)]
        else:
            sides.append(("and", diff("<=", x, o, low), diff("<=", y, o, low)))
            sides.append(("and", diff(">=", x, o, high), diff(">=", y, o, high)))
    return ("or", *sides)


class Problem:
    """Everything a backend needs: sort, declarations, assertions and the path vertices.

    ``vertices[i][a]`` names the variable of axis ``a`` of the i-th path vertex (start
    first, goal last); a coordinate's value is that variable minus ``origin``.
    ``lengths`` names formula (6)'s length variables (none without a length limit).
    ``scale``: every constant is the scene's number times it (a real scene's numbers made
    numerals), so a coordinate is (variable - origin) / scale.
    """

    __slots__ = ("assertions", "lengths", "origin", "scale", "sort", "variables", "vertices")

    def __init__(
        self,
        sort: Sort,
        origin: str,
        variables: list[str],
        vertices: list[tuple[str, ...]],
        lengths: Sequence[str] = (),
        scale: int = 1,
    ) -> None:
        self.scale = scale
        self.sort = sort
        self.origin = origin
        self.variables = variables
        self.vertices = vertices
        self.lengths = tuple(lengths)
        self.assertions: list[tuple[str, Node]] = []

    def names(self) -> list[str]:
        """The variables a model must give for the path: the origin, then each vertex's
        (once each: the stair encoding's vertices share names)."""
        return list(dict.fromkeys([self.origin, *(v for vertex in self.vertices for v in vertex)]))


_CONNECTIVES = frozenset(("and", "or", "not", "=>"))


def is_linear(node: Node) -> bool:
    """True when some atom below `node` is a general linear atom."""
    tag = node[0]
    if tag == "lin":
        return True
    if tag in _CONNECTIVES:
        children = node[1:]
    else:
        return False
    return any(child[0] != "diff" and is_linear(child) for child in children)


def logic_of(problem: Problem) -> str:
    """QF_IDL/QF_RDL when every atom is a difference atom, else QF_LIA/QF_LRA."""
    linear = any(is_linear(node) for _, node in problem.assertions)
    if problem.sort == "Int":
        return "QF_LIA" if linear else "QF_IDL"
    return "QF_LRA" if linear else "QF_RDL"
