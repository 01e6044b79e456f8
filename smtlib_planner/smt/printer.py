"""Formula -> SMT-LIB2 text, built directly (no generic printer), streamed as it is built.

The printer is a table with one entry per node kind plus one function for constants.
`check.check_text` re-reads the emitted text and holds it to the letter of its logic.
"""

from __future__ import annotations

import bisect
from collections.abc import Callable, Iterable, Iterator, Sequence
from fractions import Fraction
from typing import Any, NamedTuple

from ..numbers import Num
from .formula import Node, Problem, logic_of

Write = Callable[[str], object]
CHUNK = 512


def const(c: Num) -> str:
    """A constant as SMT-LIB writes it: 5, (- 5), (/ 7 2), (/ (- 7) 2)."""
    if isinstance(c, Fraction) and c.denominator != 1:
        num = str(c.numerator) if c.numerator >= 0 else f"(- {-c.numerator})"
        return f"(/ {num} {c.denominator})"
    c = int(c)
    return str(c) if c >= 0 else f"(- {-c})"


def _sum(terms: list[tuple[Num, str]]) -> str:
    parts = [v if k == 1 else f"(* {const(k)} {v})" for k, v in terms]
    if not parts:
        return "0"
    return parts[0] if len(parts) == 1 else f"(+ {' '.join(parts)})"


ZoneText = tuple[tuple[bool, ...], tuple[str, ...]]  # a zone's pattern of zero bounds, its constants
Pattern = tuple[tuple[int, int, bool], ...]  # a zone's sides kept: (axis, 0 below / 1 above, bound is 0)
SMALL_TABLE = 6000  # zones up to which a table is read without numpy (its import: 0.07 s)
MEMO_LIMIT = 1 << 20  # texts held by the memo before it is cleared (~80 MB at most)


