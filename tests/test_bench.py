from __future__ import annotations

import csv
from pathlib import Path

import pytest
from helpers import planc

from smtlib_planner.errors import SolverError, UsageError
from smtlib_planner.experiments import instances as tasks
from smtlib_planner.experiments import table1 as bench
from smtlib_planner.experiments.instances import Solved, Spec, Task
from smtlib_planner.scene import paper

CONTRACT_COLUMNS = [
    "W",
    "L",
    "H",
    "M",
    "N",
    "reach_count",
    "reach_time",
    "unreach_count",
    "unreach_time",
    "total_count",
    "total_time",
]


def test_paper_table_is_complete() -> None:
    assert len(paper.PAPER) == 42
    assert all(r[3] + r[5] == r[7] == 100 for r in paper.PAPER)  # reach + unreach = 100 seeds


def test_parse_rows() -> None:
    assert paper.parse_rows("10:2:6,640:512:18") == [(10, 2, 6), (640, 512, 18)]
    assert len(paper.parse_rows(None)) == 42
    with pytest.raises(UsageError, match="is not W:M:N"):
        paper.parse_rows("10:2")


def test_table1_writes_csv_and_markdown_and_resumes(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    rows = [(10, 2, 6), (20, 4, 8)]
    results = bench.table1(rows, str(tmp_path), seeds=4, solver="yices", jobs=1, timeout=60)
    with open(tmp_path / "table1.csv", newline="") as f:
        written = list(csv.DictReader(f))
    assert [r["W"] for r in written] == ["10", "20"] and written == results
    assert list(written[0])[:11] == CONTRACT_COLUMNS
    for r in written:
        assert int(r["reach_count"]) + int(r["unreach_count"]) == int(r["total_count"]) == 4
        assert int(r["presolved"]) <= int(r["total_count"])
    line = bench.summary(written)
    assert line.startswith("2 rows of the paper's: end to end ") and "solver only" in line
    md = (tmp_path / "table1.md").read_text()
    assert "| 10 | 2 | 6 |" in md and "(70%)" in md

    calls = []
    monkeypatch.setattr(
        tasks, "instance", lambda task: calls.append(task) or Solved((10, 2, 6), task.seed, "sat", 0.0, False)
    )
    again = bench.table1(rows, str(tmp_path), seeds=4, solver="yices", jobs=1, timeout=60)
    assert calls == [] and again == results  # finished rows are skipped


def test_counts_follow_the_grid_planner() -> None:
    """Reachability in the table is what the exact planner says for the same scenes."""
    from smtlib_planner.scene.generate import random_scene
    from smtlib_planner.solvers.grid import solve_grid

    outcomes = [tasks.instance(Task((20, 4, 8), Spec(20, 4, 8), seed, "yices", 60)) for seed in range(6)]
    expected = [solve_grid(random_scene((20, 20, 20), 4, 8, seed)).status for seed in range(6)]
    assert [o.status for o in outcomes] == expected


def test_measure_times_presolved_instances_again_and_checks_their_answers(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Pass 2 solves exactly the presolved instances, solver only; answers must agree."""
    todo = [Task((20, 2, 6), Spec(20, 2, 6), seed, "yices", 60) for seed in range(12)]
    [(key, outcomes)] = list(tasks.measure(todo, jobs=1))
    assert key == (20, 2, 6) and len(outcomes) == 12
    presolved = [o for o in outcomes if o.presolved]
    assert presolved and all(o.full is not None and o.full > 0 for o in presolved)
    assert all(o.full is None for o in outcomes if not o.presolved)
    monkeypatch.setattr(tasks, "solver_only", lambda task: Solved(task.key, task.seed, "unknown", 0.0, False))
    with pytest.raises(SolverError, match=r"presolve (sat|unsat), solver unknown"):
        list(tasks.measure(todo, jobs=1))


@pytest.mark.parametrize("given", ["abc", "0,1", "0.1,60"])
def test_bad_motions_of_se3_peers_are_a_usage_error_before_any_work(tmp_path: Path, given: str) -> None:
    out = tmp_path / "out"
    done = planc("bench", "peers", str(tmp_path / "p.cfg"), "--motions", given, "--out", str(out))
    assert done.returncode == 2 and "--motions" in done.stderr and not out.exists()
