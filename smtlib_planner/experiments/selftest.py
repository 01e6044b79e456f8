"""`planc selftest`: differential testing at scale against the exact grid planner.

Random scenes of every kind (2D/3D, int/real, d = 0, flat boxes, boxes on the walls or
against each other, start = goal, huge coordinates, with and without L) are solved by
every installed SMT solver with each encoding (stair on planar scenes), without the
presolve, and by the lazy strategy on each one's incremental form (with the encoding
`plan` picks), and compared with `grid.solve_grid`; the
presolve's own answers are compared too.  Every path is
validated.  A disagreement is shrunk to a minimal scene (dropping obstacles, segments and
the length limit while it persists) and written out as a scene file.
"""

from __future__ import annotations

import os
import random
from collections import Counter
from collections.abc import Callable, Sequence
from fractions import Fraction
from typing import NamedTuple

from ..api import chosen_options
from ..choices import ENCODINGS as ENCODING_NAMES
from ..errors import PlancError
from ..numbers import Num, exact
from ..planner.lazy import solve_lazy
from ..planner.options import incremental_for
from ..planner.presolve import presolve
from ..planner.runner import run
from ..scene.model import Box, Scene
from ..smt.encode import ENCODING, EncodeOptions
from ..solvers.base import Job
from ..solvers.grid import solve_grid
from ..solvers.registry import default_names, get_solver
from ..tasks import run_tasks

AUTO = EncodeOptions("auto")
ENCODINGS = tuple(EncodeOptions(name) for name in ENCODING_NAMES)


def random_case(rng: random.Random) -> Scene:
    """One random scene; the mix covers the corner cases the encoder must get right."""
    dim = rng.choice((2, 2, 3))
    real = rng.random() < 0.4
    unit = Fraction(1, rng.choice((2, 4, 10))) if real else Fraction(1)
    if not real and rng.random() < 0.1:
        unit = Fraction(1 << rng.choice((31, 33, 40)))  # coordinates beyond 32 bits
    top = 10 if dim == 2 else 6
    units = [rng.randint(1, top) for _ in range(dim)]
    space = tuple(exact(u * unit) for u in units)

    def coord(axis: int) -> Num:
        return exact(rng.randint(0, units[axis]) * unit)

    start = tuple(coord(a) for a in range(dim))
    goal = start if rng.random() < 0.05 else tuple(coord(a) for a in range(dim))
    boxes: list[Box] = []
    for _ in range(rng.randint(0, 5)):
        lo, hi = [], []
        for a in range(dim):
            x, y = sorted((rng.randint(-1, units[a] + 1), rng.randint(-1, units[a] + 1)))
            style = rng.random()
            if style < 0.1:
                y = x  # flat on this axis
            elif style < 0.2:
                x = 0  # on the wall
            elif style < 0.3 and boxes:
                x = y = int(boxes[-1].hi[a] / unit)  # against the previous box
                y += rng.randint(0, 2)
            lo.append(exact(x * unit))
            hi.append(exact(y * unit))
        boxes.append(Box(tuple(lo), tuple(hi)))
    clearance = exact(rng.choice((0, 0, 1, 1, 2)) * unit)
    length = exact(rng.randint(0, 3 * sum(units)) * unit) if rng.random() < 0.4 else None
    return Scene(
        space=space,
        start=start,
        goal=goal,
        obstacles=tuple(boxes),
        segments=rng.randint(1, 6),
        clearance=clearance,
        max_length=length,
        domain="real" if real else "int",
    )


