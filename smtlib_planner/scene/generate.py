"""Generated scenes, seeded and deterministic: random boxes as in Section IV of the paper
(start, goal and every obstacle span drawn uniformly inside the space; a span on each
axis is a sorted pair of uniform integers, the reading that reproduces the paper's
reachable counts), many small 3D boxes, and grid maps like those of games and cities
(`MAP_MAKERS`: cities of irregular blocks, rooms with doors, mazes, caves, noise) with
problems drawn on them (`map_problems`).
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from ..numbers import Num
from .model import Box, Point, Scene

if TYPE_CHECKING:
    from .maps import GridMap, Problem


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


def map_problems(grid: GridMap, seed: int, count: int = 30) -> list[Problem]:
    """`count` start/goal pairs of free cells far apart, drawn with `seed`."""
    import numpy as np

    from .maps import Problem

    rows, cols = np.nonzero(~grid.blocked)
    rng = random.Random(f"auto-problems:{grid.source}:{seed}")
    out = []
    for _ in range(count):
        a, b = rng.randrange(len(rows)), rng.randrange(len(rows))
        out.append(Problem((int(cols[a]), int(rows[a])), (int(cols[b]), int(rows[b])), grid.source))
    return out


def city_map(size: int, seed: int) -> Any:
    """Blocks of buildings between streets; each block carved into irregular lots."""
    import numpy as np

    rng = np.random.default_rng([seed, 1])
    blocked = np.zeros((size, size), dtype=bool)
    r = 2
    while r < size - 4:
        h = int(rng.integers(8, 24))
        c = 2
        while c < size - 4:
            w = int(rng.integers(8, 24))
            block = blocked[r : min(r + h, size - 2), c : min(c + w, size - 2)]
            block[...] = True
            for _ in range(int(rng.integers(0, 5))):  # courtyards and notches
                y, x = int(rng.integers(0, block.shape[0])), int(rng.integers(0, block.shape[1]))
                block[y : y + int(rng.integers(1, 6)), x : x + int(rng.integers(1, 6))] = False
            c += w + int(rng.integers(2, 5))
        r += h + int(rng.integers(2, 5))
    return blocked


def rooms_map(size: int, seed: int) -> Any:
    """A grid of rooms of random widths, each wall with a door of random place."""
    import numpy as np

    rng = np.random.default_rng([seed, 2])
    blocked = np.zeros((size, size), dtype=bool)
    cuts = [0]
    while cuts[-1] < size - 12:
        cuts.append(cuts[-1] + int(rng.integers(8, 20)))
    cuts = [a for a in cuts if a < size - 1]
    for a in cuts[1:]:
        blocked[a, :] = True
        blocked[:, a] = True
    for a in cuts[1:]:
        for lo, hi in zip(cuts, [*cuts[1:], size], strict=True):
            if hi - lo > 3:
                d = int(rng.integers(lo + 1, hi - 2))
                blocked[a, d : d + 2] = False
                d = int(rng.integers(lo + 1, hi - 2))
                blocked[d : d + 2, a] = False
    return blocked


def maze_map(size: int, seed: int) -> Any:
    """A depth-first maze with corridors and walls 1-4 cells wide (by seed)."""
    import numpy as np

    width = 1 + seed % 4
    rng = random.Random(f"maze:{size}:{seed}")
    cell = width + 1
    n = (size - 1) // cell
    blocked = np.ones((size, size), dtype=bool)
    seen = {(0, 0)}
    stack = [(0, 0)]
    while stack:
        x, y = stack[-1]
        blocked[1 + y * cell : 1 + y * cell + width, 1 + x * cell : 1 + x * cell + width] = False
        nxt = [(x + dx, y + dy) for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))]
        nxt = [p for p in nxt if 0 <= p[0] < n and 0 <= p[1] < n and p not in seen]
        if not nxt:
            stack.pop()
            continue
        px, py = rng.choice(nxt)
        x0, x1 = sorted((x, px))
        y0, y1 = sorted((y, py))
        blocked[1 + y0 * cell : 1 + y1 * cell + width, 1 + x0 * cell : 1 + x1 * cell + width] = False
        seen.add((px, py))
        stack.append((px, py))
    return blocked


def cave_map(size: int, seed: int) -> Any:
    """Caves: random noise smoothed by a cellular automaton (game-map-like)."""
    import numpy as np

    rng = np.random.default_rng([seed, 4])
    blocked: Any = rng.random((size, size)) < 0.45
    for _ in range(5):
        p = np.pad(blocked, 1, constant_values=True)
        around = sum(
            p[1 + dy : 1 + dy + size, 1 + dx : 1 + dx + size] for dy in (-1, 0, 1) for dx in (-1, 0, 1)
        )
        blocked = around >= 5
    return blocked


def noise_map(size: int, seed: int) -> Any:
    """Random blocked cells, 20% of them (like Moving AI's random maps)."""
    import numpy as np

    return np.random.default_rng([seed, 5]).random((size, size)) < 0.2


MAP_MAKERS = {"city": city_map, "rooms": rooms_map, "maze": maze_map, "cave": cave_map, "noise": noise_map}


def robots_grid(side: int, robots: int, seed: int, blocked: float = 0.2) -> Scene:
    """A `side` x `side` grid of cells with a share `blocked` of them blocked at random (one
    unit obstacle per cell, clearance 1: the cells are the lattice points), and `robots`
    robots of size 1/2 on distinct free cells going to distinct free cells; `segments` 0
    (each robot's N is the caller's to set, `Robot.segments`).  The same arguments give
    the same scene."""
    from fractions import Fraction

    from .model import Robot

    rng = random.Random(seed)
    cells = [(c, r) for r in range(side) for c in range(side)]
    walls = set(rng.sample(cells, int(blocked * len(cells))))
    free = [p for p in cells if p not in walls]
    starts, goals = rng.sample(free, robots), rng.sample(free, robots)
    half = (Fraction(1, 2), Fraction(1, 2))
    return Scene(
        space=(side - 1, side - 1),
        start=starts[0],
        goal=goals[0],
        obstacles=tuple(Box(p, p) for p in sorted(walls)),
        clearance=1,
        name=f"grid{side}-k{robots}-s{seed}",
        robots=tuple(
            Robot(f"r{i}", s, g, half, 1) for i, (s, g) in enumerate(zip(starts, goals, strict=True))
        ),
    )
