"""A plan's seconds per phase: `Timings`, summed as they are lapped (the one place where
the orchestration, `core`, and the lazy loop add up times, instead of sums kept by hand),
and `Times`, the frozen mapping a result reports."""

from __future__ import annotations

import time
from collections.abc import Iterator, Mapping
from contextlib import contextmanager

SOLVE_PHASES = ("compile", "solve")  # what each solve of a plan reports, summed over its solves


class Timings:
    """Seconds per phase since `started` (now by default).

    `with timings.lap("explain"): ...` adds the block's seconds to "explain";
    `timings.add(result.times)` adds a solve's compile and solve seconds; `since()` is
    the seconds since the start, `seconds` the phases so far."""

    def __init__(self, started: float | None = None) -> None:
        self.started = time.perf_counter() if started is None else started
        self.seconds: dict[str, float] = {}

    @contextmanager
    def lap(self, phase: str) -> Iterator[None]:
        t0 = time.perf_counter()
        try:
            yield
        finally:
            self.seconds[phase] = self.seconds.get(phase, 0.0) + time.perf_counter() - t0

    def add(self, times: Mapping[str, float], phases: tuple[str, ...] = SOLVE_PHASES) -> None:
        for phase in phases:
            self.seconds[phase] = self.seconds.get(phase, 0.0) + times.get(phase, 0.0)

    def since(self) -> float:
        return time.perf_counter() - self.started


TIMES = ("compile", "solve", "total", "explain")  # the order of `time`'s keys


class Times(Mapping[str, float]):
    """Seconds per phase, frozen: compile and solve (summed over a plan's solves), `total`
    the whole call, `explain`; printed in that order, then any other phase."""

    __slots__ = ("_seconds",)

    def __init__(self, seconds: Mapping[str, float] | None = None) -> None:
        self._seconds = dict(seconds or {})

    def __getitem__(self, phase: str) -> float:
        return self._seconds[phase]

    def __iter__(self) -> Iterator[str]:
        return iter(self._seconds)

    def __len__(self) -> int:
        return len(self._seconds)

    def __repr__(self) -> str:
        return f"Times({self._seconds!r})"

    def added(self, **seconds: float) -> Times:
        """These times with `seconds` added (or replaced)."""
        return Times({**self._seconds, **seconds})

    def to_dict(self) -> dict[str, float]:
        known = [k for k in TIMES if k in self._seconds] + [k for k in self._seconds if k not in TIMES]
        return {k: round(self._seconds[k], 6) for k in known}
