"""`planc decode`: a solver's printed answer back to the checked result; and benchmark
files held to the SMT-LIB library's submission rules."""

from __future__ import annotations

import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest
from helpers import planc, solver_binary

import smtlib_planner as api
from smtlib_planner.smt.check import check_benchmark, check_text
from smtlib_planner.smt.sexpr import parse_all, to_number

ROOT = Path(__file__).resolve().parent.parent
SCENES = ["maze", "sealed-room", "gridless", "length-limited", "drone-building"]
SOLVERS = {"z3": ["z3", "-in"], "yices": ["yices-smt2"]}


def solve_text(solver: str, text: str) -> str:
    exe = solver_binary(SOLVERS[solver][0])
    if exe is None:
        pytest.skip(f"{solver} is not installed")
    return subprocess.run([exe, *SOLVERS[solver][1:]], input=text, capture_output=True, text=True).stdout


@pytest.mark.parametrize("solver", sorted(SOLVERS))
@pytest.mark.parametrize("name", SCENES)
@pytest.mark.parametrize("encoding", ["shared", "auto"])  # auto: stair on the planar scenes
def test_round_trip_through_a_real_solver(tmp_path: Path, solver: str, name: str, encoding: str) -> None:
    """planc SCENE | SOLVER | planc decode SCENE: the same status as planc --solve, a checked path."""
    scene = f"scenes/{name}.yaml"
    answer = tmp_path / "answer.txt"
    answer.write_text(solve_text(solver, planc(scene, "--encoding", encoding).stdout))
    decoded = planc("decode", scene, str(answer), "--format", "json", "--encoding", encoding)
    solved = planc("--solve", scene, "--solver", solver, "--no-presolve", "--format", "json")
    assert decoded.returncode == solved.returncode, decoded.stderr
    got, want = json.loads(decoded.stdout), json.loads(solved.stdout)
    assert got["status"] == want["status"] and got["logic"] == want["logic"]
    if got["status"] == "sat":
        assert got["segments"] <= api.load_scene(ROOT / scene).segments
        assert ("path_exact" in got) == (name == "gridless")


@pytest.mark.parametrize(
    "origin",
    [
        pytest.param("0.0", id="z3-decimal"),
        pytest.param("(/ 1.0 2.0)", id="z3-fraction"),
        pytest.param("(/ (- 1) 2)", id="yices"),
        pytest.param("(/ (- 31) 4)", id="cvc5"),
        pytest.param("(- 6.0)", id="cvc5-api"),
    ],
)
def test_every_solvers_number_forms(origin: str) -> None:
    """A real scene of halves (the formula's numbers are twice the scene's): the origin
    written the way each solver writes numbers, after `success` lines, reads back exactly."""
    scene = {"space": [1, 1], "start": [0.5, 0], "goal": [0.5, 1], "segments": 1, "domain": "real"}
    o = to_number(parse_all(origin)[0])
    values = {"o": o, "x0": o + 1, "y0": o, "x1": o + 1, "y1": o + 2}  # start (1, 0), goal (1, 2): x2
    pairs = " ".join(f"({name} {origin if name == 'o' else _smt(v)})" for name, v in values.items())
    result = api.decode(scene, f"success\nsuccess\nsat\n({pairs})\n")
    assert result.status == "sat" and result.path == [(Fraction(1, 2), 0), (Fraction(1, 2), 1)]


def _smt(v: object) -> str:
    f = Fraction(v)  # type: ignore[arg-type]
    num = str(abs(f.numerator)) if f.numerator >= 0 else f"(- {abs(f.numerator)})"
    return num if f.denominator == 1 else f"(/ {num} {f.denominator})"


def test_wrong_answers_are_failures(tmp_path: Path) -> None:
    scene = "scenes/maze.yaml"
    answer = tmp_path / "a.txt"
    names = "o " + " ".join(f"x{i} y{i}" for i in range(9))
    answer.write_text("sat\n(" + " ".join(f"({n} 0)" for n in names.split()) + ")\n")
    done = planc("decode", scene, str(answer))
    assert done.returncode == 3 and "fails the check" in done.stderr
    answer.write_text("sat\n((o 0))\n")
    assert planc("decode", scene, str(answer)).returncode == 3
    answer.write_text("I am not a solver\n")
    assert planc("decode", scene, str(answer)).returncode == 3
    walled = "scenes/walled-in.yaml"  # an unsat that the grid planner confirms
    done = planc("decode", walled, stdin='unsat\n(error "model is not available")\n')
    assert done.returncode == 1 and "status: unsat" in done.stdout


