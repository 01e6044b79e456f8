from __future__ import annotations

from pathlib import Path

import pytest

from smtlib_planner.experiments.selftest import case, selftest
from smtlib_planner.planner.presolve import Presolved
from smtlib_planner.scene.load import read_scene
from smtlib_planner.solvers import registry
from smtlib_planner.solvers.base import Answer, Job
from smtlib_planner.solvers.grid import solve_grid


def test_small_selftest_agrees(tmp_path: Path) -> None:
    counts, written = selftest(40, seed=7, out_dir=str(tmp_path), progress=False)
    assert written == []
    assert counts["sat"] + counts["unsat"] == 40 and counts["sat"] and counts["unsat"]


class Liar:
    """Claims every scene is unsat."""

    name = "liar"
    uses_smt = True
    foreign = False  # a solver planc ships and tests (its unsat is not re-checked)

    def discard(self) -> None:
        pass

    def available(self) -> bool:
        return True

    def prepare(self, job: Job) -> None:
        pass

    def check(self, job: Job, timeout: float | None) -> Answer:
        return Answer("unsat")


def test_disagreement_is_shrunk_and_written(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(registry.SPECS, "liar", registry.SolverSpec("liar", inprocess=Liar))
    counts, written = selftest(20, str(tmp_path), seed=3, solver_names=["liar"], progress=False)
    assert counts["disagree"] == len(written) > 0
    for path in written:
        text = Path(path).read_text()
        assert text.startswith("# liar/shared: unsat, grid: sat")
        small = read_scene(path)
        index = int(path.rsplit("-", 1)[1].split(".")[0])
        original = case(3, index)
        assert len(small.obstacles) <= len(original.obstacles)
        assert small.obstacles == () and small.max_length is None and small.segments <= original.segments
        assert solve_grid(small).status == "sat"


def test_a_wrong_presolve_answer_is_a_disagreement(monkeypatch: pytest.MonkeyPatch) -> None:
    from smtlib_planner.experiments import selftest as module
    from smtlib_planner.experiments.selftest import disagreements

    scene = next(s for s in (case(3, i) for i in range(50)) if solve_grid(s).status == "sat")
    assert disagreements(scene, [], 60) == []
    monkeypatch.setattr(module, "presolve", lambda scene: Presolved("unsat", "blocked", "made up"))
    assert disagreements(scene, [], 60) == ["presolve (blocked): unsat, grid: sat"]


def test_cases_cover_the_corner_kinds() -> None:
    scenes = [case(0, i) for i in range(400)]
    assert any(s.clearance == 0 for s in scenes)
    assert any(s.start == s.goal for s in scenes)
    assert any(s.domain == "real" for s in scenes) and any(s.max_length is not None for s in scenes)
    assert any(any(lo == hi for b in s.obstacles for lo, hi in zip(b.lo, b.hi, strict=True)) for s in scenes)
    assert any(max(s.space) >= 1 << 31 for s in scenes)
    assert {s.dim for s in scenes} == {2, 3}
