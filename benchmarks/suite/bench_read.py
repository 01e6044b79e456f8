"""Reading scenes: the YAML text to a validated Scene, by obstacle count and form."""

from __future__ import annotations

import os
import random
import tempfile


def scene_text(boxes: int, named: bool, quoted: bool = True, seed: int | None = None) -> str:
    """A scene of `boxes` 2 x 2 boxes at random in 100,000^2, each named `box-I` when
    `named`: double-quoted as `Scene.to_yaml` writes a name, or plain (`quoted` False).
    Also the scene of the 10^6-box record (`benchmarks/records/history/read-memory.txt`)."""
    rng = random.Random(boxes if seed is None else seed)
    lines = [
        "space: [100000, 100000]",
        "start: [0, 0]",
        "goal: [100000, 100000]",
        "segments: 12",
        "obstacles:",
    ]
    for i in range(boxes):
        x, y = rng.randrange(5, 99990), rng.randrange(5, 99990)
        name = (f', name: "box-{i}"' if quoted else f", name: box-{i}") if named else ""
        lines.append(f"  - {{lo: [{x}, {y}], hi: [{x + 2}, {y + 2}]{name}}}")
    return "\n".join(lines) + "\n"


class ReadScene:
    params = ([1_000, 20_000], [False, True])
    param_names = ["boxes", "named"]

    def setup(self, boxes: int, named: bool) -> None:
        folder = tempfile.mkdtemp()
        self.path = os.path.join(folder, "scene.yaml")
        with open(self.path, "w") as f:
            f.write(scene_text(boxes, named))

    def teardown(self, boxes: int, named: bool) -> None:
        os.remove(self.path)
        os.rmdir(os.path.dirname(self.path))

    def time_read_scene(self, boxes: int, named: bool) -> None:
        from smtlib_planner.scene.load import read_scene

        read_scene(self.path)

    def peakmem_read_scene(self, boxes: int, named: bool) -> None:
        from smtlib_planner.scene.load import read_scene

        read_scene(self.path)
