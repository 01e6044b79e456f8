"""What planc adds to a solver, as a user runs it: `planc --solve` (a fresh process, start-up
included) against the `yices-smt2` binary alone on planc's own text, side by side in one
run; a solver process's start; and each command's start-up.

The scenes: `small_boxes_scene(640, 512, 18, seed)`, 512 small boxes in 640^3 with N = 18.
`track_ratio` takes the best of ROUNDS wall times of each, alternated, and returns planc's
over yices-smt2's: `full` (`--no-presolve --strategy full`: the same formula as the file,
through the pipe), `auto` (`--no-presolve`), `default` (plain `planc --solve`)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time

from smtlib_planner.scene.generate import small_boxes_scene

PLANC = [sys.executable, "-m", "smtlib_planner"]
BIN_PATH = os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", "")  # the wheels' binaries
ROUNDS = 5
FLAGS = {
    "full": ["--no-presolve", "--strategy", "full"],
    "auto": ["--no-presolve"],
    "default": [],
}


def _wall(argv: list[str]) -> float:
    t0 = time.perf_counter()
    done = subprocess.run(argv, capture_output=True, text=True)
    seconds = time.perf_counter() - t0
    if done.returncode not in (0, 1):
        raise RuntimeError(f"{argv}: exit {done.returncode}: {done.stderr[-500:]}")
    return seconds


class Pipe:
    params = (["full", "auto", "default"], [0, 1])
    param_names = ["planc", "seed"]
    timeout = 300
    number = 1
    repeat = 1

    def setup(self, how: str, seed: int) -> None:
        yices = shutil.which(
            "yices-smt2", path=os.path.dirname(sys.executable) + os.pathsep + os.environ["PATH"]
        )
        if yices is None:
            raise NotImplementedError("yices-smt2 is not installed")  # asv: skipped
        self.yices = yices
        self.tmp = tempfile.TemporaryDirectory()
        self.scene = os.path.join(self.tmp.name, "scene.yaml")
        self.smt2 = os.path.join(self.tmp.name, "scene.smt2")
        with open(self.scene, "w", encoding="utf-8") as f:
            f.write(small_boxes_scene(640, 512, 18, seed).to_yaml())
        subprocess.run([*PLANC, self.scene, "-o", self.smt2], check=True)

    def teardown(self, how: str, seed: int) -> None:
        self.tmp.cleanup()

    def track_ratio(self, how: str, seed: int) -> float:
        planc = [*PLANC, "--solve", "--solver", "yices", *FLAGS[how], self.scene]
        best_planc = best_yices = float("inf")
        for _ in range(ROUNDS):
            best_yices = min(best_yices, _wall([self.yices, self.smt2]))
            best_planc = min(best_planc, _wall(planc))
        return best_planc / best_yices

    track_ratio.unit = "planc / yices-smt2"  # type: ignore[attr-defined]


class SolverStart:
    """A solver binary's start and exit on `(exit)`: what starting it early could save."""

    params = ["yices-smt2", "z3"]
    param_names = ["binary"]

    def setup(self, binary: str) -> None:
        found = shutil.which(binary, path=BIN_PATH)
        if found is None:
            raise NotImplementedError(f"{binary} is not installed")
        self.argv = [found, *(["-in"] if binary == "z3" else [])]

    def time_start(self, binary: str) -> None:
        subprocess.run(self.argv, input="(exit)\n", capture_output=True, text=True, check=True)


class Startup:
    """A command's wall time in a fresh Python (bytecode cached, as after pip install)."""

    params = ["--version", "compile maze", "solve maze"]
    param_names = ["command"]
    timeout = 60

    def setup(self, command: str) -> None:
        self.tmp = tempfile.TemporaryDirectory()
        maze = os.path.join(os.path.dirname(__file__), "..", "..", "scenes", "maze.yaml")
        self.argv = {
            "--version": [*PLANC, "--version"],
            "compile maze": [*PLANC, maze, "-o", os.path.join(self.tmp.name, "maze.smt2")],
            "solve maze": [*PLANC, "--solve", maze],
        }[command]
        subprocess.run(self.argv, capture_output=True, check=True)  # bytecode written once

    def teardown(self, command: str) -> None:
        self.tmp.cleanup()

    def time_command(self, command: str) -> None:
        subprocess.run(self.argv, capture_output=True, check=True)
