"""An exact planner without SMT: search on the compressed grid of candidate coordinates.

Per axis the candidates are 0, W, the start's and goal's coordinates, and lo - d and
hi + d of every obstacle (those inside [0, W]).  Rounding every vertex coordinate of a
feasible path down to the nearest candidate is monotone and fixes the candidates, so the
path stays axis-parallel, inside the space and clear of every zone (whose faces are
candidates), with no more segments: the grid is exact for fewest segments, for both
domains.  For lengths, with the axis choices fixed the feasible vertex sets are cut out by
constraints ``x <= c``, ``x >= c`` and ``x = y`` only, so a shortest path also has its
vertices on candidates.

Coordinates are scaled to integers by their common denominator, so all arithmetic is
exact: int64 while the numbers fit, Python integers (numpy object arrays) beyond.
Memory is O(points): scenes beyond `MAX_POINTS` are refused with a clear
message rather than exhausting memory.
"""

from __future__ import annotations

import math
import time
from fractions import Fraction
from typing import Any, NamedTuple

from ..errors import GridTooLarge, SolverError
from ..numbers import Num, exact
from ..scene.model import Scene
from .base import Answer, IncrementalForm, Job

MAX_POINTS = 1 << 24
MAX_LAYER_CELLS = 1 << 26  # (N + 1) * points kept for a shortest-path reconstruction
_INT64_SAFE = 1 << 62


class GridAnswer(NamedTuple):
    status: str  # "sat" or "unsat"
    path: list[tuple[Num, ...]] | None
    segments: int | None  # fewest segments (None: unreachable at any N)
    length: Fraction | None  # shortest length within N segments (computed with a length limit)


class Grid:
    """Candidate coordinates, free points and free unit edges along each axis."""

    def __init__(self, scene: Scene, max_points: int = MAX_POINTS) -> None:
        import numpy as np

        self.np = np
        self.scene = scene
        self.scale = scene.denominator()
        zones = []
        for zone_lo, zone_hi in scene.zones():  # scaled to integers, exactly
            lo = [int(v * self.scale) for v in zone_lo]
            hi = [int(v * self.scale) for v in zone_hi]
            if all(l < h for l, h in zip(lo, hi, strict=True)):
                zones.append((lo, hi))
        space = [int(w * self.scale) for w in scene.space]
        # `inf` exceeds every path length; offsets in `_segmented_min` reach 4 * inf * n
        self.inf = 4 * (max(space) * (scene.segments + 2) * scene.dim + 1)
        coords = []
        for a, w in enumerate(space):
            cand = {0, w, int(scene.start[a] * self.scale), int(scene.goal[a] * self.scale)}
            for lo, hi in zones:
                cand.update(v for v in (lo[a], hi[a]) if 0 <= v <= w)
            coords.append(sorted(cand))
        self.shape = tuple(len(c) for c in coords)
        fits = 4 * self.inf * max(self.shape) < _INT64_SAFE
        self.dtype: Any = np.int64 if fits else object
        self.coords = [np.array(c, dtype=self.dtype) for c in coords]
        points = math.prod(self.shape)
        if points > max_points:
            raise GridTooLarge(
                f"the grid planner needs {'x'.join(map(str, self.shape))} = {points:,} grid points, "
                f"more than its limit of {max_points:,}; use an SMT solver for this scene"
            )
        self.free = np.ones(self.shape, dtype=bool)
        self.edge_free = [np.ones(self._edge_shape(a), dtype=bool) for a in range(scene.dim)]
        for lo, hi in zones:
            self._block(lo, hi)
        self.keys = [self._run_keys(a) for a in range(scene.dim)]

    def _edge_shape(self, axis: int) -> tuple[int, ...]:
        return tuple(n - 1 if a == axis else n for a, n in enumerate(self.shape))

    def _block(self, lo: list[int], hi: list[int]) -> None:
        np = self.np
        inside = []  # per axis, the index range of candidates strictly inside (lo, hi)
        edges = []  # per axis, the unit edges [c_i, c_i+1] that meet (lo, hi)
        for c, l, h in zip(self.coords, lo, hi, strict=True):
            inside.append(slice(int(np.searchsorted(c, l, "right")), int(np.searchsorted(c, h, "left"))))
            edges.append(slice(int(np.searchsorted(c, l, "left")), int(np.searchsorted(c, h, "right")) - 1))
        self.free[tuple(inside)] = False
        for a in range(self.scene.dim):
            self.edge_free[a][tuple(edges[a] if b == a else inside[b] for b in range(self.scene.dim))] = False

    def _run_keys(self, axis: int) -> Any:
        """Per point, an id shared exactly by the points a straight move along `axis` joins."""
        np = self.np
        blocked = np.moveaxis(~self.edge_free[axis], axis, -1)
        lines = blocked.reshape(-1, blocked.shape[-1])
        runs = np.zeros((lines.shape[0], lines.shape[1] + 1), dtype=np.int64)
        np.cumsum(lines, axis=1, out=runs[:, 1:])
        n = self.shape[axis]
        keys = runs + (np.arange(lines.shape[0], dtype=np.int64) * n)[:, None]
        shape = np.moveaxis(np.empty(self.shape, dtype=bool), axis, -1).shape
        return np.moveaxis(keys.reshape(shape), -1, axis)

    def index(self, point: tuple[Num, ...]) -> tuple[int, ...]:
        np = self.np
        return tuple(
            int(np.searchsorted(c, int(v * self.scale))) for c, v in zip(self.coords, point, strict=True)
        )

    def point(self, index: tuple[int, ...]) -> tuple[Num, ...]:
        out = []
        for c, i in zip(self.coords, index, strict=True):
            out.append(exact(Fraction(int(c[i]), self.scale)))
        return tuple(out)

    def sweep(self, frontier: Any) -> Any:
        """Every point one straight move (any axis) away from a point of `frontier`."""
        np = self.np
        reach = np.zeros(self.shape, dtype=bool)
        for keys in self.keys:
            hit = np.zeros(int(keys.max()) + 1, dtype=bool)
            hit[keys[frontier]] = True
            reach |= hit[keys]
        return reach & self.free


