"""The Python API: what a script or a notebook calls; the CLI is built on it."""

from __future__ import annotations

import itertools
import json
import re
import threading
from fractions import Fraction
from pathlib import Path

import pytest
from helpers import examples
from helpers import planc as planc_cli
from hypothesis import given
from hypothesis import strategies as st
from strategies import small_scenes

import smtlib_planner as planc
from smtlib_planner.planner.path import violations

ROOT = Path(__file__).resolve().parent.parent
MAZE = ROOT / "scenes" / "maze.yaml"
WALL = planc.Scene(
    space=(10, 10), start=(0, 0), goal=(10, 10), obstacles=(planc.Box((2, -1), (8, 8), "wall"),), segments=4
)


def test_the_readme_example_runs() -> None:
    """The API section of the README, run as written (from the repository's top folder)."""
    text = (ROOT / "README.md").read_text()
    section = re.search(r"## Python API\n(.*?)\n## ", text, re.S)
    assert section is not None
    blocks = re.findall(r"```python\n(.*?)```", section.group(1), re.S)
    assert len(blocks) == 2  # the plan, then the notebook's pictures, in one namespace
    import os

    cwd = os.getcwd()
    os.chdir(ROOT)
    names: dict[str, object] = {}
    try:
        for block in blocks:
            exec(compile(block, "README.md", "exec"), names)
    finally:
        os.chdir(cwd)
    assert not (ROOT / "maze.png").exists()


def test_plan_takes_a_path_a_mapping_or_a_scene() -> None:
    by_path = planc.plan(MAZE, solver="yices")
    by_text_path = planc.plan(str(MAZE), solver="yices")
    mapping = {"space": [10, 10], "start": [0, 0], "goal": [10, 10], "segments": 4}
    mapping["obstacles"] = [{"lo": [2, -1], "hi": [8, 8], "name": "wall"}]
    by_mapping = planc.plan(mapping, solver="yices")
    by_scene = planc.plan(WALL, solver="yices")
    assert by_path.status == by_text_path.status == "sat" and by_path.segments == 8
    assert by_mapping.to_dict()["path"] == by_scene.to_dict()["path"]
    for result, scene in ((by_path, planc.load_scene(MAZE)), (by_scene, WALL)):
        assert result.path is not None and not violations(scene, result.path)
        assert result.length == sum(
            abs(a - b) for p, q in itertools.pairwise(result.path) for a, b in zip(p, q, strict=True)
        )


def test_the_result_is_the_cli_result() -> None:
    result = planc.plan(MAZE, solver="yices").to_dict()
    done = planc_cli("--solve", str(MAZE), "--solver", "yices", "--format", "json")
    printed = json.loads(done.stdout)
    assert {k: v for k, v in result.items() if k != "time"} == {
        k: v for k, v in printed.items() if k != "time"
    }
    assert set(result["time"]) == set(printed["time"]) == {"compile", "solve", "total"}


def test_overrides_and_bad_input_raise_scene_errors() -> None:
    assert planc.plan(WALL, segments=1, solver="yices").status == "unsat"
    with pytest.raises(planc.SceneError) as info:
        planc.plan(WALL, segments=0)
    assert str(info.value) == "<scene>: segments: must be between 1 and 10000, got 0"
    with pytest.raises(planc.SceneError, match=r"goal: \[10, 11\] lies outside the space"):
        planc.plan(WALL._replace(goal=(10, 11)))
    with pytest.raises(planc.SceneError, match="start\\[1\\]: must be a number, not True"):
        planc.load_scene({"space": [5, 5], "start": [0, True], "goal": [5, 5], "segments": 2})
    with pytest.raises(planc.SceneError, match="must be an integer"):
        planc.plan(WALL, clearance=Fraction(1, 2))
    assert issubclass(planc.SceneError, planc.PlancError) and issubclass(planc.SolverError, planc.PlancError)


def test_a_missing_solver_raises_a_solver_error() -> None:
    with pytest.raises(planc.SolverUnavailable, match="unknown solver 'nope'"):
        planc.plan(WALL, solver="nope")
    with pytest.raises(planc.SolverError, match="not found"):
        planc.plan(WALL, solver_cmd="/nonexistent/solver")
    with pytest.raises(planc.UsageError, match="choose auto, full, lazy"):
        planc.plan(WALL, strategy="eager")


def test_minimize_reports_the_optimum_and_the_whole_time() -> None:
    for mode in ("incremental", "fresh"):
        result = planc.plan(WALL, minimize=["segments", "length"], minimize_mode=mode, solver="yices")
        assert result.minimize is not None and result.minimize["mode"] == mode
        assert result.segments == result.minimize["segments"]["value"] == 2
        assert result.length == result.minimize["length"]["value"] == 20
        # every solve is in the time: the total is at least the search, and the parts add up below it
        assert result.time["total"] >= result.minimize["seconds"]
        assert result.time["compile"] + result.time["solve"] <= result.time["total"]


