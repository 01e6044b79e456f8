"""`planc family`: benchmark files in the library's layout, each status checked again."""

from __future__ import annotations

import csv
import subprocess
from pathlib import Path

import pytest
from conftest import planc, solver_binary

from smtlib_planner.bench.family import family
from smtlib_planner.errors import UsageError
from smtlib_planner.scene.load import read_scene
from smtlib_planner.smt.check import check_benchmark
from smtlib_planner.solvers.grid import solve_grid

ROOT = Path(__file__).resolve().parent.parent


def test_a_small_family(tmp_path: Path) -> None:
    scenes = [str(ROOT / "scenes" / "maze.yaml")]
    random = ["tablei", "phase", "length"]
    manifest = family(str(tmp_path), [(20, 4, 8), (10, 2, 6)], seeds=4, scenes=scenes, families=random)
    assert {r["family"] for r in manifest} == {"tablei", "phase", "length", "crafted"}
    yices = solver_binary("yices-smt2")
    for row in manifest:
        path = tmp_path / row["path"]
        parts = Path(row["path"]).parts
        assert (
            parts[0] == "non-incremental"
            and parts[1] == row["logic"]
            and parts[2].endswith(f"-planc-{row['family']}")
        )
        text = path.read_text()
        assert check_benchmark(text) == [], row["path"]
        assert f"(set-info :status {row['status']})" in text
        if yices is not None:  # the file as the library would run it: the same answer
            out = subprocess.run([yices], input=text, capture_output=True, text=True).stdout.split()
            assert out == [row["status"]], row["path"]
    assert len({r["sha256"] for r in manifest}) == len(manifest)  # no formula twice
    phase = [r for r in manifest if r["family"] == "phase"]
    assert phase and {r["status"] for r in phase} == {"sat", "unsat"}
    for sat in (r for r in phase if r["status"] == "sat"):  # k is the fewest: k - 1 is unsat
        below = [
            r
            for r in phase
            if r["seed"] == sat["seed"] and r["W"] == sat["W"] and int(r["N"]) == int(sat["N"]) - 1
        ]
        assert below and below[0]["status"] == "unsat"
    lengths = [r for r in manifest if r["family"] == "length"]
    assert {r["logic"] for r in lengths} == {"QF_LIA", "QF_LRA"}  # over the integers and the reals
    with open(tmp_path / "manifest.csv", newline="") as f:
        assert list(csv.DictReader(f)) == manifest


def test_the_command_line(tmp_path: Path) -> None:
    done = planc("family", str(tmp_path / "f"), "--rows", "20:4:8", "--seeds", "2", "--families", "phase")
    assert done.returncode == 0 and done.stdout.startswith("family: "), done.stderr
    assert planc("family", str(tmp_path / "g"), "--families", "nope").returncode == 2


@pytest.mark.parametrize("scene", ["maze", "sealed-room"])
def test_crafted_statuses_match_the_grid(tmp_path: Path, scene: str) -> None:
    path = ROOT / "scenes" / f"{scene}.yaml"
    [row] = family(str(tmp_path), [], seeds=0, scenes=[str(path)])
    assert row["category"] == "crafted" and row["status"] == solve_grid(read_scene(str(path))).status


def test_the_incremental_family(tmp_path: Path) -> None:
    """The --minimize segments search as one script: sat down to the fewest segments k,
    unsat at k - 1, each check after its status; yices and z3 print exactly those."""
    from smtlib_planner.smt.check import check_incremental

    manifest = family(str(tmp_path), [(20, 4, 8)], seeds=4, families=["incremental"])
    assert manifest
    yices = solver_binary("yices-smt2")
    for row in manifest:
        assert Path(row["path"]).parts[0] == "incremental"
        text = (tmp_path / row["path"]).read_text()
        assert check_incremental(text) == []
        statuses = row["status"].split(",")
        assert statuses[-1] == "unsat" and set(statuses[:-1]) == {"sat"}
        if yices is not None:
            out = subprocess.run([yices, "--incremental"], input=text, capture_output=True, text=True).stdout
            assert out.split() == statuses
    assert check_incremental(text.replace("(set-info :status unsat)\n", "")) != []


def _without_times(manifest: list[dict[str, str]]) -> list[dict[str, str]]:
    return [{k: v for k, v in row.items() if not k.endswith("_s")} for row in manifest]