class Printer:
    """Prints nodes; atoms shared between assertions are printed once.

    The memo is keyed by id(), the cheapest key; `pins` holds every memoised node so no
    id can be reused by a new node while its entry exists (a streamed formula drops its
    nodes as it goes).  `trim` bounds the memo: forgetting only costs reprinting.
    """

    def __init__(self) -> None:
        self.memo: dict[int, str] = {}
        self.zone_texts: dict[tuple[int, int], ZoneText] = {}
        self.zone_tables: dict[int, tuple[tuple[str, ...], dict[int, ZoneText]]] = {}
        self.pinned_tables: dict[tuple[int, tuple[Num, ...]], list[tuple[Pattern, tuple[str, ...]]]] = {}
        self.templates: dict[tuple[tuple[str, ...], tuple[str, ...], tuple[bool, ...]], str] = {}
        self.bound_texts: dict[int, tuple[list[str], bool]] = {}
        self.pins: list[object] = []
        self.held = 0  # texts in memo and zone_texts
        self.linear = False  # whether a general linear atom was printed
        self.consts: dict[Num, str] = {}
        self.table: dict[str, Callable[[Node], str]] = {
            "diff": self._diff,
            "lin": self._lin,
            "and": self._nary,
            "or": self._nary,
            "not": self._nary,
            "=>": self._nary,
            "bool": lambda n: str(n[1]),
            "clear": self._clear,
            "clears": self._clears,
            "clears1": self._clears,
            "true": lambda n: "true",
            "false": lambda n: "false",
        }

    def __call__(self, node: Node) -> str:
        return self.table[node[0]](node)

    def _const(self, c: Num) -> str:
        k = self.consts.get(c)
        if k is None:
            k = self.consts[c] = const(c)
        return k

    def _atom(self, n: Node) -> str:
        _, op, x, y, c = n
        if c == 0:
            return f"({op} {x} {y})"
        return f"({op} (- {x} {y}) {self._const(c)})"

    def _diff(self, n: Node) -> str:
        text = self.memo[id(n)] = self._atom(n)
        self.pins.append(n)
        self.held += 1
        return text

    def trim(self) -> None:
        if self.held > MEMO_LIMIT:
            self.memo.clear()
            self.zone_texts.clear()
            self.zone_tables.clear()
            self.pinned_tables.clear()
            self.bound_texts.clear()
            self.pins.clear()
            self.held = 0

    def _clear(self, n: Node) -> str:
        """Formula (5): one %-template per segment (and pattern of zero bounds, which
        print as (op x o)), filled with one tuple of constants per zone."""
        _, a, b, o, lo, hi = n
        zone = self.zone_texts.get((id(lo), id(hi)))
        if zone is None:
            zone = self.zone_texts[(id(lo), id(hi))] = self._zone(lo, hi)
            self.pins.append((lo, hi))
            self.held += 1
        zeros, consts = zone
        return self._template(a, b, o, zeros) % consts

    def _zone(self, lo: tuple[Num, ...], hi: tuple[Num, ...]) -> tuple[tuple[bool, ...], tuple[str, ...]]:
        """A zone's pattern of zero bounds and its constants, each twice (both ends)."""
        bounds = [c for low, high in zip(lo, hi, strict=True) for c in (low, high)]
        zeros = tuple(c == 0 for c in bounds)
        consts = tuple(k for c in bounds if c != 0 for k in (self._const(c),) * 2)
        return zeros, consts

    def _template(self, a: tuple[str, ...], b: tuple[str, ...], o: str, zeros: tuple[bool, ...]) -> str:
        template = self.templates.get((a, b, zeros))
        if template is None:
            sides = [(x, y, op) for x, y in zip(a, b, strict=True) for op in ("<=", ">=")]
            # one variable at both ends (the stair encoding): one atom, `%.0s` skips the
            # constant's second copy, so the zone's constants are the same either way
            parts = [
                (f"({op} {x} {o})" if zero else f"({op} (- {x} {o}) %s%.0s)")
                if x == y
                else f"(and ({op} {x} {o}) ({op} {y} {o}))"
                if zero
                else f"(and ({op} (- {x} {o}) %s) ({op} (- {y} {o}) %s))"
                for (x, y, op), zero in zip(sides, zeros, strict=True)
            ]
            template = self.templates[(a, b, zeros)] = "(or " + " ".join(parts) + ")"
        return template

    def clear_lines(self, n: Node, prefix: str = "", suffix: str = "") -> list[str]:
        """A `clears` (or `clears1`) node as one text per zone, each `prefix` + formula (5)
        + `suffix` (`clear_pieces` is the fast way to many lines)."""
        return [line for line, _ in self.clear_pieces(n, prefix, suffix, 1)]

    def clear_pieces(self, n: Node, prefix: str, suffix: str, per: int) -> Iterator[tuple[str, int]]:
        """A `clears` (or `clears1`) node's texts, `per` zones' lines (joined by newlines)
        at a time, with their count.  A zone table's constants are formatted once, into
        one flat tuple: `per` lines take a single `%` on a template repeated `per` times,
        no Python work per zone, except for the zones with a face at 0 (their own
        templates; `benchmarks/suite/bench_emit.py` times it)."""
        if n[0] == "clears1":
            yield from _joined(self._pinned_lines(n, prefix, suffix), per)
            return
        _, a, b, o, zones = n
        table = self.zone_tables.get(id(zones))
        if table is None:
            table = self.zone_tables[id(zones)] = self._clear_table(zones)
            self.pins.append(zones)
            self.held += len(zones)
        flat, special = table
        line = prefix + self._template(a, b, o, (False,) * (2 * len(a))) + suffix
        width = 4 * len(a)  # constants per line: both bounds per axis, each twice
        count = len(flat) // width
        block = "\n".join([line] * per)
        # `per` lines take one `%` on the template repeated; a zone with a bound at 0
        # prints by its own template, and the runs between such zones one `%` each
        templates: dict[tuple[bool, ...], str] = {}
        marks = sorted(special)
        for at in range(0, count, per):
            end = min(at + per, count)
            parts = []
            i = at
            for j in marks[bisect.bisect_left(marks, at) : bisect.bisect_left(marks, end)]:
                if j > i:
                    parts.append("\n".join([line] * (j - i)) % flat[i * width : j * width])
                zeros, consts = special[j]
                template = templates.get(zeros)
                if template is None:
                    template = templates[zeros] = prefix + self._template(a, b, o, zeros) + suffix
                parts.append(template % consts)
                i = j + 1
            if end > i:
                run = "\n".join([line] * (end - i)) if end - i < per else block
                parts.append(run % flat[i * width : end * width])
            yield "\n".join(parts), end - at

    def _clear_table(
        self, zones: Sequence[tuple[tuple[Num, ...], tuple[Num, ...]]]
    ) -> tuple[tuple[str, ...], dict[int, ZoneText]]:
        """A zone table's constants, flat (each twice, zone after zone), and the zones
        with a bound at 0 (which prints as `(op x o)`), by position, with their pattern of
        zero bounds and constants (`_zone`)."""
        texts, zero = self._bound_texts(zones)
        doubled: list[str] = [""] * (2 * len(texts))
        doubled[::2] = texts
        doubled[1::2] = texts
        special = {}
        if zero:
            special = {i: self._zone(lo, hi) for i, (lo, hi) in enumerate(zones) if 0 in lo or 0 in hi}
        return tuple(doubled), special

    def _bound_texts(
        self, zones: Sequence[tuple[tuple[Num, ...], tuple[Num, ...]]]
    ) -> tuple[list[str], bool]:
        """Every zone's bounds as text (lo x, hi x, lo y, ...), and whether one is 0;
        kept per table for the segments at the start and the goal too."""
        found = self.bound_texts.get(id(zones))
        if found is None:
            bounds = [c for lo, hi in zones for low, high in zip(lo, hi, strict=True) for c in (low, high)]
            const = self._const
            found = self.bound_texts[id(zones)] = ([const(c) for c in bounds], 0 in bounds)
            self.pins.append(zones)
        return found

    def _pinned_table(
        self, zones: Sequence[tuple[tuple[Num, ...], tuple[Num, ...]]], point: tuple[Num, ...]
    ) -> list[tuple[Pattern, tuple[str, ...]]]:
        """Per zone, its pattern for `point` (the sides of the zone the point is on, each
        with whether its bound is 0) and the constants it keeps (`_pinned_small`); many
        zones by numpy, each zone's pattern a number."""
        texts, zero = self._bound_texts(zones)
        if zero or len(zones) <= SMALL_TABLE:
            return _pinned_small(texts, zones, point)
        import numpy as np

        dim = len(point)
        values: list[Num] = [*point, *(c for zone in zones for side in zone for c in side)]
        big = max(values) >= 1 << 62 or min(values) <= -(1 << 62)
        table: Any = np.array(zones, dtype=object if big else np.int64)  # (zones, lo/hi, axis)
        at = np.array(point, dtype=table.dtype)
        weights = np.array([1 << (2 * k) for k in range(dim)], dtype=np.int64)
        codes = ((at <= table[:, 0, :]) * weights).sum(axis=1) + ((at >= table[:, 1, :]) * 2 * weights).sum(
            axis=1
        )
        sides: dict[int, tuple[Pattern, tuple[int, ...]]] = {}
        for code in {int(c) for c in np.unique(codes)}:
            kept = tuple(
                (k, side, False) for k in range(dim) for side in (0, 1) if code >> (2 * k + side) & 1
            )
            sides[code] = (kept, tuple(2 * k + side for k, side, _ in kept))
        width = 2 * dim
        out = []
        for i, code in enumerate(codes.tolist()):
            kept, picks = sides[code]
            base = width * i
            out.append((kept, tuple([texts[base + j] for j in picks])))
        return out

    def _pinned_lines(self, n: Node, prefix: str, suffix: str) -> list[str]:
        """`clears1`: per zone, the sides of it the known point is on (its pattern), each
        an atom on the free vertex: one template per pattern, the text that `formula.
        pinned_clears_of` builds and `_nary` / `_atom` print."""
        _, v, o, zones, point = n
        key = (id(zones), point)
        patterns = self.pinned_tables.get(key)
        if patterns is None:
            patterns = self.pinned_tables[key] = self._pinned_table(zones, point)
            self.pins.append(zones)
            self.held += len(zones)
        templates: dict[Pattern, str] = {}
        out = []
        for kept, consts in patterns:
            if kept not in templates:
                atoms = [
                    f"({'<=' if side == 0 else '>='} {v[k]} {o})"
                    if zero
                    else f"({'<=' if side == 0 else '>='} (- {v[k]} {o}) %s)"
                    for k, side, zero in kept
                ]
                body = "(or " + " ".join(atoms) + ")" if len(atoms) > 1 else atoms[0] if atoms else "false"
                templates[kept] = prefix + body + suffix
            out.append(templates[kept] % consts)
        return out

    def _clears(self, n: Node) -> str:
        return "(and " + " ".join(self.clear_lines(n)) + ")"

    def _lin(self, n: Node) -> str:
        _, op, terms, c = n
        self.linear = True
        left = [(k, v) for k, v in terms if k > 0]
        right = [(-k, v) for k, v in terms if k < 0]
        rhs = _sum(right)
        if c != 0:
            rhs = const(c) if not right else f"(+ {rhs} {const(c)})"
        return f"({op} {_sum(left)} {rhs})"

    def _nary(self, n: Node) -> str:
        get, table = self.memo.get, self.table
        return f"({n[0]} {' '.join([get(id(a)) or table[a[0]](a) for a in n[1:]])})"


