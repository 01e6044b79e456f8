"""Scene -> formula: the paper's formulas (1)-(6) for N axis-parallel segments.

Three encodings give the same answers:

- ``shared`` (default): N+1 path vertices per axis; segment i runs from vertex i-1 to
  vertex i, so the joining equalities (3) become sharing, the clearance atoms of a
  vertex are reused by both segments that meet there, and the clearance atoms of the
  start and goal (known by (4)) are folded to constants.  Formula (2b) breaks a
  symmetry: consecutive segments turn (see `EncodeOptions`).
- ``paper``: the paper's letter: a source and a destination vertex per segment, joined
  by the equalities (3).
- ``stair`` (planar scenes): the path as a staircase of N+1 slots that alternate axes,
  x first: slot j moves x when j is odd, y when it is even, so each slot has one new
  variable and shares the other with the slot before (formulas (2), (2b) and (3) are
  built in).  An N-segment path that starts along x fills slots 1..N and leaves slot
  N+1 empty; one that starts along y leaves slot 1 empty; the one extra assertion is
  "slot 1 or slot N+1 is empty".  Formula (5) for a slot along x is then ``y <= lo_y or
  y >= hi_y or both x's below lo_x or both above hi_x``: 6 atoms, not 8, and no
  equalities.  2.7-4x faster to solve on large Moving AI maps (docs/decisions.md).

Every coordinate is a variable minus the origin ``o``, so bounds against constants are
difference atoms ``(op (- x o) c)`` and the text stays in QF_IDL/QF_RDL.
"""

from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Iterator, Sequence
from fractions import Fraction
from typing import NamedTuple

from ..choices import ENCODING_CHOICES, ENCODINGS
from ..errors import UsageError
from ..numbers import Num, exact, show_point
from ..scene.model import Box, Scene, Zone
from .formula import FALSE, TRUE, Node, Problem, Sort, conj, diff, disj, lin
from .zones import zones


class Encoding(NamedTuple):
    """One encoding as data: what sets it apart, read by the layout, the shape formulas,
    formula (5) and the incremental questions, instead of tests of its name.

    `vertices`: how the script's header names its vertices; `planar_only`; `slots`: the
    stair layout (N+1 slots alternating x and y, one new variable each); `segment_ends`:
    each segment has its own source and destination, joined by formula (3); `pins_folded`:
    start and goal are vertices pinned to constants, folded into formula (5); `turns`:
    formula (2b) applies; `not_incremental`: why the incremental questions (the lazy
    strategy, incremental minimising and explaining) cannot take it (None: they can)."""

    name: str
    vertices: str
    planar_only: bool = False
    slots: bool = False
    segment_ends: bool = False
    pins_folded: bool = False
    turns: bool = False
    not_incremental: str | None = None


ENCODING = {
    "shared": Encoding(
        "shared", "i = 0..N (vertex 0 is the start, N the goal)", pins_folded=True, turns=True
    ),
    "paper": Encoding(
        "paper",
        "si / di = source / destination of segment i = 1..N",
        segment_ends=True,
        not_incremental="the paper encoding gives each segment its own source and destination "
        "(joined by formula (3)), and the incremental questions are written on shared vertices",
    ),
    "stair": Encoding(
        "stair",
        "slot j = 1..N+1 moves x (j odd, to xj) or y (j even, to yj); x0, y0 the start",
        planar_only=True,
        slots=True,
    ),
}
assert tuple(ENCODING) == ENCODINGS


def resolve_encoding(scene: Scene, name: str) -> str:
    """The encoding `name` for `scene` ("auto": stair where planar, 2.7-4x faster to solve
    on maps, BENCHMARKS.md Decisions; shared in 3D); a `UsageError` for an unknown name or
    a planar-only encoding in 3D."""
    if scene.robots and name not in ("auto", "shared"):
        raise UsageError(f"a scene with robots takes the shared encoding, not {name!r}")
    if name == "auto":
        return "stair" if scene.dim == 2 and not scene.robots else "shared"
    if name not in ENCODING:
        raise UsageError(f"encoding {name!r}: choose {', '.join(ENCODING_CHOICES)}")
    if ENCODING[name].planar_only and scene.dim != 2:
        raise UsageError(f"the {name} encoding is for planar scenes; this one is {scene.dim}D")
    return name


