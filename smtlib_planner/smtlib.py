"""Formula -> SMT-LIB2 text, built directly; and a strict checker of that text.

The printer is a table with one entry per node kind plus one function for constants.
`check_text` re-reads emitted text and holds it to the letter of its declared logic
(the SMT-LIB logic definitions), independently of the printer.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from fractions import Fraction

from .formula import Node, Num, Problem, logic_of
from .sexpr import SExpr, is_numeral, parse_all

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


MEMO_LIMIT = 1 << 20  # texts held by the memo before it is cleared (~80 MB at most)


class Printer:
    """Prints nodes; atoms shared between assertions are printed once.

    The memo is keyed by id(), the cheapest key; `pins` holds every memoised node so no
    id can be reused by a new node while its entry exists (a streamed formula drops its
    nodes as it goes).  `trim` bounds the memo: forgetting only costs reprinting.
    """

    def __init__(self) -> None:
        self.memo: dict[int, str] = {}
        self.zone_texts: dict[tuple[int, int], tuple[tuple[bool, ...], tuple[str, ...]]] = {}
        self.templates: dict[tuple[tuple[str, ...], tuple[str, ...], tuple[bool, ...]], str] = {}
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
            "clear": self._clear,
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
            self.pins.clear()
            self.held = 0

    def _clear(self, n: Node) -> str:
        """Formula (5): one %-template per segment (and pattern of zero bounds, which
        print as (op x o)), filled with one tuple of constants per zone."""
        _, a, b, o, lo, hi = n
        zone = self.zone_texts.get((id(lo), id(hi)))
        if zone is None:
            bounds = [c for low, high in zip(lo, hi, strict=True) for c in (low, high)]
            zeros = tuple(c == 0 for c in bounds)
            consts = tuple(k for c in bounds if c != 0 for k in (self._const(c),) * 2)
            zone = self.zone_texts[(id(lo), id(hi))] = (zeros, consts)
            self.pins.append((lo, hi))
            self.held += 1
        zeros, consts = zone
        template = self.templates.get((a, b, zeros))
        if template is None:
            sides = [(x, y, op) for x, y in zip(a, b, strict=True) for op in ("<=", ">=")]
            parts = [
                f"(and ({op} {x} {o}) ({op} {y} {o}))"
                if zero
                else f"(and ({op} (- {x} {o}) %s) ({op} (- {y} {o}) %s))"
                for (x, y, op), zero in zip(sides, zeros, strict=True)
            ]
            template = self.templates[(a, b, zeros)] = "(or " + " ".join(parts) + ")"
        return template % consts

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


# Formulas (1), (2), (2b) and (3) depend only on N, the space and the variable names, so
# many scenes share them (all of a Table I row): their lines are kept by value, across
# scripts.  They hold no linear atoms, so the printer's `linear` flag needs nothing of them.
SHAPE_LABELS = frozenset(("1", "2", "2b", "3"))
SHAPE_LIMIT = 1 << 14
_SHAPE_LINES: dict[Node, str] = {}


def write_problem(
    problem: Problem,
    header: Iterable[str],
    write: Write,
    logic: str | None = None,
    assertions: Iterable[tuple[str, Node]] | None = None,
    chunk_size: int = CHUNK,
) -> str:
    """Stream the whole script to `write`; returns the logic it declared.

    With `assertions` (an iterator from `encode.encode_stream`) the formula is printed as
    it is built, under the given `logic`, which is then checked against the atoms printed.
    `write` is called once per `chunk_size` assertions.
    """
    if assertions is None:
        assertions = problem.assertions
        logic = logic or logic_of(problem)
    elif logic is None:
        raise ValueError("a streamed formula needs its logic declared up front")
    head = [f"; {_comment(line)}" for line in header]
    head.append(f"; logic {logic}: every atom is {_ATOM_KIND[logic]}")
    head.append("(set-option :produce-models true)")
    head.append(f"(set-logic {logic})")
    head.extend(f"(declare-fun {v} () {problem.sort})" for v in problem.variables)
    write("\n".join(head) + "\n")
    printer = Printer()
    chunk: list[str] = []
    label = None
    lines = _SHAPE_LINES
    for lab, node in assertions:
        if lab != label:
            chunk.append(f"; formula ({lab})")
            label = lab
        if lab in SHAPE_LABELS:  # the same text in every scene of its shape: printed once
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
    names = [problem.origin] + [v for vertex in problem.vertices for v in vertex]
    chunk.append("(check-sat)")
    chunk.append(f"(get-value ({' '.join(names)}))")
    write("\n".join(chunk) + "\n")
    if printer.linear != (logic in ("QF_LIA", "QF_LRA")):
        raise AssertionError(
            f"declared {logic} but printed {'linear' if printer.linear else 'difference'} atoms"
        )
    return logic


def conjunction(problem: Problem) -> str:
    """Every assertion in one term, (and ...): what solvers that read terms parse."""
    printer = Printer()
    return "(and " + " ".join([printer(node) for _, node in problem.assertions]) + ")"


def _comment(line: str) -> str:
    """One ASCII comment line, whatever a scene name contains."""
    flat = " ".join(line.splitlines())
    return flat.encode("ascii", "backslashreplace").decode("ascii")


_ATOM_KIND = {
    "QF_IDL": "a difference atom over Int",
    "QF_RDL": "a difference atom over Real",
    "QF_LIA": "linear over Int",
    "QF_LRA": "linear over Real",
}

# ---------------------------------------------------------------- the strict checker

_REL = ("<", "<=", ">", ">=", "=", "distinct")
_BOOL = ("and", "or", "not", "=>", "xor")


class _Checker:
    def __init__(self, logic: str, sorts: dict[str, str]) -> None:
        self.logic = logic
        self.sorts = sorts
        self.num_sort = "Int" if logic in ("QF_IDL", "QF_LIA") else "Real"

    def var(self, e: SExpr) -> bool:
        return isinstance(e, str) and self.sorts.get(e) == self.num_sort

    def dl_const(self, e: SExpr) -> bool:
        """n or (- n); in QF_RDL also (/ n m) and (/ (- n) m) with m != 0."""
        if _signed_numeral(e):
            return True
        if self.logic != "QF_RDL" or not (isinstance(e, list) and len(e) == 3 and e[0] == "/"):
            return False
        return _signed_numeral(e[1]) and is_numeral(e[2]) and int(str(e[2])) != 0

    def dl_atom(self, e: list[SExpr]) -> bool:
        if len(e) != 3:
            return False
        lhs, rhs = e[1], e[2]
        if self.var(lhs) and self.var(rhs):
            return True
        diff = isinstance(lhs, list) and len(lhs) == 3 and lhs[0] == "-"
        return diff and self.var(lhs[1]) and self.var(lhs[2]) and self.dl_const(rhs)

    def lin_term(self, e: SExpr) -> bool:
        if isinstance(e, str):
            return self.var(e) or is_numeral(e)
        if not e:
            return False
        head, args = e[0], e[1:]
        if head in ("+", "-") and args:
            return all(self.lin_term(a) for a in args)
        if head == "*" and len(args) == 2:
            consts = [a for a in args if self.is_const(a)]
            return bool(consts) and all(self.lin_term(a) for a in args)
        return self.num_sort == "Real" and head == "/" and self.is_const(e)

    def is_const(self, e: SExpr) -> bool:
        if isinstance(e, str):
            return is_numeral(e)
        return bool(e) and e[0] in ("-", "/") and all(self.is_const(a) for a in e[1:])

    def formula(self, e: SExpr, problems: list[str], where: str) -> None:
        if isinstance(e, str):
            if e not in ("true", "false") and self.sorts.get(e) != "Bool":
                problems.append(f"{where}: {e!r} is not a Boolean")
            return
        if not e or not isinstance(e[0], str):
            problems.append(f"{where}: malformed formula")
            return
        if e[0] in _BOOL:
            for a in e[1:]:
                self.formula(a, problems, where)
            return
        if e[0] not in _REL:
            problems.append(f"{where}: {e[0]!r} is not allowed in {self.logic}")
            return
        dl = self.logic in ("QF_IDL", "QF_RDL")
        ok = self.dl_atom(e) if dl else len(e) == 3 and all(self.lin_term(a) for a in e[1:])
        if not ok:
            problems.append(f"{where}: atom {_show(e)} breaks {self.logic}")


def _signed_numeral(e: SExpr) -> bool:
    return is_numeral(e) or (isinstance(e, list) and len(e) == 2 and e[0] == "-" and is_numeral(e[1]))


def _show(e: SExpr) -> str:
    return e if isinstance(e, str) else "(" + " ".join(_show(a) for a in e) + ")"


def check_text(text: str) -> list[str]:
    """Problems of an emitted script against the letter of its logic; [] when clean."""
    problems: list[str] = []
    commands = parse_all(text)
    heads = [c[0] if isinstance(c, list) and c else None for c in commands]
    if "set-logic" not in heads:
        return ["no set-logic command"]
    logic_at = heads.index("set-logic")
    logic = str(commands[logic_at][1])
    if logic not in _ATOM_KIND:
        return [f"unexpected logic {logic}"]
    models = ["set-option", ":produce-models", "true"]
    if models not in commands[:logic_at]:
        problems.append("(set-option :produce-models true) must come before set-logic")
    sorts: dict[str, str] = {}
    checker = _Checker(logic, sorts)
    for i, cmd in enumerate(commands):
        if not isinstance(cmd, list) or not cmd:
            problems.append(f"command {i + 1}: not a command")
            continue
        if cmd[0] == "declare-fun" and len(cmd) == 4 and cmd[2] == []:
            sorts[str(cmd[1])] = str(cmd[3])
        elif cmd[0] == "declare-const" and len(cmd) == 3:
            sorts[str(cmd[1])] = str(cmd[2])
        elif cmd[0] == "assert" and len(cmd) == 2:
            checker.formula(cmd[1], problems, f"assert {i + 1}")
        elif cmd[0] == "get-value" and len(cmd) == 2 and isinstance(cmd[1], list):
            unknown = [v for v in cmd[1] if not checker.var(v)]
            if unknown:
                problems.append(f"get-value of undeclared {unknown[:3]}")
        elif cmd[0] not in ("set-option", "set-logic", "set-info", "check-sat", "exit"):
            problems.append(f"command {i + 1}: unexpected {cmd[0]!r}")
    bad_sorts = sorted({s for s in sorts.values() if s not in (checker.num_sort, "Bool")})
    if bad_sorts:
        problems.append(f"{logic} declares sorts {bad_sorts}")
    if heads[-2:] != ["check-sat", "get-value"]:  # the contract: answer, then the vertices
        problems.append("the script must end with (check-sat) (get-value ...)")
    return problems
