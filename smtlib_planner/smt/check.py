"""A strict checker of emitted SMT-LIB2 text: every command and atom held to the letter
of its declared logic (the SMT-LIB logic definitions), independently of the printer."""

from __future__ import annotations

from ..choices import STATUSES
from .printer import ATOM_KIND
from .sexpr import SExpr, is_numeral, parse_all, show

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
        """n or (- n): the logics' core language (no `/`, no decimals, in QF_RDL too)."""
        return _signed_numeral(e)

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
        return False

    def is_const(self, e: SExpr) -> bool:
        """A numeral or a negated one (planc writes no other constant)."""
        return _signed_numeral(e)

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
            problems.append(f"{where}: atom {show(e, 10**6)} breaks {self.logic}")


def _signed_numeral(e: SExpr) -> bool:
    return is_numeral(e) or (isinstance(e, list) and len(e) == 2 and e[0] == "-" and is_numeral(e[1]))


def check_text(text: str) -> list[str]:
    """Problems of an emitted script against the letter of its logic; [] when clean."""
    commands = parse_all(text)
    heads = [c[0] if isinstance(c, list) and c else None for c in commands]
    if "set-logic" not in heads:
        return ["no set-logic command"]
    logic_at = heads.index("set-logic")
    models = ["set-option", ":produce-models", "true"]
    problems = _body(commands, str(commands[logic_at][1]))
    if models not in commands[:logic_at]:
        problems.append("(set-option :produce-models true) must come before set-logic")
    if heads[-2:] != ["check-sat", "get-value"]:  # the contract: answer, then the vertices
        problems.append("the script must end with (check-sat) (get-value ...)")
    return problems


BENCHMARK_INFO = (":smt-lib-version", ":source", ":license", ":category", ":status")
CATEGORIES = ('"crafted"', '"random"', '"industrial"')


def check_benchmark(text: str) -> list[str]:
    """Problems of a benchmark file against the SMT-LIB library's submission rules (the
    header's commands first, in order; no options, no model commands; one check-sat;
    `(exit)` last) and against its logic's letter; [] when clean."""
    commands = parse_all(text)
    heads = [c[0] if isinstance(c, list) and c else None for c in commands]
    problems = _header(commands, BENCHMARK_INFO)
    if problems:
        return problems
    if commands[0] != ["set-info", ":smt-lib-version", "2.6"]:
        problems.append("the SMT-LIB version must be 2.6")
    if commands[4][2] not in CATEGORIES:
        problems.append(f"category {commands[4][2]} is not one of {', '.join(CATEGORIES)}")
    if commands[5][2] not in STATUSES:
        problems.append(f"status {commands[5][2]} is not sat, unsat or unknown")
    for banned in ("set-option", "get-value", "get-model", "get-assignment", "push", "pop"):
        if banned in heads:
            problems.append(f"a benchmark file has no ({banned} ...)")
    if heads.count("check-sat") != 1:
        problems.append(f"{heads.count('check-sat')} check-sat commands, not one")
    if heads[-2:] != ["check-sat", "exit"]:
        problems.append("the file must end with (check-sat) (exit)")
    return problems + _body(commands, str(commands[1][1]))


def check_incremental(text: str) -> list[str]:
    """Problems of an incremental benchmark file: the header without a status, then
    declarations and assertions, each `check-sat` or `check-sat-assuming` right after its
    `(set-info :status ...)`, no options or model commands, `(exit)` last; [] when clean."""
    commands = parse_all(text)
    heads = [c[0] if isinstance(c, list) and c else None for c in commands]
    problems = _header(commands, BENCHMARK_INFO[:-1])  # no status: one before each check
    if problems:
        return problems
    checks = [i for i, h in enumerate(heads) if h in ("check-sat", "check-sat-assuming")]
    if not checks:
        problems.append("no check-sat")
    for i in checks:
        before = commands[i - 1]
        if not (isinstance(before, list) and before[:2] == ["set-info", ":status"] and len(before) == 3):
            problems.append(f"command {i + 1}: a check without its (set-info :status ...) before it")
        elif before[2] not in STATUSES:
            problems.append(f"command {i}: status {before[2]} is not sat, unsat or unknown")
    for banned in ("set-option", "get-value", "get-model", "get-assignment"):
        if banned in heads:
            problems.append(f"a benchmark file has no ({banned} ...)")
    if heads[-1:] != ["exit"]:
        problems.append("the file must end with (exit)")
    body = [c for c in commands if not (isinstance(c, list) and c[:1] == ["check-sat-assuming"])]
    return problems + _body(body, str(commands[1][1]))


def _header(commands: list[SExpr], info: tuple[str, ...]) -> list[str]:
    """The first commands in the library's order: the version, the logic, then `info`'s
    other keys (`:source`, `:license`, `:category`, `:status`)."""
    first = [("set-info", info[0]), ("set-logic", None), *(("set-info", key) for key in info[1:])]
    problems = []
    for k, (head, key) in enumerate(first):
        cmd = commands[k] if k < len(commands) else None
        if not (isinstance(cmd, list) and cmd[:1] == [head] and (key is None or cmd[1:2] == [key])):
            problems.append(f"command {k + 1} must be ({head}{' ' + key if key else ''} ...)")
    return problems


def _body(commands: list[SExpr], logic: str) -> list[str]:
    """Declarations and assertions held to `logic`."""
    if logic not in ATOM_KIND:
        return [f"unexpected logic {logic}"]
    problems: list[str] = []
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
        elif cmd[0] in ("push", "pop") and cmd[1:] == ["1"]:
            pass  # a check's scope (incremental files)
        elif cmd[0] not in ("set-option", "set-logic", "set-info", "check-sat", "exit"):
            problems.append(f"command {i + 1}: unexpected {cmd[0]!r}")
    bad_sorts = sorted({s for s in sorts.values() if s not in (checker.num_sort, "Bool")})
    if bad_sorts:
        problems.append(f"{logic} declares sorts {bad_sorts}")
    return problems
