"""Importing 3D worlds: `planc import WORLD --robot MESH` in a fresh process, on a world of
the size of OMPL.app's Apartment (290 boxes: 3,480 triangles, 200 x 200 x 40) with a robot
mesh of 2,562 vertices, at the longest side / 64 (the cover, the fewest segments, and the
looseness sampled at 4,000 robot positions)."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile


class ImportWorld:
    timeout = 300
    number = 1
    repeat = 3

    def setup(self) -> None:
        import numpy as np
        import trimesh

        self.tmp = tempfile.TemporaryDirectory()
        rng = np.random.default_rng(1)
        parts = []
        for _ in range(290):
            box = trimesh.creation.box(extents=rng.uniform(1, 8, 3))
            box.apply_translation(rng.uniform([0, 0, 0], [200, 200, 40]))
            parts.append(box)
        self.world = os.path.join(self.tmp.name, "world.stl")
        trimesh.util.concatenate(parts).export(self.world)
        robot = trimesh.creation.icosphere(subdivisions=4, radius=1.0)
        robot.apply_scale([3, 1, 0.6])
        self.robot = os.path.join(self.tmp.name, "robot.stl")
        robot.export(self.robot)

    def teardown(self) -> None:
        self.tmp.cleanup()

    def time_import(self) -> None:
        out = os.path.join(self.tmp.name, "scene.yaml")
        argv = [sys.executable, "-m", "smtlib_planner", "import", self.world, "--resolution", "3.2",
                "--start=1,1,1", "--goal=190,190,35", "--robot", self.robot, "-o", out]  # fmt: skip
        subprocess.run(argv, check=True, capture_output=True)