class EncodeOptions(NamedTuple):
    """Which encoding of the same formulas: every option gives the same answers.

    `turns`: formula (2b), shared encoding only: no two consecutive segments both move
    along one axis.  Not implied by (1)-(6), but it keeps every answer: two such segments
    merge into one that is clear (its span lies within theirs) and no longer, and an
    empty segment pads the end.  It spares the solver the many equivalent ways of
    splitting one move (see docs/decisions.md)."""

    encoding: str = "shared"  # "shared", "paper" or "stair" (see the module doc)
    turns: bool = True
    scale: int = 0  # the numbers' multiplier (`scale_of`); 0: the scene's own


SHARED = EncodeOptions()  # the default
AXES = "xyz"
ORIGIN = "o"


class VarPool:
    """Stable SMT names per (vertex, axis): ``x3`` is axis x of vertex 3 (``r1x3`` with the
    prefix ``r1``: robot 1's, `smt.fleet`).  The problem keeps them per path vertex
    (`Problem.vertices`), so decoding reads them back."""

    def __init__(self, dim: int, prefix: str = "") -> None:
        self.dim = dim
        self.prefix = prefix
        self.names: list[str] = [ORIGIN]

    def vertex(self, tag: str) -> tuple[str, ...]:
        names = tuple(f"{self.prefix}{AXES[a]}{tag}" for a in range(self.dim))
        self.names.extend(names)
        return names

    def scalar(self, name: str) -> str:
        self.names.append(self.prefix + name)
        return self.prefix + name


def _bounds(v: tuple[str, ...], space: Sequence[Num]) -> Node:
    """Formula (1) for one vertex: 0 <= v_a <= W_a."""
    parts = []
    for name, w in zip(v, space, strict=True):
        parts.append(diff(">=", name, ORIGIN, 0))
        parts.append(diff("<=", name, ORIGIN, w))
    return conj(parts)


def _pinned(v: tuple[str, ...], point: Sequence[Num]) -> Node:
    """Formula (4): a vertex equals the start or the goal."""
    return conj(diff("=", name, ORIGIN, p) for name, p in zip(v, point, strict=True))


def _same(a: tuple[str, ...], b: tuple[str, ...]) -> list[Node]:
    """Per axis, the atom "a and b agree on this coordinate"."""
    return [diff("=", x, y, 0) for x, y in zip(a, b, strict=True)]


def _one_axis(same: list[Node]) -> Node:
    """Formula (2): the segment keeps all but (at most) one coordinate (`same` per axis)."""
    if len(same) == 2:
        return disj(same)
    return disj(conj(pair) for pair in ((same[0], same[1]), (same[1], same[2]), (same[0], same[2])))


Sides = tuple[Node, ...]


def _pinned_sides(point: Sequence[Num], zone_list: list[Zone]) -> list[Sides]:
    """Per zone, whether the known point is below or above it on each axis (x below, x
    above, y below, ...): formula (5)'s atoms for that end, folded to TRUE or FALSE."""
    out = []
    for lo, hi in zone_list:
        atoms: list[Node] = []
        for k, p in enumerate(point):
            atoms.append(TRUE if p <= lo[k] else FALSE)
            atoms.append(TRUE if p >= hi[k] else FALSE)
        out.append(tuple(atoms))
    return out


def _clear_folding(sides_a: Sides, sides_b: Sides) -> Node:
    """Formula (5) when one end is pinned (start or goal): constants folded away."""
    return disj(conj(pair) for pair in zip(sides_a, sides_b, strict=True))


def _length(segs: list[Segment], lengths: list[str], limit: Num, stair: bool = False) -> list[Node]:
    """Formula (6) made linear, per axis: len{i}{a} >= |b_a - a_a| for segment i and axis a,
    and the sum of all of them <= L.

    Exact: the least sum is the path's L1 length.  One variable per segment and axis,
    rather than one per segment bounded by every axis' difference, is what makes "no
    shorter path" proofs fast: where the solver has not yet decided which axis a segment
    moves along, one variable per segment would let it count a diagonal move as its
    longest coordinate change only (50-100x slower proofs; docs/decisions.md).
    """
    out = []
    names = iter(lengths)
    for j, (a, b) in enumerate(segs, 1):
        # stair: one variable per slot, for the axis it moves along (the other keeps its name)
        pairs = [(a[moving(j)], b[moving(j)])] if stair else zip(a, b, strict=True)
        for x, y in pairs:
            ell = next(names)
            out.append(lin("<=", ((1, y), (-1, x), (-1, ell)), 0))
            out.append(lin("<=", ((1, x), (-1, y), (-1, ell)), 0))
    out.append(lin("<=", tuple((1, ell) for ell in lengths), limit))
    return out