def _pinned_small(
    texts: list[str], zones: Sequence[tuple[tuple[Num, ...], tuple[Num, ...]]], point: tuple[Num, ...]
) -> list[tuple[Pattern, tuple[str, ...]]]:
    """Per zone, the sides of it that `point` is on, (axis, 0 below / 1 above, bound is
    0), in axis order, and each kept side's constant, taken from the table's `texts` (lo x,
    hi x, lo y, ... zone after zone); a bound at 0 keeps none (it prints as `(op x o)`)."""
    out = []
    axes = [(k, c, 2 * k, (k, 0, False), (k, 1, False)) for k, c in enumerate(point)]
    base = 0
    for lo, hi in zones:
        kept = []
        consts = []
        for k, c, at, below, above in axes:
            low = lo[k]
            if c <= low:
                if low == 0:
                    kept.append((k, 0, True))
                else:
                    kept.append(below)
                    consts.append(texts[base + at])
            high = hi[k]
            if c >= high:
                if high == 0:
                    kept.append((k, 1, True))
                else:
                    kept.append(above)
                    consts.append(texts[base + at + 1])
        out.append((tuple(kept), tuple(consts)))
        base += 2 * len(axes)
    return out


def _joined(lines: list[str], per: int) -> Iterator[tuple[str, int]]:
    """`lines` `per` at a time, joined by newlines, with their count."""
    for at in range(0, len(lines), per):
        part = lines[at : at + per]
        yield "\n".join(part), len(part)


