"""The clearance zones that formula (5) keeps a path out of: non-empty, outermost."""

from __future__ import annotations

import bisect
from typing import Any

from ..numbers import Num
from ..scene.model import Scene, Zone


def zones(scene: Scene) -> list[Zone]:
    """The open clearance boxes (lo - d, hi + d) that are not empty and not inside
    another one (`outermost`), in the order of the obstacles.

    A zone is empty only when d = 0 and an obstacle is flat on some axis; such an
    obstacle constrains nothing, and formula (5) would wrongly forbid crossing it.
    """
    return outermost([(lo, hi) for lo, hi in scene.zones() if all(map(_below, lo, hi))])


def _below(a: Num, b: Num) -> bool:
    return a < b


# up to this many zones `outermost` needs no numpy: its import takes 0.07 s, and 4,096
# zones 59 ms in Python against 24 with it (8,192: 114 against 29)
SMALL_ZONE_COUNT = 6000


def outermost(zone_list: list[Zone], small: int = SMALL_ZONE_COUNT) -> list[Zone]:
    """The zones not inside another (of equal zones, the first), in their order: a
    segment clear of a zone is clear of every zone inside it, so formula (5) for those
    is implied and the set of paths stays the same.  On the paper's random scenes, where
    a box spans a third of the space per axis on average, this drops about half the
    zones of the largest rows.

    With the zones sorted largest first, a zone is dropped exactly when an earlier one
    contains it (a container is at least as large; ties go to the first)."""
    order = sorted(range(len(zone_list)), key=lambda i: -_volume(zone_list[i]))
    if len(zone_list) <= small:
        dropped = _inside_earlier([zone_list[i] for i in order])
    else:
        dropped = _inside_earlier_numpy([zone_list[i] for i in order])
    gone = {order[k] for k in dropped}
    return [z for i, z in enumerate(zone_list) if i not in gone]


def _inside_earlier(ordered: list[Zone]) -> set[int]:
    """Positions k of zones inside some zone at a position before k, by bit sets (Python
    ints, bit j for the zone at position j): per axis, the zones whose low end is <= k's
    are a prefix of the zones sorted by low end, and those whose high end is >= k's a
    prefix of them sorted by high end, falling; k is inside an earlier zone exactly when
    all these sets and the set of earlier positions share a bit.  A few bisections and
    ANDs per zone: 512 zones take ~3 ms, not the ~20 ms of testing pairs."""
    tests = []  # per axis and end: (sorted keys, prefix bit sets), keys negated for high ends
    for a in range(len(ordered[0][0]) if ordered else 0):
        for keys in ([lo[a] for lo, _ in ordered], [-hi[a] for _, hi in ordered]):
            order = sorted(range(len(ordered)), key=keys.__getitem__)
            prefix, bits = [0], 0
            for j in order:
                bits |= 1 << j
                prefix.append(bits)
            tests.append((keys, [keys[j] for j in order], prefix))
    out = set()
    for k in range(len(ordered)):
        common = (1 << k) - 1
        for keys, ranked, prefix in tests:
            common &= prefix[bisect.bisect_right(ranked, keys[k])]
            if not common:
                break
        else:
            out.add(k)
    return out


CONTAINERS = 256  # `_inside_earlier_numpy` tests against this many (largest) kept zones


def _inside_earlier_numpy(ordered: list[Zone], chunk: int = 64) -> set[int]:
    """`_inside_earlier` a chunk at a time: each chunk against itself and the largest
    `CONTAINERS` zones kept before it (a dropped zone's container is kept or inside a
    kept one).  With many zones a few contained ones may stay: that is always sound, and
    100,000 zones take a second rather than minutes."""
    import numpy as np

    values = [v for lo, hi in ordered for v in (*lo, *hi)]
    exact = all(isinstance(v, int) and abs(v) < 1 << 62 for v in values)
    table: Any = np.array(values, dtype=np.int64 if exact else object).reshape(len(ordered), 2, -1)
    lows, highs = table[:, 0, :], table[:, 1, :]
    kept = np.zeros(0, dtype=np.intp)
    out: set[int] = set()
    first = 0
    while first < len(ordered) and len(kept) < CONTAINERS:  # until the containers are all known
        rows = np.arange(first, min(first + chunk, len(ordered)))
        drop = _inside(np, lows, highs, rows, kept) | _inside_chunks(np, lows[rows], highs[rows])
        out.update(int(k) for k in rows[drop])
        kept = np.concatenate([kept, rows[~drop]])[:CONTAINERS]
        first += chunk
    # the rest with the containers fixed: many chunks per numpy call, the same answer
    block = chunk * 16
    for start in range(first, len(ordered), block):
        rows = np.arange(start, min(start + block, len(ordered)))
        drop = _inside(np, lows, highs, rows, kept) | _inside_chunks(np, lows[rows], highs[rows], chunk)
        out.update(int(k) for k in rows[drop])
    return out


def _inside(np: Any, lows: Any, highs: Any, rows: Any, kept: Any) -> Any:
    """Mask of `rows` inside one of the zones `kept` (axis by axis: numpy reduces a
    short last axis slowly)."""
    mask = np.ones((len(rows), len(kept)), dtype=bool)
    for a in range(lows.shape[1]):
        mask &= lows[kept, a][None, :] <= lows[rows, a][:, None]
        mask &= highs[rows, a][:, None] <= highs[kept, a][None, :]
    return mask.any(axis=1)


def _inside_chunks(np: Any, lo: Any, hi: Any, chunk: int | None = None) -> Any:
    """Mask of the zones inside an earlier zone of their own chunk (`chunk` zones each,
    the last one shorter; None: all one chunk)."""
    n, dim = lo.shape
    size = chunk or n
    pad = -n % size
    if pad:  # padding zones contain nothing and are inside nothing of the real ones
        lo = np.concatenate([lo, np.full((pad, dim), 1, dtype=lo.dtype)])
        hi = np.concatenate([hi, np.full((pad, dim), 0, dtype=hi.dtype)])
    lo, hi = lo.reshape(-1, size, dim), hi.reshape(-1, size, dim)
    within = np.tril(np.ones((size, size), dtype=bool), k=-1)[None]  # column j before row i only
    for a in range(dim):
        within = within & (lo[:, None, :, a] <= lo[:, :, None, a]) & (hi[:, :, None, a] <= hi[:, None, :, a])
    return within.any(axis=2).reshape(-1)[:n]


def _volume(zone: Zone) -> Num:
    total: Num = 1
    for a, b in zip(*zone, strict=True):
        total *= b - a
    return total
