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


class Printer:
    """Prints nodes; atoms shared between assertions are printed once (memo by id:
    the problem keeps every node alive while it is printed)."""

    def __init__(self) -> None:
        self.memo: dict[int, str] = {}
        self.consts: dict[Num, str] = {}
        self.table: dict[str, Callable[[Node], str]] = {
            "diff": self._diff,
            "lin": self._lin,
            "and": self._nary,
            "or": self._nary,
            "not": self._nary,
            "true": lambda n: "true",
            "false": lambda n: "false",
        }

    def __call__(self, node: Node) -> str:
        return self.table[node[0]](node)

    def _diff(self, n: Node) -> str:
        _, op, x, y, c = n
        if c == 0:
            text = f"({op} {x} {y})"
        else:
            k = self.consts.get(c)
            if k is None:
                k = self.consts[c] = const(c)
            text = f"({op} (- {x} {y}) {k})"
        self.memo[id(n)] = text
        return text

    def _lin(self, n: Node) -> str:
        _, op, terms, c = n
        left = [(k, v) for k, v in terms if k > 0]
        right = [(-k, v) for k, v in terms if k < 0]
        rhs = _sum(right)
        if c != 0:
            rhs = const(c) if not right else f"(+ {rhs} {const(c)})"
        return f"({op} {_sum(left)} {rhs})"

    def _nary(self, n: Node) -> str:
        # Two levels inline: clearance disjunctions of conjunctions of atoms are most of
        # a large formula, and a call per conjunction would double the printing time.
        get, table, atom = self.memo.get, self.table, self._diff
        parts = []
        for a in n[1:]:
            tag = a[0]
            if (tag == "and" or tag == "or") and len(a) == 3 and a[1][0] == a[2][0] == "diff":
                b, c = a[1], a[2]
                parts.append(f"({tag} {get(id(b)) or atom(b)} {get(id(c)) or atom(c)})")
            elif tag == "and" or tag == "or":
                sub = []
                for b in a[1:]:
                    if b[0] == "diff":
                        text = get(id(b))
                        sub.append(text if text is not None else atom(b))
                    else:
                        sub.append(table[b[0]](b))
                parts.append(f"({tag} {' '.join(sub)})")
            elif tag == "diff":
                text = get(id(a))
                parts.append(text if text is not None else atom(a))
            else:
                parts.append(table[tag](a))
        return f"({n[0]} {' '.join(parts)})"


def write_problem(problem: Problem, header: Iterable[str], write: Write, logic: str | None = None) -> str:
    """Stream the whole script to `write`; returns the logic it declared."""
    logic = logic or logic_of(problem)
    head = [f"; {_comment(line)}" for line in header]
    head.append(f"; logic {logic}: every atom is {_ATOM_KIND[logic]}")
    head.append("(set-option :produce-models true)")
    head.append(f"(set-logic {logic})")
    head.extend(f"(declare-fun {v} () {problem.sort})" for v in problem.variables)
    write("\n".join(head) + "\n")
    printer = Printer()
    chunk: list[str] = []
    label = None
    for lab, node in problem.assertions:
        if lab != label:
            chunk.append(f"; formula ({lab})")
            label = lab
        chunk.append(f"(assert {printer(node)})")
        if len(chunk) >= CHUNK:
            write("\n".join(chunk) + "\n")
            chunk = []
    names = [problem.origin] + [v for vertex in problem.vertices for v in vertex]
    chunk.append("(check-sat)")
    chunk.append(f"(get-value ({' '.join(names)}))")
    chunk.append("(exit)")
    write("\n".join(chunk) + "\n")
    return logic


def _comment(line: str) -> str:
    """One ASCII comment line, whatever a scene name contains."""
    flat = " ".join(line.splitlines())
    return flat.encode("ascii", "backslashreplace").decode("ascii")


def to_text(problem: Problem, header: Iterable[str] = ()) -> str:
    parts: list[str] = []
    write_problem(problem, header, parts.append)
    return "".join(parts)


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
    if heads[-3:] != ["check-sat", "get-value", "exit"]:
        problems.append("the script must end with (check-sat) (get-value ...) (exit)")
    return problems
