"""`planc family OUT`: a family of SMT-LIB benchmark files with trusted statuses.

The first box-obstacle motion-planning family for the library, in its layout:
`OUT/non-incremental/<LOGIC>/<YYYYMMDD>-planc-<family>/<name>.smt2` (or, with a set name,
`<LOGIC>/<set>/<family>/`) and `OUT/manifest.csv` (a row per file, a row per check of an
incremental file).  With no selection, the curated family (`curated_instances`, kept by
`curated.select`, each file measured as it is: `measured_text`).  Otherwise the families
chosen:

- `tablei`: the paper's Table I instances at the row's N (QF_IDL), random;
- `phase`: the phase transition: N = the fewest segments (sat) and one less (unsat),
  from the exact grid planner (QF_IDL);
- `length`: with a length limit at the shortest length within N (sat) and one step below
  (unsat): QF_LIA, and the same scenes over the reals with clearance 1/2 (QF_LRA);
- `crafted`: the scene files given with `--scenes`;
- `maps`, `maps-stair` (industrial): the Moving AI maps given with `--maps`, each with the
  `.scen` beside it; MAP_PROBLEMS problems of CANDIDATES, the hardest by their fewest
  segments k (2 or more apart), each at N = k (sat) and k - 1 (unsat), in the shared
  encoding and in the stair one (the same questions, planc's two planar formulations);
- `large`: scaled-up 3D, 1280^3 with 1,024 and 4,096 small boxes, N = 20 and 4 (QF_IDL;
  not in the default list: each status takes yices and z3 seconds to tens of seconds);
- `incremental` (`OUT/incremental/...`): the `--minimize segments` search as one script:
  the formula at the row's N, an activation literal per segment, and a `push`/`pop` scope
  per question "at most s segments" from N down to k - 1, each check after its
  `(set-info :status ...)` (sat down to k, unsat at k - 1).

Every status is decided by solving (`api.benchmark_status`: yices and z3 agree, the path
checked, the grid planner too where cheap; in the curated family `measure.verdict`).
Twins (k and k - 1, L* and below) are kept or left out together.  Instances whose start
or goal lies in a clearance zone are left out (the formula folds to false), as are
repeats of a formula, near-copies of a file written before (`nearcopy`) and files over
the library's 50 MB.
"""

from __future__ import annotations

import contextlib
import csv
import datetime
import hashlib
import io
import json
import math
import os
import time
from collections.abc import Sequence
from fractions import Fraction
from typing import Any, NamedTuple

from ..api import benchmark_status, load_scene
from ..errors import GridTooLarge, SolverError, SolverUnavailable, UsageError
from ..files import Ledger, folder_output, output
from ..numbers import exact
from ..planner.decider import empty_segments
from ..planner.path import blocked_reason
from ..scene.generate import random_scene, robots_grid, small_boxes_scene
from ..scene.model import Scene
from ..scene.paper import Row
from ..smt.benchmark import PEOPLE
from ..smt.benchmark import source as benchmark_source
from ..smt.compile import emit
from ..smt.encode import SHARED, EncodeOptions, declared_logic, describe
from ..smt.formula import boolean, implies
from ..smt.printer import BenchmarkInfo, incremental_checks, write_problem
from ..solvers.base import Job
from ..solvers.grid import solve_grid
from ..solvers.process import run_script
from ..solvers.registry import incremental_binary
from ..tasks import run_tasks, write_csv

MAX_BYTES = 50 << 20  # the library's limit per file
COLUMNS = [
    "path", "logic", "status", "category", "family", "name", "W", "M", "N", "d", "L", "seed",
    "obstacles", "bytes", "sha256", "yices_s", "z3_s", "encoding", "cvc5_s", "map", "problem", "k",
    "check", "note",
]  # fmt: skip
FAMILIES = ("tablei", "phase", "length", "incremental", "large", "robots")
DEFAULT = FAMILIES[:4]  # large and robots on request only
# the scaled-up 3D family: 1280^3 with many small boxes (M, N), one seed; 5-21 MB a file
LARGE = ((1024, 20), (1024, 4), (4096, 20), (4096, 4))


class Instance(NamedTuple):
    """One file to write: its family, its scene, and where it came from."""

    family: str
    category: str
    scene: Scene
    row: Row | None
    seed: int | None
    fewest: int | None = None  # the fewest segments (the incremental family's questions; a map problem's k)
    encoding: str = "shared"
    origin: tuple[str, int] | None = None  # a map problem's map and index in its .scen
    pair: str | None = None  # its twin pair (k and k - 1, L* and below): kept or left out together
    measured: bool = False  # the curated family's: each file measured as it is by every solver


MAP_PROBLEMS = 4  # problems per map, spread over its .scen (whose buckets grow harder)
MAP_SEGMENTS = 400  # the grid planner's bound when it finds a map problem's fewest segments


