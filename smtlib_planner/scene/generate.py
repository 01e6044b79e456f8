"""Random scenes as in Section IV of the paper, seeded and deterministic.

Start, goal and every obstacle span are drawn uniformly inside the space; a span on
each axis is a sorted pair of uniform integers (the reading that reproduces the
paper's reachable counts).
"""

from __future__ import annotations

import random
from collections.abc import Sequence

from ..numbers import Num
from .model import Box, Point, Scene


def random_scene(
    space: Sequence[int],
    obstacles: int,
    segments: int,
    seed: int,
    clearance: Num = 1,
    max_length: Num | None = None,
) -> Scene:
    """The `seed`-th paper-style benchmark of a W x L (x H) space with M boxes."""
    rng = random.Random(f"planc:{list(space)}:{obstacles}:{seed}")
    dim = len(space)
    start = tuple(rng.randint(0, w) for w in space)
    goal = tuple(rng.randint(0, w) for w in space)
    boxes = []
    for _ in range(obstacles):
        spans = [sorted((rng.randint(0, w), rng.randint(0, w))) for w in space]
        boxes.append(Box(tuple(s[0] for s in spans), tuple(s[1] for s in spans)))
    name = "x".join(map(str, space)) + f"-M{obstacles}-seed{seed}"
    return Scene(
        space=tuple(space),
        start=start[:dim],
        goal=goal[:dim],
        obstacles=tuple(boxes),
        segments=segments,
        clearance=clearance,
        max_length=max_length,
        name=name,
        source=f"<generated {name}>",
    )


def small_boxes_scene(side: int, obstacles: int, segments: int, seed: int, max_box: int = 60) -> Scene:
    """A hard 3D benchmark: many small boxes, start and goal in opposite corners and free."""
    rng = random.Random(f"planc-small:{side}:{obstacles}:{seed}")
    start, goal = (5, 5, 5), (side - 10, side - 10, side - 10)
    boxes: list[Box] = []
    while len(boxes) < obstacles:
        lo = tuple(rng.randint(0, side - 1) for _ in range(3))
        box = Box(lo, tuple(min(side, v + rng.randint(0, max_box)) for v in lo))
        if not _inside(start, box.zone(1)) and not _inside(goal, box.zone(1)):
            boxes.append(box)
    name = f"small-boxes-{side}-M{obstacles}-seed{seed}"
    return Scene(
        space=(side,) * 3,
        start=start,
        goal=goal,
        obstacles=tuple(boxes),
        segments=segments,
        name=name,
        source=f"<generated {name}>",
    )


def _inside(point: Point, zone: tuple[Point, Point]) -> bool:
    """`point` lies in the open box `zone` (so no path can start or end there)."""
    return all(lo < p < hi for p, lo, hi in zip(point, *zone, strict=True))
