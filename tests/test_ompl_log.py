"""planc's benchmark runs in OMPL's log format, read back by OMPL's own parser."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest

from smtlib_planner.experiments import ompl_peer
from smtlib_planner.experiments.ompl_log import STATUS, Run, write_log
from smtlib_planner.experiments.peers import peers
from smtlib_planner.experiments.sweeps import Sweep, run_sweep
from smtlib_planner.experiments.table1 import table1
from smtlib_planner.scene.paper import parse_rows

stats = pytest.importorskip("ompl._benchmark_statistics")


def database(tmp_path: Path, *logs: Path) -> sqlite3.Connection:
    db = tmp_path / "benchmark.db"
    stats.readBenchmarkLog(str(db), [str(log) for log in logs], False)
    return sqlite3.connect(db)


def per_planner(db: sqlite3.Connection) -> dict[tuple[str, str], list[tuple[int, int, int | None]]]:
    rows = db.execute(
        "SELECT e.name, p.name, r.status, r.solved, r.solution_segments FROM runs r "
        "JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id "
        "ORDER BY r.id"
    ).fetchall()
    out: dict[tuple[str, str], list[tuple[int, int, int | None]]] = {}
    for experiment, planner, status, solved, segments in rows:
        out.setdefault((experiment, planner), []).append((status, solved, segments))
    return out


def test_table1_runs_are_read_by_ompls_parser(tmp_path: Path) -> None:
    log = tmp_path / "table1.log"
    results = table1(parse_rows("10:2:6,20:4:8"), str(tmp_path), seeds=5, solver="yices", ompl_log=str(log))
    runs = per_planner(database(tmp_path, log))[("planc-table1", "planc_yices")]
    assert len(runs) == 10
    reachable = sum(int(r["reach_count"]) for r in results)
    assert sum(solved for _, solved, _ in runs) == reachable
    infeasible = STATUS.index("Infeasible")
    assert {status for status, solved, _ in runs if not solved} == {infeasible}  # proofs, not failures
    assert all(segments is not None and segments >= 1 for _, solved, segments in runs if solved)


def test_a_sweep_writes_a_log_too(tmp_path: Path) -> None:
    log = tmp_path / "sweep.log"
    sweep = Sweep("t-N", ((40, 4, 0),), "N", (2, 6), "test")
    run_sweep(sweep, str(tmp_path), solver="yices", seeds=3, ompl_log=str(log))
    assert len(per_planner(database(tmp_path, log))[("planc-t-N", "planc_yices")]) == 6


@pytest.mark.skipif(not ompl_peer.available(), reason="ompl is not installed")
def test_peers_put_ompls_planner_in_the_same_log(tmp_path: Path) -> None:
    log = tmp_path / "peers.log"
    peers(parse_rows("20:4:8"), str(tmp_path), seeds=4, budget=0.2, ompl_log=str(log))
    planners = per_planner(database(tmp_path, log))
    names = {planner for experiment, planner in planners if experiment == "planc-peers"}
    assert names == {"planc_yices", "grid", "geometric_RRTConnect"}
    assert all(len(runs) == 4 for runs in planners.values())
    planc, grid = planners[("planc-peers", "planc_yices")], planners[("planc-peers", "grid")]
    assert [s for s, _, _ in planc] == [s for s, _, _ in grid]  # the exact planners agree
    rrt = planners[("planc-peers", "geometric_RRTConnect")]
    assert STATUS.index("Infeasible") not in {s for s, _, _ in rrt}  # sampling proves nothing


def test_the_writer_keeps_to_one_word_names(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="one word"):
        write_log(
            str(tmp_path / "x.log"), "two words", {"p": [Run(0.1, 6)]}, setup="", time_limit=1, total_time=1
        )
