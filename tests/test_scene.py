from __future__ import annotations

from fractions import Fraction

import pytest

from smtlib_planner import api
from smtlib_planner.errors import SceneError, SceneProblem
from smtlib_planner.scene.load import load_scene
from smtlib_planner.scene.model import Frame

BASE = "space: [10, 10]\nstart: [0, 0]\ngoal: [10, 10]\nsegments: 4\n"


def scene_err(text: str) -> list[str]:
    with pytest.raises(SceneError) as info:
        load_scene(text, "s.yaml")
    return info.value.lines()


@pytest.mark.parametrize(
    "text",
    [
        pytest.param(BASE, id="minimal"),
        pytest.param(BASE + "obstacles: [[[1, 1], [2, 2]]]\n", id="short-obstacle"),
        pytest.param(BASE + "obstacles:\n  - {lo: [1, 1], hi: [2, 2], name: crate}\n", id="long-obstacle"),
        pytest.param(BASE + "obstacles: []\nclearance: 0\nmax_length: 0\n", id="zeros"),
        pytest.param(BASE + "obstacles: [[[3, 3], [3, 3]]]\n", id="flat-box"),
        pytest.param(BASE + "obstacles: [[[-5, 3], [30, 4]]]\n", id="box-outside-space"),
        pytest.param(BASE + "name: 2024\n", id="numeric-name"),
        pytest.param(BASE + "max_length: ~\n", id="null-optional"),
        pytest.param("space: [4, 4, 4]\nstart: [0, 0, 0]\ngoal: [4, 4, 4]\nsegments: 3\n", id="3d"),
        pytest.param(
            "space: [1.5, 2e1]\nstart: [0.25, 0]\ngoal: [1.5, 20]\nsegments: 2\n"
            "domain: real\nclearance: .5\n",
            id="real",
        ),
        pytest.param("space: [10, 10]\nstart: [0, 0]\ngoal: [10, 10]\n", id="segments-from-cli"),
    ],
)
def test_accepted(text: str) -> None:
    overrides = {"segments": "3"} if "segments" not in text else None
    scene = load_scene(text, "s.yaml", overrides)
    assert scene.dim == len(scene.start) == len(scene.goal)


def test_values_are_exact() -> None:
    text = "space: [1.5, 2e1]\nstart: [0.1, 0]\ngoal: [1.5, 20]\nsegments: 2\ndomain: real\nclearance: .5\n"
    scene = load_scene(text)
    assert scene.space == (Fraction(3, 2), 20)
    assert scene.start == (Fraction(1, 10), 0)
    assert scene.clearance == Fraction(1, 2)
    assert load_scene(BASE).clearance == 1  # the contract's default


