"""3D worlds in: `mesh.cover_world` on the bundled meshes and on generated ones, at three
resolutions (the largest side / 32, / 64, / 128).

    python benchmarks/import3d.py > benchmarks/records/import3d.md

Per world and resolution: the lattice's cells, the blocked cells, the boxes after merging,
boxes per 10^4 blocked cells, the looseness (the share of free robot positions the cover
blocks, 4,000 sampled, the exact test `mesh.collides`), the import's seconds, and the plan
(`api.plan`, default options: presolve, auto) with its status and seconds.  Goals at
R = side / 64: import under 10 s, at most 2,000 boxes per 10^4 blocked cells, looseness
under 10%, the plan under 10 s.  Then, at R = side / 64, OMPL's RRTConnect
(`experiments.ompl_peer`, RRT_BUDGET seconds, seed 1) on the same boxes beside planc (`--solver
grid` too, the exact planner): RRTConnect ignores N and proves nothing when it finds
nothing.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from _common import ROOT

from smtlib_planner import api
from smtlib_planner.scene import mesh

MESHES = ROOT / "scenes" / "meshes"
RRT_BUDGET = 10.0


def _boxes(parts: list[tuple[tuple[float, ...], tuple[float, ...], float]], source: str) -> mesh.World:
    import trimesh

    made = []
    for centre, extents, turn in parts:
        box = trimesh.creation.box(extents=extents)
        box.apply_transform(trimesh.transformations.rotation_matrix(turn, (0, 0, 1)))
        box.apply_translation(centre)
        made.append(box)
    m = trimesh.util.concatenate(made)
    tri = np.asarray(m.triangles, dtype=float)
    return mesh.World(tri, np.zeros((0, 2, 3)), mesh.closed_triangles(np.asarray(m.faces), tri), source)


def city(seed: int = 0) -> mesh.World:
    """Towers on a 6 x 6 grid of lots, 100 x 100 in all, of random heights; some turned."""
    rng = np.random.default_rng(seed)
    parts = []
    for i in range(6):
        for j in range(6):
            h = float(rng.uniform(10, 60))
            turn = float(rng.choice([0.0, 0.0, 0.3]))
            parts.append(((8 + 16.5 * i, 8 + 16.5 * j, h / 2), (10.0, 10.0, h), turn))
    return _boxes(parts, "<city of 36 towers>")


def clutter(seed: int = 0) -> mesh.World:
    """300 boxes of random size and turn in a 50^3 room."""
    rng = np.random.default_rng(seed)
    parts = [
        (tuple(rng.uniform(0, 50, 3)), tuple(rng.uniform(0.5, 4, 3)), float(rng.uniform(0, np.pi)))
        for _ in range(300)
    ]
    return _boxes(parts, "<300 turned boxes>")


def worlds() -> list[tuple[str, mesh.World, tuple[float, ...], tuple[float, ...], float]]:
    """(label, world, start, goal, robot half-side)."""
    building = mesh.read_world(str(MESHES / "3storybuilding.glb"))
    chair = mesh.read_world(str(MESHES / "chair.binvox"))
    lo, hi = chair.voxels.min(axis=(0, 1)), chair.voxels.max(axis=(0, 1))
    return [
        ("3storybuilding.glb (72 triangles)", building, (-12.0, 10.5, 20.0), (36.0, 1.5, 20.0), 0.2),
        ("chair.binvox (32^3 voxels)", chair, tuple(lo - 0.02), tuple(hi + 0.02), 0.005),
        ("city of 36 towers", city(), (1.0, 1.0, 2.0), (99.0, 99.0, 2.0), 0.5),
        ("300 turned boxes", clutter(), (0.5, 0.5, 0.5), (49.5, 49.5, 49.5), 0.3),
    ]


def main() -> None:
    print("<!-- python benchmarks/import3d.py -->")
    print("| world | R | cells | blocked | boxes | boxes per 10^4 blocked | looseness | import s | plan "
          "| plan s |")  # fmt: skip
    print("|---|---:|---:|---:|---:|---:|---:|---:|---|---:|")
    peers: list[tuple[str, Any, Any, float]] = []
    for label, world, start, goal, r in worlds():
        points = world.triangles.reshape(-1, 3) if len(world.triangles) else world.voxels.reshape(-1, 3)
        side = float((points.max(axis=0) - points.min(axis=0)).max())
        half = np.full(3, r)
        pad = 2 * r + side / 20
        bounds = (tuple(points.min(axis=0) - pad), tuple(points.max(axis=0) + pad))
        for cuts in (32, 64, 128):
            resolution = side / cuts
            t0 = time.perf_counter()
            covered = mesh.cover_world(world, resolution, start, goal, half, half, bounds, 12, label)
            seconds = time.perf_counter() - t0
            loose = mesh.looseness(world, covered.scene, half, half)
            t0 = time.perf_counter()
            result = api.plan(covered.scene, timeout=120)
            plan_s = time.perf_counter() - t0
            per = 1e4 * covered.boxes / max(covered.blocked, 1)
            cells = "x".join(map(str, covered.cells))
            if cuts == 64:
                peers.append((label, covered.scene, result, plan_s))
            print(
                f"| {label} | side/{cuts} = {resolution:.3g} | {cells} | {covered.blocked:,} "
                f"| {covered.boxes:,} | {per:,.0f} | {loose:.1%} | {seconds:.2f} "
                f"| {result.status} ({result.solver}) | {plan_s:.2f} |",
                flush=True,
            )

    from smtlib_planner.experiments import ompl_peer

    print()
    print("| world (R = side / 64) | boxes | planc | planc s | grid s | RRTConnect |")
    print("|---|---:|---|---:|---:|---|")
    for label, scene, result, plan_s in peers:
        try:
            grid = f"{_grid(scene):.2f}"
        except Exception as exc:  # too large for the grid planner
            grid = type(exc).__name__
        if ompl_peer.available():
            answer = ompl_peer.plan(scene, RRT_BUDGET, seed=1)
            rrt = f"{answer.seconds:.2f} s" + ("" if answer.valid else " (fails the exact check)")
            rrt = rrt if answer.found else f"none in {RRT_BUDGET:g} s"
        else:
            rrt = "not installed"
        print(
            f"| {label} | {len(scene.obstacles):,} | {result.status} | {plan_s:.2f} | {grid} | {rrt} |",
            flush=True,
        )


def _grid(scene: Any) -> float:
    from smtlib_planner.solvers.grid import solve_grid

    t0 = time.perf_counter()
    solve_grid(scene)
    return time.perf_counter() - t0


if __name__ == "__main__":
    main()