Segment = tuple[tuple[str, ...], tuple[str, ...]]


def _layout(scene: Scene, encoding: str, scale: int = 1, prefix: str = "") -> tuple[Problem, list[Segment]]:
    """The declarations: every variable, the path vertices, the segments' end points."""
    if encoding not in ENCODINGS:
        raise ValueError(f"unknown encoding {encoding!r}")
    if ENCODING[encoding].slots:
        return _stair_layout(scene, scale, prefix)
    pool = VarPool(scene.dim, prefix)
    n = scene.segments
    if not ENCODING[encoding].segment_ends:
        verts = [pool.vertex(str(i)) for i in range(n + 1)]
        segs = list(itertools.pairwise(verts))
    else:
        segs = [(pool.vertex(f"s{i}"), pool.vertex(f"d{i}")) for i in range(1, n + 1)]
        verts = [segs[0][0]] + [b for _, b in segs]
    lengths = []
    if scene.max_length is not None:
        lengths = [pool.scalar(f"len{i}{axis}") for i in range(1, n + 1) for axis in AXES[: scene.dim]]
    sort: Sort = "Int" if scene.domain == "int" else "Real"
    return Problem(sort, ORIGIN, pool.names, verts, lengths, scale), segs


def moving(j: int) -> int:
    """The axis slot j of the stair encoding moves along: x (0) for odd j, y (1) for even."""
    return (j + 1) % 2


def stair_vertices(n: int, prefix: str = "") -> list[tuple[str, ...]]:
    """The stair encoding's N+2 vertex names (N+1 slots): vertex 0 is (x0, y0), slot j
    names x anew when j is odd and y when it is even, and keeps the other's name."""
    verts: list[tuple[str, ...]] = [(f"{prefix}x0", f"{prefix}y0")]
    for j in range(1, n + 2):
        x, y = verts[-1]
        verts.append((f"{prefix}x{j}", y) if j % 2 else (x, f"{prefix}y{j}"))
    return verts


def _stair_layout(scene: Scene, scale: int, prefix: str = "") -> tuple[Problem, list[Segment]]:
    """The stair encoding's vertices: vertex 0 is (x0, y0), slot j replaces the x name
    (odd j) or the y name (even j) of vertex j-1 by x{j} or y{j}; N+1 slots."""
    if scene.dim != 2:
        raise ValueError(f"the stair encoding is for planar scenes, not {scene.dim}D ones")
    verts = stair_vertices(scene.segments, prefix)
    names = [ORIGIN, f"{prefix}x0", f"{prefix}y0"] + [v[moving(j)] for j, v in enumerate(verts) if j]
    lengths = [f"{prefix}len{j}" for j in range(1, len(verts))] if scene.max_length is not None else []
    sort: Sort = "Int" if scene.domain == "int" else "Real"
    problem = Problem(sort, ORIGIN, names + lengths, verts, lengths, scale)
    return problem, list(itertools.pairwise(verts))


def _stair_shape(segs: tuple[Segment, ...], space: tuple[Num, ...]) -> list[tuple[str, Node]]:
    """Formula (1) once per variable, and "slot 1 or slot N+1 is empty" (what is left of
    (2) and (2b): the slots alternate by construction)."""
    out: list[tuple[str, Node]] = [("1", _bounds(segs[0][0], space))]
    for j, (_, b) in enumerate(segs, 1):
        out.append(("1", _bounds((b[moving(j)],), (space[moving(j)],))))
    (a1, b1), (an, bn) = segs[0], segs[-1]
    last = moving(len(segs))
    out.append(("2", disj([diff("=", a1[0], b1[0], 0), diff("=", an[last], bn[last], 0)])))
    return out


def empty_slots(problem: Problem, encoding: str) -> list[Node]:
    """Per k = 1..N, what "segments k.. are not used" adds to "segments k+1.. are not":
    ``act_e{k}`` implies it, so "at most s segments" assumes act_e{s+1..N}.  Shared and
    paper: vertex k equals vertex k-1.  Stair: slot k+1 is empty, and slot 1 or slot k
    is (an s-segment path fills slots 1..s or 2..s+1)."""
    vertices = problem.vertices
    if not ENCODING[encoding].slots:
        return [
            conj(diff("=", a, b, 0) for a, b in zip(vertices[k], vertices[k - 1], strict=True))
            for k in range(1, len(vertices))
        ]

    def empty(j: int) -> Node:
        return diff("=", vertices[j][moving(j)], vertices[j - 1][moving(j)], 0)

    return [conj([empty(k + 1), disj([empty(1), empty(k)])]) for k in range(1, len(vertices) - 1)]


