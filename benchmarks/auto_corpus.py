"""The corpus on which planc's `auto` strategy is fitted and validated (`benchmarks/auto.py`).

Every scene is a hard question: its fewest segments k (by the grid planner) and k - 1,
so each instance has a sat and an unsat twin.  Four families:

- `maps`: the Moving AI maps beside planc (`../shared/maps`), split **by map**: the fit
  set sees five maps, the validation set five others.  Per map, from 40 problems of its
  `.scen` (evenly spaced), the two with the most segments k.
- `gen2d`: maps that planc makes (cities of irregular blocks, rooms with doors, mazes of
  several corridor widths, caves, random noise; 128-384 cells a side), split by seed and by
  size: the fit set never sees a validation map's seed.
- `gen3d`: 3D spaces of many small boxes (`small_boxes_scene`, 100 to 16,384 of them at
  the density of `benchmarks/scale.py`), at k, k - 1 and a generous N = 12-20, split by seed.
- `table1`: the paper's Table I rows (random boxes in 3D, at the paper's N) whose start and
  goal are free (the rows of more obstacles have next to none), split by seed.

`corpus(split)` lists (family, label, scene); the split is "fit" or "validate".
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

from _common import ROOT

from smtlib_planner.errors import GridTooLarge
from smtlib_planner.scene.generate import MAP_MAKERS, _inside, map_problems, random_scene, small_boxes_scene
from smtlib_planner.scene.maps import GridMap, Problem, read_map, read_scen, to_scene
from smtlib_planner.scene.model import Scene
from smtlib_planner.solvers.grid import solve_grid

MAPS = Path(os.environ.get("PLANC_MAPS", ROOT / "scenes" / "maps"))  # where the .map files are (PLANC_MAPS)
FIT_MAPS = ("Boston_0_256", "den520d", "maze-32-32-4", "random-64-64-20", "room-64-64-16")
VALIDATE_MAPS = ("orz900d", "lak303d", "maze-128-128-2", "warehouse-20-40-10-2-1", "empty-48-48")
SPLITS = {"fit": (0, 1), "validate": (2, 3)}  # generated scenes' seeds
MAX_K = 60  # a question past it takes any solver minutes: not a useful timing
PER_MAP = 2


def corpus(split: str, only: str | None = None) -> Iterator[tuple[str, str, Scene]]:
    """The split's scenes (of the family `only`, when given)."""
    for family, label, scene in _corpus(split, only):
        if only in (None, family):
            yield family, label, scene


def _corpus(split: str, only: str | None = None) -> Iterator[tuple[str, str, Scene]]:
    names = FIT_MAPS if split == "fit" else VALIDATE_MAPS
    for name in names if only in (None, "maps") else ():
        grid = read_map(str(MAPS / f"{name}.map"))
        problems = read_scen(str(MAPS / f"{name}-random-1.scen"))
        step = max(1, len(problems) // 40)
        yield from _questions("maps", name, grid, problems[::step])
    for seed in SPLITS[split]:
        for kind, size in (("city", 256), ("rooms", 192), ("maze", 128), ("cave", 256), ("noise", 160)):
            if only not in (None, "gen2d"):
                break
            grid = GridMap(MAP_MAKERS[kind](size, seed), f"<{kind}-{size}-{seed}>", "movingai")
            yield from _questions("gen2d", f"{kind}-{size}-s{seed}", grid, map_problems(grid, seed))
        for side, m, n in (
            (371, 100, 12),
            (545, 316, 12),
            (640, 512, 18),
            (1280, 4096, 20),
            (1280, 16384, 20),
        ):
            if only not in (None, "gen3d"):
                break
            scene = small_boxes_scene(side, m, n, seed)
            yield "gen3d", f"boxes-{side}-M{m}-s{seed} N={n}", scene  # a generous N, as users give
            yield from _twins("gen3d", f"boxes-{side}-M{m}-s{seed}", scene)
    for w, m, n in (
        TABLE1_ROWS if only in (None, "table1") else ()
    ):  # at the paper's N, where start and goal are free
        for seed in range(0 if split == "fit" else 1, 48, 2):  # even seeds to fit, odd to validate
            scene = random_scene((w, w, w), m, n, seed)
            if not any(
                _inside(p, b.zone(scene.clearance))
                for b in scene.obstacles
                for p in (scene.start, scene.goal)
            ):
                yield "table1", f"{w}:{m}:{n} s{seed}", scene


TABLE1_ROWS = ((160, 16, 10), (320, 32, 12), (640, 32, 12), (320, 64, 14), (640, 64, 14))


def _twins(family: str, label: str, scene: Scene, limit: int = MAX_K) -> Iterator[tuple[str, str, Scene]]:
    """The scene at its fewest segments k and at k - 1 (nothing when k is 1 or unknown)."""
    try:
        k = solve_grid(scene._replace(segments=limit)).segments
    except GridTooLarge:
        k = _lazy_k(scene, limit)
    if k is None or k < 2 or k > limit:
        return
    for n in (k, k - 1):
        yield family, f"{label} N={n} (k={k})", scene._replace(segments=n)


def _lazy_k(scene: Scene, limit: int) -> int | None:
    """The fewest segments by planc itself, where the grid is too large for the grid planner."""
    from smtlib_planner import api

    result = api.plan(scene._replace(segments=limit), minimize="segments", timeout=120)
    return result.segments


def _questions(
    family: str, name: str, grid: GridMap, problems: list[Problem]
) -> Iterator[tuple[str, str, Scene]]:
    ranked = []
    for i, problem in enumerate(problems):
        try:
            scene, _ = to_scene(grid, problem, MAX_K)
        except Exception:  # a problem whose start or goal is blocked on this map: skipped
            continue
        k = solve_grid(scene).segments
        if k is not None and 2 <= k <= MAX_K:
            ranked.append((k, i, scene))
    ranked.sort(key=lambda t: (-t[0], t[1]))
    for k, i, scene in ranked[:PER_MAP]:
        for n in (k, k - 1):
            yield family, f"{name} p{i} N={n} (k={k})", scene._replace(segments=n, name=f"{name}-p{i}")