# Formulas (1), (2), (2b) and (3) depend only on N, the space and the variable names, so
# many scenes share them (all of a Table I row): a caller that prints many scripts (the
# benchmark harness) passes one `Shapes` memo, keyed by value, to keep their lines across
# scripts; a single call keeps none.  They hold no linear atoms, so the printer's `linear`
# flag needs nothing of them.
SHAPE_LABELS = frozenset(("1", "2", "2b", "3"))
SHAPE_LIMIT = 1 << 14
Shapes = dict[Node, str]


def write_problem(
    problem: Problem,
    header: Iterable[str],
    write: Write,
    logic: str | None = None,
    assertions: Iterable[tuple[str, Node]] | None = None,
    chunk_size: int = CHUNK,
    ending: bool = True,
    benchmark: BenchmarkInfo | None = None,
    shapes: Shapes | None = None,
) -> str:
    """Stream the whole script to `write`; returns the logic it declared (`shapes`: the
    caller's memo of shape formulas' lines, see `SHAPE_LABELS`).

    With `benchmark`, the script is an SMT-LIB benchmark file: the library's header in its
    order, no options, no `get-value`, `(exit)` last.

    With `assertions` (an iterator from `encode.encode_stream`) the formula is printed as
    it is built, under the given `logic`, which is then checked against the atoms printed.
    `write` is called once per `chunk_size` assertions.  Without `ending` the script
    stops before its (check-sat): the base of incremental questions (`question`).
    """
    if assertions is None:
        assertions = problem.assertions
        logic = logic or logic_of(problem)
    elif logic is None:
        raise ValueError("a streamed formula needs its logic declared up front")
    if benchmark is not None:  # the library's header first, the comments after it
        head = _head(problem, header, logic, [], _benchmark_head(benchmark, logic))
    else:
        head = _head(problem, header, logic, _options(logic))
    write("\n".join(head) + "\n")
    printer = Printer()
    chunk = _assert_lines(assertions, printer, write, chunk_size, shapes)
    if ending:
        chunk.append("(check-sat)")
        chunk.append(get_value(problem.names()) if benchmark is None else "(exit)")
    write("\n".join(chunk) + "\n")
    if printer.linear != (logic in ("QF_LIA", "QF_LRA")):
        raise AssertionError(
            f"declared {logic} but printed {'linear' if printer.linear else 'difference'} atoms"
        )
    return logic


