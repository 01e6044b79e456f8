"""One planning core: `planc --solve` and `api.plan` give the same result for the same
scene and options (times aside), across solvers, strategies, encodings, minimize,
explain and smooth; options are checked once, in terms of options for the API and of
flags for the command line."""

from __future__ import annotations

import json
from typing import Any

import pytest
from helpers import ROOT, planc

from smtlib_planner import api
from smtlib_planner.errors import OptionError, SceneError, UsageError
from smtlib_planner.planner.options import PlanOptions, refinement
from smtlib_planner.scene.model import Box, Scene
from smtlib_planner.solvers.registry import command_solver, get_solver

CASES = [
    pytest.param("maze", {"solver": "yices"}, [], id="yices"),
    pytest.param("maze", {"solver": "z3", "strategy": "lazy"}, ["--strategy", "lazy"], id="z3-lazy"),
    pytest.param("maze", {"solver": "cvc5", "presolve": False}, ["--no-presolve"], id="cvc5-no-presolve"),
    pytest.param("maze", {"solver": "grid"}, [], id="grid"),
    pytest.param(
        "maze", {"solver": "yices-lib", "encoding": "shared"}, ["--encoding", "shared"], id="lib-shared"
    ),
    pytest.param("maze", {"solver": "yices", "encoding": "paper"}, ["--encoding", "paper"], id="paper"),
    pytest.param(
        "maze",
        {"solver": "yices", "minimize": "segments,length"},
        ["--minimize", "segments,length"],
        id="minimize",
    ),
    pytest.param(
        "maze",
        {"solver": "z3", "minimize": "length", "minimize_mode": "fresh"},
        ["--minimize", "length", "--minimize-mode", "fresh"],
        id="minimize-fresh",
    ),
    pytest.param("walled-in", {"solver": "yices", "explain": True}, ["--explain"], id="explain"),
    pytest.param("sealed-room", {"solver": "grid", "explain": True}, ["--explain"], id="explain-grid"),
    pytest.param("maze", {"solver": "all"}, [], id="all"),
    pytest.param("gridless", {"solver": "yices", "smooth": True}, ["--smooth"], id="smooth"),
    pytest.param("drone-building", {"solver": "yices", "strategy": "full"}, ["--strategy", "full"], id="3d"),
    pytest.param("start-blocked", {"solver": "z3"}, [], id="presolved"),
]


def untimed(value: Any) -> Any:
    """`value` without its timings (`time`, and every `seconds`), as JSON has it."""
    if isinstance(value, dict):
        return {k: untimed(v) for k, v in value.items() if k not in ("time", "seconds")}
    if isinstance(value, list):
        return [untimed(v) for v in value]
    return value


@pytest.mark.parametrize(("scene", "given", "flags"), CASES)
def test_the_command_line_and_the_api_give_one_result(
    scene: str, given: dict[str, Any], flags: list[str]
) -> None:
    path = ROOT / "scenes" / f"{scene}.yaml"
    result = api.plan(path, **given)
    solver = ["--solver", given["solver"]]
    done = planc("--solve", str(path), *solver, *flags, "--format", "json")
    assert done.returncode == result.exit_code, done.stderr
    assert untimed(json.loads(done.stdout)) == untimed(json.loads(json.dumps(result.to_dict())))


@pytest.mark.parametrize(
    ("given", "api_says", "cli_flags", "cli_says"),
    [
        pytest.param(
            {"minimize_mode": "fresh"},
            "minimize_mode needs minimize",
            ["--minimize-mode", "fresh"],
            "--minimize-mode needs --minimize",
            id="mode-without-goal",
        ),
        pytest.param(
            {"solver": "all", "explain": True},
            "explain works with one solver, not solver all",
            ["--solver", "all", "--explain"],
            "--explain works with one solver, not --solver all",
            id="explain-all",
        ),
        pytest.param(
            {"solver": "z3", "solver_cmd": "z3 -in"},
            "give solver or solver_cmd, not both",
            ["--solver", "z3", "--solver-cmd", "z3 -in"],
            "give --solver or --solver-cmd, not both",
            id="solver-and-command",
        ),
        pytest.param(
            {"strategy": "eager"}, "strategy 'eager': choose auto, full, lazy", None, None, id="strategy"
        ),
        pytest.param(
            {"minimize": "turns"},
            "minimize: 'turns' must be segments, length or (robots) makespan, or several of them "
            "(each once, comma-separated)",
            ["--minimize", "turns"],
            "--minimize: 'turns' must be",
            id="goal",
        ),
    ],
)
def test_options_are_checked_once_in_their_own_words(
    given: dict[str, Any], api_says: str, cli_flags: list[str] | None, cli_says: str | None
) -> None:
    with pytest.raises(OptionError) as caught:
        PlanOptions.make(**given)
    assert str(caught.value) == api_says
    with pytest.raises(UsageError, match=api_says.replace("(", r"\(").replace(")", r"\)")):
        api.plan(ROOT / "scenes" / "maze.yaml", **given)
    if cli_flags is not None:
        done = planc("--solve", "scenes/maze.yaml", *cli_flags)
        assert done.returncode == 2 and cli_says in done.stderr, done.stderr


