"""cvc5 in-process through its own API, reading planc's SMT-LIB2 text.

The cvc5 wheel ships no binary; this adapter gives it the same script a pipe solver
reads, through cvc5's own parser, so it costs milliseconds where building the formula
through pysmt costs tens of them.  `pysmt-cvc5` stays available.
"""

from __future__ import annotations

import importlib.util
import time
from typing import Any

from .errors import SolverError, SolverUnavailable
from .solvers import Answer, Job, parse_answer


class Cvc5ApiSolver:
    name = "cvc5"

    def available(self) -> bool:
        return importlib.util.find_spec("cvc5") is not None

    def prepare(self, job: Job) -> None:
        job.text  # noqa: B018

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
