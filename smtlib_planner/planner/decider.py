"""Incremental decisions for `--minimize`: one solver keeps the formula and what it
learnt; each question is a `check-sat-assuming` on activation literals.

The base formula is the scene's with its N (and, when length is minimised, formula (6)
with a bound every path meets, N x the longest side, unless the scene sets L). Then:

- ``e_k => vertex k = vertex k-1`` (segment k is empty) for k = 1..N, asserted once:
  "at most s segments" assumes e_{s+1} .. e_N (the stair encoding's ``e_k``: slot k+1
  is empty, and slot 1 or slot k is; `encode.empty_slots`);
- ``l_j => sum of len_i <= L_j``, asserted when the bound L_j is first asked for.

With `lazy`, the base formula has no obstacles: they join it as candidate paths hit them
(`lazy.Loader`, the lazy strategy's), for good, since every variant keeps them all; a
question is answered once its path clears every obstacle, or unsat.

A `decide(variant)` closure answers the same questions as a fresh solve of `variant`
(the scene with other N or L), so `optimize` runs either way unchanged; every path it
returns is checked against the variant by `runner.checked_path`.  The solver is
a solver's incremental form (`Adapter.incremental`, which the registry sets).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from fractions import Fraction

from ..numbers import Num, exact
from ..scene.model import Scene
from ..smt.encode import SHARED, EncodeOptions, empty_slots, scale_of
from ..smt.formula import Node, Problem, boolean, implies, lin
from ..solvers.base import Answer, IncrementalForm, Job
from .runner import Result, checked_path


def empty_segments(problem: Problem, encoding: str = "shared") -> list[tuple[str, Node]]:
    """Per segment k = 1..N, its activation literal ``act_ek`` and what it implies
    (`encode.empty_slots`; shared: vertex k equals vertex k-1, segment k is empty).  "At
    most s segments" assumes act_e{s+1..N}."""
    return [(f"act_e{k}", node) for k, node in enumerate(empty_slots(problem, encoding), 1)]


def base_scene(scene: Scene, goals: Sequence[str]) -> Scene:
    """The scene whose formula every question shares: length variables when needed."""
    if "length" in goals and scene.max_length is None:
        return scene._replace(max_length=scene.segments * max(scene.space))
    return scene


class Decider:
    """`decide(variant)` by assumptions on one incremental solver."""

    def __init__(
        self,
        scene: Scene,
        goals: Sequence[str],
        form: IncrementalForm,
        timeout: float | None = None,
        lazy: bool = False,
        options: EncodeOptions = SHARED,
    ) -> None:
        self.base = base_scene(scene, goals)
        self.loader = None
        if lazy:
            from .lazy import Loader

            options = options._replace(scale=scale_of(self.base))
            self.loader = Loader(self.base, options)
            self.job = Job(self.base._replace(obstacles=()), options)
        else:
            self.job = Job(self.base, options)
        self.timeout = timeout
        self.rounds = 0
        self.solver = form(self.job, timeout)
        self.name = form.name
        self.bounds: dict[Num, str] = {}
        self.pending_bools: list[str] = []
        self.pending_nodes: list[Node] = []
        for literal, node in empty_segments(self.job.problem, options.encoding):
            self._declare(literal, node)
        if self.loader is not None:
            self.pending_nodes.extend(self.loader.first())
        self.solves = 0

    def _declare(self, literal: str, node: Node) -> None:
        """A new activation literal that implies `node`, sent with the next question."""
        self.pending_bools.append(literal)
        self.pending_nodes.append(implies(boolean(literal), node))

    def _loading(self) -> float:
        """Seconds spent building the lazily loaded obstacles' formula (5) so far."""
        return 0.0 if self.loader is None else self.loader.compile_seconds

    def close(self) -> None:
        self.solver.close()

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
                problem = self.job.problem  # its constants are the scene's times its scale
                total = lin("<=", [(1, v) for v in problem.lengths], exact(Fraction(limit) * problem.scale))
                self._declare(literal, total)
            assume.append(literal)
        bools, nodes = self.pending_bools, self.pending_nodes
        self.pending_bools, self.pending_nodes = [], []
        compiled = self.job.compile_seconds + self._loading()
        t1 = time.perf_counter()
        loader = self.loader
        decoded = None
        if loader is None:
            answer, rounds = self.solver.ask(bools, nodes, assume, self.timeout), 1
        else:  # until its path is clear
            first = [bools]  # declared with the first question only

            def ask(added: list[Node]) -> Answer:
                return self.solver.ask(first.pop() if first else [], added, assume, self.timeout)

            answer, rounds, decoded = loader.refined(ask, self.job.problem, self.name, nodes)
        self.rounds += rounds
        compile_seconds = self.job.compile_seconds + self._loading() - compiled  # the base script, once
        solve = time.perf_counter() - t1 - compile_seconds
        self.solves += 1
        path = checked_path(variant, self.solver.name, self.job.problem, answer, path=decoded)
        times = {"compile": compile_seconds, "solve": solve, "total": time.perf_counter() - t0}
        return Result(answer.status, self.name, self.job.logic, path, times=times)
