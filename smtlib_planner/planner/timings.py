"""A plan's seconds per phase, summed as they are lapped: the one place where the
orchestration (`core`) and the lazy loop add up times, instead of sums kept by hand."""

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
