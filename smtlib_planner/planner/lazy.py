"""The lazy strategy (`--strategy lazy`): obstacles join the formula as paths hit them.

One incremental solver gets the formula without obstacles (formulas (1)-(4), (6)) and
formula (5) for a first batch (the zones the monotone routes from start to goal meet).
Each `sat` answer is a candidate path; the zones it meets are found with numpy over all
obstacles, and formula (5) for them (and, by the policy, for their neighbours) is added,
until a candidate meets none: that path is checked against the whole scene by the
validator (`runner.checked_path`), like any other.  `unsat` with a subset of the
obstacles is `unsat` for the scene: every path of the scene is a path of the subset.
Each round adds at least one obstacle, so it ends.

Policies (`benchmarks/lazy_policy.py`): `hit`, only the zones the candidate meets;
`near`, also every zone that meets one of those grown by 1/40 of the space's longest side
(at least 2d) on every side: the walls and clutter around a hit come in together, so
there are fewer rounds; `auto` (the default), `hit` where the zones cover the space
DENSE times over or more (imported maps: their rectangles touch, and `near` pulls in
most of them), `near` elsewhere (`benchmarks/records/lazy_policy.md`).
"""

from __future__ import annotations

import itertools
import math
import operator
import time
from collections.abc import Callable
from contextlib import closing
from fractions import Fraction
from typing import Any, NamedTuple, cast

from ..errors import SolverError
from ..numbers import Num
from ..progress import say
from ..scene.model import Point, Scene
from ..smt.encode import SHARED, EncodeOptions, scale_of, zone_assertions
from ..smt.formula import Node, Problem
from ..solvers.base import Adapter, Answer, IncrementalForm, Job
from ..solvers.registry import get_solver
from .forms import incremental_for, refinement
from .path import answer_path
from .refine import refine
from .reports import Lazy
from .runner import Result, checked_path
from .timings import Timings

POLICIES = ("auto", "hit", "near")
POLICY = "auto"  # by measurement: benchmarks/lazy_policy.py
DENSE = 2.0  # `auto`: `hit` where the zones cover the space this many times over, else `near`
REACH = 40  # `near`: around a hit zone, 1/REACH of the space's longest side (at least 2d)
# After this many rounds, or once this share of the obstacles has joined, every obstacle
# left joins at once (in the same solver): a worst case near the full formula's (None: never)
BUDGET: int | None = None
SHARE: float | None = None


ARRAYS_FROM = 4000  # zones from which the index is numpy's (its import costs a lazy solve 0.05 s)


class Zones:
    """Every obstacle's open clearance zone, in integers (the scene scaled by `k`), indexed
    for the questions of the lazy loop: which zones a path meets (`hit`), which meet the
    zones given grown by a reach (`near`), how many times over they cover the space.

    `Zones(scene, k)` is a `ListZones` (plain Python, a sorted slab along x) below
    ARRAYS_FROM zones, an `ArrayZones` (numpy) from there: both answer alike."""

    k: int

    def __new__(cls, scene: Scene, k: int) -> Zones:
        if cls is Zones:
            cls = ArrayZones if len(scene.obstacles) >= ARRAYS_FROM else ListZones
        return object.__new__(cls)

    def hit(self, path: list[Point]) -> set[int]:  # pragma: no cover - each index has its own
        """The zones `path` meets."""
        raise NotImplementedError

    def near(self, indices: set[int], reach: int) -> set[int]:  # pragma: no cover
        """The zones meeting one of `indices` grown by `reach` (scaled units) on every side."""
        raise NotImplementedError

    def cover(self, scene: Scene) -> float:  # pragma: no cover
        """How many times over the zones cover the space (see `ArrayZones.cover`)."""
        raise NotImplementedError

    def on_routes(self, scene: Scene) -> set[int]:
        """The zones the monotone routes from start to goal meet (a first batch)."""
        return set().union(*(self.hit(route) for route in routes(scene)))

    def _span(self, p: Point, q: Point) -> tuple[list[int], list[int]]:
        """The closed segment p -> q's span per axis, [a, b] scaled: it meets the open
        zone (lo, hi), for integers lo, hi, where floor(a) < hi and ceil(b) > lo (a path's
        coordinates are any rationals, the zones' are multiples of 1/k)."""
        a = [math.floor(Fraction(min(u, v)) * self.k) for u, v in zip(p, q, strict=True)]
        b = [math.ceil(Fraction(max(u, v)) * self.k) for u, v in zip(p, q, strict=True)]
        return a, b


