"""The picture of a turn in docs/imports.md: the `door` kind (`experiments.kinds`), a table
that passes a door 1.1 wide only on its side, imported with `--rotations auto` and planned
with no flag; the table drawn from its own mesh at the plan's poses, and halfway along each turn.

    python benchmarks/turn_picture.py docs/turn-door.png
"""

from __future__ import annotations

import itertools
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from smtlib_planner.experiments import kinds, se3


def main(out: str) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        kind = kinds.build("door", Path(tmp))
        scene = Path(tmp) / "door.yaml"
        planc = [sys.executable, "-m", "smtlib_planner"]
        done = subprocess.run([*planc, "import", str(kind.cfg), "--rotations", "auto", "--up", "z",
                               "-o", str(scene)], capture_output=True, text=True)  # fmt: skip
        assert done.returncode == 0, done.stderr
        solved = subprocess.run(
            [*planc, "--solve", str(scene), "--format", "json"], capture_output=True, text=True
        )
        result = json.loads(solved.stdout)
    path, turns = result["path_world"], result["rotations"]
    order = [list(kind.start_q), *turns, list(kind.goal_q)]
    poses = []  # (position, quaternion), in order: each turn sampled, each waypoint's pose
    for i, (a, b) in enumerate(itertools.pairwise(order)):
        if not np.allclose(abs(np.dot(a, b)), 1):
            poses += [(path[i], se3.slerp(a, b, t)) for t in (0, 0.5)]
        poses.append((path[i], b))
        if i + 1 < len(path) and i < len(turns):
            poses.append(((np.asarray(path[i]) + path[i + 1]) / 2, turns[i]))  # mid-segment
    fig = plt.figure(figsize=(10, 5.2))
    ax = fig.add_subplot(projection="3d")
    wall = [t for t in kind.world if (t[:, 0] > 4.85).all() and (t[:, 0] < 5.15).all()]
    ax.add_collection3d(Poly3DCollection(wall, facecolor="0.75", edgecolor="0.55", linewidth=0.2, alpha=0.35))
    colours = plt.cm.viridis(np.linspace(0, 0.9, len(poses)))
    for (at, q), colour in zip(poses, colours, strict=True):
        placed = kind.body @ se3.matrix(q).T + np.asarray(at)
        ax.add_collection3d(
            Poly3DCollection(placed, facecolor=colour, edgecolor="k", linewidth=0.1, alpha=0.8)
        )
    line = np.array(path)
    ax.plot(line[:, 0], line[:, 1], line[:, 2], "r--", linewidth=1)
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 5)
    ax.set_zlim(0, 2.6)
    ax.set_box_aspect((10, 5, 2.6), zoom=1.5)
    ax.view_init(elev=26, azim=-56)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    n = len(path) - 1
    ax.set_title(
        f"A table through a door 1.1 wide: {result['rotation_set']}, {n} segment{'s' * (n != 1)}, "
        "turned on its side and back (dark to light)",
        fontsize=9,
    )
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "docs/turn-door.png")
