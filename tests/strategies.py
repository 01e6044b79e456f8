"""Hypothesis strategies for small random scenes."""

from __future__ import annotations

from fractions import Fraction

from hypothesis import strategies as st

from smtlib_planner.scene.model import Box, Scene


@st.composite
def small_scenes(
    draw,
    domain: str = "int",
    sides: tuple[int, int] = (12, 8),
    max_boxes: int = 5,
    max_segments: int = 6,
    blocked: float = 0.1,
) -> Scene:
    """Random scenes: int or real (quarter units), 2D or 3D (space up to `sides` units per
    axis); start or goal inside a zone only with probability about `blocked`."""
    dim = draw(st.sampled_from([2, 3]))
    unit = Fraction(1, 4) if domain == "real" else Fraction(1)
    top = sides[0] if dim == 2 else sides[1]

    def num(lo: int, hi: int) -> int | Fraction:  # a number of units in [lo, hi]
        v = draw(st.integers(lo, hi)) * unit
        return v.numerator if v.denominator == 1 else v

    space = tuple(num(1, top) for _ in range(dim))
    units = [int(w / unit) for w in space]
    start = tuple(num(0, u) for u in units)
    goal = tuple(num(0, u) for u in units)
    clearance = num(0, 2)
    allow_blocked = draw(st.floats(0, 1)) < blocked
    boxes = []
    for _ in range(draw(st.integers(0, max_boxes))):
        spans = [sorted((num(-1, u + 1), num(-1, u + 1))) for u in units]
        box = Box(tuple(s[0] for s in spans), tuple(s[1] for s in spans))
        if allow_blocked or not any(_in_zone(p, box, clearance) for p in (start, goal)):
            boxes.append(box)
    length = num(0, 3 * sum(units)) if draw(st.booleans()) else None
    return Scene(
        space=space,
        start=start,
        goal=goal,
        obstacles=tuple(boxes),
        segments=draw(st.integers(1, max_segments)),
        clearance=clearance,
        max_length=length,
        domain="real" if domain == "real" else "int",
    )


def tiny_int_scenes() -> st.SearchStrategy[Scene]:
    """Scenes small enough for the brute-force search over every integer point; start
    and goal are often blocked, which exercises the encoder without the presolve."""
    return small_scenes("int", sides=(6, 4), max_boxes=3, max_segments=4, blocked=0.5)


def _in_zone(point, box: Box, d) -> bool:
    return all(lo - d < p < hi + d for p, lo, hi in zip(point, box.lo, box.hi, strict=True))
