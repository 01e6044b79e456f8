"""Hypothesis strategies for tiny random scenes."""

from __future__ import annotations

from hypothesis import strategies as st

from smtlib_planner.scene import Box, Scene


@st.composite
def tiny_int_scenes(draw, max_side: int = 6, with_length: bool | None = None) -> Scene:
    dim = draw(st.sampled_from([2, 2, 3]))
    side = max_side if dim == 2 else 4
    space = tuple(draw(st.integers(1, side)) for _ in range(dim))
    point = st.tuples(*(st.integers(0, w) for w in space))
    start, goal = draw(point), draw(point)
    boxes = []
    for _ in range(draw(st.integers(0, 3))):
        spans = [sorted(draw(st.tuples(st.integers(-1, w + 1), st.integers(-1, w + 1)))) for w in space]
        boxes.append(Box(tuple(s[0] for s in spans), tuple(s[1] for s in spans)))
    length = None
    use_length = draw(st.booleans()) if with_length is None else with_length
    if use_length:
        length = draw(st.integers(0, 3 * sum(space)))
    return Scene(
        space=space,
        start=start,
        goal=goal,
        obstacles=tuple(boxes),
        segments=draw(st.integers(1, 4)),
        clearance=draw(st.integers(0, 2)),
        max_length=length,
    )


@st.composite
def small_scenes(draw, domain: str = "int") -> Scene:
    """Random scenes for differential tests: int or real (quarter units), 2D or 3D."""
    from fractions import Fraction

    dim = draw(st.sampled_from([2, 3]))
    unit = Fraction(1, 4) if domain == "real" else 1
    top = 12 if dim == 2 else 8

    def num(lo: int, hi: int):  # a number of units in [lo, hi]
        v = draw(st.integers(lo, hi)) * unit
        return v.numerator if isinstance(v, Fraction) and v.denominator == 1 else v

    space = tuple(num(1, top) for _ in range(dim))
    point = lambda: tuple(num(0, int(w / unit)) for w in space)  # noqa: E731
    start, goal = point(), point()
    clearance = num(0, 2)
    allow_blocked = draw(st.integers(0, 9)) == 0  # mostly leave start and goal free
    boxes = []
    for _ in range(draw(st.integers(0, 5))):
        spans = [sorted((num(-1, int(w / unit) + 1), num(-1, int(w / unit) + 1))) for w in space]
        box = Box(tuple(s[0] for s in spans), tuple(s[1] for s in spans))
        if allow_blocked or not any(_in_zone(p, box, clearance) for p in (start, goal)):
            boxes.append(box)
    length = num(0, 3 * int(sum(space) / unit)) if draw(st.booleans()) else None
    return Scene(
        space=space,
        start=start,
        goal=goal,
        obstacles=tuple(boxes),
        segments=draw(st.integers(1, 6)),
        clearance=clearance,
        max_length=length,
        domain="real" if domain == "real" else "int",
    )


def _in_zone(point, box: Box, d) -> bool:
    return all(lo - d < p < hi + d for p, lo, hi in zip(point, box.lo, box.hi, strict=True))