class BenchmarkInfo(NamedTuple):
    """What an SMT-LIB benchmark file says of itself (the library's submission rules)."""

    status: str  # sat, unsat or unknown; "" in an incremental file (a status per check)
    category: str  # crafted, random or industrial
    source: tuple[str, ...]  # the :source text, line by line
    license: str = "https://creativecommons.org/licenses/by/4.0/"


def _options(logic: str) -> list[str]:
    """A script's first commands: models on (yices wants it before the logic), the logic."""
    return ["(set-option :produce-models true)", f"(set-logic {logic})"]


def _benchmark_head(info: BenchmarkInfo, logic: str) -> list[str]:
    """A benchmark file's first commands, in the order the library requires."""
    from ..text import printable

    # one ASCII line each (a name's newline or ESC escaped), no | or \ (a quoted symbol's ends)
    lines = (printable(line, ascii_only=True).replace("|", "/").replace("\\", "/") for line in info.source)
    source = "\n".join(lines)
    return [
        "(set-info :smt-lib-version 2.6)",
        f"(set-logic {logic})",
        f"(set-info :source |\n{source}\n|)",
        f'(set-info :license "{info.license}")',
        f'(set-info :category "{info.category}")',
        *([f"(set-info :status {info.status})"] if info.status else []),  # else one per check
    ]


def _head(
    problem: Problem, header: Iterable[str], logic: str, commands: list[str], first: Sequence[str] = ()
) -> list[str]:
    """`first` (a benchmark's header), comments, the first commands, the declarations."""
    head = [*first, *(f"; {_comment(line)}" for line in header)]
    head.append(f"; logic {logic}: every atom is {ATOM_KIND[logic]}")
    head.extend(commands)
    head.extend(f"(declare-fun {v} () {problem.sort})" for v in problem.variables)
    return head


def _assert_lines(
    assertions: Iterable[tuple[str, Node]],
    printer: Printer,
    write: Write,
    chunk_size: int,
    lines: Shapes | None,
) -> list[str]:
    """Print the assertions, `chunk_size` lines per `write`; returns the lines not yet written."""
    chunk: list[str] = []
    label = None
    for lab, node in assertions:
        if lab != label:
            chunk.append(f"; formula ({lab})")
            label = lab
        guard = guarded(printer, node)
        if guard is not None:  # a line per zone, `chunk_size` lines a write
            if chunk:
                write("\n".join(chunk) + "\n")
                chunk = []
            table, prefix, suffix = guard
            for piece, _ in printer.clear_pieces(table, "(assert " + prefix, suffix + ")", chunk_size):
                write(piece + "\n")
            printer.trim()
            continue
        if lines is not None and lab in SHAPE_LABELS:  # the same text in every scene of its shape
            line = lines.get(node)
            if line is None:
                if len(lines) > SHAPE_LIMIT:
                    lines.clear()
                line = lines[node] = f"(assert {Printer()(node)})"
            chunk.append(line)
        else:
            chunk.append(f"(assert {printer(node)})")
        if len(chunk) >= chunk_size:
            write("\n".join(chunk) + "\n")
            chunk = []
            printer.trim()
    return chunk


def get_value(names: Sequence[str]) -> str:
    return f"(get-value ({' '.join(names)}))"


