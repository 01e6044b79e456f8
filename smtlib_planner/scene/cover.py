"""Few rectangles that together cover exactly the blocked cells of a grid.

Greedy, overlaps allowed (an obstacle may lie over another): the first uncovered blocked
cell in reading order is the top-left corner of the next rectangle, and of the rectangles
of blocked cells with that corner that cannot grow right or down (one per step of the
staircase the runs below the cell make) the one covering the most uncovered cells is
taken.  Then each rectangle grows to a maximal one (left, up, right, down while the strip
beside it is all blocked), and every rectangle whose cells all lie in others is dropped.  The cover is run
on the grid and on its transpose and the smaller kept.  `runs()` is the plain partition
(each row's runs, equal runs of adjacent rows merged), the baseline it is measured against
(`benchmarks/map_cover.py`).
"""

from __future__ import annotations

from typing import Any

Rect = tuple[int, int, int, int]  # c0, r0, c1, r1: columns c0..c1, rows r0..r1, inclusive


def cover(blocked: Any) -> list[Rect]:
    """Rectangles of `blocked[r][c]` cells whose union is exactly the blocked cells."""
    import numpy as np

    blocked = np.asarray(blocked, dtype=bool)
    if blocked.size and blocked.all():  # one rectangle (a cut of a solid piece: most of them)
        return [(0, 0, blocked.shape[1] - 1, blocked.shape[0] - 1)]
    across = _greedy(blocked)
    down = [(c0, r0, c1, r1) for r0, c0, r1, c1 in _greedy(blocked.T)]
    return min(across, down, key=len)


def _greedy(blocked: Any) -> list[Rect]:
    import numpy as np

    rows, cols = blocked.shape
    below = np.zeros((rows + 1, cols), dtype=np.int64)  # blocked cells from (r, c) down
    for r in range(rows - 1, -1, -1):
        below[r] = (below[r + 1] + 1) * blocked[r]
    right = np.zeros((rows, cols + 1), dtype=np.int64)  # blocked cells from (r, c) right
    for c in range(cols - 1, -1, -1):
        right[:, c] = (right[:, c + 1] + 1) * blocked[:, c]
    covered = np.zeros((rows, cols), dtype=bool)
    rects: list[Rect] = []
    for r in range(rows):
        todo = np.flatnonzero(blocked[r] & ~covered[r])
        i = 0
        while i < len(todo):
            c = int(todo[i])
            if covered[r, c]:
                i += 1
                continue
            heights = np.minimum.accumulate(below[r, c : c + int(right[r, c])])
            steps = np.flatnonzero(np.diff(heights, append=0) != 0)  # widest at each height
            best, best_gain = (1, int(heights[0])), -1
            for w in (int(s) + 1 for s in steps):
                h = int(heights[w - 1])
                gain = int(w * h - np.count_nonzero(covered[r : r + h, c : c + w]))
                if gain > best_gain:
                    best, best_gain = (w, h), gain
            w, h = best
            covered[r : r + h, c : c + w] = True
            rects.append((c, r, c + w - 1, r + h - 1))
            i += 1
    return _pruned(_grown(rects, blocked, below, right), rows, cols)


def _grown(rects: list[Rect], blocked: Any, below: Any, right: Any) -> list[Rect]:
    """Each rectangle as large as it grows over blocked cells, one whole side at a time."""
    import numpy as np

    rows, cols = blocked.shape
    above = np.zeros((rows + 1, cols), dtype=np.int64)  # blocked cells from (r - 1, c) up
    for r in range(rows):
        above[r + 1] = (above[r] + 1) * blocked[r]
    left = np.zeros((rows, cols + 1), dtype=np.int64)  # blocked cells from (r, c - 1) left
    for c in range(cols):
        left[:, c + 1] = (left[:, c] + 1) * blocked[:, c]
    out = []
    for c0, r0, c1, r1 in rects:
        while True:  # each side in turn, as far as the whole strip beside it is blocked
            step = int(left[r0 : r1 + 1, c0].min())
            c0 -= step
            up = int(above[r0, c0 : c1 + 1].min())
            r0 -= up
            across = int(right[r0 : r1 + 1, c1 + 1].min())
            c1 += across
            down = int(below[r1 + 1, c0 : c1 + 1].min())
            r1 += down
            if not (step or up or across or down):
                break
        out.append((c0, r0, c1, r1))
    return out


def _pruned(rects: list[Rect], rows: int, cols: int) -> list[Rect]:
    """Without the rectangles every cell of which another one covers too (first ones first)."""
    import numpy as np

    count = np.zeros((rows, cols), dtype=np.int32)
    for c0, r0, c1, r1 in rects:
        count[r0 : r1 + 1, c0 : c1 + 1] += 1
    kept = []
    for c0, r0, c1, r1 in rects:
        cells = count[r0 : r1 + 1, c0 : c1 + 1]
        if cells.min() >= 2:
            cells -= 1
        else:
            kept.append((c0, r0, c1, r1))
    return kept


def runs(blocked: Any) -> list[Rect]:
    """The baseline partition: each row's maximal runs, merged with the same run of the row above."""
    import numpy as np

    blocked = np.asarray(blocked, dtype=bool)
    open_: dict[tuple[int, int], int] = {}  # (c0, c1) -> first row of the rectangle growing down
    out: list[Rect] = []
    for r in range(blocked.shape[0] + 1):
        row = blocked[r] if r < blocked.shape[0] else np.zeros(blocked.shape[1], dtype=bool)
        edges = np.flatnonzero(np.diff(np.concatenate(([0], row.astype(np.int8), [0]))))
        spans = {(int(a), int(b) - 1) for a, b in zip(edges[::2], edges[1::2], strict=True)}
        for span in [s for s in open_ if s not in spans]:
            out.append((span[0], open_.pop(span), span[1], r - 1))
        for span in spans:
            open_.setdefault(span, r)
    return out