class ListZones(Zones):
    """The zones as tuples of Python ints in a grid of buckets: each bucket, a cube of side
    `cell` (twice the zones' median width along x), lists the real zones that reach into
    it, and a question tests only the zones listed in the buckets its box reaches (and
    the `wide` ones, which would fill more than WIDE_BUCKETS buckets)."""

    WIDE_BUCKETS = 64

    def __init__(self, scene: Scene, k: int) -> None:
        self.k = k
        zones = scene.zones()
        if k == 1 and scene.domain == "int":  # ints already: no number to scale
            self.lo: list[tuple[int, ...]] = cast("list[tuple[int, ...]]", [tuple(zl) for zl, _ in zones])
            self.hi: list[tuple[int, ...]] = cast("list[tuple[int, ...]]", [tuple(zh) for _, zh in zones])
        else:
            self.lo = [tuple(_up(v, k) for v in zl) for zl, _ in zones]
            self.hi = [tuple(_up(v, k) for v in zh) for _, zh in zones]
        self.real = [all(map(operator.lt, zl, zh)) for zl, zh in zip(self.lo, self.hi, strict=True)]
        real = [i for i, r in enumerate(self.real) if r]
        widths = sorted(self.hi[i][0] - self.lo[i][0] for i in real)
        self.cell = max(2 * widths[len(widths) // 2], 1) if widths else 1
        self.buckets: dict[tuple[int, ...], list[int]] = {}
        self.wide: list[int] = []
        buckets = self.buckets
        for i in real:
            ranges = self._ranges(self.lo[i], self.hi[i])
            if math.prod(map(len, ranges)) > self.WIDE_BUCKETS:
                self.wide.append(i)
                continue
            for key in itertools.product(*ranges):
                listed = buckets.get(key)
                if listed is None:
                    buckets[key] = [i]
                else:
                    listed.append(i)

    def _ranges(self, low: list[int] | tuple[int, ...], high: list[int] | tuple[int, ...]) -> list[range]:
        """Per axis, the buckets that the box from `low` to `high` reaches (ends included)."""
        c = self.cell
        return [range(a // c, b // c + 1) for a, b in zip(low, high, strict=True)]

    def _meeting(self, low: list[int], high: list[int]) -> list[int]:
        """The real zones (lo, hi) with lo < high and hi > low on every axis."""
        ranges = self._ranges(low, high)
        seen: set[int] = set(self.wide)
        if math.prod(len(r) for r in ranges) > len(self.buckets):
            for listed in self.buckets.values():
                seen.update(listed)
        else:
            empty: list[int] = []
            get = self.buckets.get
            for key in itertools.product(*ranges):
                seen.update(get(key, empty))
        lo, hi = self.lo, self.hi
        if len(low) == 2:
            a0, a1 = low
            b0, b1 = high
            return [i for i in seen if hi[i][0] > a0 and lo[i][0] < b0 and hi[i][1] > a1 and lo[i][1] < b1]
        return [i for i in seen if all(map(operator.lt, low, hi[i])) and all(map(operator.lt, lo[i], high))]

    def hit(self, path: list[Point]) -> set[int]:
        found: set[int] = set()
        for p, q in itertools.pairwise(path):
            found.update(self._meeting(*self._span(p, q)))
        return found

    def near(self, indices: set[int], reach: int) -> set[int]:
        """The zones meeting one of `indices` grown by `reach` (scaled units) on every side."""
        found: set[int] = set()
        for i in indices:
            found.update(self._meeting([v - reach for v in self.lo[i]], [v + reach for v in self.hi[i]]))
        return found

    def cover(self, scene: Scene) -> float:
        """How many times over the zones cover the space (see `ArrayZones.cover`)."""
        top = [int(Fraction(w) * self.k) for w in scene.space]
        volume = math.prod(top)
        total = 0
        for zl, zh, real in zip(self.lo, self.hi, self.real, strict=True):
            if real:
                total += math.prod(max(min(h, t) - max(l, 0), 0) for l, h, t in zip(zl, zh, top, strict=True))
        return total / volume if volume else 0.0


class ArrayZones(Zones):
    """The zones as integer arrays (numpy): each question tests every zone at once."""

    def __init__(self, scene: Scene, k: int) -> None:
        import numpy as np

        zones = scene.zones()
        dim = scene.dim
        lo: Any
        hi: Any
        if k == 1 and scene.domain == "int":  # ints already: no number to scale
            lo = [z[0] for z in zones] or [[0] * dim]
            hi = [z[1] for z in zones] or [[0] * dim]
        else:
            lo = [[_up(v, k) for v in z[0]] for z in zones] or [[0] * dim]
            hi = [[_up(v, k) for v in z[1]] for z in zones] or [[0] * dim]
        self.lo: Any = _array(np, lo).reshape(-1, dim)
        self.hi: Any = _array(np, hi).reshape(-1, dim)
        if self.lo.dtype != self.hi.dtype:
            self.lo, self.hi = self.lo.astype(object), self.hi.astype(object)
        self.real: Any = (self.lo < self.hi).all(axis=1)  # a flat zone (d = 0) meets nothing
        if not zones:
            self.real = np.zeros(1, dtype=bool)
        self.k = k
        self.slabs: tuple[Any, Any, Any, Any] | None = None

    def met(self, p: Point, q: Point) -> Any:
        """Mask of the zones the closed segment p -> q meets (`Zones._span`)."""
        a, b = self._span(p, q)
        mask: Any = self.real.copy()
        for axis in range(len(a)):
            mask &= (self.hi[:, axis] > a[axis]) & (self.lo[:, axis] < b[axis])
        return mask

    def hit(self, path: list[Point]) -> set[int]:
        import numpy as np

        mask: Any = np.zeros(len(self.real), dtype=bool)
        for p, q in itertools.pairwise(path):
            mask |= self.met(p, q)
        return {int(i) for i in np.flatnonzero(mask)}

    def near(self, indices: set[int], reach: int) -> set[int]:
        """The zones meeting one of `indices` grown by `reach` (scaled units) on every side:
        per grown zone, the candidates from a slab along x (`_slabs`), then exactly."""
        import numpy as np

        order, starts, wide, width = self._slabs()
        found: set[int] = set()
        for i in indices:
            low, high = self.lo[i] - reach, self.hi[i] + reach
            a = int(np.searchsorted(starts, low[0] - width, side="right"))
            b = int(np.searchsorted(starts, high[0], side="left"))
            candidates = np.concatenate([order[a:b], wide])
            mask = self.real[candidates]
            for axis in range(self.lo.shape[1]):
                mask &= (self.hi[candidates, axis] > low[axis]) & (self.lo[candidates, axis] < high[axis])
            found.update(candidates[mask].tolist())
        return found

    def cover(self, scene: Scene) -> float:
        """How many times over the zones cover the space: the sum of their volumes within
        it over its volume (a map's rectangles, grown by d, overlap: orz900d's cover 21
        times; 3D scenes of small boxes 0.06-0.24)."""
        import numpy as np

        top = np.array([float(w) * self.k for w in scene.space])
        extent = np.clip(self.hi.astype(float), 0, top) - np.clip(self.lo.astype(float), 0, top)
        volume = float(np.prod(top))
        return float(np.prod(np.maximum(extent, 0), axis=1)[self.real].sum()) / volume if volume else 0.0

    def _slabs(self) -> tuple[Any, Any, Any, Any]:
        """The zones no wider along x than `width` (4 x the median width), sorted by their
        low x (`order`, `starts`); the wider ones (`wide`), which every query tests.  A
        zone of width <= `width` meets (lo, hi) only if its low x lies in (lo - width, hi)."""
        if self.slabs is None:
            import numpy as np

            widths = self.hi[:, 0] - self.lo[:, 0]
            width = int(max(4 * np.median(widths.astype(float)), 1))
            narrow = np.flatnonzero(widths <= width)
            order = narrow[np.argsort(self.lo[narrow, 0], kind="stable")]
            self.slabs = (order, self.lo[order, 0], np.flatnonzero(widths > width), width)
        return self.slabs


def _up(v: Num, k: int) -> int:
    """A zone's coordinate scaled: exact, as k is a multiple of every denominator."""
    return v * k if isinstance(v, int) else int(Fraction(v) * k)


def _array(np: Any, rows: Any) -> Any:
    """int64 while every number is within 2^62 (room to add a reach), else Python ints."""
    try:
        out = np.array(rows, dtype=np.int64)
    except OverflowError:
        return np.array(rows, dtype=object)
    if out.size and (out.max() >= 1 << 62 or out.min() <= -(1 << 62)):
        return np.array(rows, dtype=object)
    return out


def routes(scene: Scene) -> list[list[Point]]:
    """The monotone routes from start to goal, one per order of the axes."""
    out = []
    for order in itertools.permutations(range(scene.dim)):
        point, path = list(scene.start), [tuple(scene.start)]
        for axis in order:
            point[axis] = scene.goal[axis]
            path.append(tuple(point))
        out.append(path)
    return out


class Start(NamedTuple):
    """What `first_round` found for a scene, kept for the lazy run that may follow: its
    zones' index, the policy, and the obstacles of the first round."""

    obstacles: object
    ends: tuple[object, ...]
    k: int
    zones: Zones
    policy: str
    first: frozenset[int]

    def of(self, scene: Scene, k: int) -> bool:
        return self.obstacles is scene.obstacles and self.ends == _ends(scene) and self.k == k


_LAST_START: list[Start | None] = [None]


def _ends(scene: Scene) -> tuple[object, ...]:
    return (scene.start, scene.goal, scene.clearance, type(scene.clearance), scene.space)


def first_round(scene: Scene, options: EncodeOptions = SHARED) -> tuple[str, float]:
    """The lazy loop's policy for `scene` and the share of its obstacles that the first
    round loads (`Loader.first`).  Where the zones do not pile up (`near`) and that share
    is large, the loop goes on to load most of the rest a round at a time, and the full
    formula is faster (`choices.FIRST_SHARE`).  What it found is kept for the lazy run that
    may follow, which then builds nothing twice."""
    if not scene.obstacles:
        return POLICY, 0.0
    loader = Loader(scene, options)
    first = frozenset(loader.first_set())
    k = loader.zones.k
    _LAST_START[0] = Start(scene.obstacles, _ends(scene), k, loader.zones, loader.policy, first)
    return loader.policy, len(first) / len(scene.obstacles)


class Loader:
    """Which obstacles join an incremental formula, and their formula (5), as candidate
    paths hit them (see the module doc); shared by `solve_lazy` and the lazy decider of
    the minimize searches (`decider.Decider`)."""

    def __init__(self, scene: Scene, options: EncodeOptions, policy: str = POLICY) -> None:
        if policy not in POLICIES:
            raise ValueError(f"policy {policy!r}: choose {', '.join(POLICIES)}")
        self.scene = scene
        self.options = options
        k = options.scale or scale_of(scene)
        known = _LAST_START[0]  # one read: another thread may replace it
        self.known_first: frozenset[int] | None = None
        if known is not None and known.of(scene, k) and policy in ("auto", known.policy):
            self.zones, policy, self.known_first = known.zones, known.policy, known.first
        else:
            self.zones = Zones(scene, k)
            if policy == "auto":
                policy = "hit" if self.zones.cover(scene) >= DENSE else "near"
        self.policy = policy
        self.reach = max(int(2 * Fraction(scene.clearance) * k), int(max(scene.space) * k) // REACH)
        self.active: set[int] = set()
        self.compile_seconds = 0.0
        self.rounds = 0  # candidate paths seen
        self.budget, self.share = BUDGET, SHARE

    def first(self) -> list[Node]:
        """Formula (5) for the zones the monotone routes meet (and their neighbours): as
        `first_round` found them for this scene, if it did."""
        known = self.known_first
        return self._add(set(known) if known is not None else self.first_set(), grow=False)

    def first_set(self) -> set[int]:
        """The obstacles `first` loads (the routes' zones, grown by the policy)."""
        found = self.zones.on_routes(self.scene)
        if self.policy == "near" and found:
            found |= self.zones.near(found, self.reach)
        return found

    def more(self, path: list[Point], name: str) -> list[Node] | None:
        """Formula (5) for the obstacles `path` hits and had not joined (and, by the
        policy, their neighbours); None when the path is clear of every obstacle."""
        hit = self.zones.hit(path)
        if not hit:
            return None
        if not hit - self.active:
            raise SolverError(f"solver {name} returned a path through an obstacle it was given")
        self.rounds += 1
        nodes = self._add(hit)
        say(f"lazy: round {self.rounds + 1}, {len(self.active):,} of {len(self.scene.obstacles):,} obstacles")
        out_of_budget = self.budget is not None and self.rounds >= self.budget
        if out_of_budget or (
            self.share is not None and len(self.active) >= self.share * len(self.scene.obstacles)
        ):
            nodes += self._add(set(range(len(self.scene.obstacles))) - self.active, grow=False)
        return nodes

    def _add(self, new: set[int], grow: bool = True) -> list[Node]:
        t0 = time.perf_counter()
        if grow and self.policy == "near" and new:
            new |= self.zones.near(new, self.reach)
        new -= self.active
        self.active |= new
        nodes = zone_assertions(self.scene, [self.scene.obstacles[i] for i in sorted(new)], self.options)
        self.compile_seconds += time.perf_counter() - t0
        return nodes

    def refined(
        self, ask: Callable[[list[Node]], Answer], problem: Problem, name: str, first: list[Node]
    ) -> tuple[Answer, int, list[Point] | None]:
        """`refine(ask, ...)` with this loader: the last answer, the questions asked, and
        the last answer's path when it is sat (decoded once, for `more` and the check)."""
        last: list[list[Point]] = []

        def more(answer: Answer) -> list[Node] | None:
            last[:] = [answer_path(problem, answer)]
            return self.more(last[0], name)

        answer, rounds = refine(ask, more, first)
        return answer, rounds, (last[0] if answer.status == "sat" and last else None)

    def report(self, rounds: int) -> Lazy:
        return Lazy(rounds, len(self.active), len(self.scene.obstacles), self.policy)


def solve_lazy(
    scene: Scene,
    solver: IncrementalForm | Adapter | str,
    timeout: float | None = None,
    policy: str = POLICY,
    options: EncodeOptions = SHARED,
) -> Result:
    """The scene solved lazily on an incremental form (the plan's; or an adapter's or a
    registry name's, asked here; see the module doc)."""
    timings = Timings()
    form = _form(solver, options.encoding)
    name = form.name
    deadline = None if timeout is None else timings.started + timeout
    options = options._replace(scale=scale_of(scene))
    loader = Loader(scene, options, policy)
    job = Job(scene._replace(obstacles=()), options)
    with closing(form(job, timeout)) as incremental:

        def ask(nodes: list[Node]) -> Answer:
            left = None if deadline is None else max(deadline - time.perf_counter(), 0.001)
            with timings.lap("solve"):
                return incremental.ask([], nodes, [], left)

        answer, rounds, path = loader.refined(ask, job.problem, name, loader.first())
    found = checked_path(scene, name, job.problem, answer, path=path)
    timings.add({"compile": loader.compile_seconds + job.compile_seconds, "solve": 0.0})
    times = {**timings.seconds, "total": timings.since()}
    support = frozenset(loader.active) if answer.status == "unsat" else None
    report = loader.report(rounds)
    return Result(
        answer.status, name, job.logic, found, times=times, strategy="lazy", lazy=report, support=support
    )


def _form(solver: IncrementalForm | Adapter | str, encoding: str) -> IncrementalForm:
    if isinstance(solver, str):
        adapter: Adapter = get_solver(solver)
    elif hasattr(solver, "check"):  # an adapter
        adapter = cast(Adapter, solver)
    else:
        return solver
    form = incremental_for(adapter, encoding)
    if form is None:
        raise SolverError(
            f"solver {adapter.name} cannot run the lazy strategy: {refinement(adapter, encoding)}"
        )
    return form