def disagreements(scene: Scene, solver_names: Sequence[str], timeout: float) -> list[str]:
    """How the solvers and encodings differ from the grid planner on `scene` ([] if not)."""
    expected = solve_grid(scene).status
    found = []
    for options in ENCODINGS:
        if ENCODING[options.encoding].planar_only and scene.dim != 2:
            continue
        job = Job(scene, options)
        for name in solver_names:
            try:
                status = run(scene, get_solver(name), job, timeout, presolve=False).status
            except PlancError as exc:
                status = f"error ({exc})"
            if status != expected:
                found.append(f"{name}/{options.encoding}: {status}, grid: {expected}")
    for name in solver_names:  # the lazy strategy, on each solver's incremental form
        chosen = chosen_options(scene, AUTO)
        form = incremental_for(get_solver(name), chosen.encoding)
        if form is None:
            continue
        try:
            status = solve_lazy(scene, form, timeout, options=chosen).status
        except PlancError as exc:
            status = f"error ({exc})"
        if status != expected:
            found.append(f"{name}/lazy: {status}, grid: {expected}")
    answered = presolve(scene)  # its answers too: blocked, a direct path or a detour
    if answered is not None and answered.status != expected:
        found.append(f"presolve ({answered.kind}): {answered.status}, grid: {expected}")
    return found


def shrink(scene: Scene, failing: Callable[[Scene], bool]) -> Scene:
    """A smaller scene that still fails: fewer obstacles, fewer segments, no length limit."""
    changed = True
    while changed:
        changed = False
        for i in range(len(scene.obstacles)):
            smaller = scene._replace(obstacles=scene.obstacles[:i] + scene.obstacles[i + 1 :])
            if failing(smaller):
                scene, changed = smaller, True
                break
        if scene.max_length is not None and failing(scene._replace(max_length=None)):
            scene, changed = scene._replace(max_length=None), True
        if scene.segments > 1 and failing(scene._replace(segments=scene.segments - 1)):
            scene, changed = scene._replace(segments=scene.segments - 1), True
    return scene


def installed_smt_solvers() -> list[str]:
    return [name for name in default_names() if get_solver(name).available()]


def case(seed: int, index: int) -> Scene:
    """Scene `index` of run `seed`: each scene has its own generator, so workers agree."""
    return random_case(random.Random(f"planc-selftest:{seed}:{index}"))


class Check(NamedTuple):
    """Scene `number` of run `seed`, to test with `names` (solvers)."""

    seed: int
    number: int
    out_dir: str
    names: list[str]
    timeout: float


def check_one(task: Check) -> tuple[str, str | None]:
    """Test one scene; returns its outcome and the file written on disagreement."""
    seed, index, out_dir, names, timeout = task
    scene = case(seed, index)
    found = disagreements(scene, names, timeout)
    if not found:
        return solve_grid(scene).status, None
    small = shrink(scene, lambda s: bool(disagreements(s, names, timeout)))
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, f"disagreement-{seed}-{index}.yaml")
    note = "".join(f"# {line}\n" for line in disagreements(small, names, timeout) or found)
    with open(path, "w") as f:
        f.write(note + _yaml_or_repr(small))
    return "disagree", path


def selftest(
    count: int,
    out_dir: str,
    *,
    seed: int = 0,
    solver_names: Sequence[str] | None = None,
    timeout: float = 60,
    progress: bool = True,
    jobs: int = 1,
    scheduler: str | None = None,
) -> tuple[Counter[str], list[str]]:
    """Run `count` random scenes on `jobs` worker processes (or on the dask cluster at
    `scheduler`: the same scenes, so the same counts and files); outcome counts and files."""
    names = list(solver_names or installed_smt_solvers())
    tasks = [Check(seed, i, out_dir, names, timeout) for i in range(count)]
    counts: Counter[str] = Counter()
    written: list[str] = []
    outcomes = run_tasks(tasks, check_one, jobs=jobs, scheduler=scheduler, chunksize=20, progress=progress)
    for outcome, path in outcomes:
        counts[outcome] += 1
        if path:
            written.append(path)
    return counts, sorted(written)


def _yaml_or_repr(scene: Scene) -> str:
    try:
        return scene.to_yaml()
    except ValueError:  # a fraction with no finite decimal form
        return f"# {scene!r}\n"
