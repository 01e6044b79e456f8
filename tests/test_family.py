"""`planc family`: benchmark files in the library's layout, each status checked again."""

from __future__ import annotations

import csv
import itertools
import subprocess
from pathlib import Path

import pytest
from helpers import planc, solver_binary

from smtlib_planner.errors import UsageError
from smtlib_planner.family.build import family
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
        checks = [r for r in manifest if r["path"] == row["path"]]  # a row per check, in order
        assert [int(r["check"]) for r in checks] == list(range(1, len(checks) + 1))
        assert [int(r["N"]) for r in checks] == list(range(int(checks[0]["N"]), int(checks[-1]["N"]) - 1, -1))
        statuses = [r["status"] for r in checks]
        assert statuses[-1] == "unsat" and set(statuses[:-1]) == {"sat"}
        assert int(checks[-2]["N"]) == int(row["k"]) == int(checks[-1]["N"]) + 1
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

    from smtlib_planner.family import build as module

    rows, families = [(20, 4, 8)], ["tablei", "phase"]
    whole = family(str(tmp_path / "whole"), rows, seeds=3, families=families)
    out = tmp_path / "cut"
    calls: list[str] = []
    real = module.write_one

    def counted(task: module.Task) -> tuple[str, list[dict[str, str]] | None]:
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
    (out / gone["rows"][0]["path"]).unlink()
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

    from smtlib_planner.family import build as families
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
    from smtlib_planner.family.build import RESAMPLE, drawn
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

    def row(family: str, path: str, status: str, check: str = "") -> dict[str, str]:
        return {"family": family, "logic": "QF_IDL", "path": path, "status": status, "check": check}

    rows = [row("phase", "a", "sat"), row("phase", "b", "unsat")]
    rows += [row("incremental", "c", s, str(i)) for i, s in enumerate(("sat", "sat", "unsat"), 1)]
    rows += [row("incremental", "d", s, str(i)) for i, s in enumerate(("sat", "unsat"), 1)]
    assert summary(rows) == [
        "incremental: 2 files of 5 checks: 3 sat, 2 unsat (QF_IDL)",
        "phase: 1 sat, 1 unsat (QF_IDL)",
    ]


