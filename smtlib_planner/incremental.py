"""Incremental decisions for `--minimize`: one solver keeps the formula and what it
learnt; each question is a `check-sat-assuming` on activation literals.

The base formula is the scene's with its N (and, when length is minimised, formula (6)
with a bound every path meets, N x the longest side, unless the scene sets L). Then:

- ``e_k => vertex k = vertex k-1`` (segment k is empty) for k = 1..N, asserted once:
  "at most s segments" assumes e_{s+1} .. e_N;
- ``l_j => sum of len_i <= L_j``, asserted when the bound L_j is first asked for.

A `decide(variant)` closure answers the same questions as a fresh solve of `variant`
(the scene with other N or L), so `optimize` runs either way unchanged; every path it
returns is checked against the variant by `runner.checked_path`.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from fractions import Fraction
from typing import Protocol

from .errors import SolverError
from .runner import Result, checked_path
from .scene import Num, Scene
from .smtlib import const
from .solvers import QUIET, Answer, Job, parse_answer


class Backend(Protocol):
    name: str

    def ask(self, bools: list[str], terms: list[str], assume: list[str], timeout: float | None) -> Answer:
        """Declare `bools`, assert `terms`, check under `assume`; values when sat."""

    def close(self) -> None: ...


def _base(job: Job) -> str:
    """The job's script without its final (check-sat) and (get-value ...)."""
    return job.text.rsplit("(check-sat)", 1)[0]


def _question(bools: list[str], terms: list[str], assume: list[str]) -> str:
    """Declare `bools`, assert `terms`, check under the assumptions `assume`."""
    lines = [f"(declare-fun {b} () Bool)" for b in bools] + [f"(assert {t})" for t in terms]
    lines.append(f"(check-sat-assuming ({' '.join(assume)}))")
    return "\n".join(lines) + "\n"


class PipeBackend:
    """An SMT-LIB2 binary kept open (no reset): declarations and assertions accumulate."""

    def __init__(self, name: str, argv: list[str], job: Job, preamble: str = "") -> None:
        from .session import PipeSession

        self.name = name
        self.job = job
        self.session = PipeSession(name, argv)
        self.preamble = preamble
        self.started = False

    def ask(self, bools: list[str], terms: list[str], assume: list[str], timeout: float | None) -> Answer:
        names = self.job.names()
        tail = _question(bools, terms, assume) + f"(get-value ({' '.join(names)}))\n"

        def produce(write: Callable[[str], object]) -> None:
            if not self.started:
                write(self.preamble)
                write(_base(self.job))
            write(tail)

        out = self.session.exchange(produce, timeout, reset=False)
        self.started = True
        try:
            return parse_answer(self.name, out, "".join(self.session.err), 0, names)
        except SolverError:
            self.close()
            raise

    def close(self) -> None:
        self.session.close()


class LibBackend:
    """yices in-process: one context in multi-check mode."""

    name = "yices-lib"

    def __init__(self, job: Job) -> None:
        from .yices_lib import Context, Library

        self.library = Library.get()
        self.job = job
        problem = job.problem
        self.terms = self.library.variables(problem.variables, problem.sort)
        self.context = Context(self.library, job.logic, incremental=True)
        self.context.assert_formula(self.library.parse(job.conjunction))
        self.literals: dict[str, int] = {}

    def ask(self, bools: list[str], terms: list[str], assume: list[str], timeout: float | None) -> Answer:
        for name, term in zip(bools, self.library.variables(bools, "Bool"), strict=True):
            self.literals[name] = term
        for text in terms:
            self.context.assert_formula(self.library.parse(text))
        status = self.context.check(timeout, [self.literals[a] for a in assume])
        if status == "unsat":
            return Answer("unsat")
        problem = self.job.problem
        return Answer("sat", self.context.values(problem.variables, self.terms, problem.sort))

    def close(self) -> None:
        self.context.close()


