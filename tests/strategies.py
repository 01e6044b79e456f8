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
