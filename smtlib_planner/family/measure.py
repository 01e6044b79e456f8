"""A benchmark file run as it is, the way SMT-COMP runs it: each solver reads the whole
text and prints its answers; what counts is the CPU time (the solver process's own, or
this process's for a solver run in it).

`MEASURED` are the three solvers planc installs: yices-smt2 and z3 as binaries (through
the registry's pipe, in their own process group, killed at the time limit) and cvc5
through its Python API (the wheel has no binary), with its own per-check time limit.
"""

from __future__ import annotations

import resource
import subprocess
import threading
import time
from typing import NamedTuple

from ..errors import SolverError
from ..solvers.process import end_group, start_solver
from ..solvers.registry import incremental_binary

MEASURED = ("yices", "z3", "cvc5")
TIMEOUT = "timeout"  # the answer of a solver that ran out of time
_CHILDREN = threading.Lock()  # the children's CPU time is per process: one binary at a time


class Run(NamedTuple):
    """What one solver answered (its answers joined by commas; `timeout`, or `error`
    with the message in `error`) and its CPU seconds."""

    answer: str
    cpu: float
    error: str = ""


def available(name: str) -> bool:
    if name == "cvc5":
        try:
            import cvc5  # noqa: F401
        except ImportError:
            return False
        return True
    return incremental_binary(name) is not None


def measure(name: str, text: str, timeout: float) -> Run:
    """`name` on `text` within `timeout` CPU-ish seconds (the limit is on wall time for a
    binary, on cvc5's own clock for the API)."""
    if name == "cvc5":
        return _cvc5(text, timeout)
    argv = incremental_binary(name)
    if argv is None:
        return Run("error", 0.0, f"{name} is not installed")
    with _CHILDREN:
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        proc = start_solver(name, argv)
        try:
            out, _ = proc.communicate(text, timeout=timeout)
            answer, error = ",".join(out.split()) or "none", ""
        except subprocess.TimeoutExpired:
            answer, error = TIMEOUT, ""
        finally:
            end_group(proc)  # reaped: its CPU time is in the children's now
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return Run(answer, cpu, error)


def _cvc5(text: str, timeout: float) -> Run:
    import cvc5

    from ..solvers.cvc5_api import invoke_all

    tm = cvc5.TermManager()
    solver = cvc5.Solver(tm)
    solver.setOption("tlimit-per", str(int(timeout * 1000)))
    solver.setOption("incremental", "true")
    symbols = cvc5.SymbolManager(tm)
    parser = cvc5.InputParser(solver, symbols)
    t0 = time.process_time()
    parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, text, "benchmark")
    try:
        out = invoke_all(parser, solver, symbols, timeout)
    except SolverError as exc:
        cpu = time.process_time() - t0
        return Run(TIMEOUT, cpu) if "timed out" in exc.message else Run("error", cpu, exc.message)
    return Run(",".join(out.split()) or "none", time.process_time() - t0)


def verdict(answers: dict[str, str]) -> tuple[str, str]:
    """The status that the answering methods agree on (sat or unsat; joined per check for
    an incremental file) and, when there is none, why: `unknown` when fewer than two
    answer, a `SolverError` when two disagree."""
    given = {name: a for name, a in answers.items() if a and all(p in ("sat", "unsat") for p in a.split(","))}
    if len(set(given.values())) > 1:
        shown = ", ".join(f"{name} {a}" for name, a in given.items())
        raise SolverError(f"the methods disagree: {shown}")
    if len(given) >= 2:
        return next(iter(given.values())), ""
    others = ", ".join(f"{name} {a}" for name, a in answers.items() if name not in given) or "no method"
    return "unknown", f"fewer than two methods answered ({others})"
