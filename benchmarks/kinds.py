"""The five kinds of OMPL.app's rigid-body problems (`smtlib_planner.experiments.kinds`: a rod
in a cage, a table through a door, a long box round a corner, cubicles' narrow gaps, a
Z_UP COLLADA cone through a slot) and the bundled building (`kinds.building`: its
`docs/imports.md` example with a beam 1.6 long), per rotation set, beside OMPL's
RRTConnect, in one run.

    python benchmarks/kinds.py [SEEDS [BUDGET [SAMPLES [KINDS]]]] > benchmarks/records/kinds.md

(KINDS: some of them, comma-separated; default all five and the building.)

Per kind and rotation set (none, yaw:4, cube, auto; `none` is the translating import):

- `planc import PROBLEM.cfg --rotations SET --up UP -o SCENE.yaml`, one process, wall
  clock: its exit, the boxes it wrote (every pose and turn), the rounds of cutting pieces
  finer (or the whole-world halvings of a translating import), and N;
- `planc --solve SCENE.yaml --format json`, one process, wall clock, no flag;
- **FCL's check** of the plan with the robot's own mesh against the world's, both read
  from the files (`kinds.build`), every 0.05% of the volume's diagonal along segments and
  every half degree of turns (`se3.plan_is_free`);
- **the cover against FCL**, per pose: SAMPLES robot positions (default 2,000) drawn in the
  volume, at the pose's orientation.  `looseness`: the share of the positions free for the
  mesh that the cover blocks; `missed`: positions where the mesh meets the world that the
  cover leaves free (a sound cover has none).  The mean looseness over the poses, and the
  missed summed.

Then OMPL's RRTConnect in SE(3) with FCL mesh-mesh collision, as OMPL.app plans, SEEDS runs
(default 3) of BUDGET seconds (default 30) at 0.1% (OMPL.app's) and 1% (OMPL's default)
motion checks; each path found re-checked at 0.05% of the diagonal (`se3.states_are_free`).
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from _common import ROOT

from smtlib_planner.experiments import kinds, se3
from smtlib_planner.scene.load import read_scene

SETS = ("none", "yaw:4", "cube", "auto")


def run(*args: str) -> tuple[int, float, str, str]:
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "smtlib_planner", *args], capture_output=True, text=True)
    return done.returncode, time.perf_counter() - t0, done.stdout, done.stderr


def cover_against_fcl(kind: kinds.Kind, scene, checker: se3.Checker, samples: int, rng) -> tuple[float, int]:
    """The mean looseness over the poses and the missed collisions summed (module doc)."""
    low, high = np.array(kind.low, dtype=float), np.array(kind.high, dtype=float)
    origin = np.array([float(v) for v in scene.frame.origin])
    parts = [(p.rotation, p.obstacles) for p in scene.poses] or [(kind.start_q, scene.obstacles)]
    shares, missed = [], 0
    for rotation, boxes in parts:
        q = [float(v) for v in rotation]
        zones = [box.zone(scene.clearance) for box in boxes]
        zlo = np.array([[float(v) for v in lo] for lo, _ in zones]).reshape(-1, 3)
        zhi = np.array([[float(v) for v in hi] for _, hi in zones]).reshape(-1, 3)
        points = low + rng.random((samples, 3)) * (high - low)
        free = np.array([checker.free(p, q) for p in points])
        local = points - origin
        blocked = np.array([((p > zlo) & (p < zhi)).all(axis=1).any() for p in local])
        shares.append((free & blocked).sum() / max(int(free.sum()), 1))
        missed += int((~free & ~blocked).sum())
    return float(np.mean(shares)), missed


def said(stderr: str) -> str:
    return stderr.strip().splitlines()[-1].replace("|", "/") if stderr.strip() else ""


def rounds_of(text: str) -> str:
    found = re.findall(r"(\d+) pieces of the cover cut finer in (\d+) rounds", text)
    if found:
        return "; ".join(f"{r} ({p} pieces)" for p, r in found[-1:])
    halved = re.search(r"at side ([0-9.]+)[^;]* too\)", text) or re.search(r"walled the goal off", text)
    return "halved" if halved else "0"


def one_set(kind: kinds.Kind, rotation_set: str, tmp: Path, checker: se3.Checker, samples: int, rng):
    """The table's row for `kind` imported with `rotation_set` and planned, and what the
    import said (module doc)."""
    out = tmp / f"{rotation_set.replace(':', '')}.yaml"
    flags = [] if rotation_set == "none" else ["--rotations", rotation_set, "--up", kind.up]
    code, imported, _, err = run("import", *kind.import_args(), *flags, "-o", str(out))
    cells = [kind.name, rotation_set, f"{imported:.1f}", str(code)]
    if code != 0:
        return cells + ["-"] * 9, said(err)
    scene = read_scene(str(out))
    parts = [*scene.poses, *scene.turns]
    boxes = sum(len(p.obstacles) for p in parts) if parts else len(scene.obstacles)
    _, solved, stdout, _ = run("--solve", str(out), "--format", "json")
    result = json.loads(stdout)
    check = "-"
    if result["status"] == "sat":
        path = result["path_world"]
        turns = result.get("rotations") or [list(kind.start_q)] * (len(path) - 1)
        at = se3.plan_is_free(checker, path, turns, kind.start_q, kind.goal_q, se3.FINE * kind.diagonal)
        check = "free" if at is None else f"COLLIDES: {at}"
    loose, missed = cover_against_fcl(kind, scene, checker, samples, rng)
    cells += [f"{boxes:,}", rounds_of(err), str(scene.segments), f"{solved:.2f}", result["status"]]
    cells += [scene.rotation_set or "none", check, f"{loose:.1%}", str(missed)]
    return cells, said(err)


def main() -> None:
    seeds = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    budget = float(sys.argv[2]) if len(sys.argv) > 2 else 30.0
    samples = int(sys.argv[3]) if len(sys.argv) > 3 else 2000
    names = sys.argv[4].split(",") if len(sys.argv) > 4 else [*kinds.KINDS, "building"]
    print("# The five kinds of OMPL.app's rigid-body problems: planc per rotation set, RRTConnect\n")
    command = f"python benchmarks/kinds.py {' '.join(sys.argv[1:])}"
    print(f"`{command}`; the module doc says what each column is.\n")
    head = ["kind", "set", "import s", "exit", "boxes", "cut rounds", "N", "solve s", "answer", "set taken"]
    head += ["FCL check", "looseness", "missed"]
    print("| " + " | ".join(head) + " |")
    print("|---|---|---:|---:|---:|---|---:|---:|---|---|---|---:|---:|")
    words, peers = [], []
    rng = np.random.default_rng(0)
    for name in names:
        with tempfile.TemporaryDirectory() as tmp:
            kind = kinds.building(ROOT) if name == "building" else kinds.build(name, Path(tmp))
            checker = se3.Checker(kind.world, kind.body)
            for rotation_set in SETS:
                cells, word = one_set(kind, rotation_set, Path(tmp), checker, samples, rng)
                words.append(f"- {name}, {rotation_set}: {word}")
                print("| " + " | ".join(cells) + " |", flush=True)
            bounds = (np.array(kind.low, dtype=float), np.array(kind.high, dtype=float))
            for share in (se3.RESOLUTION, 0.01):
                for seed in range(1, seeds + 1):
                    ends = (kind.start, kind.start_q), (kind.goal, kind.goal_q)
                    step = se3.FINE * kind.diagonal
                    answer = se3.rrt_connect(checker, bounds, *ends, budget, seed, share, step)
                    peers.append((name, share, answer))
    print("\nWhat each import said (its last line):\n")
    print("\n".join(words))
    head = ["kind", "RRTConnect motions", "paths / runs", "seconds to a path (each)"]
    print("\n| " + " | ".join([*head, "paths meeting the world at 0.05%"]) + " |")
    print("|---|---|---:|---|---:|")
    for name in names:
        for share in (se3.RESOLUTION, 0.01):
            runs = [a for n, s, a in peers if n == name and s == share]
            found = [a for a in runs if a.found]
            times = ", ".join(f"{a.seconds:.1f}" for a in found) or f"none in {budget:g} s"
            bad = sum(not a.valid for a in found)
            print(f"| {name} | {share * 100:g}% | {len(found)} / {len(runs)} | {times} | {bad} |", flush=True)


if __name__ == "__main__":
    main()