@functools.lru_cache(maxsize=64)
def _shape(
    encoding: str, segs: tuple[Segment, ...], space: tuple[Num, ...], turns: bool
) -> tuple[tuple[str, Node], ...]:
    """Formulas (1), (2), (2b) and (3): they depend on N, the space and the names only,
    so scenes of one shape (a Table I row) share them, built once."""
    out: list[tuple[str, Node]] = []
    spec = ENCODING[encoding]
    ends = [v for seg in segs for v in seg] if spec.segment_ends else [segs[0][0]] + [b for _, b in segs]
    out.extend(("1", _bounds(v, space)) for v in ends)
    same = [_same(a, b) for a, b in segs]
    out.extend(("2", _one_axis(agree)) for agree in same)
    if spec.turns and turns:
        for first, then in itertools.pairwise(same):
            out.extend(("2b", disj([first[axis], then[axis]])) for axis in range(len(space)))
    if spec.segment_ends:
        for (_, prev_end), (start, _) in itertools.pairwise(segs):
            out.append(("3", conj(diff("=", x, y, 0) for x, y in zip(start, prev_end, strict=True))))
    return tuple(out)


def _assertions(
    scene: Scene, options: EncodeOptions, problem: Problem, segs: list[Segment]
) -> Iterator[tuple[str, Node]]:
    """Formulas (1)-(6), labelled by formula, in the order they are printed."""
    encoding = options.encoding
    spec = ENCODING[encoding]
    if spec.slots:
        yield from _stair_shape(tuple(segs), tuple(scene.space))
    else:
        yield from _shape(encoding, tuple(segs), tuple(scene.space), options.turns)
    yield "4", _pinned(segs[0][0], scene.start)
    yield "4", _pinned(segs[-1][1], scene.goal)
    zone_list = zones(scene)
    if spec.slots:  # the pins propagate at once: no folding needed
        table = tuple(zone_list)
        yield from (("5", ("clears", a, b, ORIGIN, table)) for a, b in (segs if table else ()))
        if scene.max_length is not None:
            yield from (("6", node) for node in _length(segs, list(problem.lengths), scene.max_length, True))
        return
    # Shared: the start and goal vertices are constants (formula (4)); their clearance
    # atoms are folded, which halves the first and last segments' formulas.
    known = {segs[0][0]: scene.start, segs[-1][1]: scene.goal} if spec.pins_folded else {}
    table = tuple(zone_list)
    for a, b in segs if table else ():
        if a in known and b in known:  # one segment from start to goal: constants only
            for za, zb in zip(
                _pinned_sides(known[a], zone_list), _pinned_sides(known[b], zone_list), strict=True
            ):
                yield "5", _clear_folding(za, zb)
        elif a in known or b in known:  # one node for all zones (formula.pinned_clears_of)
            point, free = (known[a], b) if a in known else (known[b], a)
            yield "5", ("clears1", free, ORIGIN, table, tuple(point))
        else:  # one node for all zones (formula.clears_of)
            yield "5", ("clears", a, b, ORIGIN, table)
    if scene.max_length is not None:
        for node in _length(segs, list(problem.lengths), scene.max_length):
            yield "6", node


def scale_of(scene: Scene) -> int:
    """What every number of `scene` is multiplied by in the formula so that each constant
    is a numeral (QF_RDL's core language has no `/`): the common denominator of all its
    numbers, the length limit included; 1 for an int scene."""
    limit = [Fraction(v).denominator for v in (scene.max_length, scene.max_makespan) if v is not None]
    return math.lcm(scene.denominator(), *limit)


def scaled(scene: Scene, k: int) -> Scene:
    """`scene` with every number multiplied by `k` (exactly: ints when whole)."""
    if k == 1:
        return scene

    made: dict[int, tuple[Num, Num]] = {}  # id -> (the number, scaled): an import's boxes share numbers

    def one(v: Num) -> Num:
        known = made.get(id(v))
        if known is None or known[0] is not v:
            known = made[id(v)] = (v, exact(Fraction(v) * k))
        return known[1]

    def up(point: tuple[Num, ...]) -> tuple[Num, ...]:
        return tuple(map(one, point))

    boxes = tuple(box._replace(lo=up(box.lo), hi=up(box.hi)) for box in scene.obstacles)
    limit = None if scene.max_length is None else exact(Fraction(scene.max_length) * k)
    return scene._replace(
        space=up(scene.space),
        start=up(scene.start),
        goal=up(scene.goal),
        obstacles=boxes,
        clearance=exact(Fraction(scene.clearance) * k),
        max_length=limit,
    )