@pytest.mark.parametrize(
    ("given", "api_says", "cli_flags"),
    [
        ({"solver": "yices-lib", "memory": 100}, "memory limits a solver binary; yices-lib would run",
         ["--solver", "yices-lib", "--memory", "100"]),
        ({"solver_cmd": " "}, "solver_cmd: empty command", ["--solver-cmd", " "]),
        ({"solver_cmd": "z3 'open"}, "solver_cmd: No closing quotation", ["--solver-cmd", "z3 'open"]),
    ],
)  # fmt: skip
def test_the_registry_speaks_of_options_too(
    given: dict[str, Any], api_says: str, cli_flags: list[str]
) -> None:
    """A solver the registry cannot make as asked: the API names the option, the CLI its flag."""
    with pytest.raises(OptionError) as caught:
        api.plan(ROOT / "scenes" / "maze.yaml", **given)
    assert str(caught.value).startswith(api_says) and "--" not in str(caught.value)
    done = planc("--solve", "scenes/maze.yaml", *cli_flags)
    assert done.returncode == 2 and done.stderr.startswith("planc: --" + api_says.replace("_", "-")), (
        done.stderr
    )


def test_what_refines_says_why_not() -> None:
    assert refinement(get_solver("yices"), "stair") is None
    assert refinement(get_solver("grid"), "shared") == "grid is not an SMT solver"
    assert "incremental form" in (refinement(command_solver("z3 -in"), "shared") or "")
    assert "source and destination" in (refinement(get_solver("z3"), "paper") or "")


def test_a_resolved_plan_is_made_once_per_scene() -> None:
    scene = api.load_scene(ROOT / "scenes" / "maze.yaml")
    yices = get_solver("yices")
    planar = PlanOptions().resolve(scene, yices)
    assert planar.encode.encoding == "stair" and planar.strategy == "full" and planar.incremental
    lazy = PlanOptions(strategy="lazy").resolve(scene, yices)
    assert lazy.strategy == "lazy"
    drone = api.load_scene(ROOT / "scenes" / "drone-building.yaml")
    assert PlanOptions().resolve(drone, yices).encode.encoding == "shared"
    with pytest.raises(UsageError, match="the stair encoding is for planar scenes; this one is 3D"):
        PlanOptions(encoding="stair").resolve(drone, yices)


@pytest.mark.parametrize(
    "obstacles",
    [[[(2, 2), (4, 4)]], [{"lo": (2, 2), "hi": (4, 4)}], [5], [[(2, 2)]]],
    ids=["short-form", "mapping", "a-number", "one-corner"],
)
def test_a_scene_built_in_code_takes_what_a_file_takes(obstacles: list[Any]) -> None:
    """The short forms of a file are read; anything else is a SceneError, never an
    AttributeError."""
    scene = Scene((10, 10), (0, 0), (10, 10), obstacles, 3)  # type: ignore[arg-type]
    if obstacles in ([5], [[(2, 2)]]):
        with pytest.raises(SceneError, match=r"obstacles\[0\]"):
            api.plan(scene)
    else:
        assert api.load_scene(scene).obstacles == (Box((2, 2), (4, 4)),)
        assert api.plan(scene).status == "sat"


def test_a_scene_in_code_may_leave_obstacles_and_n_to_the_call() -> None:
    scene = Scene((10, 10), (0, 0), (10, 10))  # no obstacles, N not given
    assert api.plan(scene, segments=2).segments == 2
    with pytest.raises(SceneError, match=r"segments: missing \(required; or give it as an override"):
        api.plan(scene)
    mapping = {"space": [10, 10], "start": [0, 0], "goal": [10, 10]}
    assert api.plan(mapping, segments=3).status == "sat"
