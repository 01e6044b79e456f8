"""A world's cover that can be cut finer where a proof of "no path" rests on it.

The import cuts the world into cells of side R and merges the blocked cells into boxes
(`mesh.merge`), each cut down to what blocks it (`mesh._tight`).  Here each merged box is
a **piece**: its region (the box of cells it was merged from), the side of those cells,
and its tight box.  Every point of the world lies in the tight box of some piece: a point
in a closed cell that is blocked lies in that cell's tight part, and every blocked cell
lies in the region of one piece.

**Cutting a piece** (`Pieces.refine`) covers its region again with cells of half the side
(the triangles and voxels that reach the region, the closed parts' insides by the parity of
all their triangles), merged and cut down the same way: the region's world is held by the
new pieces, whose tight boxes lie inside the old one's.  So the cover stays conservative
(every point of the world's surface stays in a piece; a path from outside into a closed
part crosses its surface), and only shrinks.  A piece is **final** (not cut again) when

- its cells are `FLOOR` halvings finer than R (R / 16: the scene's lattice unit, to which
  every obstacle is rounded out anyway), or
- its cut would take more than `MOST_CELLS` cells (a floor slab across a large world at
  R / 8): it is kept as it is, and said so.

Which pieces to cut is the caller's: the import of a robot that turns cuts the pieces under
the boxes that its lazy search for a plan loaded before it proved "no plan" (that proof
rests on those boxes alone), round by round, until a plan is found or every such piece is
tight (`planner.turning.turning_scene`).
"""

from __future__ import annotations

from typing import Any

from .mesh import Blocked, Lattice, World, _fill_inside, _tight, blocked_cells, merge

FLOOR = 4  # halvings of R at most: cells of R / 16
MOST_CELLS = 2_000_000  # cells of a piece's cut at most (a larger one is kept as it is)


