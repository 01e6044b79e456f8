"""What every adapter shares: the job it is given, the answer it returns, its protocol.

Adapters import this module, `answer` and `process`, never the registry above them.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Mapping, Sequence
from typing import Protocol

from ..numbers import Num
from ..scene.model import Point, Scene
from ..smt.compile import build, header, no_gc, stream
from ..smt.encode import SHARED, EncodeOptions, declared_logic
from ..smt.formula import Node, Problem, logic_of
from ..smt.printer import CHUNK, Shapes, conjunction, write_problem

Write = Callable[[str], object]
TERM_PARTS = 512  # assertions per term parsed in-process: a timeout is checked between two


class StopTimer:
    """Calls `stop()` once `timeout` seconds after the block starts, unless the block
    has ended first; never after it has ended (so never on a freed solver context).
    `fired` tells whether it did."""

    def __init__(self, timeout: float | None, stop: Callable[[], object]) -> None:
        self.fired = False
        self._stop = stop
        self._lock = threading.Lock()
        self._ended = False
        self._timer = None if timeout is None else threading.Timer(timeout, self._fire)

    def _fire(self) -> None:
        with self._lock:
            if not self._ended:
                self.fired = True
                self._stop()

    def __enter__(self) -> StopTimer:
        if self._timer is not None:
            self._timer.daemon = True
            self._timer.start()
        return self

    def __exit__(self, *exc: object) -> None:
        with self._lock:
            self._ended = True
        if self._timer is not None:
            self._timer.cancel()


class Answer:
    """A solver's verdict; `values` maps variable names to exact values when sat; `core`,
    after unsat under assumptions, the assumptions the solver named as enough for it
    (None when it was not asked or cannot say)."""

    __slots__ = ("core", "path", "status", "values")

    def __init__(
        self,
        status: str,
        values: Mapping[str, Num] | None = None,
        path: list[Point] | None = None,
        core: list[str] | None = None,
    ) -> None:
        self.status = status
        self.values: Mapping[str, Num] = values or {}
        self.path = path  # set by adapters that plan directly
        self.core = core


class Job:
    """A scene to solve; the formula and the text are built once, when first asked for,
    and the time spent building them is counted in `compile_seconds`."""

    def __init__(self, scene: Scene, options: EncodeOptions = SHARED, shapes: Shapes | None = None) -> None:
        self.scene = scene
        self.options = options
        self.shapes = shapes  # the caller's memo of shape formulas (`printer.Shapes`), if any
        self._problem: Problem | None = None
        self._text: str | None = None
        self._logic: str | None = None
        self._conjunction: list[str] | None = None
        self.compile_seconds = 0.0

    @property
    def problem(self) -> Problem:
        if self._problem is None:
            t0 = time.perf_counter()
            self._problem = build(self.scene, self.options)
            self.compile_seconds += time.perf_counter() - t0
        return self._problem

    @property
    def logic(self) -> str:
        if self._logic is None:
            self._logic = logic_of(self.problem)
        return self._logic

    def write_script(self, write: Write, chunk_size: int | None = None, ending: bool = True) -> None:
        """Send the SMT-LIB2 script to `write`: the cached text, else streamed as printed
        (so a solver on a pipe parses while planc prints), `chunk_size` assertions a call.
        Without `ending`, the script stops before its (check-sat)."""
        if self._text is not None and ending:
            write(self._text)
            return
        t0 = time.perf_counter()
        size = chunk_size or CHUNK
        with no_gc():
            lines = header(self.scene, self.options)
            if self._problem is None:  # encode while printing; the problem is kept for decoding
                problem, assertions = stream(self.scene, self.options)
                self._logic = declared_logic(self.scene)
                try:
                    write_problem(
                        problem, lines, write, self._logic, assertions, size, ending, shapes=self.shapes
                    )
                finally:  # complete only when every assertion went out
                    self._problem = problem if next(assertions, None) is None else None
            else:
                write_problem(self._problem, lines, write, self.logic, None, size, ending, shapes=self.shapes)
        self.compile_seconds += time.perf_counter() - t0

    @property
    def conjunction(self) -> list[str]:
        """The formula alone as terms, (and ...) of `TERM_PARTS` assertions each, for
        solvers that parse terms (a deadline can be checked between two parts)."""
        if self._conjunction is None:
            problem = self.problem
            t0 = time.perf_counter()
            self._conjunction = conjunction(problem, TERM_PARTS)
            self.compile_seconds += time.perf_counter() - t0
        return self._conjunction

    @property
    def text(self) -> str:
        """The whole script, built once and kept (for several solvers on one job)."""
        if self._text is None:
            parts: list[str] = []
            self.write_script(parts.append)
            self._text = "".join(parts)
        return self._text

    def names(self) -> list[str]:
        """The variables whose values give the path."""
        return self.problem.names()


class Adapter(Protocol):
    """One way of running one solver (see `registry` for which exist)."""

    name: str
    uses_smt: bool  # False for planners that answer without SMT (the grid): no logic to report
    # True for a solver planc does not ship (--solver-cmd): its unsat is checked by the grid planner
    foreign: bool
    # its incremental form, set by the registry for the solvers that have one; None: none
    incremental: IncrementalForm | None

    def available(self) -> bool: ...

    def prepare(self, job: Job) -> None:
        """Build (and time, as compile) what `check` will read."""

    def check(self, job: Job, timeout: float | None) -> Answer: ...

    def discard(self) -> None:
        """Forget any long-lived state: its last answer failed a check."""


class Incremental(Protocol):
    """One solver that keeps a job's formula and what it learnt across questions: each
    question declares Boolean variables, asserts formulas over them, and checks under
    assumptions (check-sat-assuming).  Made with `cores`, an unsat answer under assumptions
    also carries the assumptions its proof used (`Answer.core`), where the solver says."""

    name: str

    def ask(
        self, bools: Sequence[str], nodes: Sequence[Node], assume: Sequence[str], timeout: float | None
    ) -> Answer:
        """Declare `bools`, assert `nodes`, check under `assume`; values when sat."""

    def close(self) -> None: ...


class IncrementalForm(Protocol):
    """How to start a solver's incremental form for a job (the registry's solvers)."""

    name: str

    def available(self) -> bool:
        """Whether it is installed here."""

    def __call__(self, job: Job, timeout: float | None = None, cores: bool = False) -> Incremental:
        """A new incremental solver holding `job`'s formula (see `Incremental`)."""


def incremental_form(adapter: Adapter) -> IncrementalForm | None:
    """`adapter`'s incremental form when it has one installed here, else None (an adapter
    of a caller's own may not have the attribute at all)."""
    form: IncrementalForm | None = getattr(adapter, "incremental", None)
    return form if form is not None and form.available() else None
