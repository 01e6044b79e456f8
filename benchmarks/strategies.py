"""`--strategy full` against planc's default (and planc's grid planner) on the large Moving
AI maps and on 3D scenes of many small boxes, side by side in one run (yices, no presolve).

    python benchmarks/strategies.py [MAPS_DIR] [--boxes] > benchmarks/records/strategies.md

Per map, its hardest problem among the last 20 of its .scen (the most segments k, by the
grid planner), at k (sat) and k - 1 (unsat).  Seconds are `api.plan` on the loaded scene
(compile, solve, decode, check; the scene's YAML is not read), best of one.  Columns: full
with the shared encoding (the paper's formulas, the issue's baseline), full with the
encoding `plan` picks (stair where planar), and the default (`--strategy auto`, the
encoding `auto`: what `planc --solve` runs).  OMPL's
RRTConnect (`experiments.ompl_peer`, when installed) gets the map's scene once, with a budget of
RRT_BUDGET seconds: it ignores N (any number of segments, in any direction), so it has no
unsat row, and when it finds nothing it proves nothing.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from _common import maps_folder

from smtlib_planner import api
from smtlib_planner.errors import GridTooLarge
from smtlib_planner.scene.generate import small_boxes_scene
from smtlib_planner.scene.maps import read_map, read_scen, to_scene
from smtlib_planner.scene.model import Scene
from smtlib_planner.solvers.grid import solve_grid

MAPS = ("orz900d", "Boston_0_256", "den520d", "lak303d")
BOXES = ((1280, 16384, 20),)  # 10^2 to 10^5 boxes: benchmarks/scale.py


RUNS = {  # column: (strategy, encoding)
    "full shared": ("full", "shared"),
    "full": ("full", "auto"),
    "default": ("auto", "auto"),
}


def timed(scene: Scene, column: str) -> tuple[str, float, str]:
    t0 = time.perf_counter()
    if column == "grid":
        try:
            status, extra = solve_grid(scene).status, ""
        except GridTooLarge:
            return "", float("nan"), "too large for the grid planner"
    else:
        strategy, encoding = RUNS[column]
        result = api.plan(scene, solver="yices", strategy=strategy, encoding=encoding, presolve=False)
        status = result.status
        lazy = result.extra.get("lazy")
        extra = f"{result.extra['strategy']}, {result.extra['encoding']}"
        if lazy:
            extra += f", {lazy['rounds']} rounds, {lazy['obstacles']:,} boxes"
    return status, time.perf_counter() - t0, extra


def hardest(folder: Path, name: str) -> tuple[Scene, int]:
    grid = read_map(str(folder / f"{name}.map"))
    problems = read_scen(str(folder / f"{name}-random-1.scen"))[-20:]
    best = None
    for problem in problems:
        scene, _ = to_scene(grid, problem, 1)
        k = solve_grid(scene._replace(segments=400)).segments
        if k is not None and (best is None or k > best[1]):
            best = (scene, k)
    assert best is not None
    return best


RRT_BUDGET = 30.0


def rrt(scene: Scene) -> str:
    """RRTConnect's seconds to a path (checked exactly), or what it did instead."""
    from smtlib_planner.experiments import ompl_peer

    if not ompl_peer.available():
        return "not installed"
    answer = ompl_peer.plan(scene, RRT_BUDGET, seed=1)
    if not answer.found:
        return f"none in {RRT_BUDGET:g} s"
    return f"{answer.seconds:.2f}" + ("" if answer.valid else " (path fails the exact check)")


def row(label: str, scene: Scene, peer: str = "") -> None:
    out = {s: timed(scene, s) for s in ("grid", *RUNS)}
    statuses = {s for s, _, _ in out.values() if s}
    assert len(statuses) == 1, (label, out)
    g, fs, f, d = (out[s][1] for s in ("grid", *RUNS))
    print(
        f"| {label} | {len(scene.obstacles):,} | {statuses.pop()} | {g:.2f} | {fs:.2f} | {f:.2f} | {d:.2f} "
        f"| {d / fs:.2f} | {d / f:.2f} | {d / g:.1f} | {out['default'][2]} | {peer} |",
        flush=True,
    )


def main() -> None:
    folder = maps_folder()
    only_boxes = "--boxes" in sys.argv
    print(
        "| scene | obstacles | status | grid s | full shared s | full s | default s | default/full shared "
        "| default/full | default/grid | default ran | RRTConnect s |"
    )
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---|---|")
    for name in () if only_boxes else MAPS:
        scene, k = hardest(folder, name)
        for n in (k, k - 1):
            row(f"{name} N={n} (k={k})", scene._replace(segments=n), rrt(scene) if n == k else "(no N)")
    for width, m, n in BOXES:
        row(f"3D {width}^3, N={n}", small_boxes_scene(width, m, n, 0))


if __name__ == "__main__":
    main()