class Pieces:
    """The pieces of a world's cover (module doc), as arrays: per piece its tight box
    (`lo`, `hi`, world units), its region's low corner and cells per axis, and its level
    (its cells are R / 2 ** level)."""

    def __init__(self, world: World, blocked: Blocked, lattice: Lattice) -> None:
        import numpy as np

        self.world = world
        self.resolution = lattice.step
        tri = world.triangles
        self.tri_lo = tri.min(axis=1) if len(tri) else np.zeros((0, 3))
        self.tri_hi = tri.max(axis=1) if len(tri) else np.zeros((0, 3))
        self.closed = tri[world.closed] if len(tri) else tri
        self.lo, self.hi, self.corner, self.cells = _merged(blocked, lattice)
        self.level = np.zeros(len(self.lo), dtype=np.int64)
        self.large = np.zeros(len(self.lo), dtype=bool)  # its cut would pass MOST_CELLS

    def __len__(self) -> int:
        return len(self.lo)

    def boxes(self) -> list[tuple[Any, Any]]:
        """The tight boxes, (low, high) per piece."""
        return list(zip(self.lo, self.hi, strict=True))

    def final(self, which: Any) -> Any:
        """Per piece of `which`: not to be cut again (at the floor, or too large)."""
        return (self.level[which] >= FLOOR) | self.large[which]

    def words(self, which: Any) -> str:
        """The pieces `which` in words: how many, at which cell sides, how many too large."""
        from collections import Counter

        sides = Counter(int(v) for v in self.level[which])
        at = ", ".join(f"{sides[k]} at side {self.resolution / 2**k:g}" for k in sorted(sides))
        large = int(self.large[which].sum())
        more = f"; {large} too large to cut" if large else ""
        return f"{len(which)} pieces of the world ({at}{more})"

    def refine(self, which: Any, report: Any = None) -> int:
        """Cut each piece of `which` (indices) that is not final at half its cells' side,
        and replace it by the pieces of its cut (at the end, in order); one whose cut
        would be too large is marked so.  Returns how many were cut."""
        import numpy as np

        say = report or (lambda step, done: None)
        which = np.unique(np.asarray(which, dtype=np.int64))
        which = which[~self.final(which)]
        gone, new = [], []
        for n, p in enumerate(which.tolist()):
            say("cutting the cover finer where it blocks", n / max(len(which), 1))
            cut = self._cut(p)
            if cut is None:
                self.large[p] = True
                continue
            gone.append(p)
            new.append((*cut, np.full(len(cut[0]), self.level[p] + 1)))
        if not gone:
            return 0
        keep = np.ones(len(self.lo), dtype=bool)
        keep[gone] = False
        self.lo = np.concatenate([self.lo[keep], *(part[0] for part in new)])
        self.hi = np.concatenate([self.hi[keep], *(part[1] for part in new)])
        self.corner = np.concatenate([self.corner[keep], *(part[2] for part in new)])
        self.cells = np.concatenate([self.cells[keep], *(part[3] for part in new)])
        self.level = np.concatenate([self.level[keep], *(part[4] for part in new)])
        fresh = np.zeros(sum(len(part[0]) for part in new), dtype=bool)
        self.large = np.concatenate([self.large[keep], fresh])
        return len(gone)

    def _cut(self, p: int) -> tuple[Any, Any, Any, Any] | None:
        """Piece p's region at half its cells' side: the new pieces' tight boxes, corners and
        cells (None when the cut would pass `MOST_CELLS`)."""
        import numpy as np

        step = self.resolution / 2 ** (int(self.level[p]) + 1)
        shape = tuple(int(v) for v in 2 * self.cells[p])
        if np.prod(shape) > MOST_CELLS:
            return None
        lattice = Lattice(self.corner[p], step, (shape[0], shape[1], shape[2]))
        region_lo, region_hi = self.corner[p], self.corner[p] + np.array(shape) * step
        slack = step  # the triangles that reach the region, and a hair more
        near = ((self.tri_lo <= region_hi + slack) & (self.tri_hi >= region_lo - slack)).all(axis=1)
        world = self.world
        voxels = world.voxels
        if len(voxels):
            reach = (voxels[:, 0] <= region_hi + slack) & (voxels[:, 1] >= region_lo - slack)
            voxels = voxels[reach.all(axis=1)]
        part = World(world.triangles[near], voxels, np.zeros(int(near.sum()), dtype=bool), world.source)
        blocked = blocked_cells(part, lattice)
        if len(self.closed):  # inside a closed part: the parity of all its triangles
            solid = np.zeros(shape, dtype=bool)
            _fill_inside(solid, self.closed, lattice)
            blocked = blocked._replace(cells=blocked.cells | solid, solid=solid)
        # inside the old tight box too: it holds the region's surface; a cell whose centre is
        # inside a closed part, outside the old box, held nothing the old box held
        return _merged(blocked, lattice, (self.lo[p], self.hi[p]))


def _merged(blocked: Blocked, lattice: Lattice, within: Any = None) -> tuple[Any, Any, Any, Any]:
    """The pieces of a lattice's blocked cells (`mesh.merge`, `mesh._tight`): their tight
    boxes (cut to `within`, (low, high), when given; a piece left empty dropped), corners
    and cells per axis."""
    import numpy as np

    lo, hi, corner, cells = [], [], [], []
    for first, last in merge(blocked.cells):
        t_lo, t_hi = _tight(blocked, lattice, first, last)
        if within is not None:
            t_lo, t_hi = np.maximum(t_lo, within[0]), np.minimum(t_hi, within[1])
            if not (t_lo <= t_hi).all():
                continue
        lo.append(t_lo)
        hi.append(t_hi)
        corner.append(lattice.low + np.array(first) * lattice.step)
        cells.append(np.array(last) - np.array(first) + 1)
    return _rows(lo, float), _rows(hi, float), _rows(corner, float), _rows(cells, "int64")


def _rows(rows: list[Any], kind: Any) -> Any:
    import numpy as np

    return np.array(rows, dtype=kind).reshape(-1, 3)