class _Clock:
    """A deadline checked between search layers (numpy work inside a layer is short)."""

    def __init__(self, timeout: float | None) -> None:
        self.end = None if timeout is None else time.monotonic() + timeout
        self.timeout = timeout

    def check(self) -> None:
        if self.end is not None and time.monotonic() > self.end:
            raise SolverError(f"solver grid timed out after {self.timeout:g} s")


def fewest_segments(
    grid: Grid, limit: int | None = None, clock: _Clock | None = None
) -> tuple[int | None, Any]:
    """Breadth-first search over moves; returns (fewest segments or None, layer array)."""
    np = grid.np
    start, goal = grid.index(grid.scene.start), grid.index(grid.scene.goal)
    layer = np.full(grid.shape, -1, dtype=np.int32)
    if not (grid.free[start] and grid.free[goal]):
        return None, layer
    layer[start] = 0
    frontier = np.zeros(grid.shape, dtype=bool)
    frontier[start] = True
    k = 0
    while layer[goal] < 0 and frontier.any() and (limit is None or k < limit):
        if clock is not None:
            clock.check()
        k += 1
        frontier = grid.sweep(frontier) & (layer < 0)
        layer[frontier] = k
    return (int(layer[goal]) if layer[goal] >= 0 else None), layer


def _segmented_min(np: Any, values: Any, keys: Any, big: int) -> Any:
    """Per row, prefix minimum restarted at each new key (keys nondecreasing per row);
    `big` exceeds the spread of `values`, so an earlier run never wins."""
    rank = (keys - keys[:, :1]).astype(values.dtype)
    return np.minimum.accumulate(values - big * rank, axis=1) + big * rank


def _relax(grid: Grid, dist: Any, axis: int) -> Any:
    """min over p on the same run along `axis` of dist[p] + |x_q - x_p|."""
    np = grid.np
    x = grid.coords[axis]
    d = np.moveaxis(dist, axis, -1).reshape(-1, grid.shape[axis])
    keys = np.moveaxis(grid.keys[axis], axis, -1).reshape(d.shape)
    big = 4 * grid.inf
    forward = _segmented_min(np, d - x, keys, big) + x
    backward = _segmented_min(np, (d + x)[:, ::-1], -keys[:, ::-1], big)[:, ::-1] - x
    best = np.minimum(forward, backward)
    shape = np.moveaxis(dist, axis, -1).shape
    return np.moveaxis(best.reshape(shape), -1, axis)


