"""One task runner for every command that runs many scenes (`planc family`, `planc bench`,
`planc selftest`).

`run_tasks(tasks, work)` calls `work(task)` for each task: here (in order), in `jobs`
worker processes (in order), or on a dask.distributed cluster (as they finish).  Each
local worker keeps its long-lived solver session across tasks (`warm_up` starts it).
`write_csv` writes a table whole, into an output folder's ledger when given one.
"""

from __future__ import annotations

import collections
import csv
import os
import sys
import time
from collections.abc import Callable, Generator, Iterator, Sequence
from typing import Any

from .errors import SolverError, UsageError
from .files import Ledger
from .planner.runner import run
from .scene.generate import random_scene
from .solvers.process import kill_all
from .solvers.registry import batch_solver


def warm_up(solver: str) -> None:
    """Start `solver`'s long-lived process (and import what an instance needs), once per
    worker before any instance is timed: a worker's first instance would otherwise pay
    for both (`benchmarks/costs.py`: a session's first script)."""
    run(random_scene((10, 10, 10), 2, 6, 0, clearance=1), batch_solver(solver), presolve=False)


class Progress:
    """How far a long run is, on stderr: a tqdm bar on a terminal; off one (a log, a CI
    job), a line every `every` seconds: done / total, the rate and the time left; nothing
    with `on` False (`--quiet`)."""

    def __init__(
        self, total: int, on: bool = True, every: float = 30.0, stream: Any = None, clock: Any = None
    ) -> None:
        clock = time.monotonic if clock is None else clock
        self.stream = sys.stderr if stream is None else stream
        self.total, self.done, self.every, self.clock = total, 0, every, clock
        self.started = self.last = clock()
        terminal = on and total > 0 and self.stream.isatty()
        self.lines = on and total > 0 and not terminal
        self.bar = None
        if terminal:
            from tqdm import tqdm

            self.bar = tqdm(total=total, unit="scene", file=self.stream)

    def update(self) -> None:
        self.done += 1
        if self.bar is not None:
            self.bar.update()
        elif self.lines and (self.clock() - self.last >= self.every or self.done == self.total):
            self.last = self.clock()
            spent = max(self.last - self.started, 1e-9)
            rate = self.done / spent
            left = (self.total - self.done) / rate if rate else 0.0
            print(
                f"planc: {self.done:,}/{self.total:,} scenes, {rate:.1f} per s, {_duration(left)} left",
                file=self.stream,
                flush=True,
            )

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _duration(seconds: float) -> str:
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


def run_tasks(
    tasks: Sequence[Any],
    work: Callable[[Any], Any],
    *,
    jobs: int = 1,
    scheduler: str | None = None,
    solver: str | None = None,
    chunksize: int = 4,
    progress: bool = True,
) -> Iterator[Any]:
    """`work(task)` for every task: here, in `jobs` worker processes (in order), or on the
    dask.distributed cluster at `scheduler` (as they finish).  With `solver`, each local
    worker is warmed up first (`warm_up`).  How far it is on stderr (`Progress`) unless
    `progress` is False."""
    if solver is not None and scheduler is None and tasks and jobs <= 1:
        warm_up(solver)
    bar = Progress(len(tasks), progress)
    if scheduler is not None:
        outcomes = _on_cluster(tasks, work, scheduler)
    elif jobs <= 1:
        outcomes = map(work, tasks)
    else:
        outcomes = _in_pool(tasks, work, jobs, solver, chunksize)
    for outcome in outcomes:
        yield outcome
        bar.update()
    bar.close()


def _in_pool(
    tasks: Sequence[Any], work: Callable[[Any], Any], jobs: int, solver: str | None, chunksize: int
) -> Iterator[Any]:
    """The outcomes in task order, from `jobs` worker processes (`_completed`)."""
    chunks = [range(i, min(i + chunksize, len(tasks))) for i in range(0, len(tasks), chunksize)]
    waiting: dict[int, Any] = {}
    following = 0
    for index, outcome in _completed(tasks, work, jobs, solver, chunks):
        waiting[index] = outcome
        while following in waiting:
            yield waiting.pop(following)
            following += 1


def _completed(
    tasks: Sequence[Any], work: Callable[[Any], Any], jobs: int, solver: str | None, chunks: list[range]
) -> Iterator[tuple[int, Any]]:
    """(index, outcome) of every task as they finish.  A worker that dies (killed, out of
    memory, a crash inside a solver library) loses no outcome already reported: the chunks
    in flight when it died are run again one task at a time on a single new worker, so
    the task it dies on a second time is known, and is an error naming it; then the rest
    goes on in a new pool."""
    todo = collections.deque(chunks)
    while todo:
        suspects = yield from _round(tasks, work, jobs, solver, todo, window=2 * jobs)
        singles = collections.deque(range(i, i + 1) for chunk in suspects for i in chunk)
        again = yield from _round(tasks, work, 1, solver, singles, window=1)
        if again:
            index = again[0].start
            raise SolverError(f"a worker process died twice running task {index} ({tasks[index]!r})")


