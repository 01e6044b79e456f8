"""Fuzzed scene files never produce a traceback: a scene, or a located SceneError."""

from __future__ import annotations

import io
import re
import subprocess
import sys
from pathlib import Path

import pytest
from helpers import examples
from hypothesis import given
from hypothesis import strategies as st

from smtlib_planner.errors import MAX_SHOWN, SceneError
from smtlib_planner.scene.load import load_scene
from smtlib_planner.smt.compile import emit

ROOT = Path(__file__).resolve().parent.parent
VALID = [p.read_text() for p in sorted((ROOT / "scenes").glob("*.yaml"))]
TOKENS = [
    "1e400",
    "1e-400",
    "-1e400",
    "0.1",
    "1_000",
    "0x1F",
    ".nan",
    ".inf",
    "-.inf",
    "yes",
    "~",
    "null",
    "!!python/object/apply:os.system ['echo owned']",
    "!!float",
    "!local",
    "&a",
    "*a",
    "*missing",
    "[",
    "]",
    "{",
    "}",
    ",",
    ":",
    "- ",
    "\n",
    "\t",
    "  ",
    "'",
    '"',
    "#",
    "|",
    ">",
    "?",
    "%YAML 1.1\n---\n",
    "---\n",
    "...\n",
    "ü",
    "名前",
    "\u202e",
    "\x00",
    "\x07",
    "space: [1, 1]\n",
    "segments: 5\n",
    "obstacles: [[[0, 0], [1, 1]]]\n",
    "domain: real\n",
    "domain: int\n",
    "max_length: 3\n",
    "9" * 50,
    "[[[[[[[[",
    "{a: {a: {a: {a:",
]


def _outcome(text: str) -> None:
    """Load `text`; a valid scene must also compile."""
    try:
        scene = load_scene(text, "fuzz.yaml")
    except SceneError as exc:
        lines = exc.lines()
        if re.fullmatch(r"\.\.\. and \d+ more", lines[-1]):  # the problems past those shown
            lines = lines[:-1]
            assert len(lines) <= MAX_SHOWN, lines
        assert lines and all(p.startswith("fuzz.yaml:") or p.startswith("--") for p in lines), lines
        assert all("\n" not in p for p in exc.lines())
        return
    if len(scene.obstacles) * scene.segments <= 20_000:
        emit(scene, io.StringIO())


@examples(1500)
@given(st.text(max_size=300))
def test_random_text(text: str) -> None:
    _outcome(text)


@st.composite
def mutated(draw: st.DrawFn) -> str:
    text = draw(st.sampled_from(VALID))
    for _ in range(draw(st.integers(1, 6))):
        at = draw(st.integers(0, len(text)))
        kind = draw(st.sampled_from(["insert", "delete", "replace", "duplicate"]))
        if kind == "insert":
            text = text[:at] + draw(st.sampled_from(TOKENS)) + text[at:]
        elif kind == "delete":
            text = text[:at] + text[at + draw(st.integers(1, 20)) :]
        elif kind == "replace":
            text = text[:at] + draw(st.sampled_from(TOKENS)) + text[at + draw(st.integers(1, 10)) :]
        else:
            lines = text.splitlines(keepends=True)
            if lines:
                i = draw(st.integers(0, len(lines) - 1))
                text = "".join([*lines[: i + 1], lines[i], *lines[i + 1 :]])
    return text


@examples(3000)
@given(mutated())
def test_mutated_scenes(text: str) -> None:
    _outcome(text)


@pytest.mark.parametrize(
    "text",
    [
        pytest.param("[" * 100_000, id="deep-list"),
        pytest.param("{a: " * 50_000, id="deep-map"),
        pytest.param("- " * 20_000 + "1", id="deep-block"),
        pytest.param("a: &a [" + ", ".join(["*a"] * 3) + "]\n", id="self-alias"),
        pytest.param("space: [1e400, 1]\nstart: [0, 0]\ngoal: [0, 0]\nsegments: 1\n", id="huge-in-int"),
        pytest.param(
            "space: [1e-400, 1]\nstart: [0, 0]\ngoal: [0, 0]\nsegments: 1\ndomain: real\n", id="tiny"
        ),
        pytest.param(
            "space: [10, 10]\nstart: [0, 0]\ngoal: [1, 1]\nsegments: 99999999999999999999\n", id="big-n"
        ),
        pytest.param("a: 1\nb: x\x00y\n", id="nul"),
    ],
)
def test_hostile_inputs(text: str) -> None:
    _outcome(text)


def test_many_problems_end_with_a_count_line() -> None:
    """A 3D space over 2D obstacles gives a problem per coordinate: more than are shown."""
    maze = (ROOT / "scenes" / "maze-32-32-4-1.yaml").read_text()
    text = re.sub(r"(?m)^space: \[(\d+), (\d+)\]", r"space: [\1, \2, 21]", maze)
    assert text != maze
    with pytest.raises(SceneError) as caught:
        load_scene(text, "fuzz.yaml")
    assert len(caught.value.problems) > MAX_SHOWN
    assert re.fullmatch(r"\.\.\. and \d+ more", caught.value.lines()[-1])
    _outcome(text)


def test_cli_on_hostile_file_exits_0_or_2(tmp_path: Path) -> None:
    for i, text in enumerate(
        ["[" * 100_000, "\xff\xfe", "!!python/object/apply:os.system ['touch owned']", VALID[0]]
    ):
        path = tmp_path / f"f{i}.yaml"
        path.write_bytes(text.encode("utf-8", "surrogateescape") if i != 1 else b"\xff\xfe\x00")
        done = subprocess.run(
            [sys.executable, "-m", "smtlib_planner", str(path)], capture_output=True, text=True, cwd=tmp_path
        )
        assert done.returncode in (0, 2), done.stderr
        assert "Traceback" not in done.stderr
    assert not (tmp_path / "owned").exists()