def shortest_layers(grid: Grid, segments: int, clock: _Clock | None = None) -> list[Any]:
    """dist[k][p]: shortest scaled length from the start to p with at most k segments."""
    np = grid.np
    if (segments + 1) * math.prod(grid.shape) > MAX_LAYER_CELLS:
        raise GridTooLarge("the grid planner's shortest-path search would exceed its memory limit")
    inf = grid.inf
    dist = np.full(grid.shape, inf, dtype=grid.dtype)
    start = grid.index(grid.scene.start)
    if grid.free[start]:
        dist[start] = 0
    layers = [dist]
    for _ in range(segments):
        if clock is not None:
            clock.check()
        best = dist.copy()
        for axis in range(grid.scene.dim):
            np.minimum(best, _relax(grid, dist, axis), out=best)
        best[~grid.free] = inf
        np.minimum(best, inf, out=best)
        dist = best
        layers.append(dist)
    return layers


def _line(grid: Grid, q: tuple[int, ...], axis: int) -> tuple[Any, ...]:
    return tuple(slice(None) if a == axis else i for a, i in enumerate(q))


def _back_bfs(grid: Grid, layer: Any, k: int) -> list[tuple[int, ...]]:
    """A fewest-segment path ending at the goal, found backwards through the layers."""
    np = grid.np
    q = grid.index(grid.scene.goal)
    path = [q]
    while k > 0:
        for axis, keys in enumerate(grid.keys):
            line = _line(grid, q, axis)
            hits = np.flatnonzero((keys[line] == keys[q]) & (layer[line] == k - 1))
            if hits.size:
                q = tuple(int(hits[0]) if a == axis else i for a, i in enumerate(q))
                break
        else:  # pragma: no cover - the layers guarantee a predecessor
            raise AssertionError("broken BFS layers")
        path.append(q)
        k -= 1
    return path[::-1]


def _back_shortest(grid: Grid, layers: list[Any]) -> list[tuple[int, ...]]:
    np = grid.np
    q = grid.index(grid.scene.goal)
    path = [q]
    k = len(layers) - 1
    while k > 0:
        here = layers[k][q]
        if layers[k - 1][q] == here:
            k -= 1
            continue
        for axis, keys in enumerate(grid.keys):
            line = _line(grid, q, axis)
            cost = layers[k - 1][line] + np.abs(grid.coords[axis] - grid.coords[axis][q[axis]])
            hits = np.flatnonzero((keys[line] == keys[q]) & (cost == here))
            if hits.size:
                q = tuple(int(hits[0]) if a == axis else i for a, i in enumerate(q))
                break
        else:  # pragma: no cover
            raise AssertionError("broken shortest-path layers")
        path.append(q)
        k -= 1
    return path[::-1]


def solve_grid(scene: Scene, max_points: int = MAX_POINTS, timeout: float | None = None) -> GridAnswer:
    """Decide the scene exactly: a path within N segments (and L, when given)."""
    clock = _Clock(timeout)
    grid = Grid(scene, max_points)
    fewest, layer = fewest_segments(grid, scene.segments if scene.max_length is None else None, clock)
    if fewest is None or fewest > scene.segments:
        return GridAnswer("unsat", None, fewest, None)
    if scene.max_length is None:
        return GridAnswer("sat", [grid.point(i) for i in _back_bfs(grid, layer, fewest)], fewest, None)
    layers = shortest_layers(grid, scene.segments, clock)
    goal = grid.index(scene.goal)
    best = Fraction(int(layers[-1][goal]), grid.scale)
    if best > scene.max_length:
        return GridAnswer("unsat", None, fewest, best)
    return GridAnswer("sat", [grid.point(i) for i in _back_shortest(grid, layers)], fewest, best)


class GridSolver:
    """The exact compressed-grid planner (no SMT) as an adapter: a baseline and a cross-check."""

    name = "grid"
    uses_smt = False
    foreign = False  # a solver planc ships and tests (its unsat is not re-checked)
    incremental: IncrementalForm | None = None  # set by the registry

    def available(self) -> bool:
        return True

    def prepare(self, job: Job) -> None:
        pass

    def discard(self) -> None:
        pass

    def check(self, job: Job, timeout: float | None) -> Answer:
        answer = solve_grid(job.scene, timeout=timeout)
        return Answer(answer.status, path=answer.path)
