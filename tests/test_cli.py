from __future__ import annotations

import itertools
import subprocess
import sys
from pathlib import Path

import pytest
from helpers import planc

from smtlib_planner.cli import main
from smtlib_planner.smt.check import check_text

ROOT = Path(__file__).resolve().parent.parent
MAZE = str(ROOT / "scenes" / "maze.yaml")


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


def test_a_closed_pipe_is_quiet_and_exit_141_never_0() -> None:
    """The text (~1 MB at N = 400) is more than a pipe holds: head leaves before it is written."""
    big = subprocess.run(
        ["bash", "-c", f"{sys.executable} -m smtlib_planner {MAZE} --segments 400 | head -c 10; "
         'echo " ${PIPESTATUS[0]}"'],
        capture_output=True, text=True, cwd=ROOT,
    )  # fmt: skip
    assert big.stdout == "; scene: s 141\n"
    assert big.stderr == ""


def _json(*args: str) -> tuple[int, dict[str, object]]:
    import json

    done = planc("--solve", *args, "--format", "json")
    return done.returncode, json.loads(done.stdout)


@pytest.mark.parametrize(
    ("scene", "code", "status"),
    [
        ("maze", 0, "sat"),
        ("drone-building", 0, "sat"),
        ("gridless", 0, "sat"),
        ("sealed-room", 1, "unsat"),
        ("length-limited", 1, "unsat"),
        ("start-blocked", 1, "unsat"),
    ],
)
def test_solve_exit_codes_and_result(scene: str, code: int, status: str) -> None:
    rc, result = _json(str(ROOT / "scenes" / f"{scene}.yaml"))
    assert rc == code
    assert result["status"] == status
    assert set(result["time"]) == {"compile", "solve", "total"}  # type: ignore[arg-type]
    if status == "sat":
        path = result["path"]
        assert isinstance(path, list) and result["segments"] == len(path) - 1
        for p, q in itertools.pairwise(path):
            assert sum(a != b for a, b in zip(p, q, strict=True)) == 1
    else:
        assert "path" not in result


def test_solve_reports_the_blocking_obstacle() -> None:
    _, result = _json(str(ROOT / "scenes" / "start-blocked.yaml"))
    assert result["reason"] == "the start [5, 5] lies in the clearance zone of obstacle 1 (crate) at line 7"


def test_real_result_has_exact_coordinates() -> None:
    _, result = _json(str(ROOT / "scenes" / "gridless.yaml"))
    exact = result["path_exact"]
    assert isinstance(exact, list) and exact[0] == ["1/2", "1/2"]
    assert result["logic"] == "QF_RDL"


def test_solve_yaml_output_is_yaml() -> None:
    import yaml

    done = planc("--solve", MAZE)
    assert done.returncode == 0
    result = yaml.safe_load(done.stdout)
    assert result["status"] == "sat" and result["solver"] == "yices" and result["logic"] == "QF_IDL"


def test_solver_all_agrees() -> None:
    rc, result = _json(str(ROOT / "scenes" / "sealed-room.yaml"), "--solver", "all")
    assert rc == 1
    assert set(result["agreement"].values()) == {"unsat"}  # type: ignore[union-attr]
    assert {"yices", "z3", "grid"} <= set(result["agreement"])  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("args", "code", "phrase"),
    [
        (("--solve", MAZE, "--solver", "yicse"), 3, "did you mean 'yices'?"),
        ((MAZE, "--timeout", "3"), 2, "--timeout needs --solve"),
        (("--solve", MAZE, "-o", "x.smt2"), 2, "cannot be combined with --solve"),
        (("--solve", MAZE, "--timeout", "-1"), 2, "must be a positive number of seconds"),
        (("--solve", MAZE, "--solver", "z3", "--solver-cmd", "z3 -in"), 2, "not both"),
        (("--solve", MAZE, "--minimize-mode", "fresh"), 2, "--minimize-mode needs --minimize"),
        ((MAZE, "--minimize-mode", "fresh"), 2, "--minimize-mode needs --solve"),
        ((MAZE, "--no-presolve"), 2, "--no-presolve needs --solve"),
        (("--solve", MAZE, "--minimize", "length", "--minimize-mode", "lazy"), 2, "invalid choice"),
        (("bench", "table1", "--budget", "2", "--out", "x"), 2, "--budget is for peers"),
        (("--solve", MAZE, "--memory", "0"), 2, "must be at least 1 MB"),
        (("--solve", MAZE, "--memory", "lots"), 2, "not a whole number of megabytes"),
        (("--solve", MAZE, "--solver", "yices-lib", "--memory", "100"), 2, "--memory limits a solver binary"),
        ((MAZE, "--category", "random"), 2, "--category needs --benchmark"),
        (("decode", MAZE, "/nonexistent/answer"), 2, "cannot read"),
        (("family", "x", "--families", "tablei,maps"), 2, "'maps' is not one of"),
    ],
)
def test_solve_usage_errors(args: tuple[str, ...], code: int, phrase: str) -> None:
    done = planc(*args)
    assert done.returncode == code
    assert phrase in done.stderr
    assert not (ROOT / "x.smt2").exists()