def test_smooth_and_real_scenes() -> None:
    real = WALL._replace(domain="real", clearance=Fraction(1, 2))
    result = planc.plan(real, smooth=True, solver="z3")
    assert result.smooth is not None and result.smooth["arcs"]
    assert "path_exact" in result.to_dict() and "path_exact" not in planc.plan(WALL).to_dict()


def test_compile_scene_is_what_planc_prints() -> None:
    text = planc.compile_scene(MAZE)
    assert text == (ROOT / "smt2_out" / "maze.smt2").read_text().replace("scenes/maze.yaml", str(MAZE))


def test_to_yaml_round_trips() -> None:
    assert planc.load_scene({"space": [3, 3], "start": [0, 0], "goal": [3, 3], "segments": 2}).to_yaml()
    again = planc.load_scene(MAZE)
    path = ROOT / "scenes" / "maze.yaml"
    assert planc.load_scene(path)._replace(source="x") == again._replace(source="x")
    from smtlib_planner.scene.load import load_scene as from_text

    assert from_text(WALL.to_yaml()) == WALL._replace(obstacles=(planc.Box((2, -1), (8, 8), "wall", 5),))


NAMES = st.one_of(st.none(), st.text(min_size=1, max_size=12))  # newlines, controls, quotes, accents


@examples(150)
@given(st.one_of(small_scenes("int"), small_scenes("real")), NAMES, NAMES,
       st.sampled_from(["box", "pair", "mapping"]), st.booleans())  # fmt: skip
def test_to_yaml_loads_back_to_an_equal_scene(
    scene: planc.Scene, name: str | None, box_name: str | None, form: str, given_n: bool
) -> None:
    """A Scene built in code, in any of a file's obstacle forms, with any names, and with
    or without `segments`: `to_yaml` writes what `load_scene` reads back to the same scene."""
    from smtlib_planner.scene.load import load_scene as from_text

    boxes = [b._replace(name=box_name) for b in scene.obstacles]
    shapes = {
        "box": boxes,
        "pair": [[list(b.lo), list(b.hi)] for b in boxes],
        "mapping": [{"lo": b.lo, "hi": b.hi, **({"name": b.name} if b.name else {})} for b in boxes],
    }
    built = scene._replace(
        obstacles=tuple(shapes[form]), name=name, segments=scene.segments if given_n else 0
    )
    expected = planc.load_scene(built._replace(segments=scene.segments))  # validated as a file would be
    overrides = {} if given_n else {"segments": str(scene.segments)}
    again = from_text(built.to_yaml(), "again.yaml", overrides)

    def plain(s: planc.Scene) -> planc.Scene:
        return s._replace(source="", obstacles=tuple(planc.Box(b.lo, b.hi, b.name) for b in s.obstacles))

    assert plain(again) == plain(expected)


def test_calls_from_several_threads_agree() -> None:
    scenes = [WALL._replace(segments=n) for n in (1, 2, 3, 4)] * 3
    expected = [planc.plan(s, solver="yices").to_dict()["status"] for s in scenes]
    found: list[str | None] = [None] * len(scenes)

    def work(i: int) -> None:
        found[i] = planc.plan(scenes[i], solver="yices").to_dict()["status"]

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(scenes))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert found == expected and "sat" in found and "unsat" in found


def test_nothing_is_printed(capsys: pytest.CaptureFixture[str]) -> None:
    planc.plan(MAZE)
    with pytest.raises(planc.SolverError):
        planc.plan(MAZE, solver_cmd="false")
    captured = capsys.readouterr()
    assert captured.out == captured.err == ""


def test_fewest_segments_is_the_grid_planners_fixpoint() -> None:
    assert planc.fewest_segments(MAZE) == planc.Fewest(
        8, "the fewest with which a path exists (planc's grid planner)"
    )
    walled = planc.fewest_segments(ROOT / "scenes" / "walled-in.yaml")
    assert walled.segments is None and "no path at any N" in walled.why
    assert planc.plan(MAZE, segments=7).status == "unsat"  # the fewest is the least N with a path


def test_an_output_is_refused_only_over_an_input_of_the_same_call(tmp_path: Path) -> None:
    """One compile_scene call does not replace its own scene file; a later call may write
    where an earlier one read (the API keeps no record of inputs between calls)."""
    scene = tmp_path / "s.yaml"
    scene.write_text(MAZE.read_text())
    with pytest.raises(planc.UsageError, match="it is the input"):
        planc.compile_scene(str(scene), output=str(scene))
    assert scene.read_text() == MAZE.read_text()
    planc.load_scene(str(scene))  # read in one call ...
    planc.compile_scene(MAZE, output=str(scene))  # ... written in another
    assert scene.read_text().startswith(";")
