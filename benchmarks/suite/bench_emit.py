"""Writing SMT-LIB2 text: the paper's largest Table I instance in both encodings, many
small boxes (text per second), and scenes of 10,000 to 100,000 boxes end to end, with the
peak memory of a fresh `planc SCENE -o FILE` (its max RSS)."""

from __future__ import annotations

import io
import os
import subprocess
import sys
import tempfile

from smtlib_planner.scene.generate import random_scene, small_boxes_scene


class EmitTableI:
    """640^3, M = 512, N = 18 (`random_scene` seed 0): encode and print, in-process."""

    params = ["shared", "paper"]
    param_names = ["encoding"]

    def setup(self, encoding: str) -> None:
        self.scene = random_scene((640, 640, 640), 512, 18, 0)

    def time_emit(self, encoding: str) -> None:
        from smtlib_planner.smt.compile import emit
        from smtlib_planner.smt.encode import EncodeOptions

        emit(self.scene, io.StringIO(), EncodeOptions(encoding))


class Throughput:
    """Many small boxes (`small_boxes_scene` seed 0): seconds, and megabytes per second."""

    params = ["640:4096:18", "1280:16384:20"]
    param_names = ["side:boxes:N"]
    timeout = 240

    def setup(self, row: str) -> None:
        side, boxes, n = (int(v) for v in row.split(":"))
        self.scene = small_boxes_scene(side, boxes, n, 0)

    def time_emit(self, row: str) -> None:
        from smtlib_planner.smt.compile import emit

        emit(self.scene, io.StringIO())

    def track_megabytes_per_second(self, row: str) -> float:
        import time

        from smtlib_planner.smt.compile import emit

        out = io.StringIO()
        t0 = time.perf_counter()
        emit(self.scene, out)
        return len(out.getvalue()) / 1e6 / (time.perf_counter() - t0)

    track_megabytes_per_second.unit = "MB/s"  # type: ignore[attr-defined]


class LargeCompile:
    """`planc SCENE -o FILE` in a fresh process on 1000^3 with M random boxes, N = 10."""

    params = [10_000, 100_000]
    param_names = ["obstacles"]
    timeout = 600
    number = 1
    repeat = 1

    def setup(self, m: int) -> None:
        self.tmp = tempfile.TemporaryDirectory()
        self.scene = os.path.join(self.tmp.name, "scene.yaml")
        with open(self.scene, "w", encoding="utf-8") as f:
            f.write(random_scene((1000, 1000, 1000), m, 10, seed=0).to_yaml())

    def teardown(self, m: int) -> None:
        self.tmp.cleanup()

    def _compile(self) -> None:
        out = os.path.join(self.tmp.name, "out.smt2")
        subprocess.run([sys.executable, "-m", "smtlib_planner", self.scene, "-o", out], check=True)

    def time_compile(self, m: int) -> None:
        self._compile()

    def track_peak_rss_mb(self, m: int) -> float:
        """The fresh process's max RSS (this benchmark's only child)."""
        probe = (
            "import resource, subprocess, sys; "
            "subprocess.run(sys.argv[1:], check=True); "
            "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)"
        )
        out = os.path.join(self.tmp.name, "out.smt2")
        argv = [sys.executable, "-c", probe, sys.executable, "-m", "smtlib_planner", self.scene, "-o", out]
        done = subprocess.run(argv, check=True, capture_output=True, text=True)
        return int(done.stdout.split()[-1]) / 1024

    track_peak_rss_mb.unit = "MB"  # type: ignore[attr-defined]