@pytest.mark.parametrize(
    ("text", "where", "field", "phrase"),
    [
        pytest.param("space: [10, 10\n", "s.yaml:2:1", "", "not valid YAML", id="not-yaml"),
        pytest.param(BASE + "colour: red\n", "s.yaml:5:1", "scene", "unknown key 'colour'", id="unknown-key"),
        pytest.param(
            BASE + "obstacles: [{lo: [1, 1], hi: [2, 2], size: 3}]\n",
            "s.yaml:5:38",
            "obstacles[0]",
            "unknown key 'size'",
            id="unknown-obstacle-key",
        ),
        pytest.param(
            BASE.replace("[0, 0]", "[0, 0, 0]"),
            "s.yaml:2:8",
            "start",
            "must have 2 coordinates",
            id="wrong-length",
        ),
        pytest.param(
            "space: [10]\nstart: [0]\ngoal: [1]\nsegments: 1\n",
            "s.yaml:1:8",
            "space",
            "must have 2 or 3 coordinates",
            id="1d-space",
        ),
        pytest.param(
            BASE + "obstacles: [[[3, 1], [2, 2]]]\n",
            "s.yaml:5:13",
            "obstacles[0]",
            "lo > hi on axis x",
            id="lo-above-hi",
        ),
        pytest.param(BASE + "clearance: .nan\n", "s.yaml:5:12", "clearance", "must be a number", id="nan"),
        pytest.param(BASE + "max_length: .inf\n", "s.yaml:5:13", "max_length", "must be a number", id="inf"),
        pytest.param(
            BASE + "clearance: yes\n", "s.yaml:5:12", "clearance", "not the boolean 'yes'", id="boolean"
        ),
        pytest.param(
            BASE + "clearance: 0.5\n",
            "s.yaml:5:12",
            "clearance",
            "must be an integer (domain: int)",
            id="fraction-in-int",
        ),
        pytest.param(
            BASE.replace("segments: 4", "segments: 0"),
            "s.yaml:4:11",
            "segments",
            "must be between 1",
            id="segments-zero",
        ),
        pytest.param(
            BASE.replace("segments: 4", "segments: 2.5"),
            "s.yaml:4:11",
            "segments",
            "must be an integer",
            id="segments-fraction",
        ),
        pytest.param(
            BASE + "clearance: -1\n", "s.yaml:5:12", "clearance", "must be >= 0", id="negative-clearance"
        ),
        pytest.param(
            BASE + "max_length: -3\n", "s.yaml:5:13", "max_length", "must be >= 0", id="negative-length"
        ),
        pytest.param(
            BASE + "name: !!python/object/apply:os.system ['echo owned']\n",
            "s.yaml:5:7",
            "name",
            "YAML tags are not allowed",
            id="python-tag",
        ),
        pytest.param(
            BASE + "clearance: !!float 1\n",
            "s.yaml:5:12",
            "clearance",
            "YAML tags are not allowed",
            id="float-tag",
        ),
        pytest.param(
            BASE + "obstacles: !boxes []\n",
            "s.yaml:5:12",
            "obstacles",
            "YAML tags are not allowed",
            id="local-tag",
        ),
        pytest.param(
            BASE + "segments: 5\n", "s.yaml:5:1", "scene", "duplicate key 'segments'", id="duplicate"
        ),
        pytest.param(
            BASE + 'clearance: "1"\n', "s.yaml:5:12", "clearance", "not a string", id="quoted-number"
        ),
        pytest.param(
            BASE.replace("goal: [10, 10]", "goal: [11, 10]"),
            "s.yaml:3:7",
            "goal",
            "outside the space",
            id="goal-outside",
        ),
        pytest.param(
            BASE.replace("space: [10, 10]", "space: [0, 10]"),
            "s.yaml:1:8",
            "space",
            "must be > 0",
            id="empty-space",
        ),
        pytest.param(
            "start: [0, 0]\ngoal: [1, 1]\nsegments: 2\n", "s.yaml:1:1", "space", "missing", id="missing-space"
        ),
        pytest.param(
            "space: [10, 10]\nstart: [0, 0]\ngoal: [1, 1]\n",
            "s.yaml:1:1",
            "segments",
            "missing",
            id="missing-segments",
        ),
        pytest.param(
            BASE + "domain: complex\n", "s.yaml:5:9", "domain", "must be 'int' or 'real'", id="bad-domain"
        ),
        pytest.param(
            BASE + "domain: real\nclearance: 1e5000\n",
            "s.yaml:6:12",
            "clearance",
            "exponent",
            id="huge-exponent",
        ),
        pytest.param(BASE + "clearance: 0x10\n", "s.yaml:5:12", "clearance", "must be a number", id="hex"),
        pytest.param(
            BASE + "obstacles: [[1, 2, 3]]\n", "s.yaml:5:13", "obstacles[0]", "must be {lo", id="bad-obstacle"
        ),
        pytest.param(
            BASE + "obstacles: {lo: [1, 1]}\n",
            "s.yaml:5:12",
            "obstacles",
            "must be a list",
            id="obstacles-not-list",
        ),
        pytest.param("- 1\n- 2\n", "s.yaml:1:1", "scene", "must be a mapping", id="not-mapping"),
        pytest.param(BASE + "frame: [1, 2]\n", "s.yaml:5:8", "frame", "must be a mapping", id="frame-list"),
        pytest.param(
            BASE + "frame: {origin: [0, 0]}\n", "s.yaml:5:8", "frame.step", "missing", id="frame-no-step"
        ),
        pytest.param(
            BASE + "frame: {origin: [0, 0], step: [1, 0]}\n",
            "s.yaml:5:31",
            "frame.step",
            "nonzero",
            id="step-0",
        ),
        pytest.param(
            BASE + "frame: {origin: [0], step: [1, 1]}\n",
            "s.yaml:5:17",
            "frame.origin",
            "2 coordinates",
            id="frame-dim",
        ),
        pytest.param(
            BASE + "frame: {origin: [0, 0], step: [1, 1], y_axis: left}\n",
            "s.yaml:5:47",
            "frame.y_axis",
            "must be up or down",
            id="y-axis",
        ),
        pytest.param(BASE + "cover: loose\n", "s.yaml:5:8", "cover", "must be conservative", id="cover"),
        pytest.param("", "s.yaml:1:1", "scene", "empty", id="empty"),
        pytest.param(
            BASE + "clearance: " + "9" * 500 + "\n", "s.yaml:5:12", "clearance", "more than", id="long-number"
        ),
    ],
)
def test_rejected(text: str, where: str, field: str, phrase: str) -> None:
    problems = scene_err(text)
    assert len(problems) >= 1
    first = problems[0]
    assert first.startswith(where + ": "), first
    assert field in first and phrase in first, first