def test_selftest_command(tmp_path: Path) -> None:
    done = planc("selftest", "--count", "12", "--seed", "5", "--out", str(tmp_path / "f"), "--quiet")
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("selftest: 12 scenes, seed 5: sat ")
    bad = planc("selftest", "--count", "3", "--solver", "yicse")
    assert bad.returncode == 3 and "did you mean 'yices'?" in bad.stderr


def test_minimize_segments_and_length() -> None:
    rc, result = _json(str(ROOT / "scenes" / "paper-figure1.yaml"), "--minimize", "segments,length")
    assert rc == 0
    report = result["minimize"]
    assert report["segments"]["value"] == result["segments"] == 5  # type: ignore[index]
    assert report["segments"]["proof"] == "unsat with at most 4 segments"  # type: ignore[index]
    assert report["length"]["value"] == result["length"]  # type: ignore[index]
    rc, _ = _json(str(ROOT / "scenes" / "sealed-room.yaml"), "--minimize", "length")
    assert rc == 1
    done = planc("--solve", MAZE, "--minimize", "speed")
    assert done.returncode == 2 and "--minimize: 'speed'" in done.stderr


def test_a_scene_file_named_like_a_command_compiles(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "bench").write_text(Path(MAZE).read_text())
    monkeypatch.chdir(tmp_path)
    assert main(["bench"]) == 0
    assert "; scene: switchback-maze from bench" in capsys.readouterr().out
    (tmp_path / "bench").unlink()  # without the file, the word is the command
    assert main(["bench", "table1", "--budget", "2", "--out", "x"]) == 2
    assert "--budget is for peers" in capsys.readouterr().err


def test_every_solve_flag_needs_solve(capsys: pytest.CaptureFixture[str]) -> None:
    """The list of solve-only flags comes from the parser, so none is missed."""
    from smtlib_planner.cli.main import build_parser

    group = next(g for g in build_parser()._action_groups if g.title and g.title.startswith("solving"))
    flags = [a.option_strings[-1] for a in group._group_actions]
    assert "--smooth" in flags and "--no-presolve" in flags and len(flags) >= 9
    values = {
        "--smooth": [],
        "--no-presolve": [],
        "--timeout": ["1"],
        "--format": ["json"],
        "--memory": ["9"],
    }
    values["--minimize-mode"] = ["fresh"]
    values["--strategy"] = ["lazy"]
    values["--explain"] = []
    values["--max-makespan"] = ["9"]
    for flag in flags:
        assert main([MAZE, flag, *values.get(flag, ["x"])]) == 2, flag
        assert f"{flag} needs --solve" in capsys.readouterr().err, flag


@pytest.mark.parametrize(
    ("argv", "first"),
    [
        pytest.param(["import", "scenes/maps/maze-32-32-4.map", "--bogus"],
                     "planc import: unrecognized arguments: --bogus (see planc import --help)", id="import"),
        pytest.param(["solve", "scenes/maze.yaml"],
                     "planc: 'solve' is neither a command nor a scene file: solving is planc --solve SCENE",
                     id="solve-as-a-word"),
        pytest.param(["--bogus", "scenes/maze.yaml"], "planc: unrecognized arguments: --bogus", id="top"),
    ],
)  # fmt: skip
def test_a_usage_error_is_one_line_naming_its_command(argv: list[str], first: str) -> None:
    done = planc(*argv)
    assert done.returncode == 2 and done.stderr.splitlines() == [done.stderr.strip()], done.stderr
    assert done.stderr.startswith(first), done.stderr


def test_the_chosen_line_never_says_a_solver_lacks_what_it_has() -> None:
    """An outside binary named z3 has no incremental form through --solver-cmd: said so,
    not 'z3 has no incremental form here (yices, z3 ... have)'."""
    done = planc("--solve", "scenes/maze.yaml", "--solver-cmd", "z3 -in", "--no-presolve")
    chosen = next(line for line in done.stdout.splitlines() if line.startswith("chosen:"))
    assert "a --solver-cmd binary" in chosen and "(yices, z3" not in chosen
