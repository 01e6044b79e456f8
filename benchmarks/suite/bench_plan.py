"""Compiling and planning: Table I scenes to SMT-LIB2 text, a plan through the default
solver, and the grid planner's check of an outside solver's unsat (the command's start-up
is `bench_pipe.Startup`)."""

from __future__ import annotations

import io

from smtlib_planner.scene.generate import random_scene

ROWS = {
    "160:64:14": ((160, 160), 64, 14),
    "640:512:18": ((640, 640), 512, 18),
    "3D 160:256:14": ((160,) * 3, 256, 14),
}


class Compile:
    params = list(ROWS)
    param_names = ["row"]

    def setup(self, row: str) -> None:
        space, boxes, segments = ROWS[row]
        self.scene = random_scene(space, boxes, segments, 0)

    def time_compile(self, row: str) -> None:
        from smtlib_planner.smt.compile import emit
        from smtlib_planner.smt.encode import SHARED

        emit(self.scene, io.StringIO(), SHARED)


class Plan:
    params = list(ROWS)
    param_names = ["row"]
    timeout = 120

    def setup(self, row: str) -> None:
        space, boxes, segments = ROWS[row]
        self.scene = random_scene(space, boxes, segments, 0)

    def time_plan(self, row: str) -> None:
        import smtlib_planner as planc

        planc.plan(self.scene)

    def time_confirm_unsat(self, row: str) -> None:
        """What `unsat_checked: grid` costs: the exact grid planner at N - 1."""
        from smtlib_planner.solvers.grid import solve_grid

        solve_grid(self.scene._replace(segments=self.scene.segments - 1))