def question(bools: Sequence[str], nodes: Sequence[Node], assume: Sequence[str]) -> str:
    """Declare the Boolean variables `bools`, assert `nodes`, check under `assume`."""
    printer = Printer()
    lines = [f"(declare-fun {b} () Bool)" for b in bools]
    lines += assert_lines(printer, nodes)
    lines.append(check_sat(assume))
    return "\n".join(lines) + "\n"


def assert_lines(printer: Printer, nodes: Sequence[Node]) -> list[str]:
    """One `(assert ...)` per node, and per zone of a zone table (`clears`, `clears1`), as
    a whole script prints them: a solver searches as it would on the script."""
    lines: list[str] = []
    for node in nodes:
        guard = guarded(printer, node)
        if guard is not None:
            table, prefix, suffix = guard
            lines += printer.clear_lines(table, "(assert " + prefix, suffix + ")")
        else:
            lines.append(f"(assert {printer(node)})")
    return lines


def check_sat(assume: Sequence[str]) -> str:
    """`(check-sat-assuming (...))`, or `(check-sat)` without assumptions (cvc4 1.8 and
    cvc5 1.0 reject an empty list, which the standard allows)."""
    return f"(check-sat-assuming ({' '.join(assume)}))" if assume else "(check-sat)"


def incremental_checks(
    bools: Sequence[str], nodes: Sequence[Node], checks: Sequence[tuple[Sequence[str], str]]
) -> str:
    """An incremental benchmark's tail: declare `bools`, assert `nodes`, then each check
    in a scope of its own, as the library's incremental benchmarks have them and SMT-COMP's
    scrambler reads them: `(push 1)`, its literals asserted, its `(set-info :status ...)`,
    `(check-sat)`, `(pop 1)`; then `(exit)`."""
    printer = Printer()
    lines = [f"(declare-fun {b} () Bool)" for b in bools]
    lines += assert_lines(printer, nodes)
    for assume, status in checks:
        lines += [
            "(push 1)",
            *(f"(assert {a})" for a in assume),
            f"(set-info :status {status})",
            "(check-sat)",
        ]
        lines.append("(pop 1)")
    lines.append("(exit)")
    return "\n".join(lines) + "\n"


def guarded(printer: Printer, node: Node) -> tuple[Node, str, str] | None:
    """A zone table's node as (table, prefix, suffix) of its lines: a `clears` or
    `clears1` node as it is, or ``(or g1 ... gk TABLE)`` (a zone table under the
    literals of a turning robot's pose, `smt.turning`) with each line ``(or g1 ... gk
    LINE)``, which is the same formula; None for any other node."""
    tag = node[0]
    if tag in ("clears", "clears1"):
        return node, "", ""
    if tag == "or" and len(node) > 2 and node[-1][0] in ("clears", "clears1"):
        return node[-1], "(or " + " ".join([printer(g) for g in node[1:-1]]) + " ", ")"
    return None


def conjunction(problem: Problem, per: int | None = None) -> list[str]:
    """Every assertion as terms that solvers reading terms parse: one (and ...) when
    `per` is None, else terms of at most `per` assertions or zones' formula (5) each, so
    a caller can stop between two."""
    printer = Printer()
    if per is None:
        return ["(and " + " ".join([printer(node) for _, node in problem.assertions]) + ")"]
    parts: list[str] = []
    small: list[str] = []
    for _, node in problem.assertions:
        guard = guarded(printer, node)
        if guard is not None:  # a zone table: `per` zones a term
            table, prefix, suffix = guard
            parts += ["(and " + text + ")" for text, _ in printer.clear_pieces(table, prefix, suffix, per)]
        else:
            small.append(printer(node))
    parts += ["(and " + " ".join(small[i : i + per]) + ")" for i in range(0, len(small), per)]
    return parts or ["true"]


def _comment(line: str) -> str:
    """One ASCII comment line, whatever a scene name contains."""
    from ..text import printable

    return printable(line, ascii_only=True)


ATOM_KIND = {
    "QF_IDL": "a difference atom over Int",
    "QF_RDL": "a difference atom over Real",
    "QF_LIA": "linear over Int",
    "QF_LRA": "linear over Real",
}
