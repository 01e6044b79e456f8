from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from smtlib_planner.cli import main
from smtlib_planner.smtlib import check_text

ROOT = Path(__file__).resolve().parent.parent
MAZE = str(ROOT / "scenes" / "maze.yaml")


def planc(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "smtlib_planner", *args], input=stdin, capture_output=True, text=True, cwd=ROOT
    )


def test_compile_to_stdout(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([MAZE]) == 0
    out = capsys.readouterr().out
    assert out.startswith("; scene: switchback-maze")
    assert check_text(out) == []


def test_compile_to_file(tmp_path: Path) -> None:
    out = tmp_path / "maze.smt2"
    assert main([MAZE, "-o", str(out)]) == 0
    assert out.read_text() == (ROOT / "smt2_out" / "maze.smt2").read_text().replace("scenes/maze.yaml", MAZE)
    assert [p.name for p in tmp_path.iterdir()] == ["maze.smt2"]  # no temporary left behind


def test_bad_scene_exit_2_no_traceback_no_file(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("space: [10, 10]\nstart: [0, 0]\ngoal: [10, 10]\nsegments: 3\nclearance: -1\n")
    out = tmp_path / "out.smt2"
    done = planc(str(bad), "-o", str(out))
    assert done.returncode == 2
    assert done.stderr == f"{bad}:5:12: clearance: must be >= 0, got -1\n"
    assert done.stdout == ""
    assert not out.exists()


def test_existing_output_survives_bad_input(tmp_path: Path) -> None:
    out = tmp_path / "out.smt2"
    out.write_text("old")
    bad = tmp_path / "bad.yaml"
    bad.write_text("not: [valid")
    assert main([str(bad), "-o", str(out)]) == 2
    assert out.read_text() == "old"


def test_stdin_and_overrides() -> None:
    scene = (ROOT / "scenes" / "maze.yaml").read_text()
    done = planc("-", "--segments", "7", "--clearance", "0", "--max-length", "99", stdin=scene)
    assert done.returncode == 0, done.stderr
    assert "N = 7 segments, clearance d = 0, max_length L = 99" in done.stdout
    assert "(set-logic QF_LIA)" in done.stdout
    assert "from <stdin>" in done.stdout


def test_bad_override_names_flag() -> None:
    done = planc(MAZE, "--segments", "0")
    assert done.returncode == 2
    assert done.stderr == "--segments: must be between 1 and 10000, got 0\n"


@pytest.mark.parametrize(
    ("args", "phrase"),
    [
        ((), "the following arguments are required"),
        (("--encoding", "fancy", MAZE), "invalid choice"),
        (("missing.yaml",), "missing.yaml: cannot read"),
    ],
)
def test_usage_errors_exit_2(args: tuple[str, ...], phrase: str) -> None:
    done = planc(*args)
    assert done.returncode == 2
    assert phrase in done.stderr
    assert "Traceback" not in done.stderr


def test_paper_encoding_flag(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([MAZE, "--encoding", "paper"]) == 0
    out = capsys.readouterr().out
    assert "; formula (3)" in out and "encoding paper" in out


def test_closed_pipe_is_quiet() -> None:
    big = subprocess.run(
        f"{sys.executable} -m smtlib_planner {MAZE} --segments 400 | head -c 10",
        shell=True,
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert big.stdout == "; scene: s"
    assert big.stderr == ""
