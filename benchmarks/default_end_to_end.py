"""planc's default strategy against `--strategy full` and `--strategy lazy`, the way a user
runs planc: one `planc --solve` process per problem, wall clock, start-up included, the
best of ROUNDS runs taken in turn (default, full, lazy, default, ...), every status
checked to agree.

    python benchmarks/default_end_to_end.py measure MAPS_FOLDER [--maps-only] [--rounds R]
        [VARIANT=JSON ...] > OUT.tsv
    python benchmarks/default_end_to_end.py table OUT.tsv [HELD_OUT_MAPS] [--rounds R] > OUT.md

(`--rounds`: ROUNDS, 2 unless given; give `table` the same, for its header.)

The problems: per Moving AI map of the folder (its `.map` and `-random-1.scen`), the two of
40 evenly spaced problems with the most segments k (by the grid planner), at k (sat) and
k - 1 (unsat), as `auto_corpus.py` draws them; and the 3D scenes of many small boxes of its
validation split (`gen3d`).  Families: the map's Moving AI kind (city, game, maze, room,
random, warehouse, empty), or gen3d.

A VARIANT is a candidate default measured beside the three: `NAME={"module.CONSTANT":
value, ...}` sets planc's constants in the process before it runs (e.g.
`budget4={"smtlib_planner.planner.lazy.BUDGET": 4}`), with the strategy left to `auto`;
`"checkout": PATH` runs another checkout of planc instead (`git worktree add PATH REV`),
and `"flags": [...]` adds flags (`["--strategy", "full"]`).

`table` sums per family and in all, with default / min(full, lazy) per problem, per
family and in total (and each variant's); with HELD_OUT_MAPS (comma-separated names) the
rows of those maps only: the maps a fitted rule never saw.
"""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

from _common import ROOT, maps_folder, planc_env
from auto_corpus import _questions, corpus

from smtlib_planner.scene.maps import read_map, read_scen

ROUNDS = 2
KINDS = {"Boston": "city", "Berlin": "city", "Paris": "city", "den": "game", "lak": "game", "orz": "game",
         "brc": "game", "ost": "game", "maze": "maze", "room": "room", "random": "random",
         "warehouse": "warehouse", "empty": "empty"}  # fmt: skip
STRATEGIES = {"default": [], "full": ["--strategy", "full"], "lazy": ["--strategy", "lazy"]}
PROBE = (
    "import importlib, json, os, sys\n"
    "root = os.environ.get('PLANC_CHECKOUT')\n"
    "if root:  # that checkout, not the one an editable install's finder points to\n"
    "    sys.meta_path[:] = [f for f in sys.meta_path if 'editable' not in repr(f)]\n"
    "    sys.path.insert(0, root)\n"
    "for name, value in json.loads(sys.argv[1]).items():\n"
    "    module, _, attribute = name.rpartition('.')\n"
    "    setattr(importlib.import_module(module), attribute, value)\n"
    "from smtlib_planner.cli import main\n"
    "sys.exit(main(sys.argv[2:]))\n"
)


def kind(name: str) -> str:
    return next((k for prefix, k in KINDS.items() if name.startswith(prefix)), "other")