def test_all_problems_reported() -> None:
    problems = scene_err("space: [10, 10]\nstart: [0, -1]\ngoal: [10, 10]\nsegments: 0\nclearance: -2\n")
    fields = [p.split(": ")[1] for p in problems]
    assert fields == ["start", "segments", "clearance"]


def test_override_errors_name_the_flag() -> None:
    with pytest.raises(SceneError) as info:
        load_scene(BASE, "s.yaml", {"segments": "zero", "clearance": "-1"})
    assert info.value.lines() == [
        "--segments: must be a number, got 'zero'",
        "--clearance: must be >= 0, got -1",
    ]


def test_override_wins() -> None:
    scene = load_scene(BASE, "s.yaml", {"segments": "9", "max_length": "30"})
    assert (scene.segments, scene.max_length) == (9, 30)


def test_alias_bomb_is_harmless() -> None:
    bomb = "a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1]\n"
    for name in "bcdefgh":
        prev = chr(ord(name) - 1)
        bomb += f"{name}: &{name} [*{prev}, *{prev}, *{prev}, *{prev}, *{prev}, *{prev}, *{prev}, *{prev}]\n"
    problems = scene_err(bomb)
    assert all("unknown key" in p or "missing" in p for p in problems)


def test_anchors_are_allowed_for_reuse() -> None:
    scene = load_scene("space: &s [10, 10]\nstart: [0, 0]\ngoal: *s\nsegments: 2\n")
    assert scene.goal == (10, 10)


def test_problems_are_records_with_their_fields() -> None:
    with pytest.raises(SceneError) as info:
        load_scene("space: [10, 10]\nstart: [0, 0]\ngoal: [10, 10]\nsegments: 0\n", "s.yaml")
    assert info.value.problems == [
        SceneProblem("s.yaml", 4, 11, "segments", "must be between 1 and 10000, got 0")
    ]


def test_past_the_cap_the_rest_are_counted() -> None:
    """Every problem is found; the message shows 25 and says how many more there are."""
    boxes = "".join(f"  - [[{i}, 5], [{i}, 4]]\n" for i in range(40))  # lo > hi on axis y, 40 times
    with pytest.raises(SceneError) as info:
        load_scene(BASE + "obstacles:\n" + boxes, "s.yaml")
    assert len(info.value.problems) == 40
    lines = info.value.lines()
    assert len(lines) == 26 and lines[-1] == "... and 15 more"
    assert lines[0] == "s.yaml:6:5: obstacles[0]: lo > hi on axis y (5 > 4)"
    assert str(info.value).splitlines() == lines


def _tree(node):  # a composed node as plain data: kind, value, tag, plain, position
    if node.kind == "scalar":
        return ("s", node.value, node.tag, node.plain, node.line, node.col)
    if node.kind == "seq":
        return ("q", node.tag, node.line, node.col, tuple(_tree(c) for c in node.value))
    return ("m", node.tag, node.line, node.col, tuple((_tree(k), _tree(v)) for k, v in node.value))