def test_an_interrupted_family_resumes_where_it_stopped(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import json

    from smtlib_planner.bench import family as module

    rows, families = [(20, 4, 8)], ["tablei", "phase"]
    whole = family(str(tmp_path / "whole"), rows, seeds=3, families=families)
    out = tmp_path / "cut"
    calls: list[str] = []
    real = module.write_one

    def counted(task: tuple[str, module.Instance, str, str, float]) -> tuple[str, dict[str, str] | None]:
        if len(calls) == 4 and "cut" not in calls:
            calls.append("cut")
            raise KeyboardInterrupt  # as ^C in the middle of the run
        calls.append(task[0])
        return real(task)

    monkeypatch.setattr(module, "write_one", counted)
    with pytest.raises(KeyboardInterrupt):
        family(str(out), rows, seeds=3, families=families)
    assert not (out / "manifest.csv").exists()
    record = [json.loads(line) for line in (out / module.PROGRESS).read_text().splitlines()[1:]]
    assert [entry["task"] for entry in record] == calls[:4]
    gone = record[0]  # a file lost since: made again
    (out / gone["row"]["path"]).unlink()
    with pytest.raises(UsageError, match="other options"):
        family(str(out), rows, seeds=2, families=families)
    resumed = family(str(out), rows, seeds=3, families=families)
    again = calls[5:]
    assert gone["task"] in again and set(again).isdisjoint(calls[1:4])
    assert len(again) == len(whole) - 3  # (no repeats or files left out in these rows)
    assert _without_times(resumed) == _without_times(whole)
    assert not (out / module.PROGRESS).exists()
    # --fresh ignores a record made with other options
    (out / module.PROGRESS).write_text('{"day": "20260101", "options": {}}\n')
    again = family(str(out), rows, seeds=3, families=families, fresh=True)
    assert _without_times(again) == _without_times(whole)


def test_the_maps_families(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """--maps: per problem N = k and k - 1, k from an independent fewest-turns search over
    the map's cells, in the shared and the stair encoding; each file held to the library's
    rules and answered as its status says."""
    from test_maps import MAPS, fewest_runs, free_cells, map_lines

    from smtlib_planner.bench import family as families
    from smtlib_planner.scene.maps import read_scen

    monkeypatch.setattr(families, "MAP_PROBLEMS", 3)
    path = MAPS / "maze-32-32-4.map"
    manifest = family(str(tmp_path), [], seeds=0, maps=[str(path)])
    assert {(r["family"], r["encoding"]) for r in manifest} == {("maps", "shared"), ("maps-stair", "stair")}
    problems = read_scen(str(MAPS / "maze-32-32-4-random-1.scen"))
    free = free_cells(map_lines(path))
    yices = solver_binary("yices-smt2")
    seen = set()
    for row in manifest:
        assert row["category"] == "industrial" and row["logic"] == "QF_IDL"
        index = int(row["name"].split("-p")[1].split("-N")[0])
        k = fewest_runs(free, problems[index].start, problems[index].goal)
        assert row["status"] == ("sat" if int(row["N"]) >= k else "unsat"), row
        assert int(row["N"]) in (k, k - 1)
        assert (row["map"], row["problem"], row["k"]) == ("maze-32-32-4", str(index), str(k))
        assert row["yices_s"] and row["z3_s"] and row["cvc5_s"] == ""  # cvc5 only after a time-out
        text = (tmp_path / row["path"]).read_text()
        assert check_benchmark(text) == [], row["path"]
        assert ("Encoding: stair" in text) == (row["encoding"] == "stair")
        if yices is not None:
            out = subprocess.run([yices], input=text, capture_output=True, text=True).stdout.split()
            assert out == [row["status"]], row["path"]
        seen.add((index, row["N"], row["encoding"]))
    assert len(seen) == len(manifest) == 3 * 2 * 2  # 3 problems, k and k - 1, two encodings


def test_a_map_without_its_problem_list_is_a_usage_error(tmp_path: Path) -> None:
    lone = tmp_path / "lone.map"
    lone.write_text((ROOT / "scenes" / "maps" / "maze-32-32-4.map").read_text())
    with pytest.raises(UsageError, match=r"lone\*\.scen"):
        family(str(tmp_path / "out"), [], seeds=0, maps=[str(lone)])


def test_bad_maps_on_the_command_line(tmp_path: Path) -> None:
    """A missing map, or one without its .scen: one line, exit 2, no output folder; and
    --encoding stair on a 3D scene with --solve: exit 2."""
    lone = tmp_path / "lone.map"
    lone.write_text((ROOT / "scenes" / "maps" / "maze-32-32-4.map").read_text())
    for bad in (str(tmp_path / "nosuch.map"), str(lone)):
        out = tmp_path / "out"
        done = planc("family", str(out), "--seeds", "0", "--maps", bad)
        assert done.returncode == 2 and done.stderr.strip().count("\n") == 0, done.stderr
        assert bad in done.stderr and not out.exists()
    solved = planc("--solve", "scenes/drone-building.yaml", "--encoding", "stair")
    assert solved.returncode == 2 and "planar" in solved.stderr and solved.stdout == ""


def test_a_blocked_draw_is_drawn_again_and_named_so() -> None:
    from smtlib_planner.bench.family import RESAMPLE, drawn
    from smtlib_planner.planner.path import blocked_reason
    from smtlib_planner.scene.generate import random_scene

    first = random_scene((160, 160, 160), 128, 14, 0)
    assert blocked_reason(first) is not None  # the first draw of this seed is blocked
    again = drawn(160, 128, 14, 0)
    assert again is not None and blocked_reason(again) is None
    assert again.name is not None and again.name.startswith("160x160x160-M128-seed0r")
    free = random_scene((40, 40, 40), 2, 6, 1)
    assert blocked_reason(free) is None and drawn(40, 2, 6, 1) == free  # a free first draw is kept
    assert RESAMPLE == 20


def test_the_summary_says_in_words_what_was_written() -> None:
    from smtlib_planner.cli.family import summary

    rows = [
        {"family": "phase", "logic": "QF_IDL", "status": "sat"},
        {"family": "phase", "logic": "QF_IDL", "status": "unsat"},
        {"family": "incremental", "logic": "QF_IDL", "status": "sat,sat,unsat"},
        {"family": "incremental", "logic": "QF_IDL", "status": "sat,unsat"},
    ]
    assert summary(rows) == [
        "incremental: 2 files of 2-3 checks each (QF_IDL)",
        "phase: 1 sat, 1 unsat (QF_IDL)",
    ]


def test_near_copies_are_told_apart() -> None:
    from smtlib_planner.bench.family import NEAR, near_copy
    from smtlib_planner.scene.model import Box, Scene

    wall = (Box((5, 0), (5, 8)),)
    a = Scene((20, 20), (1, 1), (15, 3), wall, 3)
    assert near_copy(a, 3, a._replace(start=(1 + NEAR, 1), goal=(15, 3 - NEAR)), 3)  # a planted pair
    assert near_copy(a, 3, a._replace(start=(15, 3), goal=(1, 1)), 3)  # the same trip backwards
    assert not near_copy(a, 3, a._replace(start=(2 + NEAR, 1)), 3)
    assert not near_copy(a, 3, a, 4)  # another k is another question
    empty = a._replace(obstacles=())
    assert near_copy(empty, 2, empty._replace(start=(19, 19), goal=(0, 0)), 2)  # an empty map: one per k


def test_map_problems_are_the_hardest_and_no_two_alike() -> None:
    from smtlib_planner.bench.family import MAP_PROBLEMS, map_instances, near_copy

    maze = str(ROOT / "scenes" / "maps" / "maze-32-32-4.map")
    scenes = [i.scene for i in map_instances([maze]) if i.family == "maps"]
    k_of: dict[str, int] = {}  # each problem comes at k (sat) and k - 1 (unsat)
    for scene in scenes:
        stem = (scene.name or "").rsplit("-N", 1)[0]
        k_of[stem] = max(k_of.get(stem, 0), scene.segments)
    assert len(k_of) == MAP_PROBLEMS and len(scenes) == 2 * MAP_PROBLEMS
    at_k = [s for s in scenes if s.segments == k_of[(s.name or "").rsplit("-N", 1)[0]]]
    for i, a in enumerate(at_k):
        assert not any(near_copy(a, a.segments, b, b.segments) for b in at_k[i + 1 :])
