"""`--scheduler`: the benchmark's scenes on a dask.distributed cluster give the table a
local run gives (counts are exact; times are not compared)."""

from __future__ import annotations

import csv
import re
from pathlib import Path

import pytest

from smtlib_planner.errors import UsageError
from smtlib_planner.experiments.table1 import table1
from smtlib_planner.scene.paper import parse_rows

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
    monkeypatch.setattr("smtlib_planner.tasks.CONNECT_SECONDS", 2)
    with pytest.raises(UsageError, match=re.escape("--scheduler tcp://127.0.0.1:9: cannot connect")):
        table1(
            parse_rows("20:4:8"),
            str(tmp_path),
            seeds=2,
            solver="yices",
            timeout=60,
            scheduler="tcp://127.0.0.1:9",
        )


def test_selftest_and_family_on_a_local_cluster_match_local_runs(tmp_path: Path) -> None:
    """The one task runner: the same scenes give the same counts and files either way."""
    from smtlib_planner.experiments.selftest import selftest
    from smtlib_planner.family.build import family

    def files(manifest: list[dict[str, str]]) -> list[tuple[str, str, str]]:
        return [(r["path"], r["status"], r["sha256"]) for r in manifest]

    local_counts, local_written = selftest(60, str(tmp_path / "local"), seed=7, progress=False, jobs=2)
    local_family = files(family(str(tmp_path / "family-local"), [(20, 4, 8)], seeds=3, jobs=2))
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        address = cluster.scheduler_address
        counts, written = selftest(60, str(tmp_path / "cluster"), seed=7, progress=False, scheduler=address)
        on_cluster = files(family(str(tmp_path / "family-cluster"), [(20, 4, 8)], seeds=3, scheduler=address))
    assert counts == local_counts and sum(counts.values()) == 60 and counts["disagree"] == 0
    assert [Path(p).name for p in written] == [Path(p).name for p in local_written] == []
    assert on_cluster == local_family and on_cluster
