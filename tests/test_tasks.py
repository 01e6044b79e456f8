"""The task runner's worker pool: outcomes in task order, and a worker that dies loses
nothing that was reported (its tasks run again), or names the task it dies on."""

from __future__ import annotations

import os
import signal
from pathlib import Path

import pytest

from smtlib_planner.errors import SolverError
from smtlib_planner.tasks import run_tasks


def square(task: tuple[int, str]) -> int:
    """Task (n, marker): n squared; a worker given a marker path dies (SIGKILL, as the
    kernel's out-of-memory killer ends a process) the first time the file is missing, or
    every time when the path ends in 'always'."""
    n, marker = task
    if marker and (marker.endswith("always") or not os.path.exists(marker)):
        Path(marker).touch()
        os.kill(os.getpid(), signal.SIGKILL)
    if n < 0:
        raise ValueError(f"task {n}")
    return n * n


def test_outcomes_come_in_task_order() -> None:
    tasks = [(n, "") for n in range(23)]
    assert list(run_tasks(tasks, square, jobs=2, chunksize=3)) == [n * n for n in range(23)]


def test_a_worker_that_dies_loses_no_outcome(tmp_path: Path) -> None:
    marker = str(tmp_path / "died-once")
    tasks = [(n, marker if n == 9 else "") for n in range(30)]
    assert list(run_tasks(tasks, square, jobs=2, chunksize=4)) == [n * n for n in range(30)]
    assert os.path.exists(marker)  # the worker did die on task 9


def test_a_task_that_kills_every_worker_is_named(tmp_path: Path) -> None:
    tasks = [(n, str(tmp_path / "always") if n == 5 else "") for n in range(12)]
    seen = []
    with pytest.raises(SolverError, match=r"died twice running task 5 \(\(5, "):
        for outcome in run_tasks(tasks, square, jobs=2, chunksize=2):
            seen.append(outcome)
    assert seen == [n * n for n in range(5)]  # what came before it was reported


def test_an_error_in_a_task_reaches_the_caller() -> None:
    tasks = [(n, "") for n in (1, 2, -3, 4)]
    with pytest.raises(ValueError, match="task -3"):
        list(run_tasks(tasks, square, jobs=2, chunksize=1))


def test_progress_off_a_terminal_is_a_line_every_interval() -> None:
    import io

    from smtlib_planner.tasks import Progress

    now = [0.0]
    out = io.StringIO()  # not a terminal
    progress = Progress(10, every=30.0, stream=out, clock=lambda: now[0])
    for _ in range(10):
        now[0] += 10.0  # a scene every 10 s: a line every third scene, and at the end
        progress.update()
    progress.close()
    lines = out.getvalue().splitlines()
    assert lines[0] == "planc: 3/10 scenes, 0.1 per s, 70 s left"
    assert len(lines) == 4 and lines[-1] == "planc: 10/10 scenes, 0.1 per s, 0 s left"
    quiet = io.StringIO()
    muted = Progress(10, on=False, stream=quiet)
    muted.update()
    assert quiet.getvalue() == ""