def _round(
    tasks: Sequence[Any],
    work: Callable[[Any], Any],
    jobs: int,
    solver: str | None,
    todo: collections.deque[range],
    window: int,
) -> Generator[tuple[int, Any], None, list[range]]:
    """Run chunks from `todo` on a new pool of `jobs` workers, at most `window` of them in
    flight (so few are suspects when a worker dies) until `todo` is empty (returns []) or
    a worker died (returns the chunks in flight that did not finish)."""
    if not todo:
        return []
    import multiprocessing
    from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
    from concurrent.futures.process import BrokenProcessPool

    context = multiprocessing.get_context("spawn")
    pool = ProcessPoolExecutor(jobs, mp_context=context, initializer=worker_setup, initargs=(solver,))
    flying: dict[Future[list[Any]], range] = {}
    try:
        while todo or flying:
            while todo and len(flying) < window:
                chunk = todo.popleft()
                flying[pool.submit(_run_chunk, work, [tasks[i] for i in chunk])] = chunk
            finished, _ = wait(flying, return_when=FIRST_COMPLETED)
            for future in sorted(finished, key=lambda f: flying[f].start):
                try:
                    outcomes = future.result()
                except BrokenProcessPool:
                    pool.shutdown(wait=True)  # every future in flight is settled now
                    return (yield from _settle(flying))
                yield from zip(flying.pop(future), outcomes, strict=True)
    except BaseException:
        _terminate(pool)
        raise
    finally:
        # Done: the workers leave by themselves (their atexit ends their solver sessions).
        pool.shutdown(wait=True)
    return []


def _settle(flying: dict[Any, range]) -> Generator[tuple[int, Any], None, list[range]]:
    """After a worker died: the outcomes of the chunks that finished, and the others."""
    lost = []
    for future, chunk in sorted(flying.items(), key=lambda item: item[1].start):
        if future.exception() is None:
            yield from zip(chunk, future.result(), strict=True)
        else:
            lost.append(chunk)
    return lost


def _run_chunk(work: Callable[[Any], Any], chunk: list[Any]) -> list[Any]:
    return [work(task) for task in chunk]


def _terminate(pool: Any) -> None:
    """End the workers now (an error or an interrupt): SIGTERM, which their handler turns
    into the end of their solvers' process groups.  Python 3.11's executor has no public
    way to do it (3.14 adds `terminate_workers`)."""
    terminate = getattr(pool, "terminate_workers", None)
    if terminate is not None:
        terminate()
        return
    for process in list((getattr(pool, "_processes", None) or {}).values()):
        process.terminate()


def worker_setup(solver: str | None) -> None:
    """A worker process's start: SIGTERM (the pool's end) ends its solvers' process groups
    too, which would otherwise outlive it; then `warm_up`."""
    import signal

    def end(signum: int, frame: Any) -> None:
        kill_all()  # no wait here: the signal may have come in the middle of one
        os._exit(128 + signum)

    signal.signal(signal.SIGTERM, end)
    if solver is not None:
        warm_up(solver)


CONNECT_SECONDS = 30  # to reach a --scheduler before giving up


def _on_cluster(tasks: Sequence[Any], work: Callable[[Any], Any], scheduler: str) -> Iterator[Any]:
    """The tasks on a dask.distributed cluster (its workers need planc installed)."""
    try:
        from distributed import Client, KilledWorker, as_completed
    except ImportError:
        raise UsageError("--scheduler needs dask.distributed: pip install 'planc[dask]'") from None
    try:
        client = Client(scheduler, timeout=CONNECT_SECONDS)  # type: ignore[no-untyped-call]
    except (OSError, TimeoutError, ValueError) as exc:
        raise UsageError(f"--scheduler {scheduler}: cannot connect: {exc}") from None
    with client:
        futures = client.map(work, list(tasks), pure=False)
        index = {future.key: i for i, future in enumerate(futures)}
        for future in as_completed(futures):  # type: ignore[no-untyped-call]
            try:
                yield future.result()
            except KilledWorker:  # the scheduler reran it on other workers: they died too
                i = index[future.key]
                raise SolverError(f"workers died running task {i} ({tasks[i]!r})") from None


def write_csv(
    path: str, rows: list[dict[str, str]], columns: list[str], ledger: Ledger | None = None
) -> None:
    """Write through a temporary file, so an interrupted run leaves the last good table;
    with `ledger`, a file planc writes into an output folder (never over a user's own)."""
    from .files import folder_output, output

    stream = folder_output(ledger, os.path.basename(path), newline="") if ledger else output(path, newline="")
    with stream as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)