def test_map_problems_are_the_hardest_and_no_two_alike() -> None:
    from smtlib_planner.family.build import MAP_PROBLEMS, map_instances

    maze = str(ROOT / "scenes" / "maps" / "maze-32-32-4.map")
    scenes = [i.scene for i in map_instances([maze]) if i.family == "maps"]
    k_of: dict[str, int] = {}  # each problem comes at k (sat) and k - 1 (unsat)
    for scene in scenes:
        stem = (scene.name or "").rsplit("-N", 1)[0]
        k_of[stem] = max(k_of.get(stem, 0), scene.segments)
    assert len(k_of) == MAP_PROBLEMS and len(scenes) == 2 * MAP_PROBLEMS
    kept = sorted(k_of.values())
    assert all(b - a >= 2 for a, b in itertools.pairwise(kept)), kept  # no N twice: near-copies
    # the largest k among the candidates, by an independent fewest-turns search over the cells
    from test_maps import MAPS, fewest_runs, free_cells, map_lines

    from smtlib_planner.family.build import CANDIDATES
    from smtlib_planner.scene.maps import read_scen

    problems = read_scen(str(MAPS / "maze-32-32-4-random-1.scen"))
    free = free_cells(map_lines(MAPS / "maze-32-32-4.map"))
    step = max(1, len(problems) // CANDIDATES)
    ks = {fewest_runs(free, problems[i].start, problems[i].goal) for i in range(len(problems) - 1, -1, -step)}
    assert max(k_of.values()) == max(ks)  # the hardest of them first


def _text(scene: object, **changes: object) -> str:
    from smtlib_planner import api

    return api.compile_scene(scene._replace(**changes), benchmark=True, status="unknown")  # type: ignore[attr-defined]


def test_near_copies_are_found_by_their_formulas() -> None:
    """Two problems of one map at one N differ in the lines fixing start and goal: a
    near-copy (the issue's planted pair, `p249-N6` and `p499-N6`); another N, or another
    scene of random boxes, is not."""
    from smtlib_planner.family import nearcopy
    from smtlib_planner.scene.generate import random_scene
    from smtlib_planner.scene.load import read_scene

    maze = read_scene(str(ROOT / "scenes" / "maze-32-32-4-1.yaml"))
    a = nearcopy.profile(_text(maze))
    moved = nearcopy.profile(_text(maze, start=(29, 21), goal=(6, 3)))
    assert 0 < nearcopy.differ(a, moved) <= nearcopy.NEAR_LINES and nearcopy.near(a, moved)
    assert not nearcopy.near(a, nearcopy.profile(_text(maze, segments=12)))
    r0, r1 = (random_scene((40, 40, 40), 16, 10, seed) for seed in (0, 1))
    assert not nearcopy.near(nearcopy.profile(_text(r0)), nearcopy.profile(_text(r1)))
    files = [("a", "QF_IDL", a), ("b", "QF_IDL", moved), ("c", "QF_LIA", moved)]
    assert nearcopy.groups(files) == [["a", "b"]]  # one logic only; the first is the one kept


def test_the_curated_selection_keeps_every_hard_pair_and_each_logic() -> None:
    from smtlib_planner.family.curated import BUCKETS, EASY_PER_HARD, bucket, ladder, select

    assert [bucket(t) for t in (0.2, 1.0, 9.9, 10.0, 59.0, 60.0, 601.0)] == [0, 1, 1, 2, 2, 3, 3]
    assert len(BUCKETS) == 4
    pairs = [("h1", "maps", "QF_IDL", [12.0, 30.0]), ("h2", "boxes3d", "QF_IDL", [5.0, 70.0])]
    pairs += [(f"m{i}", "maps" if i % 2 else "cave", "QF_IDL", [2.0, 3.0]) for i in range(6)]
    pairs += [(f"e{i}", "maps", "QF_IDL", [0.1, 0.2]) for i in range(6)]
    pairs += [("lia", "maps-length", "QF_LIA", [0.01, 0.02])]
    kept, notes = select(pairs)
    assert {"h1", "h2", "lia"} <= kept  # every hard pair, and QF_LIA though it is easy
    medium = [k for k in kept if k.startswith("m")]
    easy = [k for k in kept if k.startswith("e")]
    assert 2 * len(medium) <= EASY_PER_HARD[1] * 4 and 2 * len(easy) <= EASY_PER_HARD[0] * 4
    assert {"m0", "m1"} <= kept  # round-robin: both families of the medium bucket
    assert any("left out" in n for n in notes) and any("QF_LIA kept" in n for n in notes)
    scenes = [(k, f"s{k}") for k in (9, 9, 8, 7, 5, 4, 3, 2)]
    assert [k for k, _ in ladder(scenes, 3)] == [9, 5, 3]  # spread, k 2 apart (N = k, k - 1 once each)
    assert [k for k, _ in ladder(scenes, 4)] == [9, 7, 5, 3]
    assert [k for k, _ in ladder(scenes, 1)] == [9]


def test_a_status_needs_two_methods_and_no_dissent() -> None:
    from smtlib_planner.errors import SolverError
    from smtlib_planner.family.measure import verdict

    assert verdict({"yices": "sat", "z3": "timeout", "cvc5": "sat"}) == ("sat", "")
    status, why = verdict({"yices": "unsat", "z3": "timeout", "cvc5": "error"})
    assert status == "unknown" and "z3 timeout" in why
    with pytest.raises(SolverError, match="disagree"):
        verdict({"yices": "sat", "z3": "unsat", "grid": "sat"})


def test_one_set_folder_with_a_folder_per_family_and_the_people(tmp_path: Path) -> None:
    manifest = family(
        str(tmp_path), [(20, 4, 8)], seeds=2, families=["phase", "incremental"],
        set_name="<day>-motionplanning-tester", people="A. Tester",
    )  # fmt: skip
    assert manifest
    for row in manifest:
        _, logic, set_name, folder, _ = Path(row["path"]).parts
        assert set_name.endswith("-motionplanning-tester") and set_name[:8].isdigit()
        assert folder == row["family"] and logic == row["logic"]
        assert "Generated by: A. Tester\n" in (tmp_path / row["path"]).read_text()[:2000]
    bad = planc("family", str(tmp_path / "x"), "--set", "my set", "--rows", "20:4:8")
    assert bad.returncode == 2 and "--set" in bad.stderr and not (tmp_path / "x").exists()


def test_the_curated_family_small(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The curated family on a few small maps: pairs whole (sat at k, unsat below), every
    file measured and its status agreed, each logic there, no near-copies, no empty folder."""
    import json

    from smtlib_planner.family import curated, nearcopy

    monkeypatch.setattr(curated, "MAPS", (("maze", 64, 3, 30), ("rooms", 96, 0, 30)))
    monkeypatch.setattr(curated, "BUNDLED", ("maze-32-32-4",))
    monkeypatch.setattr(curated, "REAL", {("rooms", 96, 0): (1,)})
    monkeypatch.setattr(curated, "LENGTH", {("maze", 64, 3): (0,)})
    monkeypatch.setattr(curated, "BOXES", ((200, 60, 0),))
    monkeypatch.setattr(curated, "TABLE1", ((20, 4, 8),))
    monkeypatch.setattr(curated, "INCREMENTAL", (("maze-32-32-4", 0, 0),))
    monkeypatch.setattr(curated, "LADDER", 2)
    notes: list[str] = []
    manifest = family(str(tmp_path), [], curated=True, timeout=30, report=notes)
    logics = {(Path(r["path"]).parts[0], r["logic"]) for r in manifest}
    assert {l for k, l in logics if k == "non-incremental"} == {"QF_IDL", "QF_RDL", "QF_LIA", "QF_LRA"}
    assert ("incremental", "QF_IDL") in logics
    files = [r for r in manifest if not r["check"]]
    for row in files:
        head = (tmp_path / row["path"]).read_text()[:3000]
        assert "CPU seconds on this file as it is: yices " in head and row["status"] in ("sat", "unsat")
        assert all(row[c] for c in ("yices_s", "z3_s", "cvc5_s"))
        assert check_benchmark((tmp_path / row["path"]).read_text()) == []
    for sat in (r for r in files if r["status"] == "sat"):
        same = ("map", "problem", "family", "logic")
        twin = [r for r in files if all(r[c] == sat[c] for c in same) and r["status"] == "unsat"]
        assert len(twin) == 1, sat["name"]
    profiles = [(r["path"], r["logic"], nearcopy.profile((tmp_path / r["path"]).read_text())) for r in files]
    twins = {(r["family"], r["map"], r["problem"]) for r in files}
    groups = nearcopy.groups(profiles)
    by_path = {r["path"]: (r["family"], r["map"], r["problem"]) for r in files}
    assert all(len({by_path[p] for p in g}) == 1 for g in groups)  # only a pair's own twins (L*, L* - 1)
    assert len(twins) < len(files)
    assert any("left out" in n for n in notes)
    empty = [d for d in tmp_path.rglob("*") if d.is_dir() and not any(d.iterdir())]
    assert empty == []
    assert json.loads((tmp_path / "family-options.json").read_text())["options"]["curated"] is True


@pytest.mark.parametrize(
    ("argv", "curated", "timeout"),
    [
        ([], True, 600.0),  # no selection option: the curated family, an ample limit
        (["--jobs", "2", "--status-timeout", "90"], True, 90.0),
        (["--seeds", "2"], False, 60.0),
        (["--maps", "m.map", "--timeout", "30"], False, 30.0),  # --timeout: the old name
        (["--families", "phase"], False, 60.0),
    ],
)
def test_the_command_line_picks_the_curated_family(
    argv: list[str], curated: bool, timeout: float, monkeypatch: pytest.MonkeyPatch
) -> None:
    import argparse

    from smtlib_planner.cli import family as cli
    from smtlib_planner.family import build as module

    seen: dict[str, object] = {}

    def fake(out: str, rows: object, **kwargs: object) -> list[dict[str, str]]:
        seen.update(kwargs)
        return []

    monkeypatch.setattr(module, "family", fake)
    parser = argparse.ArgumentParser()
    cli.add_arguments(parser)
    assert cli.run(parser.parse_args(["out", *argv])) == 0
    assert seen["curated"] is curated and seen["timeout"] == timeout


def test_the_robots_family(tmp_path: Path) -> None:
    """Joint problems at their least makespan (sat) and one below it (unsat), in QF_LIA
    and QF_LRA: each file carries its bound, passes the library's checks and gets the
    status it says from yices as the library would run it; and from planc's own plan."""
    manifest = family(str(tmp_path), [], seeds=1, families=["robots"])
    assert {r["logic"] for r in manifest} == {"QF_LIA", "QF_LRA"}
    yices = solver_binary("yices-smt2")
    bounds: dict[str, dict[str, str]] = {}
    for row in manifest:
        text = (tmp_path / row["path"]).read_text()
        assert check_benchmark(text) == [], row["path"]
        assert "Robots: " in text and "max_makespan" in text
        if yices is not None:
            out = subprocess.run([yices], input=text, capture_output=True, text=True).stdout.split()
            assert out == [row["status"]], row["path"]
        base, bound = row["name"].removesuffix("-real").rsplit("-T", 1)
        bounds.setdefault(base + row["logic"], {})[bound] = row["status"]
    assert len(bounds) >= 4
    for statuses in bounds.values():  # at M sat, at M - 1 unsat
        (low, below), (high, above) = sorted(statuses.items(), key=lambda kv: int(kv[0]))
        assert int(high) == int(low) + 1 and (below, above) == ("unsat", "sat")
