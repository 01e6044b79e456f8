"""How a plan is made, as one frozen value: `PlanOptions`, validated once when it is made
(by the command line from its flags, by the API from keyword arguments), its `auto`
choices resolved once per scene and solver (`PlanOptions.resolve`).

The choice lists are `choices.py`'s, once: argparse's `choices=` and these checks read them.
Errors speak of options (`minimize_mode needs minimize`); the command line turns them
into its flags (`OptionError.for_flags`: `--minimize-mode needs --minimize`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, NamedTuple

from .. import numbers
from ..choices import ALL, ENCODING_CHOICES, FIRST_SHARE, GOALS, LAZY_FROM, MINIMIZE_MODES, STRATEGIES
from ..errors import OptionError
from ..scene.model import Scene
from ..smt.encode import EncodeOptions, resolve_encoding
from ..solvers.base import Adapter, IncrementalForm, incremental_form
from .forms import incremental_for as incremental_for  # for direct callers (tests, the selftest)
from .forms import refinement


def goals_of(minimize: str | Sequence[str] | None) -> tuple[str, ...]:
    """`minimize` ("segments", "length", "segments,length" or a sequence of them) as goals."""
    if minimize is None:
        return ()
    goals = [g.strip() for g in minimize.split(",")] if isinstance(minimize, str) else list(minimize)
    if any(g not in GOALS for g in goals) or len(set(goals)) != len(goals) or not goals:
        raise OptionError(
            f"{{}}: {minimize!r} must be segments, length or (robots) makespan, or several of them "
            "(each once, comma-separated)",
            "minimize",
        )
    return tuple(goals)


class _Options(NamedTuple):
    solver: str | Adapter | None = None  # a registry name, "all", or an adapter; None: the fastest
    solver_cmd: str | None = None
    minimize: tuple[str, ...] = ()
    minimize_mode: str | None = None
    smooth: bool = False
    strategy: str = "auto"
    explain: bool = False
    timeout: float | None = None
    memory: int | None = None
    encoding: str = "auto"
    presolve: bool = True
    max_makespan: Any = None  # a scene with robots: every robot at its goal by then


class PlanOptions(_Options):
    """Everything but the scene that decides how a plan is made (see `api.plan`),
    immutable and checked when it is made."""

    __slots__ = ()

    def __new__(cls, *args: Any, **given: Any) -> PlanOptions:
        self = super().__new__(cls, *args, **given)
        self._check()
        return self

    def _check(self) -> None:
        _choice(self.strategy, STRATEGIES, "strategy")
        _choice(self.encoding, ENCODING_CHOICES, "encoding")
        if self.minimize_mode is not None:
            _choice(self.minimize_mode, MINIMIZE_MODES, "minimize_mode")
            if not self.minimize:
                raise OptionError("{} needs {}", "minimize_mode", "minimize")
        if self.minimize:
            goals_of(self.minimize)
        if self.solver is not None and self.solver_cmd is not None:
            raise OptionError("give {} or {}, not both", "solver", "solver_cmd")
        if self.timeout is not None and not _positive(self.timeout):
            raise OptionError(f"{{}} must be a positive number of seconds, got {self.timeout!r}", "timeout")
        if self.memory is not None and (
            isinstance(self.memory, bool) or not isinstance(self.memory, int) or self.memory < 1
        ):
            raise OptionError(f"{{}} must be a whole number of MB, at least 1, got {self.memory!r}", "memory")
        if self.strategy == "lazy" and self.minimize_mode == "fresh":
            raise OptionError("{} lazy loads a minimisation's obstacles on its incremental questions, "
                              "not with {} fresh", "strategy", "minimize_mode")  # fmt: skip
        if self.all_solvers:
            for name, wanted in (("minimize", self.minimize), ("explain", self.explain)):
                if wanted:
                    raise OptionError(f"{{}} works with one solver, not {{}} {ALL}", name, "solver")
            if self.strategy == "lazy":
                raise OptionError(f"{{}} lazy works with one solver, not {{}} {ALL}", "strategy", "solver")

    @classmethod
    def make(cls, minimize: str | Sequence[str] | None = None, **given: Any) -> PlanOptions:
        """From keyword arguments as the API takes them (`minimize` as text or a list)."""
        return cls(minimize=goals_of(minimize), **given)

    @property
    def all_solvers(self) -> bool:
        return isinstance(self.solver, str) and self.solver.lower() == ALL

    def resolve(self, scene: Scene, adapter: Adapter | None) -> Resolved:
        """Every choice of the plan for `scene` and `adapter` (None: every installed solver),
        made once: the solvers, the encoding, the strategy, the incremental form (or why
        there is none), the minimising mode and the presolve.  What runs the plan takes
        these and never asks again."""
        if "makespan" in self.minimize:
            raise OptionError("{} makespan is for a scene with robots (robots:)", "minimize")
        if self.max_makespan is not None:
            raise OptionError("{} is for a scene with robots (robots:)", "max_makespan")
        name = resolve_encoding(scene, self.encoding)
        encode = EncodeOptions(name)
        if adapter is None:
            from ..solvers.registry import installed

            return Resolved(encode, "full", None, solvers=tuple(installed()), presolve=self.presolve)
        why_not = refinement(adapter, name)
        if self.strategy == "lazy" and why_not is not None:
            raise OptionError(f"{{}} lazy needs a solver with an incremental form: {why_not}", "strategy")
        form = incremental_form(adapter) if why_not is None else None
        mode = None
        if self.minimize:
            mode = "incremental" if form is not None and self.minimize_mode != "fresh" else "fresh"
        strategy: str | None = self.strategy
        chosen = None
        if strategy == "auto":
            strategy, chosen = ("full", why_not) if why_not is not None else choose_strategy(scene)
        if not adapter.uses_smt and not self.minimize:
            strategy = None  # a planner without SMT has no strategy (nor encoding) to report
        if mode == "fresh":
            strategy = "full"  # fresh solves load every obstacle
        return Resolved(encode, strategy, why_not, chosen, form, (adapter,), self.presolve, mode)


def choose_strategy(scene: Scene) -> tuple[str, str]:
    """`auto`'s strategy for `scene`, and why, in words: lazy from LAZY_FROM obstacles
    (fitted over the cheap features `benchmarks/auto.py` measures), unless the zones do not
    pile up (the lazy loop's `near` policy) and its first round would already load
    FIRST_SHARE of them (`lazy.first_round`; fitted end to end on one split of maps and
    generated scenes, validated on the other: `benchmarks/first_share.py`)."""
    count = len(scene.obstacles)
    why = f"{scene.dim}D, {numbers.count(count, 'obstacle')} (lazy from {LAZY_FROM})"
    if count < LAZY_FROM:
        return "full", why
    from .lazy import first_round

    policy, share = first_round(scene)
    if policy == "near" and share >= FIRST_SHARE:
        first = f"{share:.0%} of them in the lazy loop's first round (full from {FIRST_SHARE:.0%})"
        return "full", f"{why}, {first}"
    return "lazy", why


class Resolved(NamedTuple):
    """`PlanOptions` made concrete for one scene and solver (`PlanOptions.resolve`)."""

    encode: EncodeOptions
    strategy: str | None  # "full" or "lazy"; None: the planner is not an SMT solver
    cannot_refine: str | None  # why the solver cannot answer incremental questions (None: it can)
    chosen: str | None = None  # why `auto` chose the strategy, in words (None: it was given)
    form: IncrementalForm | None = None  # the solver's incremental form, when it can refine
    solvers: tuple[Adapter, ...] = ()  # who answers: the one solver, or every installed one
    presolve: bool = True
    minimize_mode: str | None = None  # "incremental" or "fresh", when minimising

    @property
    def encoding(self) -> str:
        return self.encode.encoding

    @property
    def incremental(self) -> bool:
        return self.cannot_refine is None


def _choice(value: object, choices: tuple[str, ...], option: str) -> None:
    if value not in choices:
        raise OptionError(f"{{}} {value!r}: choose {', '.join(choices)}", option)


def _positive(value: object) -> bool:
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    return number and 0 < value < math.inf  # type: ignore[operator]
