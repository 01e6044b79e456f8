"""The lazy loop's plain-Python zone index (`lazy.ListZones`, below `lazy.ARRAYS_FROM`
zones), checkouts side by side in one run.

    PLANC_MAPS=FOLDER python benchmarks/zone_index.py ROUNDS NAME=CHECKOUT [NAME=CHECKOUT ...] > OUT.md

Per bundled Moving AI map (the first problem of its `-random-1.scen`, as
`planc import MAP --scen` makes it) and the pipe's 3D scene of 512 small boxes: the index
built, `near` of every zone at the `near` policy's reach (what a lazy round asks of the
zones it loads, all at once here), and `hit` of the L-shaped path from start to goal.
Each checkout runs in a child Python of its own (`git worktree add PATH REV`), the best of
ROUNDS per measure, taken in turn; every checkout's sets must agree.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path

from _common import ROOT, maps_folder, planc_env

CHILD = r"""
import json, sys, time
sys.meta_path[:] = [f for f in sys.meta_path if 'editable' not in repr(f)]
sys.path.insert(0, sys.argv[1])
from smtlib_planner.api import load_scene
from smtlib_planner.planner.lazy import ListZones, Loader
from smtlib_planner.smt.encode import SHARED
out = {}
for path in sys.argv[2:]:
    scene = load_scene(path)
    reach = Loader(scene, SHARED, "near").reach
    t0 = time.perf_counter()
    zones = ListZones(scene, 1)
    t1 = time.perf_counter()
    near = zones.near(set(range(len(scene.obstacles))), reach)
    t2 = time.perf_counter()
    hit = zones.hit([scene.start, (scene.goal[0], *scene.start[1:]), scene.goal])
    t3 = time.perf_counter()
    out[path] = [t1 - t0, t2 - t1, t3 - t2, sorted(near), sorted(hit)]
print(json.dumps(out))
"""


def scenes(folder: Path, tmp: Path) -> list[tuple[str, str, int]]:
    from smtlib_planner.scene.generate import small_boxes_scene
    from smtlib_planner.scene.maps import read_map, read_scen, to_scene

    out = []
    for path in sorted(folder.glob("*.map")):
        scen = path.with_name(f"{path.stem}-random-1.scen")
        if not scen.exists():
            continue
        scene, _ = to_scene(read_map(str(path)), read_scen(str(scen))[0], 64)
        if len(scene.obstacles) == 0:
            continue
        file = tmp / f"{path.stem}.yaml"
        file.write_text(scene.to_yaml(), encoding="utf-8")
        out.append((path.stem, str(file), len(scene.obstacles)))
    boxes = small_boxes_scene(640, 512, 18, 0)
    file = tmp / "boxes.yaml"
    file.write_text(boxes.to_yaml(), encoding="utf-8")
    out.append(("small boxes 640^3 M=512", str(file), 512))
    return out


def main(argv: list[str]) -> None:
    rounds = int(argv[0])
    checkouts = dict(a.split("=", 1) for a in argv[1:]) or {"this": str(ROOT)}
    names = list(checkouts)
    with tempfile.TemporaryDirectory() as tmp:
        rows = scenes(maps_folder([]), Path(tmp))
        files = [f for _, f, _ in rows]
        best: dict[str, dict[str, list[float]]] = {n: {} for n in names}
        sets: dict[str, dict[str, object]] = {n: {} for n in names}
        for _ in range(rounds):
            for n, path in checkouts.items():
                done = subprocess.run(
                    [sys.executable, "-c", CHILD, path, *files],
                    capture_output=True,
                    text=True,
                    env=planc_env(),
                )
                if done.returncode != 0:
                    raise SystemExit(f"{n}: {done.stderr[-500:]}")
                for file, (*seconds, near, hit) in json.loads(done.stdout).items():
                    old = best[n].get(file, [float("inf")] * 3)
                    best[n][file] = [min(a, b) for a, b in zip(old, seconds, strict=True)]
                    sets[n][file] = (near, hit)
    for file in files:
        if len({json.dumps(sets[n][file]) for n in names}) != 1:
            raise SystemExit(f"{file}: the checkouts' sets differ")
    print(f"# python benchmarks/zone_index.py {' '.join(argv)}: best of {rounds} per measure, ms, in turn\n")
    head = " | ".join(f"{n} build | {n} near all | {n} hit" for n in names)
    print(f"| scene | zones | {head} |")
    print("|---|---:|" + "---:|---:|---:|" * len(names))
    for name, file, count in rows:
        cells = " | ".join(" | ".join(f"{1000 * v:.2f}" for v in best[n][file]) for n in names)
        print(f"| {name} | {count} | {cells} |")


if __name__ == "__main__":
    main(sys.argv[1:])