def _outcome(text: str):
    try:
        return load_scene(text, "s.yaml")
    except SceneError as exc:
        return [str(p) for p in exc.problems]


def _lines(count: int, line: str = "  - {lo: [1, 2], hi: [3, 4]}") -> str:
    return "\n".join([line] * count)


HEAD = "space: [20, 20]\nstart: [0, 0]\ngoal: [20, 20]\nsegments: 4\n"
FAST_CASES = {
    "ints": HEAD + "obstacles:\n" + _lines(300) + "\nclearance: 1\n",
    "decimals": "domain: real\n"
    + HEAD
    + "obstacles:\n"
    + _lines(250, "  - {lo: [1.5, 2], hi: [3, .5e1]}")
    + "\n",
    "lo above hi": HEAD
    + "obstacles:\n"
    + _lines(250)
    + "\n  - {lo: [5, 2], hi: [3, 4]}\n"
    + _lines(9)
    + "\n",
    "3 axes in 2D": HEAD + "obstacles:\n" + _lines(250) + "\n  - {lo: [1, 2, 3], hi: [3, 4, 5]}\n",
    "last of the file": HEAD + "obstacles:\n" + _lines(300),
    "a name": HEAD + "obstacles:\n" + _lines(250) + "\n  - {lo: [1, 2], hi: [3, 4], name: crate}\n",
    "quoted names": HEAD
    + "obstacles:\n"
    + "\n".join(
        f'  - {{lo: [{i}, 2], hi: [{i + 1}, 4], name: "{n}"}}'
        for i, n in enumerate(["crate 1", "yes", "null", "", "café", "a#b", "x: y", "1e3"] * 40)
    )
    + "\n",
    "an escaped name": HEAD
    + "obstacles:\n"
    + _lines(250)
    + '\n  - {lo: [1, 2], hi: [3, 4], name: "a\\tb"}\n',
    "a separator in a name": HEAD
    + "obstacles:\n"
    + _lines(250)
    + '\n  - {lo: [1, 2], hi: [3, 4], name: "a\u2028b"}\n',
    "a 3D box named in 2D": HEAD
    + "obstacles:\n"
    + _lines(250)
    + '\n  - {lo: [1, 2, 3], hi: [3, 4, 5], name: "x"}\n',
    "a comment": HEAD + "obstacles:\n" + _lines(250) + "\n  # more\n" + _lines(10) + "\n",
    "a blank line": HEAD + "obstacles:\n" + _lines(250) + "\n\n" + _lines(10) + "\n",
    "a column-0 comment": HEAD + "obstacles:\n" + _lines(250) + "\n# more\n" + _lines(10) + "\n",
    "two indentations": HEAD + "obstacles:\n" + _lines(250) + "\n   - {lo: [1, 2], hi: [3, 4]}\n",
    "a string block": "name: |\n  obstacles:\n" + HEAD + "obstacles:\n" + _lines(250) + "\n",
    "duplicate key": HEAD + "obstacles:\n" + _lines(250) + "\nobstacles: []\n",
    "tabs": HEAD + "obstacles:\n" + _lines(250) + "\n  - {lo: [1, 2],\thi: [3, 4]}\n",
    "plain decimals": "domain: real\n"
    + HEAD
    + "obstacles:\n"
    + _lines(250, "  - {lo: [-0.5, 2.0], hi: [3.125, 4.75]}")
    + "\n  - {lo: [0.0, -0.0], hi: [10.5, 7]}\n",
    "plain decimals in an int scene": HEAD
    + "obstacles:\n"
    + _lines(250, "  - {lo: [1.5, 2], hi: [3, 4]}")
    + "\n",
    "plain decimals, lo above hi": "domain: real\n"
    + HEAD
    + "obstacles:\n"
    + _lines(250, "  - {lo: [1.5, 2.25], hi: [3.5, 4]}")
    + "\n  - {lo: [9.5, 2.25], hi: [3.5, 4]}\n",
    # a robot that turns: its poses' and turns' blocks, nested
    "a pose's and a turn's blocks": HEAD
    + "obstacles:\n"
    + _lines(250)
    + "\nposes:\n  - {}\n  - rotation: [1, 0, 0, 0]\n    obstacles:\n"
    + _lines(250, "      - {lo: [5, 6], hi: [7, 8]}")
    + "\nturns:\n  - between: [0, 1]\n    obstacles:\n"
    + _lines(220, "      - {lo: [1.5, 2], hi: [3, 4]}")
    + "\ngoal_pose: 1\n",
    "lo above hi in a pose": HEAD
    + "poses:\n  - {}\n  - rotation: [1, 0, 0, 0]\n    obstacles:\n"
    + _lines(250, "      - {lo: [5, 6], hi: [7, 8]}")
    + "\n      - {lo: [9, 6], hi: [7, 8]}\n",
    "a pose's block, then a deeper line": HEAD
    + "poses:\n  - {}\n  - rotation: [1, 0, 0, 0]\n    obstacles:\n"
    + _lines(250, "      - {lo: [5, 6], hi: [7, 8]}")
    + "\n        - {lo: [5, 6], hi: [7, 8]}\n",
}


