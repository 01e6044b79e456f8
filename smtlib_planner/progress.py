"""What a long run is doing, for whoever shows it: the command line, on a terminal
(`cli.common.Steps`).  The planner says each step as it starts (`say`); nothing listens
unless a caller asks (`shown`), so a library user sees nothing and pays one call."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

Listener = Callable[[str, "float | None"], None]
_LISTENER: list[Listener | None] = [None]


def say(step: str, done: float | None = None) -> None:
    """Now doing `step` (`done` of it, 0 to 1, when known)."""
    listener = _LISTENER[0]
    if listener is not None:
        listener(step, done)


@contextmanager
def shown(listener: Listener) -> Iterator[None]:
    """`listener` hears every `say` while the block runs."""
    previous = _LISTENER[0]
    _LISTENER[0] = listener
    try:
        yield
    finally:
        _LISTENER[0] = previous