class Cvc5Backend:
    """cvc5 in-process through its own API: one solver in incremental mode, its parser
    fed planc's text as it grows."""

    name = "cvc5"

    def __init__(self, job: Job, timeout: float | None) -> None:
        import cvc5

        self.cvc5 = cvc5
        self.job = job
        self.tm = cvc5.TermManager()
        self.solver = cvc5.Solver(self.tm)
        self.solver.setOption("incremental", "true")
        if timeout is not None:
            self.solver.setOption("tlimit-per", str(max(1, int(timeout * 1000))))
        self.timeout = timeout
        self.symbols = cvc5.SymbolManager(self.tm)
        self.parser = cvc5.InputParser(self.solver, self.symbols)
        self.parser.setIncrementalStringInput(cvc5.InputLanguage.SMT_LIB_2_6, "planc")
        self.started = False

    def ask(self, bools: list[str], terms: list[str], assume: list[str], timeout: float | None) -> Answer:
        names = self.job.names()
        text = _question(bools, terms, assume)
        if not self.started:
            text = _base(self.job) + text
            self.started = True
        printed = self._run(text)
        if printed.split()[-1:] == ["sat"]:  # the model only after sat: an error would end the input
            printed += self._run(f"(get-value ({' '.join(names)}))\n")
        return parse_answer(self.name, printed, "", 0, names)

    def _run(self, text: str) -> str:
        """Feed `text` to the parser; run its commands; what they print."""
        from .cvc5_api import invoke_all

        if self.parser.done():  # cvc5 1.x ends the input after an unsat answer; symbols stay
            self.parser.setIncrementalStringInput(self.cvc5.InputLanguage.SMT_LIB_2_6, "planc")
        self.parser.appendIncrementalStringInput(text)
        return invoke_all(self.parser, self.solver, self.symbols, self.timeout)

    def close(self) -> None:
        pass  # the solver is freed with this object


PIPES = {"yices": ["yices-smt2", "--incremental"], "z3": ["z3", "-in"]}


def backend_available(name: str) -> bool:
    """Whether solver `name` has an incremental form here."""
    from .solvers import find_command

    key = name.lower()
    if key == "yices-lib":
        from .yices_lib import library_path

        return library_path() is not None
    if key == "cvc5":
        import importlib.util

        return importlib.util.find_spec("cvc5") is not None
    return key in PIPES and find_command(PIPES[key][0]) is not None


def backend_for(name: str, job: Job, timeout: float | None = None) -> Backend | None:
    """The incremental form of solver `name`, or None (then decisions are fresh solves)."""
    key = name.lower()
    if not backend_available(key):
        return None
    if key == "yices-lib":
        return LibBackend(job)
    if key == "cvc5":
        return Cvc5Backend(job, timeout)
    return PipeBackend(key, PIPES[key], job, QUIET if key == "yices" else "")


def base_scene(scene: Scene, goals: list[str]) -> Scene:
    """The scene whose formula every question shares: length variables when needed."""
    if "length" in goals and scene.max_length is None:
        return scene._replace(max_length=scene.segments * max(scene.space))
    return scene


class Decider:
    """`decide(variant)` by assumptions on one incremental solver."""

    def __init__(self, scene: Scene, goals: list[str], name: str, timeout: float | None = None) -> None:
        self.base = base_scene(scene, goals)
        self.job = Job(self.base)
        self.timeout = timeout
        backend = backend_for(name, self.job, timeout)
        if backend is None:
            raise ValueError(f"solver {name} has no incremental form")
        self.backend = backend
        self.name = name
        self.bounds: dict[Num, str] = {}
        self.pending_bools: list[str] = []
        self.pending_terms: list[str] = []
        vertices = self.job.problem.vertices
        for k in range(1, len(vertices)):
            same = " ".join(f"(= {a} {b})" for a, b in zip(vertices[k], vertices[k - 1], strict=True))
            self.pending_bools.append(f"act_e{k}")
            self.pending_terms.append(f"(=> act_e{k} (and {same}))")
        self.solves = 0

    def close(self) -> None:
        self.backend.close()

    def __enter__(self) -> Decider:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __call__(self, variant: Scene) -> Result:
        t0 = time.perf_counter()
        assume = [f"act_e{k}" for k in range(variant.segments + 1, self.base.segments + 1)]
        limit = variant.max_length
        if limit is not None and limit != self.base.max_length:
            literal = self.bounds.get(limit)
            if literal is None:
                literal = self.bounds[limit] = f"act_l{len(self.bounds) + 1}"
                lengths = " ".join(v for v in self.job.problem.variables if v.startswith("len"))
                self.pending_bools.append(literal)
                self.pending_terms.append(f"(=> {literal} (<= (+ {lengths} 0) {const(Fraction(limit))}))")
            assume.append(literal)
        bools, terms = self.pending_bools, self.pending_terms
        self.pending_bools, self.pending_terms = [], []
        answer = self.backend.ask(bools, terms, assume, self.timeout)
        self.solves += 1
        path = checked_path(variant, self.backend, self.job.problem, answer)
        times = {"compile": self.job.compile_seconds, "total": time.perf_counter() - t0}
        return Result(answer.status, self.name, self.job.logic, path, times=times)