@pytest.mark.parametrize("case", sorted(FAST_CASES))
def test_a_long_flow_style_obstacle_list_reads_as_yaml_reads_it(
    case: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """`compose`'s fast paths for planc's own flow style (the obstacle block, and the whole
    simple form): the same nodes (values and positions), the same scene or the same
    located problems as the YAML parser."""
    from smtlib_planner.scene import compose

    def nodes(text: str):
        try:
            return _tree(compose.compose(text, "s.yaml"))
        except SceneError as exc:
            return str(exc)

    text = FAST_CASES[case]
    fast, fast_nodes = _outcome(text), nodes(text)
    monkeypatch.setattr(compose, "FAST_FROM", 10**9)
    monkeypatch.setattr(compose, "simple_document", lambda text: None)  # YAML alone
    assert fast == _outcome(text)
    assert fast_nodes == nodes(text)
    monkeypatch.undo()
    tried = compose._fast_obstacles(text) is not None  # (a comment at column 0 ends the block:
    # the items after it give `obstacles` a value, and the whole file is read by YAML)
    declined = ("a comment", "a blank line", "two indentations", "tabs", "an escaped name",
                "a separator in a name", "a pose's block, then a deeper line")  # fmt: skip
    assert tried == (case not in declined)
    if case == "a pose's and a turn's blocks":  # all three blocks, the nested ones too
        assert len(compose._fast_obstacles(text)[1]) == 3
    if case == "plain decimals":  # read from the line's own numbers, not through nodes
        first = compose._fast_obstacles(text)[1][0][1].value[0]
        assert first.decimals == ((Fraction(-1, 2), 2), (Fraction(25, 8), Fraction(19, 4)))


def test_a_frame_reads_back_and_gives_the_path_in_world_units() -> None:
    text = BASE + "frame: {origin: [1.5, 100], step: [0.25, -0.5]}\ncover: conservative\n"
    scene = load_scene(text, "s.yaml")
    assert scene.frame == Frame((Fraction(3, 2), 100), (Fraction(1, 4), Fraction(-1, 2)))
    assert load_scene(scene.to_yaml(), "again.yaml")._replace(source="s.yaml") == scene
    result = api.plan(scene, solver="yices").to_dict()
    world = [[1.5 + 0.25 * x, 100 - 0.5 * y] for x, y in result["path"]]
    assert result["path_world"] == world and result["cover"] == "conservative"
    assert "path_world" not in api.plan(load_scene(BASE, "s.yaml"), solver="yices").to_dict()


def test_problems_come_in_the_file_order() -> None:
    text = (
        "space: [10, 10]\nstart: [0, 0]\ngoal: [10, 10]\nobstacles:\n  - {lo: [1, 1], hi: [0, 0]}\n"
        "segments: -1\nclearance: -2\nextra: 1\n"
    )
    lines = [int(line.split(":")[1]) for line in scene_err(text)]
    assert lines == sorted(lines) and len(lines) == 4
