"""cvc5 in-process through its own API, reading planc's SMT-LIB2 text.

The cvc5 wheel ships no binary; this adapter gives it the same script a pipe solver
reads, through cvc5's own parser, so it costs milliseconds where building the formula
through pysmt costs tens of them.  `pysmt-cvc5` stays available.
"""

from __future__ import annotations

import importlib.util
import time
from collections.abc import Sequence
from typing import Any

from ..errors import SolverError, SolverUnavailable
from ..smt.formula import Node
from ..smt.printer import get_value, question
from .answer import parse_answer
from .base import Answer, IncrementalForm, Job


def available() -> bool:
    return importlib.util.find_spec("cvc5") is not None


class Cvc5ApiSolver:
    name = "cvc5"
    uses_smt = True
    foreign = False  # a solver planc ships and tests (its unsat is not re-checked)
    incremental: IncrementalForm | None = None  # set by the registry

    def available(self) -> bool:
        return available()

    def prepare(self, job: Job) -> None:
        job.text  # noqa: B018

    def discard(self) -> None:
        """Nothing kept: every check has its own solver."""

    def check(self, job: Job, timeout: float | None) -> Answer:
        try:
            import cvc5
        except ImportError:
            raise SolverUnavailable("solver cvc5 is not installed (pip install cvc5)") from None
        tm = cvc5.TermManager()
        solver = cvc5.Solver(tm)
        symbols = cvc5.SymbolManager(tm)
        if timeout is not None:
            solver.setOption("tlimit-per", str(max(1, int(timeout * 1000))))
        parser = cvc5.InputParser(solver, symbols)
        parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, job.text, "planc")
        out = invoke_all(parser, solver, symbols, timeout)
        return parse_answer(self.name, out, "", 0, job.names())


def invoke_all(parser: Any, solver: Any, symbols: Any, timeout: float | None) -> str:
    """Run every command the parser has; what they print.  An API error, or `unknown`
    at the time limit, is a `SolverError`."""
    outputs = []
    t0 = time.perf_counter()
    try:
        while not (command := parser.nextCommand()).isNull():
            outputs.append(command.invoke(solver, symbols))
    except RuntimeError as exc:  # cvc5's API exceptions derive from RuntimeError
        raise SolverError(f"solver cvc5 failed: {' '.join(str(exc).split())[:200]}") from None
    out = "".join(outputs)
    late = timeout is not None and time.perf_counter() - t0 >= timeout * 0.95
    if late and out.lstrip().startswith("unknown"):
        raise SolverError(f"solver cvc5 timed out after {timeout:g} s")
    return out


class Cvc5Incremental:
    """Incremental questions to one cvc5 solver in incremental mode, in-process: its
    parser is fed planc's text as it grows."""

    name = "cvc5"

    def __init__(self, job: Job, timeout: float | None, cores: bool = False) -> None:
        import cvc5

        self.cvc5 = cvc5
        self.job = job
        self.tm = cvc5.TermManager()
        self.solver = cvc5.Solver(self.tm)
        self.solver.setOption("incremental", "true")
        if cores:
            self.solver.setOption("produce-unsat-assumptions", "true")
        self.cores = cores
        if timeout is not None:
            self.solver.setOption("tlimit-per", str(max(1, int(timeout * 1000))))
        self.timeout = timeout
        self.symbols = cvc5.SymbolManager(self.tm)
        self.parser = cvc5.InputParser(self.solver, self.symbols)
        self.parser.setIncrementalStringInput(cvc5.InputLanguage.SMT_LIB_2_6, "planc")
        self.started = False

    def ask(
        self, bools: Sequence[str], nodes: Sequence[Node], assume: Sequence[str], timeout: float | None
    ) -> Answer:
        names = self.job.names()
        parts: list[str] = []
        if not self.started:
            self.job.write_script(parts.append, ending=False)
            self.started = True
        parts.append(question(bools, nodes, assume))
        printed = self._run("".join(parts))
        asked = self.cores and bool(assume)
        if printed.split()[-1:] == ["sat"]:  # the model only after sat: an error would end the input
            printed += self._run(get_value(names) + "\n")
        elif asked and printed.split()[-1:] == ["unsat"]:
            printed += self._run("(get-unsat-assumptions)\n")
        return parse_answer(self.name, printed, "", 0, names, assume if asked else None)

    def _run(self, text: str) -> str:
        """Feed `text` to the parser; run its commands; what they print."""
        if self.parser.done():  # cvc5 1.x ends the input after an unsat answer; symbols stay
            self.parser.setIncrementalStringInput(self.cvc5.InputLanguage.SMT_LIB_2_6, "planc")
        self.parser.appendIncrementalStringInput(text)
        return invoke_all(self.parser, self.solver, self.symbols, self.timeout)

    def close(self) -> None:
        pass  # the solver is freed with this object
