"""The five kinds of OMPL.app's rigid-body problems (`experiments.kinds`), end to end as a
user runs them: `planc import PROBLEM.cfg --rotations auto`, then `planc --solve` of the
scene with no flag.  Each plan is checked by FCL (OMPL.app's collision library) with the
robot's own mesh against the world's, both read from the files here (not through the
importer), each segment sampled at most 0.05% of the volume's diagonal apart and each turn
every half degree."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from helpers import ROOT, planc

from smtlib_planner.experiments import kinds

se3 = pytest.importorskip("smtlib_planner.experiments.se3")
pytest.importorskip("fcl")

# the set auto must take: no set before it has a plan (an upright rod and a table turned
# about the vertical stay too wide; a long box cannot end along y without turning)
WANT = {
    "cage": "cube", "door": "cube", "corner": "yaw:4", "cubicles": "none", "z-up": "none", "building": "none",
}  # fmt: skip


def imported(kind: kinds.Kind, folder: Path, *flags: str) -> tuple[dict, str]:
    out = folder / "scene.yaml"
    rotations = ["--rotations", "auto", "--up", kind.up] if kind.name != "z-up" else []
    done = planc("import", *kind.import_args(), *rotations, *flags, "-o", str(out))
    assert done.returncode == 0, done.stderr
    solved = planc("--solve", str(out), "--format", "json")
    assert solved.returncode == 0, solved.stdout + solved.stderr
    return json.loads(solved.stdout), done.stderr


def turns_of(kind: kinds.Kind, result: dict) -> list:
    return result.get("rotations") or [list(kind.start_q)] * (len(result["path_world"]) - 1)


@pytest.mark.parametrize("name", [*kinds.KINDS, "building"])
def test_each_kind_is_planned_and_the_plan_is_free_for_the_robot_mesh(tmp_path: Path, name: str) -> None:
    """... and the bundled building, imported as a mesh with a beam for a robot."""
    kind = kinds.building(ROOT) if name == "building" else kinds.build(name, tmp_path)
    result, said = imported(kind, tmp_path)
    assert result["status"] == "sat"
    assert result.get("rotation_set", "none") == WANT[name], said
    checker = se3.Checker(kind.world, kind.body)
    path, turns = result["path_world"], turns_of(kind, result)
    assert se3.plan_is_free(checker, path, turns, kind.start_q, kind.goal_q, 0.0005 * kind.diagonal) is None
    assert np.allclose(path[0], kind.start) and np.allclose(path[-1], kind.goal)
    if WANT[name] != "none":  # it turned, and it had to: the start's pose alone is walled in
        assert any(not np.allclose(np.abs(np.dot(q, kind.start_q)), 1) for q in turns)
        skipped = "none: the goal's orientation is not one of its poses" in said  # the corner's
        assert skipped or ("none at cell side" in said and "no plan within 64 segments" in said)
        kept = se3.plan_is_free(checker, path, [list(kind.start_q)] * len(turns), kind.start_q, None, 0.01)
        assert kept is not None  # the check sees the world: the same path without its turns meets it


def test_the_cubicles_gaps_narrower_than_two_cells_are_found_at_side_64(tmp_path: Path) -> None:
    """The gaps are 0.8 wide, the cells 0.5 (the longest side, 32, over 64): the cover at
    that side closes them, and the import cuts the pieces that wall the goal off finer."""
    kind = kinds.build("cubicles", tmp_path)
    result, said = imported(kind, tmp_path)
    assert "cells of side 0.5" in said and "pieces of the cover cut finer" in said
    assert result["status"] == "sat"


def test_the_z_up_robot_is_placed_by_its_vertex_mean_and_a_corner_mean_would_collide(tmp_path: Path) -> None:
    """The cone's vertex list and triangle corners have means 0.45 apart along it, and the
    slot leaves 0.1 either side: the plan, read about the vertex mean as OMPL.app reads it,
    is free; the same positions read about the corners' mean meet the wall."""
    kind = kinds.build("z-up", tmp_path)
    result, _ = imported(kind, tmp_path)
    corners = kind.body.reshape(-1, 3).mean(axis=0)  # about the vertex mean already
    assert abs(corners[0] - 0.45) < 0.01 and np.allclose(corners[1:], 0, atol=1e-6)
    checker = se3.Checker(kind.world, kind.body)
    path, turns = result["path_world"], turns_of(kind, result)
    assert se3.plan_is_free(checker, path, turns, kind.start_q, kind.goal_q, 0.0005 * kind.diagonal) is None
    shifted = [list(np.asarray(p) - corners) for p in path]  # the body placed by its corners' mean
    assert se3.plan_is_free(checker, shifted, turns, kind.start_q, kind.goal_q, 0.01) is not None
