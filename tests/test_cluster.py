"""`--scheduler`: the benchmark's scenes on a dask.distributed cluster give the table a
local run gives (counts are exact; times are not compared)."""

from __future__ import annotations

import csv
import re
from pathlib import Path

import pytest

from smtlib_planner.bench.table1 import parse_rows, table1
from smtlib_planner.errors import UsageError

distributed = pytest.importorskip("distributed")


def _counts(folder: Path) -> list[tuple[str, ...]]:
    with open(folder / "table1.csv") as f:
        return [
            (r["W"], r["M"], r["N"], r["reach_count"], r["unreach_count"], r["presolved"])
            for r in csv.DictReader(f)
        ]


def test_table1_on_a_local_cluster_matches_a_local_run(tmp_path: Path) -> None:
    rows = parse_rows("20:4:8,40:16:10")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        table1(
            rows,
            str(tmp_path / "cluster"),
            seeds=12,
            solver="yices",
            timeout=60,
            scheduler=cluster.scheduler_address,
        )
    table1(rows, str(tmp_path / "local"), seeds=12, solver="yices", timeout=60)
    assert _counts(tmp_path / "cluster") == _counts(tmp_path / "local")
    assert sum(int(c[3]) for c in _counts(tmp_path / "local")) > 0


def test_an_unreachable_scheduler_is_a_usage_error(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr("smtlib_planner.bench.tasks.CONNECT_SECONDS", 2)
    with pytest.raises(UsageError, match=re.escape("--scheduler tcp://127.0.0.1:9: cannot connect")):
        table1(
            parse_rows("20:4:8"),
            str(tmp_path),
            seeds=2,
            solver="yices",
            timeout=60,
            scheduler="tcp://127.0.0.1:9",
        )
