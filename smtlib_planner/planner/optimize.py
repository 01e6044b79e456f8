"""`--minimize segments|length`: optimal plans by a sequence of decisions, with proofs.

Fewest segments: from a first path with s segments, ask for at most k < s segments
(binary search) until the smallest sat k is found; the unsat answer for k - 1 is the
proof.  Shortest length (within N segments): binary search on the limit L over the
exact grid of possible lengths (multiples of 1 / the common denominator of the
scene's numbers), from the L1 distance of start and goal up to the first path's length;
the unsat answer just below the optimum is the proof.

Each decision is a `decide(variant)` call: a fresh solve of a fresh encoding through any
adapter (every solver in the registry), or a question to one incremental solver
(`decider.Decider`); the search is the same either way.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from fractions import Fraction

from ..errors import GridTooLarge, SolverError
from ..numbers import count, exact
from ..progress import say
from ..scene.model import Scene
from ..solvers.grid import solve_grid
from .path import length
from .reports import Goal, Minimized
from .runner import Result

Decide = Callable[[Scene], Result]


def _segments(result: Result) -> int:
    assert result.path is not None
    return len(result.path) - 1


def fewest_segments(scene: Scene, best: Result, decide: Decide) -> tuple[Result, Goal]:
    """The fewest segments, given a sat `best`; binary search below its count."""
    lo, hi = 0, _segments(best)  # unsat known for lo (0 segments unless start == goal)
    if hi == 0:
        return best, Goal(0, 0)
    solves = 0
    while hi - lo > 1:
        mid = (lo + hi) // 2
        solves += 1
        say(f"the fewest segments: more than {lo}, at most {hi}; asking {max(mid, 1)}")
        result = decide(scene._replace(segments=max(mid, 1)))
        if result.status == "sat":
            best, hi = result, min(_segments(result), mid)
        else:
            lo = mid
    proof = f"unsat with at most {count(hi - 1, 'segment')}" if hi > 1 else "a single segment is needed"
    return best, Goal(hi, solves, proof)


def _grid_hint(scene: Scene) -> Fraction | None:
    """The exact shortest length within N by planc's grid planner, when its grid is small
    enough: the search asks about it (and one step below) first.  Only a hint: the
    answers that decide are the solver's, so a wrong hint would cost solves, not
    correctness."""
    try:
        answer = solve_grid(scene._replace(max_length=scene.segments * max(scene.space)), timeout=5)
    except (GridTooLarge, SolverError):
        return None
    return answer.length if answer.status == "sat" else None


def shortest_length(
    scene: Scene, best: Result, decide: Decide, hint: Fraction | None = None
) -> tuple[Result, Goal]:
    """The shortest L1 length within the scene's N, given a sat `best`; `hint`, a
    likely optimum, is asked about first, then one step below it."""
    assert best.path is not None
    scale = scene.denominator()
    # every vertex coordinate of a shortest path is a candidate coordinate (see grid.py),
    # so the optimum is a multiple of 1/scale
    lower = sum(abs(Fraction(a) - Fraction(b)) for a, b in zip(scene.start, scene.goal, strict=True))
    lo = int(lower * scale) - 1  # no path is shorter than the L1 distance (a multiple too)
    # the optimum is a multiple of 1/scale and at most the length found, so at most hi/scale
    hi = math.floor(Fraction(length(best.path)) * scale)
    solves = 0
    probes = [] if hint is None else [int(hint * scale), int(hint * scale) - 1]
    while hi - lo > 1:
        while probes and not lo < probes[0] < hi:
            probes.pop(0)
        mid = probes.pop(0) if probes else (lo + hi) // 2
        solves += 1
        say(f"the shortest length: at most {Fraction(hi, scale)}; asking {Fraction(mid, scale)}")
        result = decide(scene._replace(max_length=exact(Fraction(mid, scale))))
        if result.status == "sat":
            best = result
            hi = math.floor(Fraction(length(result.path or [])) * scale)
        else:
            lo = mid
    value = Fraction(hi, scale)
    if Fraction(length(best.path or [])) > value:  # a solver path off the grid: ask for the optimum
        solves += 1
        best = decide(scene._replace(max_length=exact(value)))
    assert best.status == "sat"
    if hi > lower * scale:
        proof = f"unsat with length at most {Fraction(hi - 1, scale)}"
    else:
        proof = "equals the L1 distance from start to goal"
    return best, Goal(exact(value), solves, proof)


def minimize(scene: Scene, goals: list[str], decide: Decide, hints: bool = True) -> Result:
    """Solve, then optimise `goals` in order (segments first, then length among those).
    With `hints` the length search starts from the grid planner's optimum, when known."""
    best = decide(scene)
    if best.status != "sat":
        return best
    found: list[tuple[str, Goal]] = []
    for goal in goals:
        if goal == "segments":
            best, fewest = fewest_segments(scene, best, decide)
            scene = scene._replace(segments=max(int(fewest.value), 1))
            found.append((goal, fewest))
        else:
            hint = _grid_hint(scene) if hints else None
            best, shortest = shortest_length(scene, best, decide, hint)
            found.append((goal, shortest))
    return best._replace(minimize=Minimized(tuple(found)))
