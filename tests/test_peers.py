"""The peers: OMPL's RRTConnect (re-checked exactly here) and `planc bench peers`."""

from __future__ import annotations

import csv
import itertools
import subprocess
import sys
from pathlib import Path

import pytest

from smtlib_planner.experiments.ompl_peer import available, path_is_clear, plan, segment_hits_zone
from smtlib_planner.scene.generate import random_scene
from smtlib_planner.scene.model import Box, Scene
from smtlib_planner.smt.zones import zones

ROOT = Path(__file__).resolve().parent.parent
needs_ompl = pytest.mark.skipif(not available(), reason="the ompl extra is not installed")


def test_segment_against_an_open_box() -> None:
    lo, hi = (2.0, 2.0), (4.0, 4.0)
    assert segment_hits_zone((0.0, 3.0), (5.0, 3.0), lo, hi)  # straight through
    assert segment_hits_zone((3.0, 3.0), (3.0, 3.0), lo, hi)  # a point inside
    assert not segment_hits_zone((0.0, 2.0), (5.0, 2.0), lo, hi)  # along an edge: touching is allowed
    assert not segment_hits_zone((0.0, 4.0), (2.0, 6.0), lo, hi)  # through the corner only
    assert segment_hits_zone((0.0, 4.0), (2.1, 6.0), lo, hi) is False
    assert segment_hits_zone((1.0, 2.5), (3.0, 4.5), lo, hi)  # diagonal, in at (2.2, 3.7)
    assert not segment_hits_zone((1.0, 3.5), (2.5, 5.0), lo, hi)  # passes the corner outside
    assert not segment_hits_zone((0.0, 0.0), (1.0, 9.0), lo, hi)


def _inside_sampled(scene: Scene, path: list[tuple[float, ...]]) -> bool:
    """Dense sampling, written apart from the slab test: does any sample enter a zone?"""
    boxes = [([float(v) for v in lo], [float(v) for v in hi]) for lo, hi in zones(scene)]
    for p, q in itertools.pairwise(path):
        for j in range(2001):
            t = j / 2000
            x = [a + (b - a) * t for a, b in zip(p, q, strict=True)]
            if any(all(lo[k] < x[k] < hi[k] for k in range(len(x))) for lo, hi in boxes):
                return True
    return False


@needs_ompl
def test_rrtconnect_paths_are_rechecked_exactly() -> None:
    found = 0
    for seed in range(30):
        scene = random_scene((40, 40, 40), 8, 10, seed)
        answer = plan(scene, 0.3, seed=seed + 1)
        if not answer.found:
            continue
        found += 1
        assert answer.path is not None
        assert answer.valid == path_is_clear(scene, answer.path)
        if answer.valid:  # the exact check passed: no sample may enter a zone
            assert not _inside_sampled(scene, answer.path)
    assert found >= 5


@needs_ompl
def test_rrtconnect_finds_nothing_from_a_blocked_start() -> None:
    box = Box((4, 4), (6, 6))
    scene = Scene((10, 10), (5, 5), (9, 9), (box,), 4, 1, None, "int")
    answer = plan(scene, 0.2)
    assert not answer.found and answer.path is None


def test_bench_peers_writes_its_table(tmp_path: Path) -> None:
    argv = [sys.executable, "-m", "smtlib_planner", "bench", "peers", "--rows", "20:4:8", "--seeds", "4"]
    argv += ["--budget", "0.2", "--out", str(tmp_path)]
    done = subprocess.run(argv, capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "peers.csv") as f:
        (row,) = list(csv.DictReader(f))
    assert (row["W"], row["M"], row["N"], row["seeds"]) == ("20", "4", "8", "4")
    assert int(row["planc_reach"]) <= 4 and float(row["planc_time"]) > 0
    if available():
        assert int(row["ompl_found_reach"]) <= int(row["planc_reach"])
    assert "| 20 | 4 | 8 |" in (tmp_path / "peers.md").read_text()


def test_bench_peers_runs_the_solver_and_timeout_it_is_given(tmp_path: Path) -> None:
    """`--solver` and `--timeout` reach planc's solves (they were silently dropped)."""
    from helpers import planc

    log = tmp_path / "peers.log"
    done = planc("bench", "peers", "--rows", "20:4:8", "--seeds", "2", "--budget", "0.1", "--solver", "z3",
                 "--timeout", "30", "--quiet", "--out", str(tmp_path), "--ompl-log", str(log))  # fmt: skip
    assert done.returncode == 0, done.stderr
    text = log.read_text()
    assert "planc_z3" in text and "planc_yices" not in text