CANDIDATES = 24  # problems of a map's .scen measured (evenly spread) before MAP_PROBLEMS are kept


def map_instances(paths: Sequence[str]) -> list[Instance]:
    """The maps families' instances: per map, the MAP_PROBLEMS hardest of CANDIDATES
    problems of its `.scen` by their fewest segments k (the grid planner's; a `.scen` is
    not always sorted by difficulty: the MAPF `*-random-*.scen` are shuffled), at k and
    k - 1, in both planar encodings; no N asked of two problems (their formulas would
    differ in the start and goal only: near-copies), so their k are 2 or more apart."""
    from ..scene.maps import read_map, read_scen, scen_of, to_scene

    out = []
    for path in paths:
        grid = read_map(path)
        problems = read_scen(scen_of(path))
        stem = os.path.splitext(os.path.basename(path))[0]
        step = max(1, len(problems) // CANDIDATES)
        measured = []
        for index in range(len(problems) - 1, -1, -step):
            scene, _ = to_scene(grid, problems[index], MAP_SEGMENTS, name=f"{stem}-p{index}")
            try:
                k = solve_grid(scene).segments
            except GridTooLarge:
                continue
            if k is not None and k >= 2:
                measured.append((k, index, scene))
        kept: list[tuple[int, Scene]] = []
        for k, _, scene in sorted(measured, key=lambda t: (-t[0], -t[1])):
            if len(kept) < MAP_PROBLEMS and all(abs(k - j) >= 2 for j, _ in kept):
                kept.append((k, scene))  # not one N twice: two problems at one N are near-copies
        for k, scene in kept:
            for family, encoding in (("maps", "shared"), ("maps-stair", "stair")):
                for n in (k, k - 1):
                    named = _named(scene._replace(segments=n), family)
                    origin = (stem, int((scene.name or "").rsplit("-p", 1)[1]))
                    pair = f"{family}:{scene.name}"
                    out.append(Instance(family, "industrial", named, None, None, k, encoding, origin, pair))
    return out


def curated_instances() -> list[Instance]:
    """The curated family's candidates (`curated`), every one half of a twin pair: the
    maps' ladders (with their real, length and incremental variants), then random 3D
    boxes, then Table I scenes."""
    from . import curated as c

    out: list[Instance] = []
    for kind, side, seed, kmax in (*c.MAPS, *((b, 0, 0, 60) for b in c.BUNDLED)):
        out += _curated_map(kind, side, seed, kmax)
    for side, m, seed in c.BOXES:
        scene = small_boxes_scene(side, m, 20, seed)
        k3 = c.fewest_3d(scene)
        if k3 is not None and k3 >= 2:
            boxes = [scene._replace(segments=n) for n in (k3, k3 - 1)]
            out += _twins("boxes3d", "random", boxes, f"boxes:{scene.name}", k3, None)
    for w, m, n in c.TABLE1:
        for seed in range(3):
            found = drawn(w, m, n, seed)
            if found is None:
                continue
            try:
                kt = solve_grid(found._replace(segments=4 * max(n, 8))).segments
            except GridTooLarge:
                continue
            if kt is not None and kt >= 2:
                scenes = [found._replace(segments=j) for j in (kt, kt - 1)]
                out += _twins("tablei", "random", scenes, f"tablei:{found.name}", kt, None)
    return out


def _twins(
    family: str, category: str, scenes: Sequence[Scene], key: str, k: int | None, origin: Any
) -> list[Instance]:
    """A twin pair of the curated family (kept both or neither), as instances."""
    return [
        Instance(family, category, _named(scene, family), None, None, k, "shared", origin, key, True)
        for scene in scenes
    ]


def _curated_map(kind: str, side: int, seed: int, kmax: int) -> list[Instance]:
    """One map's candidates: its ladder of problems at k and k - 1, the chosen rungs' real
    and length-limited variants, and its incremental problems."""
    from . import curated as c

    out: list[Instance] = []
    name, category, problems = c.problems_of(kind, side, seed, kmax)
    for rung, (k, scene) in enumerate(c.ladder(problems, c.LADDER)):
        origin = (name, int((scene.name or "").rsplit("-p", 1)[1]))
        key = f"maps:{scene.name}"
        out += _twins("maps", category, [scene._replace(segments=n) for n in (k, k - 1)], key, k, origin)
        if rung in c.REAL.get((kind, side, seed), ()):
            real = c.real(scene)
            try:
                kr = solve_grid(real._replace(segments=4 * k)).segments
            except GridTooLarge:
                kr = None
            if kr is not None and kr >= 2:
                reals = [real._replace(segments=n) for n in (kr, kr - 1)]
                out += _twins("maps-real", category, reals, key + "-real", kr, origin)
        if rung in c.LENGTH.get((kind, side, seed), ()):
            for variant in (scene, c.real(scene)):
                limited = c.length_twins(variant._replace(segments=k + 2))
                if limited:
                    out += _twins("maps-length", category, limited, f"length:{variant.name}", k, origin)
    if (kind, side, seed) in c.INCREMENTAL:
        for k, scene in c.ladder(problems, 1):
            named = _named(scene._replace(segments=k + 3), "incremental")
            pair = f"incremental:{scene.name}"
            out.append(Instance("incremental", category, named, None, None, k, "shared", None, pair))
    return out


def instances(rows: Sequence[Row], seeds: int, families: Sequence[str] = DEFAULT) -> list[Instance]:
    """The random families' instances: per row and seed, the scene at the row's N, the
    phase pair and the length pair (where the scene has a path at all)."""
    out = []
    if "large" in families:
        for m, n in LARGE:
            scene = small_boxes_scene(1280, m, n, 0)
            out.append(Instance("large", "random", _named(scene, "large"), (1280, m, n), 0))
    for row in rows:
        w, m, n = row
        for seed in range(seeds):
            found = drawn(w, m, n, seed)
            if found is None:
                continue
            if "tablei" in families:
                out.append(Instance("tablei", "random", _named(found, "tablei"), row, seed))
            out += _pairs(found, row, seed, families)
    if "robots" in families:
        out += robot_instances(seeds)
    return out


# The robots family's grids (side, robots) and each robot's segments beyond its own fewest
ROBOT_GRIDS = ((6, 3), (8, 4), (10, 5))
ROBOT_MARGIN = 2
ROBOT_SECONDS = 60.0  # per solver call, when the least makespan is found


def robot_instances(seeds: int) -> list[Instance]:
    """Joint problems of several robots (`generate.robots_grid`, each robot its own fewest
    segments + ROBOT_MARGIN): at the least makespan M (found by planc, `--minimize
    makespan`) and at M - 1, each in QF_LIA (domain int) and QF_LRA (domain real, the
    same numbers); the statuses come from the solvers when each file is written."""
    from ..api import plan
    from ..smt.fleet import robot_scene

    out = []
    for side, k in ROBOT_GRIDS:
        for seed in range(seeds):
            for draw in range(RESAMPLE):
                scene = robots_grid(side, k, seed * RESAMPLE + draw)
                fewest = [
                    solve_grid(robot_scene(scene._replace(segments=4 * side), r)).segments
                    for r in scene.robots
                ]
                alone = [n for n in fewest if n is not None]
                if len(alone) == len(fewest):  # every robot reaches its goal alone
                    break
            else:
                continue
            robots = tuple(
                r._replace(segments=n + ROBOT_MARGIN) for r, n in zip(scene.robots, alone, strict=True)
            )
            scene = scene._replace(robots=robots, segments=max(alone) + ROBOT_MARGIN)
            try:
                best = plan(scene, minimize="makespan", timeout=ROBOT_SECONDS)
            except SolverError:
                continue
            if best.status != "sat" or best.makespan is None:
                continue
            for domain in ("int", "real"):
                pair = f"robots:{scene.name}:{domain}"
                for bound in (best.makespan, best.makespan - 1):
                    named = f"robots-{scene.name}-T{bound}" + ("-real" if domain == "real" else "")
                    variant = scene._replace(domain=domain, max_makespan=bound, name=named)
                    out.append(Instance("robots", "random", variant, None, seed, pair=pair))
    return out


RESAMPLE = 20  # draws of a random scene tried until its start and goal are free


def drawn(w: int, m: int, n: int, seed: int) -> Scene | None:
    """The `seed`-th Table I scene of the row, drawn again (at most RESAMPLE times) while
    its start or goal lies in a zone, so a dense row still gives scenes; the name says
    which draw it is (`...-seed3` the first, `...-seed3r2` the third).  None when every
    draw is blocked."""
    for draw in range(RESAMPLE):
        scene = random_scene((w, w, w), m, n, seed + draw * 1_000_003)
        if blocked_reason(scene) is None:
            name = scene.name or ""
            first = name.rsplit("-seed", 1)[0]
            return scene._replace(name=f"{first}-seed{seed}" + (f"r{draw}" if draw else ""))
    return None


def _pairs(scene: Scene, row: Row, seed: int, families: Sequence[str]) -> list[Instance]:
    """N = k and k - 1 (k the fewest segments), and L = L* and L* - 1 within the row's N."""
    try:
        fewest = solve_grid(scene._replace(segments=4 * max(scene.segments, 8)))
    except GridTooLarge:
        return []
    out = []
    k = fewest.segments
    if "phase" in families and k is not None and k >= 2:
        for n in (k, k - 1):
            named = _named(scene._replace(segments=n), "phase")
            out.append(Instance("phase", "random", named, row, seed, pair=f"phase:{scene.name}"))
    if "incremental" in families and k is not None and k >= 2 and k <= scene.segments:
        out.append(Instance("incremental", "random", _named(scene, "incremental"), row, seed, k))
    if "length" in families:
        out += _length_pair(scene, row, seed, "length")
        # the same over the reals (QF_LRA): half the clearance, so the optimum is a multiple of 1/2
        real = scene._replace(domain="real", clearance=Fraction(1, 2), name=f"{scene.name}-real")
        out += _length_pair(real, row, seed, "length")
    return out


def _length_pair(scene: Scene, row: Row, seed: int, family: str) -> list[Instance]:
    """L = the shortest length within N (sat) and one step below it (unsat), one step
    being 1 / the scene's common denominator (the optimum is a multiple of it)."""
    bound = scene._replace(max_length=scene.segments * max(scene.space) * scene.dim)
    try:
        best = solve_grid(bound).length
    except GridTooLarge:
        return []
    step = Fraction(1, scene.denominator())
    if best is None or best < step:
        return []
    limits = [exact(best), exact(best - step)]
    pair = f"{family}:{scene.name}"
    return [
        Instance(family, "random", _named(bound._replace(max_length=lim), family), row, seed, pair=pair)
        for lim in limits
    ]


def _named(scene: Scene, family: str) -> Scene:
    limit = f"-L{str(scene.max_length).replace('/', 'over')}" if scene.max_length is not None else ""
    real = (scene.name or "").endswith("-real")
    base = (scene.name or "scene").removesuffix("-real").rsplit("-seed", 1)
    seed = f"-s{base[1]}" if len(base) == 2 else ""
    seed += "-real" if real else ""
    return scene._replace(name=f"{family}-{base[0]}-N{scene.segments}{limit}{seed}")


def target(instance: Instance, day: str, set_name: str | None = None) -> str:
    """Where `instance`'s file goes, under OUT: the library's folder layout, a set per
    family (`<day>-planc-<family>`), or with `set_name` one set with a folder per family."""
    kind = "incremental" if instance.family == "incremental" else "non-incremental"
    logic = declared_logic(instance.scene)
    if set_name is not None:
        folder = os.path.join(kind, logic, set_name.replace("<day>", day), instance.family)
    else:
        folder = os.path.join(kind, logic, f"{day}-planc-{instance.family}")
    import re

    # a plain ASCII file name, whatever a scene file was called (a newline, an accent)
    name = re.sub(r"[^A-Za-z0-9._-]", "_", instance.scene.name or "scene")
    return os.path.join(folder, f"{name}.smt2")


def _distinct(todo: Sequence[Instance], sources: Sequence[str], day: str, set_name: str | None) -> None:
    """Two inputs that would write one file: a usage error, before any work."""
    first: dict[str, str] = {}
    for instance, source in zip(todo, sources, strict=True):
        path = target(instance, day, set_name)
        if path in first:
            raise UsageError(
                f"{first[path]} and {source} would both write {os.path.basename(path)}; "
                "rename one of them, or make them in two families"
            )
        first[path] = source


# key, instance, OUT, day, time limit, set, people
Task = tuple[str, Instance, str, str, float, str | None, str]


def write_one(task: Task) -> tuple[str, list[dict[str, str]] | None]:
    """Decide the status, write the file (if it is small enough): the task's key with its
    manifest rows (one per check), or with None when it was left out."""
    key, instance, out_dir, day, timeout, set_name, people = task
    scene = instance.scene
    logic = declared_logic(scene)
    note = ""
    checks: list[tuple[int, str]] = []
    if instance.family == "incremental":
        assert instance.fewest is not None
        text, status, seconds = incremental_text(scene, instance.fewest, instance.category, timeout, people)
        checks = [(scene.segments - i, st) for i, st in enumerate(status.split(","))]
    elif instance.measured:
        text, status, seconds, note = measured_text(instance, timeout, people)
        if status == "unknown":
            return key, None  # the curated family holds known statuses only
    else:
        options = EncodeOptions(instance.encoding)
        status, seconds = benchmark_status(scene, timeout, options)
        checked = tuple(k for k, v in seconds.items() if not math.isinf(v)) if status != "unknown" else ()
        info = BenchmarkInfo(
            status, instance.category, benchmark_source(scene, instance.encoding, checked, timeout, people)
        )
        buffer = io.StringIO()
        emit(scene, buffer, options, benchmark=info)
        text = buffer.getvalue()
    if len(text) > MAX_BYTES:
        return key, None  # over the library's 50 MB
    if status == "unknown" and not note:
        note = "no two methods answered within the time limit"
    path = target(instance, day, set_name)
    os.makedirs(os.path.join(out_dir, os.path.dirname(path)), exist_ok=True)
    with output(os.path.join(out_dir, path), encoding="ascii", newline="\n") as f:
        f.write(text)
    body = text.split("(set-info :category", 1)[1].split("\n", 1)[1]  # the formula, not the header
    w, m, _ = instance.row if instance.row else ("", "", "")
    row = {
        "path": path, "logic": logic, "status": status, "category": instance.category,
        "family": instance.family, "name": scene.name or "", "W": str(w), "M": str(m),
        "N": str(scene.segments), "d": str(scene.clearance),
        "L": "" if scene.max_length is None else str(scene.max_length),
        "seed": "" if instance.seed is None else str(instance.seed),
        "obstacles": str(len(scene.obstacles)), "bytes": str(len(text)),
        "sha256": hashlib.sha256(body.encode()).hexdigest(),
        "yices_s": _seconds(seconds, "yices"), "z3_s": _seconds(seconds, "z3"),
        "encoding": instance.encoding, "cvc5_s": _seconds(seconds, "cvc5"),
        "map": instance.origin[0] if instance.origin else "",
        "problem": str(instance.origin[1]) if instance.origin else "",
        "k": "" if instance.fewest is None else str(instance.fewest),
        "check": "", "note": note,
    }  # fmt: skip
    if not checks:
        return key, [row]
    # an incremental file: a row per check, "at most N segments" and its status
    return key, [{**row, "N": str(n), "status": st, "check": str(i + 1)} for i, (n, st) in enumerate(checks)]


def measured_text(instance: Instance, timeout: float, people: str) -> tuple[str, str, dict[str, float], str]:
    """A curated file: its text, measured as it is by each of MEASURED (CPU seconds, inf
    where it ran out of time), the status at least two methods agree on (the grid planner
    too, where its grid is small enough), and why it is unknown when it is."""
    from .measure import MEASURED, TIMEOUT, available, measure, verdict

    scene = instance.scene
    options = EncodeOptions(instance.encoding)
    source = benchmark_source(scene, instance.encoding, MEASURED, timeout, people)
    buffer = io.StringIO()
    emit(scene, buffer, options, benchmark=BenchmarkInfo("unknown", instance.category, source))
    text = buffer.getvalue()
    answers: dict[str, str] = {}
    seconds: dict[str, float] = {}
    for name in MEASURED:
        if not available(name):
            continue
        run = measure(name, text, timeout)
        if run.error:
            raise SolverError(f"{scene.name}: {name} failed on its benchmark file: {run.error}")
        answers[name] = run.answer
        seconds[name] = math.inf if run.answer == TIMEOUT else run.cpu
    with contextlib.suppress(GridTooLarge, SolverError):  # too large, or past its time limit: no verdict
        answers["grid"] = solve_grid(scene, timeout=timeout).status
    try:
        status, why = verdict(answers)
    except SolverError as exc:
        raise SolverError(f"{scene.name}: {exc.message}") from None
    if status == "unknown":
        return text, status, seconds, why
    answered = tuple(n for n in MEASURED if answers.get(n) == status)
    took = ", ".join(f"{n} over {timeout:g}" if math.isinf(t) else f"{n} {t:.2f}" for n, t in seconds.items())
    agreed = ", ".join((*answered, *(("the grid planner",) if "grid" in answers else ())))
    said = f"CPU seconds on this file as it is: {took}; the status from {agreed}."
    told = benchmark_source(scene, instance.encoding, answered, timeout, people, measured=said)
    head, body = text.split("(set-info :status unknown)", 1)
    head = head.replace("\n".join(source), "\n".join(told), 1)  # the :source, now that it is known
    return f"{head}(set-info :status {status}){body}", status, seconds, ""


INCREMENTAL = ("yices", "z3")  # the solvers that confirm an incremental file's statuses


def incremental_text(
    scene: Scene, fewest: int, category: str, timeout: float, people: str = PEOPLE
) -> tuple[str, str, dict[str, float]]:
    """The incremental file of `scene` (its statuses from `fewest`, the grid planner's),
    checked by running it through yices and z3, which must print exactly those answers:
    the text, its statuses joined, and each solver's seconds."""
    problem = Job(scene).problem
    info = BenchmarkInfo(
        "", category, benchmark_source(scene, checked=INCREMENTAL, time_limit=timeout, people=people)
    )
    buffer = io.StringIO()
    write_problem(
        problem, describe(scene, SHARED), buffer.write, declared_logic(scene), ending=False, benchmark=info
    )
    literals = empty_segments(problem)
    names = [name for name, _ in literals]
    nodes = [implies(boolean(name), node) for name, node in literals]
    n = scene.segments
    checks = [(names[s:], "sat" if s >= fewest else "unsat") for s in range(n, fewest - 2, -1)]
    buffer.write(incremental_checks(names, nodes, checks))
    text = buffer.getvalue()
    expected = [status for _, status in checks]
    seconds = {}
    for name in INCREMENTAL:
        argv = incremental_binary(name)
        if argv is None:
            continue
        t0 = time.perf_counter()
        answered = run_script(name, argv, text, timeout).split()
        seconds[name] = time.perf_counter() - t0
        if answered != expected:
            raise SolverError(f"{scene.name}: {name} answered {answered}, the grid planner {expected}")
    if not seconds:
        raise SolverUnavailable("an incremental family's statuses need yices or z3 to confirm them")
    return text, ",".join(expected), seconds


def _seconds(times: dict[str, float], name: str) -> str:
    """A solver's seconds, `timeout` where it ran out of time, blank where it was not asked."""
    if name not in times:
        return ""
    return "timeout" if math.isinf(times[name]) else f"{times[name]:.5f}"


PROGRESS = "family-progress.jsonl"  # OUT's record of finished tasks until the manifest is written


def family(
    out_dir: str,
    rows: Sequence[Row],
    *,
    seeds: int = 3,
    scenes: Sequence[str] = (),
    maps: Sequence[str] = (),
    families: Sequence[str] = DEFAULT,
    jobs: int = 1,
    scheduler: str | None = None,
    progress: bool = True,
    timeout: float = 60,
    fresh: bool = False,
    curated: bool = False,
    set_name: str | None = None,
    people: str | None = None,
    report: list[str] | None = None,
) -> list[dict[str, str]]:
    """Write the family under `out_dir` and its manifest; returns the manifest's rows.

    `curated`: the curated family (`curated_instances`, kept by `curated.select`) instead
    of `rows`, `seeds` and `families`.  `report` receives what was left out, in words.

    Resumable: each finished task is recorded in OUT/family-progress.jsonl as it is
    reported, and the same call on the same folder (unless `fresh`) skips the tasks
    recorded there whose files are still in place.  The record goes once the manifest is
    written.  Repeats of a formula and near-copies (`nearcopy`) are dropped in task
    order, so the files kept are the same however the tasks were run."""
    options = {
        "rows": [list(r) for r in rows], "seeds": seeds, "scenes": [os.path.abspath(p) for p in scenes],
        "families": list(families), "timeout": timeout, "maps": [os.path.abspath(p) for p in maps],
        "curated": curated, "set": set_name, "people": people or PEOPLE,
    }  # fmt: skip
    todo, sources = _todo(rows, seeds, scenes, maps, families, curated)
    record = os.path.join(out_dir, PROGRESS)
    day, done = (None, {}) if fresh else _resume(record, options, out_dir)
    day = day or f"{datetime.date.today():%Y%m%d}"
    _distinct(todo, sources, day, set_name)
    ledger = Ledger(out_dir)
    _finished(out_dir, options, fresh, record, ledger)
    _foreign(out_dir, ledger)  # before any file is written
    os.makedirs(out_dir, exist_ok=True)
    keys = [f"{i}:{instance.family}:{instance.scene.name}" for i, instance in enumerate(todo)]
    results = {key: done[key] for key in keys if key in done}
    tasks = [
        (key, instance, out_dir, day, timeout, set_name, people or PEOPLE)
        for key, instance in zip(keys, todo, strict=True)
        if key not in done
    ]
    header = None if done else {"day": day, "options": options}
    results.update(_written(tasks, record, header, ledger, jobs, scheduler, progress))
    notes = report if report is not None else []
    kept = _kept(ledger, todo, keys, results, curated, notes)
    manifest = [row for key in keys if key in kept for row in results[key] or ()]
    manifest.sort(key=lambda r: (r["path"], int(r["check"] or 0)))
    _close(ledger, manifest, {"day": day, "options": options}, record)
    return manifest


def _close(ledger: Ledger, manifest: list[dict[str, str]], header: dict[str, Any], record: str) -> None:
    """The files checked on disk, the manifest and the options written, the record of
    progress removed and the ledger compacted: the family is complete."""
    _check_on_disk(ledger.folder, manifest)
    write_csv(os.path.join(ledger.folder, "manifest.csv"), manifest, COLUMNS, ledger)
    with folder_output(ledger, OPTIONS, encoding="utf-8") as f:
        f.write(json.dumps(header, indent=1) + "\n")
    os.remove(record)
    ledger.compact()


def _todo(
    rows: Sequence[Row],
    seeds: int,
    scenes: Sequence[str],
    maps: Sequence[str],
    families: Sequence[str],
    curated: bool,
) -> tuple[list[Instance], list[str]]:
    """Every instance of the call, in task order, and where each came from, in words."""
    todo = curated_instances() if curated else instances(rows, seeds, families)
    sources = [f"{i.family} {i.scene.name}" for i in todo]
    for path in scenes:
        scene = load_scene(path)
        name = os.path.splitext(os.path.basename(path))[0]
        todo.append(Instance("crafted", "crafted", scene._replace(name=f"crafted-{name}"), None, None))
        sources.append(path)
    mapped = map_instances(maps)
    return todo + mapped, sources + [f"map problem {i.scene.name}" for i in mapped]


def _written(
    tasks: list[tuple[Any, ...]],
    record: str,
    header: dict[str, Any] | None,
    ledger: Ledger,
    jobs: int,
    scheduler: str | None,
    progress: bool,
) -> dict[str, list[dict[str, str]] | None]:
    """Each task's file written (`write_one`), the hardest first so that the workers end
    together, and recorded in the ledger and in `record` (begun with `header` when new)
    as it is reported."""
    tasks = sorted(tasks, key=lambda t: -len(t[1].scene.obstacles) * max(t[1].scene.segments, 1))
    results = {}
    with open(record, "a" if header is None else "w", encoding="utf-8") as log:
        if header is not None:
            log.write(json.dumps(header) + "\n")
        for key, found in run_tasks(
            tasks, write_one, jobs=jobs, scheduler=scheduler, progress=progress, chunksize=1
        ):
            if found:
                ledger.record(found[0]["path"])
            log.write(json.dumps({"task": key, "rows": found}) + "\n")
            log.flush()
            results[key] = found
    return results


def _kept(
    ledger: Ledger,
    todo: Sequence[Instance],
    keys: Sequence[str],
    results: dict[str, list[dict[str, str]] | None],
    curated: bool,
    notes: list[str],
) -> set[str]:
    """The tasks whose files stay (the others' files are removed): no repeat of a formula,
    no near-copy of a file kept before it, and in the curated family the pairs that
    `curated.select` keeps, both twins or neither."""
    from . import nearcopy

    group_of = {key: (instance.pair or key) for key, instance in zip(keys, todo, strict=True)}
    written = [key for key in keys if results.get(key)]
    dropped: set[str] = set()  # pairs
    seen: set[str] = set()
    for key in written:
        sha = results[key][0]["sha256"]  # type: ignore[index]
        if sha in seen:  # the same formula under another name
            dropped.add(group_of[key])
        seen.add(sha)
    unknown = {group_of[k] for k in keys if k in results and results[k] is None}
    if curated and unknown:
        notes.append(f"{len(unknown)} pairs left out: a file of each has no status two methods agree on")
    dropped |= unknown if curated else set()
    profiles = []
    for key in written:
        if group_of[key] in dropped:
            continue
        row = results[key][0]  # type: ignore[index]
        with open(os.path.join(ledger.folder, row["path"]), encoding="ascii") as f:
            profiles.append((key, row["logic"], nearcopy.profile(f.read())))
    copies = 0
    for group in nearcopy.groups(profiles):
        first = group_of[group[0]]
        later = {group_of[k] for k in group[1:]} - {first}
        copies += len(later - dropped)
        dropped |= later
    if copies:
        notes.append(f"{copies} {'pairs' if curated else 'files'} left out as near-copies of others")
    del profiles
    keep = {key for key in written if group_of[key] not in dropped}
    if curated:
        keep = _selected(keep, written, group_of, results, notes)
    for key in written:
        if key not in keep:
            ledger.remove(results[key][0]["path"])  # type: ignore[index]  # and its folders left empty
    return keep


def _selected(
    keep: set[str],
    written: Sequence[str],
    group_of: dict[str, str],
    results: dict[str, list[dict[str, str]] | None],
    notes: list[str],
) -> set[str]:
    """The tasks of `keep` whose pairs `curated.select` keeps (by logic, family and the
    fastest solver's seconds), both twins or neither; its reasons go into `notes`."""
    from .curated import select

    pairs: dict[str, tuple[str, str, str, list[float]]] = {}
    for key in keep:
        rows = results[key] or []
        pair = group_of[key]
        track = rows[0]["path"].split(os.sep, 1)[0]  # incremental or non-incremental
        logic = rows[0]["logic"] if track == "non-incremental" else f"{track} {rows[0]['logic']}"
        entry = pairs.setdefault(pair, (pair, rows[0]["family"], logic, []))
        entry[3].append(_fastest(rows[0]))
    ordered = [pairs[g] for g in dict.fromkeys(group_of[k] for k in written) if g in pairs]
    chosen, why = select(ordered)
    notes += why
    return {key for key in keep if group_of[key] in chosen}


def _fastest(row: dict[str, str]) -> float:
    """The fastest solver's seconds on a file (inf: none answered in time)."""
    times = [float(row[c]) for c in ("yices_s", "z3_s", "cvc5_s") if row[c] not in ("", "timeout")]
    return min(times, default=math.inf)


OPTIONS = "family-options.json"  # what a finished family in OUT was made with


def _finished(out_dir: str, options: dict[str, object], fresh: bool, progress: str, ledger: Ledger) -> None:
    """A finished family in `out_dir` (a manifest, no progress record) is made again only
    with the same options, or with `fresh`, which first removes the files planc wrote
    there (`ledger`): only those, and only as planc wrote them.  Anything else in the way
    is a `UsageError` before a file is removed or written."""
    manifest = os.path.join(out_dir, "manifest.csv")
    for name in ("manifest.csv", OPTIONS):
        ledger.claim(name)  # a user's own manifest.csv is not planc's to replace
    if fresh:
        _foreign(out_dir, ledger)
        if os.path.lexists(progress) and _resume_header(progress) is None:
            raise UsageError(f"{progress}: not a family's progress record; remove it: nothing written")
        for rel in sorted(ledger.files):
            ledger.remove(rel)
        with contextlib.suppress(FileNotFoundError):
            os.remove(progress)
        return
    if os.path.exists(progress) or not os.path.exists(manifest):
        return
    try:
        with open(os.path.join(out_dir, OPTIONS), encoding="utf-8") as f:
            made = _json(f.read()) or {}
    except OSError:
        made = {}
    if not fresh and made.get("options") != json.loads(json.dumps(options)):
        raise UsageError(
            f"{out_dir} holds a finished family made with other options; pass --fresh to replace it "
            "(its files go first), or choose another folder"
        )
    for row in read_manifest(out_dir):  # the same options: its files are made again
        ledger.claim(row["path"])
        ledger.remove(row["path"])


def _foreign(out_dir: str, ledger: Ledger) -> None:
    """A benchmark file in the family's folders that planc did not write (or that was
    changed since): a `UsageError` naming it, before any work."""
    for kind in ("non-incremental", "incremental"):
        for folder, _, files in os.walk(os.path.join(out_dir, kind)):
            for name in sorted(files):
                rel = os.path.relpath(os.path.join(folder, name), out_dir)
                if name.endswith(".smt2") and not ledger.owned(rel):
                    raise UsageError(
                        f"{out_dir} holds {rel}, which planc did not write (or it changed since); "
                        "remove it or choose another folder: nothing written"
                    )


def _check_on_disk(out_dir: str, manifest: list[dict[str, str]]) -> None:
    """The manifest says what the files on disk say: each file there, whole, with the
    status in its header; no other benchmark file in the family's folders."""
    listed = {row["path"] for row in manifest}
    for row in manifest:
        path = os.path.join(out_dir, row["path"])
        if not _intact(path, int(row["bytes"])):
            raise SolverError(f"{row['path']}: missing or changed while the family was written")
        with open(path, encoding="ascii") as f:
            head = f.read(1 << 12)
        if f"(set-info :status {row['status'].split(',')[0]})" not in head and row["family"] != "incremental":
            raise SolverError(f"{row['path']}: its status is not {row['status']} as the manifest says")
    for kind in ("non-incremental", "incremental"):
        for folder, _, files in os.walk(os.path.join(out_dir, kind)):
            for name in files:
                path = os.path.relpath(os.path.join(folder, name), out_dir)
                if name.endswith(".smt2") and path not in listed:
                    raise UsageError(f"{out_dir} holds {path}, which this family did not write; remove it")


def _resume(
    progress: str, options: dict[str, object], out_dir: str
) -> tuple[str | None, dict[str, list[dict[str, str]] | None]]:
    """The day and finished tasks of an unfinished run on this folder with these options
    (a task counts when its file is still there, whole); (None, {}) when there is none."""
    try:
        with open(progress, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except FileNotFoundError:
        return None, {}
    header = _resume_header(progress)
    if header is None:
        raise UsageError(f"{progress}: not a family's progress record; remove it, or pass --fresh")
    if header.get("options") != json.loads(json.dumps(options)):
        raise UsageError(
            f"{out_dir} holds an unfinished family made with other options; rerun it with those, "
            f"pass --fresh to start over, or choose another folder"
        )
    done: dict[str, list[dict[str, str]] | None] = {}
    for line in lines[1:]:
        entry = _json(line)  # a line cut short by the interruption is not a finished task
        if entry is None or "task" not in entry or "rows" not in entry:
            continue
        rows = entry["rows"]
        if rows is None or _intact(os.path.join(out_dir, rows[0]["path"]), int(rows[0]["bytes"])):
            done[entry["task"]] = rows
    return str(header["day"]), done


def _resume_header(progress: str) -> dict[str, Any] | None:
    """The first line of a family's progress record, or None when it is not one."""
    try:
        with open(progress, encoding="utf-8") as f:
            header = _json(f.readline(1 << 20))
    except (OSError, UnicodeDecodeError):
        return None
    return header if header is not None and "day" in header else None


def _json(line: str) -> dict[str, Any] | None:
    try:
        value = json.loads(line)
    except ValueError:
        return None
    return value if isinstance(value, dict) else None


def _intact(path: str, size: int) -> bool:
    try:
        return os.path.getsize(path) == size
    except OSError:
        return False


def read_manifest(out_dir: str) -> list[dict[str, str]]:
    """A manifest's rows; one without a `path` column is a `UsageError`."""
    path = os.path.join(out_dir, "manifest.csv")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise UsageError(f"{path}: not a manifest planc can read ({exc})") from None
    if any(not isinstance(row.get("path"), str) for row in rows):
        raise UsageError(f"{path}: not a family's manifest (a row without a path)")
    return rows
