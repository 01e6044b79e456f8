"""3D worlds in: a mesh (any format trimesh reads), a binvox voxel file or an OctoMap `.bt`
tree (through octomap-python, where its wheel installs), as a scene whose
boxes conservatively cover every robot position that collides.

The robot is a box that translates: at reference point p it occupies [p - a, p + b] (a, b
per axis: its extent below and above p).  The world is cut into cells of side R (the
resolution).  A cell is **blocked** when it meets a triangle of the world (an exact
separating-axis test of the closed cell against the triangle, a hair wider for rounding),
lies inside a closed (watertight) part of the mesh (parity of a ray's crossings at its
centre), or meets a filled voxel.  Blocked cells are merged into boxes (per layer the
exact rectangle cover of `cover.py`, then equal rectangles of consecutive layers into
slabs).  Each merged box is then cut down to what blocks it (its solid cells whole, and
for its surface cells the union of each triangle's bounding box cut to the cell), grown by
the robot (b below, a above) and rounded outward to a lattice of unit u = R / SUB, as an
obstacle with clearance u.  The scene is the world shifted (`frame`: world = origin +
coordinate, the origin the low corner of the space), so start, goal and path keep the
world's numbers and units; its domain is real unless every number is whole.

Why that is conservative: if the robot box at p meets a triangle at a point q, q lies in a
closed cell C, which is blocked, in some merged box B; q lies in the triangle's bounding
box cut to C, so in B's cut-down box [L, H]; then p lies in [L - b, H + a], and that closed
box lies inside the open zone (lo - u, hi + u) of B's obstacle, as lo = u ceil((L - b) / u)
and hi = u floor((H + a) / u) (rounded out by an eighth of a unit more, `MARGIN`, so that a
path keeps at least u / 8 from the world).  The same holds for a filled voxel and for a point
inside a closed part (their cells count whole).  So every path of the scene is free for the
robot's box, and an `unsat` is a proof about the cover.  The cover is looser than the
world by at most a cell (a diagonal surface's cells) plus two and an eighth units on each side; its
looseness is measured (`looseness`).
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from fractions import Fraction
from typing import Any, NamedTuple

from ..errors import SceneError, SceneProblem
from ..numbers import Num, exact
from .model import Box, Domain, Frame, Scene

MAX_CELLS = 20_000_000  # cells of the lattice an import may cut the world into (a bool each)
EPS = 1e-9  # the cell's half-side grows by EPS x R in the overlap tests (rounding, outward)
CHUNK = 1 << 20  # (triangle, cell) pairs tested at once


class World(NamedTuple):
    """What a world file holds: triangles (T x 3 x 3, world units), filled voxels as boxes
    (V x 2 x 3: low and high corners), and which triangles bound a closed part."""

    triangles: Any
    voxels: Any
    closed: Any  # bool per triangle: part of a watertight component (its inside is filled)
    source: str


class Cover(NamedTuple):
    scene: Scene
    cells: tuple[int, int, int]  # the lattice's cells per axis
    blocked: int  # blocked cells
    boxes: int  # boxes after merging


Report = Callable[[str, float | None], None] | None  # (step, share done), as `cover_world` says


def _quiet(step: str, done: float | None) -> None:
    """A report that shows nothing."""


def fail(source: str, field: str, message: str) -> SceneError:
    return SceneError([SceneProblem(source, 0, 0, field, message)])


def read_world(path: str) -> World:
    """The triangles (or voxels) of a mesh file; a one-line `SceneError` for a file that
    is missing, not a mesh, empty, or has a coordinate that is not finite."""
    import logging

    import numpy as np

    logging.getLogger("trimesh").setLevel(logging.ERROR)  # its fall-back notices are not ours
    try:
        import trimesh
    except ImportError:  # pragma: no cover - a dependency
        raise fail(path, "", "reading meshes needs trimesh (pip install trimesh)") from None
    from ..files import note_input

    if not os.path.exists(path):
        raise fail(path, "", "cannot read: no such file")
    if not os.path.isfile(path):
        raise fail(path, "", "cannot read: not a regular file (a mesh is read from a file)")
    note_input(path)
    if path.lower().endswith(".bt"):
        return read_octomap(path)
    try:
        as_written: dict[str, Any] = {} if path.lower().endswith(".binvox") else {"process": False}  # NaN too
        loaded: Any = trimesh.load(path, **as_written)
    except ImportError:  # trimesh guesses a text encoding with an optional module: not ours to name
        raise fail(path, "", "not a mesh or voxel file trimesh can read (neither binary nor text)") from None
    except Exception as exc:  # trimesh raises many kinds for a file it cannot parse
        raise fail(
            path, "", f"not a mesh or voxel file trimesh can read ({type(exc).__name__}: {str(exc)[:200]})"
        ) from None
    empty = np.zeros((0, 3, 3))
    if isinstance(loaded, trimesh.voxel.VoxelGrid):
        centres = np.asarray(loaded.points, dtype=float)
        pitch = np.broadcast_to(np.asarray(loaded.pitch, dtype=float), (3,))
        voxels = np.stack([centres - pitch / 2, centres + pitch / 2], axis=1)
        if not len(voxels):
            raise fail(path, "", "the voxel file has no filled voxel")
        _finite(path, voxels)
        return World(empty, voxels, np.zeros(0, dtype=bool), path)
    if isinstance(loaded, trimesh.Scene):
        loaded = loaded.to_geometry() if hasattr(loaded, "to_geometry") else loaded.dump(concatenate=True)
    if not isinstance(loaded, trimesh.Trimesh):
        raise fail(path, "", f"holds no triangles (a {type(loaded).__name__})")
    triangles = np.asarray(loaded.triangles, dtype=float)
    if not len(triangles):
        raise fail(path, "", "the mesh has no triangle")
    _finite(path, triangles)
    return World(triangles, np.zeros((0, 2, 3)), closed_triangles(np.asarray(loaded.faces), triangles), path)


def read_octomap(path: str) -> World:
    """An OctoMap binary tree (`.bt`): its occupied leaves as voxels (a cube of the leaf's
    size about its centre, grown by a millionth of it for the tree's float32 centres)."""
    import numpy as np

    try:
        import octomap
    except ImportError:
        raise fail(
            path, "", "reading OctoMap .bt files needs octomap-python (pip install octomap-python)"
        ) from None
    tree = octomap.OcTree(0.1)
    if not tree.readBinary(path.encode()):
        raise fail(path, "", "not an OctoMap binary tree (.bt) octomap can read")
    rows = [
        (*leaf.getCoordinate(), leaf.getSize()) for leaf in tree.begin_leafs() if tree.isNodeOccupied(leaf)
    ]
    if not rows:
        raise fail(path, "", "the tree has no occupied voxel")
    leaves = np.asarray(rows, dtype=float)
    half = leaves[:, 3:4] / 2 * (1 + 1e-6)
    voxels = np.stack([leaves[:, :3] - half, leaves[:, :3] + half], axis=1)
    _finite(path, voxels)
    return World(np.zeros((0, 3, 3)), voxels, np.zeros(0, dtype=bool), path)


def _finite(path: str, values: Any) -> None:
    import numpy as np

    if not np.isfinite(values).all():
        raise fail(path, "", "a vertex coordinate is not a finite number (NaN or inf)")


def vertex_mean(triangles: Any) -> Any:
    """A robot mesh's reference point as OMPL.app takes it: the mean of its vertices, each
    once (assimp joins identical vertices, and `scene::sceneCenter` averages the vertex
    list), not of the triangles' corners, where a vertex counts once per triangle."""
    import numpy as np

    return np.unique(np.asarray(triangles, dtype=float).reshape(-1, 3), axis=0).mean(axis=0)


def closed_triangles(faces: Any, triangles: Any) -> Any:
    """Per triangle: whether its connected part (by shared vertex positions) is watertight,
    every edge shared by exactly two of its triangles."""
    import numpy as np

    # vertices by position, so that copies at one point join (files that repeat vertices)
    flat = triangles.reshape(-1, 3)
    _, vid = np.unique(flat, axis=0, return_inverse=True)
    vid = vid.reshape(-1, 3)
    n = int(vid.max()) + 1
    label = np.arange(n)
    while True:  # each vertex takes the least label of its triangles, until none changes
        least = label[vid].min(axis=1)
        new = label.copy()
        np.minimum.at(new, vid.ravel(), np.repeat(least, 3))
        new = new[new]
        if (new == label).all():
            break
        label = new
    part = label[vid[:, 0]]
    edges = np.sort(np.concatenate([vid[:, [0, 1]], vid[:, [1, 2]], vid[:, [2, 0]]]), axis=1)
    _, inverse, counts = np.unique(edges, axis=0, return_inverse=True, return_counts=True)
    per_edge = counts[inverse.ravel()].reshape(3, -1).T  # each triangle's three edges' counts
    open_parts = np.unique(part[(per_edge != 2).any(axis=1)])
    return ~np.isin(part, open_parts)


def overlaps(v0: Any, v1: Any, v2: Any, half: Any) -> Any:
    """Per row: whether the triangle (v0, v1, v2), given relative to a box's centre, meets
    the closed box of half-sides `half` (the 13 axes of the separating-axis theorem)."""
    import numpy as np

    ok = (np.minimum(np.minimum(v0, v1), v2) <= half).all(axis=1)
    ok &= (np.maximum(np.maximum(v0, v1), v2) >= -half).all(axis=1)
    e0, e1, e2 = v1 - v0, v2 - v1, v0 - v2
    normal = np.cross(e0, e1)
    ok &= np.abs((normal * v0).sum(axis=1)) <= (half * np.abs(normal)).sum(axis=1)
    for e in (e0, e1, e2):
        for axis in range(3):
            unit = np.zeros(3)
            unit[axis] = 1.0
            a = np.cross(unit, e)
            p = np.stack([(v * a).sum(axis=1) for v in (v0, v1, v2)])
            r = (half * np.abs(a)).sum(axis=1)
            ok &= ~((p.min(axis=0) > r) | (p.max(axis=0) < -r))
    return ok


class Lattice(NamedTuple):
    """Cells of side `step`; cell i along an axis spans [low + i step, low + (i + 1) step]."""

    low: Any  # world corner of cell (0, 0, 0)
    step: float
    shape: tuple[int, int, int]


class Blocked(NamedTuple):
    """The blocked cells, and what in each blocks it: `solid` cells (inside a closed part)
    block whole; what blocks any other cell lies within its `tight` box (per cell id in
    `ids`, sorted: the union of each triangle's bounding box, or voxel, cut to the cell)."""

    cells: Any  # bool, the lattice's shape
    solid: Any  # bool, the lattice's shape
    ids: Any  # flat ids of the surface cells, sorted
    tight_lo: Any  # per id, world corner
    tight_hi: Any


def blocked_cells(world: World, lattice: Lattice, report: Report = None) -> Blocked:
    """The cells that meet a triangle, a filled voxel, or lie inside a closed part
    (`report`, if given, hears how far: `cover_world`)."""
    import numpy as np

    say = report or _quiet

    solid = np.zeros(lattice.shape, dtype=bool)
    top = np.array(lattice.shape) - 1
    step, low = lattice.step, lattice.low
    tri = world.triangles
    found: list[tuple[Any, Any, Any]] = []
    if len(tri):
        lo = np.clip(np.floor((tri.min(axis=1) - low) / step - EPS).astype(np.int64), 0, None)
        hi = np.minimum(np.floor((tri.max(axis=1) - low) / step + EPS).astype(np.int64), top)
        keep = (lo <= hi).all(axis=1)
        ids, lo, hi = np.flatnonzero(keep), lo[keep], hi[keep]
        counts = np.prod(hi - lo + 1, axis=1)
        half = np.full(3, step / 2 * (1 + 2 * EPS))
        start = 0
        while start < len(ids):  # triangles in groups of about CHUNK candidate cells
            say("covering the world", start / len(ids))
            stop = start + max(1, int(np.searchsorted(np.cumsum(counts[start:]), CHUNK)))
            found.append(_mark_triangles(tri[ids[start:stop]], lo[start:stop], hi[start:stop], lattice, half))
            start = stop
        if world.closed.any():
            say("filling the closed parts", None)
            _fill_inside(solid, tri[world.closed], lattice)
    if len(world.voxels):  # cell i meets [l, h] iff i <= h' and i + 1 >= l'; cut to the cell
        v_lo, v_hi = world.voxels[:, 0], world.voxels[:, 1]
        i0 = np.clip(np.ceil((v_lo - low) / step - EPS).astype(np.int64) - 1, 0, None)
        i1 = np.minimum(np.floor((v_hi - low) / step + EPS).astype(np.int64), top)
        keep = (i0 <= i1).all(axis=1)
        owner, cell = _cells(i0[keep], i1[keep])
        corner = low + cell * step
        t_lo = np.maximum(v_lo[keep][owner], corner)
        t_hi = np.maximum(np.minimum(v_hi[keep][owner], corner + step), t_lo)
        found.append((np.ravel_multi_index(cell.T, lattice.shape), t_lo, t_hi))
    cells = solid.copy()
    if not found:
        return Blocked(cells, solid, np.zeros(0, dtype=np.int64), np.zeros((0, 3)), np.zeros((0, 3)))
    flat = np.concatenate([f[0] for f in found])
    t_lo, t_hi = np.concatenate([f[1] for f in found]), np.concatenate([f[2] for f in found])
    order = np.argsort(flat, kind="stable")
    flat, t_lo, t_hi = flat[order], t_lo[order], t_hi[order]
    ids, first = np.unique(flat, return_index=True)
    cells.ravel()[ids] = True
    return Blocked(cells, solid, ids, np.minimum.reduceat(t_lo, first), np.maximum.reduceat(t_hi, first))


def _cells(lo: Any, hi: Any) -> tuple[Any, Any]:
    """Every cell of the index boxes lo..hi (rows, inclusive): which box, and the cell."""
    import numpy as np

    sizes = hi - lo + 1
    counts = np.prod(sizes, axis=1)
    owner = np.repeat(np.arange(len(lo)), counts)
    rank = np.arange(len(owner)) - np.repeat(np.cumsum(counts) - counts, counts)
    sy, sz = sizes[owner, 1], sizes[owner, 2]
    return owner, lo[owner] + np.stack([rank // (sy * sz), (rank // sz) % sy, rank % sz], axis=1)


def _mark_triangles(tri: Any, lo: Any, hi: Any, lattice: Lattice, half: Any) -> tuple[Any, Any, Any]:
    """The (flat id, tight low, tight high) of every (triangle, cell) pair that meets."""
    import numpy as np

    owner, cell = _cells(lo, hi)
    corner = lattice.low + cell * lattice.step
    centre = corner + 0.5 * lattice.step
    t = tri[owner]
    hit = overlaps(t[:, 0] - centre, t[:, 1] - centre, t[:, 2] - centre, half)
    c, t, corner = cell[hit], t[hit], corner[hit]
    tight_lo = np.maximum(t.min(axis=1), corner)
    tight_hi = np.minimum(t.max(axis=1), corner + lattice.step)
    tight_lo = np.minimum(tight_lo, tight_hi)  # a triangle that touches the cell's face only
    return np.ravel_multi_index(c.T, lattice.shape), tight_lo, tight_hi


def _fill_inside(blocked: Any, tri: Any, lattice: Lattice) -> None:
    """Cells whose centre is inside the closed triangles: odd crossings of a ray up the
    z axis through the centre (moved off the lattice by a hair, so that it meets no edge
    of a mesh drawn on the lattice)."""
    import numpy as np

    nx, ny, nz = lattice.shape
    step = lattice.step
    shift = np.array([0.3183098861, 0.2718281828]) * 1e-6 * step
    x = lattice.low[0] + (np.arange(nx) + 0.5) * step + shift[0]
    y = lattice.low[1] + (np.arange(ny) + 0.5) * step + shift[1]
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    ix0 = np.clip(np.ceil((np.minimum(np.minimum(a[:, 0], b[:, 0]), c[:, 0]) - x[0]) / step), 0, nx).astype(
        int
    )
    ix1 = np.clip(
        np.floor((np.maximum(np.maximum(a[:, 0], b[:, 0]), c[:, 0]) - x[0]) / step), -1, nx - 1
    ).astype(int)
    iy0 = np.clip(np.ceil((np.minimum(np.minimum(a[:, 1], b[:, 1]), c[:, 1]) - y[0]) / step), 0, ny).astype(
        int
    )
    iy1 = np.clip(
        np.floor((np.maximum(np.maximum(a[:, 1], b[:, 1]), c[:, 1]) - y[0]) / step), -1, ny - 1
    ).astype(int)
    cols, heights = [], []
    for t in np.flatnonzero((ix0 <= ix1) & (iy0 <= iy1)):
        mx, my = np.meshgrid(np.arange(ix0[t], ix1[t] + 1), np.arange(iy0[t], iy1[t] + 1), indexing="ij")
        gx, gy = mx.ravel(), my.ravel()
        px, py = x[gx], y[gy]
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = a[t], b[t], c[t]
        det = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy)
        if det == 0:
            continue  # seen edge-on from below: no crossing
        l1 = ((by - cy) * (px - cx) + (cx - bx) * (py - cy)) / det
        l2 = ((cy - ay) * (px - cx) + (ax - cx) * (py - cy)) / det
        inside = (l1 >= 0) & (l2 >= 0) & (l1 + l2 <= 1)
        cols.append(gx[inside] * ny + gy[inside])
        heights.append(l1[inside] * az + l2[inside] * bz + (1 - l1[inside] - l2[inside]) * cz)
    if not cols:
        return
    col, z = np.concatenate(cols), np.concatenate(heights)
    span = float(np.ptp(z)) + (nz + 2) * step + 1.0
    key = np.sort(z + col * span)
    centres = lattice.low[2] + (np.arange(nz) + 0.5) * step
    every = np.arange(nx * ny)
    below = np.searchsorted(key, centres[None, :] + (every * span)[:, None])
    before = np.searchsorted(key, every * span + float(z.min()) - 1.0)
    inside = ((below - before[:, None]) % 2 == 1).reshape(nx, ny, nz)
    blocked |= inside


def merge(blocked: Any) -> list[tuple[tuple[int, int, int], tuple[int, int, int]]]:
    """Boxes of cells (inclusive index ranges) whose union is exactly the blocked cells:
    each z layer's rectangle cover, equal rectangles of consecutive layers as one slab."""
    from .cover import cover

    boxes = []
    open_rects: dict[tuple[int, int, int, int], int] = {}  # rectangle -> its first layer
    for k in range(blocked.shape[2] + 1):
        layer = set(cover(blocked[:, :, k].T)) if k < blocked.shape[2] and blocked[:, :, k].any() else set()
        for rect in [r for r in open_rects if r not in layer]:
            c0, r0, c1, r1 = rect
            boxes.append(((c0, r0, open_rects.pop(rect)), (c1, r1, k - 1)))
        for rect in layer:
            open_rects.setdefault(rect, k)
    return boxes


def frac(v: float) -> Fraction:
    """A float as the exact decimal it prints as (0.1 is 1/10)."""
    return Fraction(repr(float(v)))


SUB = 16  # lattice units per cell: the zones' margin (the clearance, one unit) is 1/16 of a cell
# Lattice units of margin, outward, when a world box becomes an obstacle: its zone then keeps
# a robot box at least MARGIN units (R / 128) from the world.  With 1e-6 (rounding alone) a
# plan could pass a wall 1e-7 away, and FCL, as OMPL.app checks states, calls that a contact.
MARGIN = 1 / 8


def cover_world(
    world: World,
    resolution: float,
    start: tuple[float, ...],
    goal: tuple[float, ...],
    below: tuple[float, ...],
    above: tuple[float, ...],
    bounds: tuple[tuple[float, ...], tuple[float, ...]] | None,
    segments: int,
    name: str,
    report: Report = None,
) -> Cover:
    """The scene of `world` for a robot occupying [p - below, p + above] at p (see the
    module doc); its reference point ranges over `bounds` (default: the world's bounding
    box grown by the robot).  `report(step, share done or None)`, if given, hears each
    step as it starts and how far the covering is (`cli.common.Steps` shows it)."""
    import numpy as np

    say = report or _quiet

    source = world.source
    a, b = _robot(source, resolution, below, above)
    origin, space = _space(world, resolution, a, b, bounds)
    lattice = _lattice(source, resolution, origin, space, a, b)
    say("covering the world", 0.0)
    blocked = blocked_cells(world, lattice, say)
    say("merging the blocked cells into boxes", None)
    grown = _obstacles(blocked, lattice, resolution, origin, space, a, b)
    obstacles = tuple(joined_boxes(grown, exact(frac(resolution) / SUB)))
    ends = {key: _end(source, key, point, origin, space) for key, point in (("start", start), ("goal", goal))}
    scene = Scene(
        space=tuple(map(exact, space)),
        start=tuple(map(exact, ends["start"])),
        goal=tuple(map(exact, ends["goal"])),
        obstacles=obstacles,
        segments=segments,
        clearance=exact(frac(resolution) / SUB),
        domain=domain_of([*space, *ends["start"], *ends["goal"]], obstacles),
        name=name,
        source=source,
        frame=Frame(origin, (1, 1, 1)),
        cover="conservative",
    )
    _ends_clear(scene, {"start": start, "goal": goal})
    return Cover(scene, lattice.shape, int(np.asarray(blocked.cells).sum()), len(obstacles))


def domain_of(points: Sequence[Num], *boxes: Sequence[Box]) -> Domain:
    """ "int" when every number of an import (the space, the ends, the boxes) is whole."""
    numbers = [*points, *(v for part in boxes for box in part for v in (*box.lo, *box.hi))]
    return "int" if all(Fraction(v).denominator == 1 for v in numbers) else "real"


def _robot(
    source: str, resolution: float, below: tuple[float, ...], above: tuple[float, ...]
) -> tuple[Any, Any]:
    """The robot's extents below and above its reference point, checked, as arrays."""
    import numpy as np

    if not (math.isfinite(resolution) and resolution > 0):
        raise fail(source, "--resolution", f"must be a positive number, got {resolution!r}")
    a, b = np.asarray(below, dtype=float), np.asarray(above, dtype=float)
    if not (np.isfinite(a).all() and np.isfinite(b).all() and (a >= 0).all() and (b >= 0).all()):
        raise fail(source, "--robot-size", "the robot's extents must be finite and >= 0")
    return a, b


def _space(
    world: World,
    resolution: float,
    a: Any,
    b: Any,
    bounds: tuple[tuple[float, ...], tuple[float, ...]] | None,
) -> tuple[tuple[Fraction, ...], tuple[Fraction, ...]]:
    """The space's origin and size, exact: `bounds`, or the world's box grown by the
    robot, out to multiples of R exactly; a count of cells past `MAX_CELLS` refused."""
    import numpy as np

    source = world.source
    points = world.triangles.reshape(-1, 3) if len(world.triangles) else world.voxels.reshape(-1, 3)
    extent = points.max(axis=0) - points.min(axis=0) + a + b
    if bounds is not None:
        extent = np.asarray(bounds[1], dtype=float) - np.asarray(bounds[0], dtype=float)
    with np.errstate(all="ignore"):  # 1e-300 or 5e-324: a count of cells past any integer
        along = extent / resolution
    if not (np.isfinite(along).all() and (along <= MAX_CELLS).all()):
        raise fail(
            source, "--resolution",
            f"{resolution:g} cuts the world into more than {MAX_CELLS:,} cells: take a coarser one",
        )  # fmt: skip
    if bounds is None:
        first = np.floor((points.min(axis=0) - b) / resolution).astype(np.int64)
        last = np.ceil((points.max(axis=0) + a) / resolution).astype(np.int64)
        origin = tuple(int(i) * frac(resolution) for i in first)
        return origin, tuple(int(n) * frac(resolution) for n in last - first)
    lo_b, hi_b = np.asarray(bounds[0], dtype=float), np.asarray(bounds[1], dtype=float)
    if not (hi_b > lo_b).all():
        raise fail(source, "--bounds", "every high corner must exceed the low one")
    origin = tuple(frac(v) for v in lo_b)
    return origin, tuple(frac(h) - o for h, o in zip(hi_b, origin, strict=True))


def _lattice(
    source: str, resolution: float, origin: tuple[Fraction, ...], space: tuple[Fraction, ...], a: Any, b: Any
) -> Lattice:
    """The cells of side R over the space, padded by the cells beyond it that reach in."""
    import numpy as np

    lo_w = np.array([float(v) for v in origin])
    size = np.array([float(w) for w in space])
    if (size < resolution / SUB).any():
        raise fail(source, "--resolution", f"{resolution:g} is coarser than the space ({_shown(size)})")
    pad = np.ceil(np.maximum(a, b) / resolution).astype(np.int64) + 1  # cells beyond the space that reach in
    shape3 = np.ceil(size / resolution).astype(np.int64) + 2 * pad
    cells = int(np.prod(shape3))
    if cells > MAX_CELLS:
        raise fail(
            source, "--resolution",
            f"{resolution:g} cuts the world into {cells:,} cells (at most {MAX_CELLS:,}): take a coarser one",
        )  # fmt: skip
    return Lattice(lo_w - pad * resolution, resolution, (int(shape3[0]), int(shape3[1]), int(shape3[2])))


def _obstacles(
    blocked: Any,
    lattice: Lattice,
    resolution: float,
    origin: tuple[Fraction, ...],
    space: tuple[Fraction, ...],
    a: Any,
    b: Any,
    tight: list[tuple[Any, Any]] | None = None,
) -> list[Box]:
    """The obstacles: each merged box of blocked cells, tightened to what it holds
    (`tight`, when made already), grown by the robot (a below, b above: negative where
    the robot box does not reach its reference point), rounded outward to lattice units
    and cut to the space; exact (ints where whole)."""
    pairs = tight if tight is not None else tight_boxes(blocked, lattice)
    boxes: list[Box] = grown_boxes(pairs, [(a, b)], resolution, origin, space, unique=False)
    return boxes


def grown_boxes(
    tight: list[tuple[Any, Any]],
    extents: list[tuple[Any, Any]],
    resolution: float,
    origin: tuple[Fraction, ...],
    space: tuple[Fraction, ...],
    unique: bool = True,
    sources: bool = False,
) -> Any:
    """`_obstacles` for each (a, b) of `extents` in turn, at once (numpy over the boxes), the
    repeats dropped when `unique` (the first kept); with `sources`, also which of `tight`
    each grew from: (boxes, indices)."""
    import numpy as np

    if not tight or not extents:
        return ([], np.zeros(0, dtype=np.int64)) if sources else []
    unit = resolution / SUB
    exact_unit = frac(resolution) / SUB
    lo_w = np.array([float(v) for v in origin])
    size = np.array([float(w) for w in space])
    t_lo = np.array([t[0] for t in tight], dtype=float)
    t_hi = np.array([t[1] for t in tight], dtype=float)
    los, his, whence = [], [], []
    for a, b in extents:
        lo = np.ceil((t_lo - np.asarray(b, dtype=float) - lo_w) / unit - MARGIN).astype(np.int64)
        hi = np.floor((t_hi + np.asarray(a, dtype=float) - lo_w) / unit + MARGIN).astype(np.int64)
        # the zone (lo - 1, hi + 1) (units) holds [t_lo - b, t_hi + a]; thinner than a unit
        # between two lattice points (a flat face, a point robot): lo is hi + 1, and the flat
        # box on hi holds it, its zone reaching a unit either side
        lo = np.minimum(lo, hi)
        meets = (hi + 1 > 0).all(axis=1) & ((lo - 1) * unit < size).all(axis=1)  # its zone meets the space
        # cut to the space (hi >= 0 here, so lo <= hi stays): the zone still holds its part
        los.append(np.maximum(lo[meets], 0))
        his.append(hi[meets])
        whence.append(np.flatnonzero(meets))
    # a value at or past the space's side is the side: clipped to the first such, the
    # values and the numbers they stand for are one to one (so are repeats)
    cap = np.array([math.ceil(w / exact_unit) for w in space], dtype=np.int64)
    lo, hi = np.minimum(np.concatenate(los), cap), np.minimum(np.concatenate(his), cap)
    source = np.concatenate(whence)
    if unique and len(lo):
        _, first = np.unique(np.concatenate([lo, hi], axis=1), axis=0, return_index=True)
        keep = np.sort(first)
        lo, hi, source = lo[keep], hi[keep], source[keep]
    n = len(lo)
    columns = []
    for k in range(len(space)):  # each value once per axis: its number, shared by the boxes
        values, where = np.unique(np.concatenate([lo[:, k], hi[:, k]]), return_inverse=True)
        numbers = np.empty(len(values), dtype=object)
        numbers[:] = [exact(min(int(v) * exact_unit, space[k])) for v in values.tolist()]
        columns.append(numbers[where].tolist())
    lows = zip(*(column[:n] for column in columns), strict=True)
    highs = zip(*(column[n:] for column in columns), strict=True)
    boxes = [Box(box_lo, box_hi) for box_lo, box_hi in zip(lows, highs, strict=True)]
    return (boxes, source) if sources else boxes


def tight_boxes(blocked: Blocked, lattice: Lattice) -> list[tuple[Any, Any]]:
    """Each merged box of blocked cells, cut down to what blocks it (`_tight`)."""
    return [_tight(blocked, lattice, first, last) for first, last in merge(blocked.cells)]


def _end(
    source: str, key: str, point: tuple[float, ...], origin: tuple[Fraction, ...], space: tuple[Fraction, ...]
) -> tuple[Fraction, ...]:
    """The start or goal in scene coordinates, refused outside the space."""
    end = tuple(frac(v) - o for v, o in zip(point, origin, strict=True))
    if not all(0 <= v <= w for v, w in zip(end, space, strict=True)):
        hi = [float(o + w) for o, w in zip(origin, space, strict=True)]
        where = (
            f"{_shown(point)} lies outside the space, {_shown([float(o) for o in origin])} to {_shown(hi)}"
        )
        raise fail(source, f"--{key}", where)
    return end


def _ends_clear(scene: Scene, given: dict[str, tuple[float, ...]]) -> None:
    """Refuse a start or goal inside the cover (where the robot box meets the world)."""
    for key in given:
        point = getattr(scene, key)
        for box in scene.obstacles:
            zl, zh = box.zone(scene.clearance)
            if all(lo < v < hi for lo, v, hi in zip(zl, point, zh, strict=True)):
                where = (
                    f"{list(given[key])} lies in the cover: the robot box there meets the world, or nearly"
                )
                raise fail(scene.source, f"--{key}", where)


def _shown(values: Any) -> str:
    return "[" + ", ".join(f"{float(v):g}" for v in values) + "]"


def _tight(blocked: Blocked, lattice: Lattice, first: Any, last: Any) -> tuple[Any, Any]:
    """The world box that holds what blocks the cells first..last (inclusive): solid cells
    whole, surface cells by their tight boxes."""
    import numpy as np

    f, l_ = np.array(first), np.array(last)
    grid = np.stack(np.meshgrid(*(np.arange(f[k], l_[k] + 1) for k in range(3)), indexing="ij"), axis=-1)
    grid = grid.reshape(-1, 3)
    flat = np.ravel_multi_index(grid.T, lattice.shape)
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    solid = blocked.solid.ravel()[flat]
    if solid.any():
        lo = np.minimum(lo, lattice.low + grid[solid].min(axis=0) * lattice.step)
        hi = np.maximum(hi, lattice.low + (grid[solid].max(axis=0) + 1) * lattice.step)
    rest = flat[~solid]
    at = np.minimum(np.searchsorted(blocked.ids, rest), max(len(blocked.ids) - 1, 0))
    at = at[blocked.ids[at] == rest] if len(blocked.ids) else at[:0]  # the surface cells among them
    if len(at):
        lo = np.minimum(lo, blocked.tight_lo[at].min(axis=0))
        hi = np.maximum(hi, blocked.tight_hi[at].max(axis=0))
    return lo, hi


COLLIDE_CHUNK = 128  # triangles tested at once against every point's box (128 x 4,000 pairs)


def collides(world: World, points: Any, below: Any, above: Any) -> Any:
    """Per robot position (rows of `points`): whether the robot box meets a triangle or a
    filled voxel, or its reference point lies inside a closed part (the exact question
    the cover answers conservatively; for tests and the looseness)."""
    import numpy as np

    below, above = np.asarray(below, dtype=float), np.asarray(above, dtype=float)
    centre = points + (above - below) / 2
    half = (above + below) / 2
    out = np.zeros(len(points), dtype=bool)
    tri = world.triangles
    box_lo, box_hi = points - below, points + above
    tri_lo, tri_hi = (tri.min(axis=1), tri.max(axis=1)) if len(tri) else (tri, tri)
    for first in range(0, len(tri), COLLIDE_CHUNK):  # the pairs whose boxes meet, then exactly
        part = slice(first, first + COLLIDE_CHUNK)
        meet = (tri_lo[part, None] <= box_hi[None]) & (tri_hi[part, None] >= box_lo[None])
        t, p = np.nonzero(meet.all(axis=2))
        if len(t):
            near = tri[part][t] - centre[p][:, None]
            out[p[overlaps(near[:, 0], near[:, 1], near[:, 2], half)]] = True
    for lo, hi in world.voxels:
        out |= ((points - below <= hi) & (points + above >= lo)).all(axis=1)
    closed = tri[world.closed] if len(tri) else tri
    if len(closed):
        out |= inside(points, closed)
    return out


def inside(points: Any, tri: Any) -> Any:
    """Per point: odd crossings of the ray up the z axis with the triangles."""
    import numpy as np

    crossings = np.zeros(len(points), dtype=np.int64)
    px, py, pz = points[:, 0] + 3.1e-9, points[:, 1] + 2.7e-9, points[:, 2]
    for (ax, ay, az), (bx, by, bz), (cx, cy, cz) in tri:
        det = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy)
        if det == 0:
            continue
        l1 = ((by - cy) * (px - cx) + (cx - bx) * (py - cy)) / det
        l2 = ((cy - ay) * (px - cx) + (ax - cx) * (py - cy)) / det
        z = l1 * az + l2 * bz + (1 - l1 - l2) * cz
        crossings += (l1 >= 0) & (l2 >= 0) & (l1 + l2 <= 1) & (z > pz)
    return crossings % 2 == 1


def looseness(
    world: World, scene: Scene, below: Any, above: Any, samples: int = 4000, seed: int = 0
) -> float:
    """The share of free robot positions (sampled uniformly in the space) that the cover
    blocks: 0 for a cover as tight as the world."""
    import numpy as np

    assert scene.frame is not None
    rng = np.random.default_rng(seed)
    space = np.array([float(w) for w in scene.space])
    coords = rng.random((samples, 3)) * space
    origin = np.array([float(v) for v in scene.frame.origin])
    world_points = origin + coords * float(scene.frame.step[0])
    free = ~collides(world, world_points, below, above)
    blocked = np.zeros(samples, dtype=bool)
    for lo, hi in scene.zones():
        blocked |= ((coords > np.array(lo, dtype=float)) & (coords < np.array(hi, dtype=float))).all(axis=1)
    return float((free & blocked).sum() / max(int(free.sum()), 1))


class WorldProblem(NamedTuple):
    """What `planc import` of a 3D world covers: the world, the robot's ends and extents
    about its reference point, the bounds, the name, and the robot in words."""

    world: Any
    start: tuple[float, ...]
    goal: tuple[float, ...]
    bounds: tuple[tuple[float, ...], tuple[float, ...]] | None
    name: str
    below: Any
    above: Any
    robot_note: str
    orientation: tuple[float, ...] | None = None  # an OMPL.app problem's start orientation [w, x, y, z]
    robot: Any = None  # the robot mesh (`rotations.Robot`), for --rotations
    goal_orientation: tuple[float, ...] | None = None  # an OMPL.app problem's, [w, x, y, z]


def default_resolution(world: Any, bounds: tuple[tuple[float, ...], tuple[float, ...]] | None) -> float:
    """An OMPL.app problem without --resolution: 64 cells along the longest side."""
    import numpy as np

    points = world.triangles.reshape(-1, 3) if len(world.triangles) else world.voxels.reshape(-1, 3)
    lo, hi = (
        (np.asarray(bounds[0]), np.asarray(bounds[1])) if bounds else (points.min(axis=0), points.max(axis=0))
    )
    return float((hi - lo).max()) / 64


def joined_boxes(boxes: Sequence[Box], clearance: Num) -> list[Box]:
    """`boxes` with every two that agree on all axes but one, and whose zones (the boxes
    grown by `clearance`, open) overlap on that one, made one box, until no two do.  The
    union of the zones is the same, so every path is clear of the same (the formula and
    the validator see zones only); the boxes themselves may fill gaps narrower than twice
    the clearance.  Exact: the numbers are read as integers over their common denominator
    (numpy's int64 while they fit, Python's integers beyond)."""
    import numpy as np

    if len(boxes) < 2:
        return list(boxes)
    # each number object once (a cover's boxes share them): by identity, as hashing a
    # Fraction costs more than the rest of the join
    objects = {id(v): v for box in boxes for v in (*box.lo, *box.hi)}
    den = math.lcm(Fraction(clearance).denominator, *(Fraction(v).denominator for v in objects.values()))
    scaled = {key: int(Fraction(v) * den) for key, v in objects.items()}
    rows = [[scaled[id(v)] for v in (*box.lo, *box.hi)] for box in boxes]
    # zones overlap when the next box starts less than this past the run
    reach = 2 * int(Fraction(clearance) * den)
    dim = len(boxes[0].lo)
    wide = max(abs(v) for v in scaled.values()) * 4 * (len(boxes) + 1) + reach >= 1 << 62
    table = np.array(rows, dtype=object if wide else np.int64)
    while True:
        before = len(table)
        for axis in range(dim):
            table = _joined_along(np, table, dim, axis, reach)
        if len(table) == before:
            break
    back = {scaled[key]: v for key, v in objects.items()}  # a joined box's ends are given ends
    out = []
    for row in table.tolist():
        ends = [back[v] for v in row]
        out.append(Box(tuple(ends[:dim]), tuple(ends[dim:])))
    return out


def _joined_along(np: Any, table: Any, dim: int, axis: int, reach: int) -> Any:
    """One pass of `joined_boxes` along `axis` over rows (lo..., hi...): sorted by the other
    axes' ends, then by the low end on this one, each run of rows whose zones overlap (the
    next low end less than `reach` past the run's highest high end) made one row."""
    others = [c for c in range(2 * dim) if c % dim != axis]
    order = np.lexsort([table[:, axis], *(table[:, c] for c in reversed(others))])
    table = table[order]
    n = len(table)
    same = np.ones(n, dtype=bool)
    same[0] = False
    for c in others:
        same[1:] &= table[1:, c] == table[:-1, c]
    group = np.cumsum(~same)  # the rows of one group agree on every other axis
    low, high = table[:, axis], table[:, dim + axis]
    base = min(low.min(), high.min())
    span = max(low.max(), high.max()) - base + reach + 1
    shifted = (high - base) + group * span  # a running max that never crosses into the next group
    running = np.maximum.accumulate(shifted) - group * span + base
    starts = ~same
    starts[1:] |= low[1:] - running[:-1] >= reach
    first = np.flatnonzero(starts)
    joined = table[first].copy()
    joined[:, dim + axis] = np.maximum.reduceat(high, first)
    return joined
