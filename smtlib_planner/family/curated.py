"""The curated family: what `planc family OUT` writes with no selection options, the set
planc would submit to the library.

Candidates (`candidates`), every one a twin pair, the question at the fewest segments k
(sat) and at k - 1 (unsat), or at the shortest length L* within N (sat) and one step
below (unsat):

- `maps` (QF_IDL): maps that planc generates (cities, rooms, caves, mazes; `MAPS`) and
  the Moving AI maps bundled in `scenes/maps/`, a ladder of `LADDER` problems per map
  spread over their fewest segments k (by the grid planner), no two of one k;
- `maps-real` (QF_RDL): one or two problems of some of the maps over the reals;
- `maps-length` (QF_LIA; QF_LRA over the reals): one or two problems of some of the maps
  with a length limit at L* and L* - 1 step, within N = k + 2;
- `boxes3d` (QF_IDL): 3D spaces of thousands of small boxes, k by planc itself;
- `tablei` (QF_IDL): the paper's Table I rows at their phase transition;
- `incremental`: the `--minimize segments` search of a few maps' problems.

Every candidate file is measured as it is (`measure`: yices, z3 and cvc5, CPU seconds
within the status time limit) and its status is what at least two methods answer with
none against (the grid planner's exact answer among them where its grid is small
enough).  `select` then keeps pairs by the fastest solver's time, for a spread over
`BUCKETS`, and every logic.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Sequence
from fractions import Fraction
from typing import Any

from ..errors import GridTooLarge, PlancError
from ..scene.model import Scene

# generated maps: (kind, side, seed, the largest k asked); a maze's k runs to the hundreds
MAPS = (
    ("maze", 96, 2, 110),  # corridors 3 cells wide: k = 110 takes yices 15 s, in 4.8 MB
    ("maze", 96, 6, 110),
    ("maze", 96, 10, 110),
    ("maze", 128, 1, 75),  # corridors 2 wide, 840 rectangles
    ("maze", 64, 3, 60),
    ("cave", 256, 0, 60),  # 2,633 rectangles, k <= 18
    ("rooms", 192, 0, 60),
    ("city", 256, 0, 60),  # open streets: k <= 5
    ("maze", 96, 14, 110),
    ("maze", 96, 18, 110),
    ("maze", 128, 2, 130),  # corridors 3 wide: k to 200
)
BUNDLED = ("maze-32-32-4", "random-64-64-20", "room-64-64-16")  # scenes/maps: industrial
LADDER = 4  # problems per map, spread over their k
PROBLEMS = 40  # problems drawn on a generated map (or read from a bundled .scen) to choose from
# the maps whose ladder problems (rung 0: the largest k) are asked over the reals too, and
# with a length limit: (kind, side, seed) -> rungs
REAL = {("cave", 256, 0): (1,), ("maze", 96, 6): (0, 1)}
LENGTH = {("rooms", 192, 0): (1,), ("maze", 64, 3): (1,), ("maze", 96, 10): (0, 1)}
BOXES = ((1280, 4096, 0), (1280, 16384, 0))  # 3D: side, boxes, seed
TABLE1 = ((20, 4, 8), (40, 16, 10), (80, 32, 12))  # rows (W, M, N) with free starts at seeds 0-2
INCREMENTAL = (("rooms", 192, 0), ("maze-32-32-4", 0, 0))

# the fastest solver's CPU seconds: the buckets of difficulty, and the share of files to keep
BUCKETS = (("< 1 s", 0.0, 1.0), ("1-10 s", 1.0, 10.0), ("10-60 s", 10.0, 60.0), ("60-600 s", 60.0, 600.0))
EASY_PER_HARD = (0.6, 1.0)  # at most this many files of < 1 s and 1-10 s per file of >= 10 s


def bucket(seconds: float) -> int:
    """The index in BUCKETS of a file whose fastest solver took `seconds` (inf: none answered)."""
    for i, (_, lo, hi) in enumerate(BUCKETS):
        if lo <= seconds < hi:
            return i
    return len(BUCKETS) - 1


def select(pairs: Sequence[tuple[str, str, str, list[float]]]) -> tuple[set[str], list[str]]:
    """The pairs to keep, from (pair key, family, logic, each file's fastest seconds), in
    candidate order: every pair of 10 s or more (a pair's bucket is its harder file's), of
    the easier buckets at most EASY_PER_HARD files per hard file, taken round-robin over
    the families so that each stays in; and at least one pair of each logic.  Also what
    was left out, in words."""
    hard_files = sum(len(t) for _, _, _, t in pairs if bucket(max(t)) >= 2)
    kept: set[str] = {key for key, _, _, t in pairs if bucket(max(t)) >= 2}
    notes = []
    for b, share in ((1, EASY_PER_HARD[1]), (0, EASY_PER_HARD[0])):
        room = math.floor(share * max(hard_files, 1))
        inside = [p for p in pairs if bucket(max(p[3])) == b]
        taken = 0
        for key, _, _, times in _round_robin(inside):
            if taken + len(times) > room:
                continue
            kept.add(key)
            taken += len(times)
        left = sum(len(t) for k, _, _, t in inside if k not in kept)
        if left:
            limit = f"at most {share:g} per file of 10 s or more"
            notes.append(f"{left} files of {BUCKETS[b][0]} left out ({limit})")
    for logic in sorted({p[2] for p in pairs}):
        if not any(p[0] in kept for p in pairs if p[2] == logic):
            first = min((p for p in pairs if p[2] == logic), key=lambda p: -max(p[3]))
            kept.add(first[0])
            notes.append(f"{logic} kept with its hardest pair, {first[0]}")
    return kept, notes


def _round_robin(
    pairs: Sequence[tuple[str, str, str, list[float]]],
) -> Iterable[tuple[str, str, str, list[float]]]:
    """The pairs one family at a time in turn, each family's hardest first."""
    by_family: dict[str, list[tuple[str, str, str, list[float]]]] = {}
    for p in pairs:
        by_family.setdefault(p[1], []).append(p)
    queues = [sorted(v, key=lambda p: -max(p[3])) for v in by_family.values()]
    while any(queues):
        for q in queues:
            if q:
                yield q.pop(0)


def ladder(scenes: Sequence[tuple[int, Scene]], count: int) -> list[tuple[int, Scene]]:
    """`count` of the (k, scene) problems, spread evenly over their k from the largest
    down, no two of them asked at one N (two problems of one map at one N are near-copies:
    their k are 2 or more apart)."""
    by_k: dict[int, Scene] = {}
    for k, scene in scenes:
        by_k.setdefault(k, scene)
    ks: list[int] = []
    for k in sorted(by_k, reverse=True):
        if not ks or ks[-1] - k >= 2:
            ks.append(k)
    if len(ks) <= count:
        return [(k, by_k[k]) for k in ks]
    if count == 1:
        return [(ks[0], by_k[ks[0]])]
    picks = sorted({round(i * (len(ks) - 1) / (count - 1)) for i in range(count)})
    return [(ks[i], by_k[ks[i]]) for i in picks]


def map_scene(kind: str, side: int, seed: int) -> tuple[Any, str, str]:
    """A map to draw problems on: the grid, its name and category."""
    from ..scene.generate import MAP_MAKERS
    from ..scene.maps import GridMap, read_map

    if kind in BUNDLED:
        return read_map(os.path.join(_maps_folder(), f"{kind}.map")), kind, "industrial"
    name = f"{kind}-{side}-s{seed}"
    return GridMap(MAP_MAKERS[kind](side, seed), f"<generated {name}>", "movingai"), name, "random"


def _maps_folder() -> str:
    here = os.path.dirname(os.path.abspath(__file__))
    return os.path.join(here, "..", "..", "scenes", "maps")


def problems_of(kind: str, side: int, seed: int, kmax: int) -> tuple[str, str, list[tuple[int, Scene]]]:
    """A map's problems with their fewest segments k (2 <= k <= kmax)."""
    from ..scene.generate import map_problems
    from ..scene.maps import read_scen, scen_of, to_scene
    from ..solvers.grid import solve_grid

    grid, name, category = map_scene(kind, side, seed)
    if kind in BUNDLED:
        listed = read_scen(scen_of(os.path.join(_maps_folder(), f"{kind}.map")))
        step = max(1, len(listed) // PROBLEMS)
        problems = listed[::step]
    else:
        problems = map_problems(grid, seed, PROBLEMS)
    out = []
    for i, problem in enumerate(problems):
        try:
            scene, _ = to_scene(grid, problem, 4 * kmax, name=f"{name}-p{i}")
            k = solve_grid(scene).segments
        except (PlancError, GridTooLarge):  # a problem on a blocked cell: not a question
            continue
        if k is not None and 2 <= k <= kmax:
            out.append((k, scene))
    return name, category, out


def length_twins(scene: Scene) -> list[Scene] | None:
    """The scene with max_length L* (the shortest within its N) and L* - 1 step."""
    from ..numbers import exact
    from ..solvers.grid import solve_grid

    bound = scene._replace(max_length=scene.segments * max(scene.space) * scene.dim)
    try:
        best = solve_grid(bound).length
    except GridTooLarge:
        return None
    step = Fraction(1, scene.denominator())
    if best is None or best < step:
        return None
    return [bound._replace(max_length=exact(best)), bound._replace(max_length=exact(best - step))]


def real(scene: Scene) -> Scene:
    """The scene over the reals, clearance 1/2 (paths may run between the cells' centres)."""
    return scene._replace(domain="real", clearance=Fraction(1, 2), name=f"{scene.name}-real")


FEWEST_3D_TIMEOUT = 300.0  # seconds for planc to find a 3D scene's fewest segments


def fewest_3d(scene: Scene) -> int | None:
    """The fewest segments of a 3D scene too large for the grid planner: planc's own
    `--minimize segments` (its proof at k - 1 included), None when it does not finish."""
    from .. import api
    from ..errors import SolverError

    try:
        result = api.plan(scene, minimize="segments", timeout=FEWEST_3D_TIMEOUT)
    except SolverError:
        return None
    return result.segments if result.status == "sat" else None