def encode(scene: Scene, options: EncodeOptions = SHARED, prefix: str = "") -> Problem:
    """Build the formula of `scene` with its N, d and optional L (its numbers scaled to
    integers, `scale_of`; `Problem.scale` says by what); `prefix` starts each variable's
    name but the origin's (`VarPool`).  A scene with robots: `smt.fleet.encode_fleet`
    (`compile.build` and `compile.stream` choose)."""
    k = options.scale or scale_of(scene)
    problem, segs = _layout(scene, options.encoding, k, prefix)
    problem.assertions.extend(_assertions(scaled(scene, k), options, problem, segs))
    return problem


def zone_assertions(
    scene: Scene, boxes: Sequence[Box], options: EncodeOptions, prefix: str = ""
) -> list[Node]:
    """Formula (5) for `boxes` alone, on the variables of `encode(scene, options, prefix)`
    (with `options.scale` the scale of the scene they come from): what the lazy strategy
    adds to a formula first built without them."""
    k = options.scale or scale_of(scene)
    problem, segs = _layout(scene, options.encoding, k, prefix)
    part = scaled(scene._replace(obstacles=tuple(boxes), max_length=None), k)
    return [node for label, node in _assertions(part, options, problem, segs) if label == "5"]


def encode_stream(
    scene: Scene, options: EncodeOptions = SHARED, keep: bool = True
) -> tuple[Problem, Iterator[tuple[str, Node]]]:
    """The problem's declarations now and its assertions as they are built, so a printer
    can send text to a solver before the encoding is done.  With `keep` each assertion
    is also stored: once the iterator is exhausted the problem is complete."""
    k = options.scale or scale_of(scene)
    problem, segs = _layout(scene, options.encoding, k)
    assertions = _assertions(scaled(scene, k), options, problem, segs)
    if not keep:
        return problem, assertions

    def kept() -> Iterator[tuple[str, Node]]:
        store = problem.assertions.append
        for item in assertions:
            store(item)
            yield item

    return problem, kept()


def declared_logic(scene: Scene) -> str:
    """The logic `encode` produces: linear atoms exactly when a length limit is given.

    Used to print a streamed script's header before the formula exists; the streaming
    code checks it against `formula.logic_of` once the formula is complete.  With robots
    the speed limit (a time against a distance) is a linear atom: QF_LIA / QF_LRA."""
    if scene.robots:
        return "QF_LIA" if scene.domain == "int" else "QF_LRA"
    if scene.domain == "int":
        return "QF_IDL" if scene.max_length is None else "QF_LIA"
    return "QF_RDL" if scene.max_length is None else "QF_LRA"


def describe(scene: Scene, options: EncodeOptions) -> list[str]:
    """Header lines: what the scene is and what each variable means."""
    encoding = options.encoding
    axes = ", ".join(AXES[: scene.dim])
    vertex = ENCODING[encoding].vertices
    lines = [
        f"scene: {scene.name or '(unnamed)'} from {scene.source}",
        f"space {show_point(scene.space)}, start {show_point(scene.start)}, goal {show_point(scene.goal)}, "
        f"{len(scene.obstacles)} obstacles, domain {scene.domain}",
        f"N = {scene.segments} segments, clearance d = {scene.clearance}, "
        f"max_length L = {scene.max_length if scene.max_length is not None else 'none'}, "
        f"encoding {encoding}",
        f"variables: {axes} + vertex tag ({vertex}); coordinate = variable - {ORIGIN}",
        f"{ORIGIN} is the origin, so bounds are difference atoms (op (- v {ORIGIN}) c)",
    ]
    if scene.max_length is not None:
        lines.append("lenia >= |change of axis a along segment i|, sum of them <= L (formula (6), linear)")
    k = options.scale or scale_of(scene)
    if k != 1:
        lines.append(
            f"scale {k}: every constant is the scene's number x {k} (numerals only); coordinate = value / {k}"
        )
    return lines