def test_a_pipe_into_decode() -> None:
    z3 = solver_binary("z3")
    if z3 is None:
        pytest.skip("z3 is not installed")
    planc_cmd = f"{sys.executable} -m smtlib_planner"
    line = f"{planc_cmd} scenes/maze.yaml | {z3} -in | {planc_cmd} decode scenes/maze.yaml"
    done = subprocess.run(line, shell=True, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0 and "status: sat" in done.stdout, done.stderr


@pytest.mark.parametrize("name", [*SCENES, "start-blocked", "office-floor", "paper-figure1"])
def test_benchmark_files_keep_the_library_rules(name: str) -> None:
    text = api.compile_scene(ROOT / "scenes" / f"{name}.yaml", benchmark=True)
    assert check_benchmark(text) == []
    assert "(/" not in text.split("(set-logic", 1)[1]  # numerals only, real scenes included
    status = text.split("(set-info :status ", 1)[1].split(")", 1)[0]
    expected = api.plan(ROOT / "scenes" / f"{name}.yaml", presolve=False).status
    assert status == expected
    z3 = solver_binary("z3")
    if z3 is not None:  # the file as it is: one answer, no error, exit 0
        done = subprocess.run([z3, "-in"], input=text, capture_output=True, text=True)
        assert done.returncode == 0 and done.stdout.split() == [status]


def test_the_checkers_catch_what_the_rules_forbid() -> None:
    text = api.compile_scene(ROOT / "scenes" / "maze.yaml", benchmark=True, status="sat")
    assert check_benchmark(text) == []
    plain = api.compile_scene(ROOT / "scenes" / "maze.yaml")
    assert check_text(plain) == [] and check_benchmark(plain)  # a plain script is not a benchmark
    assert any("get-value" in p for p in check_benchmark(text.replace("(exit)", "(get-value (o))\n(exit)")))
    assert any("category" in p for p in check_benchmark(text.replace('"crafted"', '"handmade"')))
    assert any("end with" in p for p in check_benchmark(text.replace("(exit)", "")))
    swapped = text.replace(
        "(set-info :smt-lib-version 2.6)\n(set-logic QF_IDL)",
        "(set-logic QF_IDL)\n(set-info :smt-lib-version 2.6)",
    )
    assert check_benchmark(swapped)


def test_benchmark_flags_on_the_command_line(tmp_path: Path) -> None:
    out = tmp_path / "maze.smt2"
    done = planc(
        "scenes/maze.yaml", "--benchmark", "--status", "unknown", "--category", "random", "-o", str(out)
    )
    assert done.returncode == 0 and check_benchmark(out.read_text()) == []
    assert (
        '(set-info :category "random")' in out.read_text() and "(set-info :status unknown)" in out.read_text()
    )
    assert planc("scenes/maze.yaml", "--status", "sat").returncode == 2
    assert planc("--solve", "scenes/maze.yaml", "--benchmark").returncode == 2
    wrong = tmp_path / "sealed.smt2"
    refused = planc("scenes/sealed-room.yaml", "--benchmark", "--status", "sat", "-o", str(wrong))
    assert refused.returncode == 2 and "status sat: the solvers (yices, z3) say unsat" in refused.stderr
    assert not wrong.exists()
    text = planc("scenes/sealed-room.yaml", "--benchmark").stdout
    head = text.split("|)", 1)[0]
    assert text.startswith("(set-info :smt-lib-version 2.6)\n(set-logic QF_IDL)\n(set-info :source |\n")
    assert "Generated by: the planc project" in head and "Generator: planc " in head
    assert "Target solver: yices, z3" in head and "Time limit: 60\n" in head


def test_the_stair_encoding_is_for_planar_scenes(tmp_path: Path) -> None:
    """--encoding stair on a 3D scene: one line, exit 2, no file; the text of a planar
    scene declares one variable per slot and `--solve` reports the encoding it ran."""
    out = tmp_path / "cube.smt2"
    failed = planc("scenes/drone-building.yaml", "--encoding", "stair", "-o", str(out))
    assert failed.returncode == 2 and not out.exists()
    assert failed.stderr.strip().count("\n") == 0 and "planar" in failed.stderr
    text = planc("scenes/maze.yaml", "--encoding", "stair").stdout
    assert "(declare-fun y2 () Int)" in text and "(declare-fun x2 () Int)" not in text
    solved = json.loads(planc("--solve", "scenes/maze.yaml", "--no-presolve", "--format", "json").stdout)
    assert solved["encoding"] == "stair"
    cube = planc("--solve", "scenes/drone-building.yaml", "--no-presolve", "--format", "json").stdout
    assert json.loads(cube)["encoding"] == "shared"
    every = planc("--solve", "scenes/maze.yaml", "--solver", "all", "--no-presolve", "--format", "json")
    assert json.loads(every.stdout)["encoding"] == "stair"


def test_a_decoded_result_names_its_encoding_and_times() -> None:
    text = api.compile_scene(ROOT / "scenes" / "maze.yaml", encoding="stair")
    z3 = solver_binary("z3")
    if z3 is None:
        pytest.skip("z3 is not installed")
    answer = subprocess.run([z3, "-in"], input=text, capture_output=True, text=True, timeout=60).stdout
    result = api.decode(ROOT / "scenes" / "maze.yaml", answer, encoding="stair").to_dict()
    assert result["encoding"] == "stair" and result["status"] == "sat"
    assert set(result["time"]) == {"compile", "total"}


@pytest.mark.parametrize("scene", ["maze", "drone-building"])
def test_decode_reads_the_encoding_from_the_answer(scene: str) -> None:
    """Without --encoding, decode takes the encoding whose variables the answer gives; an
    encoding given that does not fit names the one that does."""
    path = str(ROOT / "scenes" / f"{scene}.yaml")
    encodings = ["shared", "paper"] + (["stair"] if scene == "maze" else [])
    for encoding in encodings:
        answer = solve_text("yices", planc(path, "--encoding", encoding).stdout)
        result = json.loads(planc("decode", path, "-", "--format", "json", stdin=answer).stdout)
        assert result["encoding"] == encoding and result["status"] == "sat"
        other = next(e for e in encodings if e != encoding)
        wrong = planc("decode", path, "-", "--encoding", other, stdin=answer)
        assert wrong.returncode == 3 and f"this answer is for the {encoding} encoding" in wrong.stderr
