"""The one refinement loop of the lazy strategy, the incremental decider and the
explanation: ask with part of the obstacles; while the answer is a path that hits an
obstacle left out, add what it hit and ask again."""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol, TypeVar


class Answered(Protocol):
    @property
    def status(self) -> str: ...


Asked = TypeVar("Asked")  # what a question carries: formulas to add, or a set of obstacles
Reply = TypeVar("Reply", bound=Answered)


def refine(
    ask: Callable[[Asked], Reply], more: Callable[[Reply], Asked | None], first: Asked
) -> tuple[Reply, int]:
    """`ask(first)`, then `ask(more(reply))` while the reply is sat and `more` finds
    something to add (None: its path is clear of every obstacle); the last reply and the
    number of questions."""
    reply = ask(first)
    rounds = 1
    while reply.status == "sat":
        added = more(reply)
        if added is None:
            break
        reply = ask(added)
        rounds += 1
    return reply, rounds