def problems(folder: Path, maps_only: bool = False) -> list[tuple[str, str, str, object]]:
    """(family, map, label, scene) of every problem (see the module doc)."""
    out = []
    for path in sorted(folder.glob("*.map")):
        scen = path.with_name(f"{path.stem}-random-1.scen")
        if not scen.exists():
            continue
        grid, listed = read_map(str(path)), read_scen(str(scen))
        step = max(1, len(listed) // 40)
        for _, label, scene in _questions("maps", path.stem, grid, listed[::step]):
            out.append((kind(path.stem), path.stem, label, scene))
    if not maps_only:
        for _, label, scene in corpus("validate", "gen3d"):
            out.append(("gen3d", "gen3d", label, scene))
    return out


def wall(argv: list[str], checkout: str | None = None) -> tuple[float, str]:
    env = planc_env()
    if checkout is not None:
        env["PLANC_CHECKOUT"] = checkout
    t0 = time.perf_counter()
    done = subprocess.run(argv, capture_output=True, text=True, env=env, cwd=ROOT)
    seconds = time.perf_counter() - t0
    if done.returncode not in (0, 1):
        raise SystemExit(f"{argv}: exit {done.returncode}: {done.stderr[-400:]}")
    return seconds, json.loads(done.stdout)["status"]


def measure(folder: Path, variants: dict[str, dict[str, object]], maps_only: bool = False) -> None:
    runs: dict[str, tuple[str, list[str], str | None]] = {
        name: ("{}", flags, None) for name, flags in STRATEGIES.items()
    }
    for name, given in variants.items():
        setting = {k: v for k, v in given.items() if k not in ("checkout", "flags")}
        runs[name] = (json.dumps(setting), list(given.get("flags", [])), given.get("checkout"))  # type: ignore[arg-type]
    writer = csv.writer(sys.stdout, delimiter="\t", lineterminator="\n")
    writer.writerow(["family", "map", "problem", "obstacles", "status", *runs])
    with tempfile.TemporaryDirectory() as tmp:
        for family, name, label, scene in problems(folder, maps_only):
            path = os.path.join(tmp, "scene.yaml")
            Path(path).write_text(scene.to_yaml(), encoding="utf-8")  # type: ignore[attr-defined]
            best = dict.fromkeys(runs, float("inf"))
            statuses = set()
            for _ in range(ROUNDS):
                for run, (setting, flags, checkout) in runs.items():
                    argv = [sys.executable, "-c", PROBE, setting, "--solve", "--solver", "yices",
                            "--format", "json", *flags, path]  # fmt: skip
                    seconds, status = wall(argv, checkout)
                    best[run] = min(best[run], seconds)
                    statuses.add(status)
            if len(statuses) != 1:
                raise SystemExit(f"{label}: the strategies disagree: {statuses}")
            obstacles = len(scene.obstacles)  # type: ignore[attr-defined]
            row = [family, name, label, obstacles, statuses.pop(), *(f"{best[r]:.4f}" for r in runs)]
            writer.writerow(row)
            sys.stdout.flush()


def table(path: str, held_out: set[str] | None) -> None:
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f, delimiter="\t") if held_out is None or r["map"] in held_out]
    runs = [c for c in rows[0] if c not in ("family", "map", "problem", "obstacles", "status")]
    others = [r for r in runs if r not in ("full", "lazy")]
    print(f"# {' '.join(sys.argv)}: best of {ROUNDS} wall seconds per problem, one process each")
    print()
    heads = " | ".join(runs) + " | " + " | ".join(f"{r} / best" for r in others)
    print(f"| family | problems | {heads} |")
    print("|---|---:|" + "---:|" * (len(runs) + len(others)))
    sums: dict[str, dict[str, float]] = defaultdict(lambda: defaultdict(float))
    worst: dict[str, float] = defaultdict(float)
    count: dict[str, int] = defaultdict(int)
    for r in rows:
        best = min(float(r["full"]), float(r["lazy"]))
        for group in (r["family"], "all"):
            count[group] += 1
            sums[group]["best"] += best
            for run in runs:
                sums[group][run] += float(r[run])
        for run in others:
            worst[run] = max(worst[run], float(r[run]) / best)
    for group in sorted(sums, key=lambda g: (g == "all", g)):
        cells = " | ".join(f"{sums[group][r]:.2f}" for r in runs)
        ratios = " | ".join(f"{sums[group][r] / sums[group]['best']:.2f}" for r in others)
        print(f"| {group} | {count[group]} | {cells} | {ratios} |")
    print()
    print("Worst single problem, x the better of full and lazy: "
          + ", ".join(f"{r} {worst[r]:.2f}" for r in others))  # fmt: skip
    print()
    print(f"| problem | status | obstacles | {heads} |")
    print("|---|---|---:|" + "---:|" * (len(runs) + len(others)))
    for r in rows:
        best = min(float(r["full"]), float(r["lazy"]))
        ratios = " | ".join(f"{float(r[o]) / best:.2f}" for o in others)
        cells = " | ".join(r[x] for x in runs)
        print(f"| {r['problem']} | {r['status']} | {r['obstacles']} | {cells} | {ratios} |")


def main() -> None:
    global ROUNDS
    if "--rounds" in sys.argv:
        at = sys.argv.index("--rounds")
        ROUNDS = int(sys.argv[at + 1])
        del sys.argv[at : at + 2]
    if len(sys.argv) >= 3 and sys.argv[1] == "measure":
        variants = {}
        for item in (a for a in sys.argv[3:] if a != "--maps-only"):
            name, _, setting = item.partition("=")
            variants[name] = json.loads(setting)
        measure(maps_folder(sys.argv[2:3]), variants, "--maps-only" in sys.argv)
    elif len(sys.argv) >= 3 and sys.argv[1] == "table":
        table(sys.argv[2], set(sys.argv[3].split(",")) if len(sys.argv) > 3 else None)
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main()
