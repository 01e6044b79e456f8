"""A solver process kept for many scripts: no process start per scene.

Each exchange streams a script into the solver, then `(echo "planc-K")` and `(reset)`;
the answer is everything the solver printed before the line `planc-K`.  The echo
marks the end of one answer without guessing from its shape, and `(reset)` leaves the
solver as new for the next script.  A solver that errs, dies or runs past the deadline
is killed and started afresh for the next exchange: a session never carries doubt
from one script into the next.
"""

from __future__ import annotations

import atexit
import collections
import contextlib
import os
import queue
import re
import subprocess
import threading
from collections.abc import Callable
from typing import IO, NoReturn

from .errors import SolverError
from .solvers import Answer, Job, find_command, parse_answer, start_solver

Produce = Callable[[Callable[[str], object]], None]
# assertions per write, each write flushed: the solver starts parsing while planc is
# still printing; 16 assertions a flush beat 512 by 8-22% end to end, small rows to large
# (measured side by side, 2026-12-12), and a flush per write beats one per 4 kB by 0-9%
# even on small scripts (`benchmarks/flush.txt`)
FLUSH_EVERY = 16
# the line that each script's (echo "planc-K") prints, quoted by some solvers
_MARK = re.compile(r'(?m)^"?(planc-\d+)"?\r?$')


class PipeSession:
    """One long-lived solver process on a pipe."""

    def __init__(self, name: str, argv: list[str]) -> None:
        self.name = name
        self.argv = argv
        self.proc: subprocess.Popen[str] | None = None
        self.chunks: queue.Queue[str | None] = queue.Queue()
        self.err: collections.deque[str] = collections.deque(maxlen=20)
        self.count = 0

    def _start(self) -> subprocess.Popen[str]:
        proc = start_solver(self.name, self.argv, bufsize=1 << 16)
        self.chunks = queue.Queue()
        self.err.clear()
        threading.Thread(target=_chunks, args=(proc.stdout, self.chunks), daemon=True).start()
        threading.Thread(target=_tail, args=(proc.stderr, self.err), daemon=True).start()
        self.proc = proc
        return proc

    def close(self) -> None:
        """Stop the process (if any) and reap it."""
        proc, self.proc = self.proc, None
        if proc is not None:
            with contextlib.suppress(OSError):
                proc.kill()
            proc.wait()
            if proc.stdin is not None:
                with contextlib.suppress(OSError):
                    proc.stdin.close()
            # stdout and stderr are closed by their reader threads at end of file: closing
            # them here could free a descriptor that a reader is still reading

    def exchange(self, produce: Produce, timeout: float | None, reset: bool = True) -> str:
        """Send one script; return what the solver printed for it.  With `reset=False`
        the solver keeps its assertions (incremental use: the caller closes it)."""
        proc = self.proc if self.proc is not None and self.proc.poll() is None else self._start()
        self.count += 1
        mark = f"planc-{self.count}"
        expired = threading.Event()

        def expire() -> None:
            expired.set()
            with contextlib.suppress(OSError):
                proc.kill()

        timer = threading.Timer(timeout, expire) if timeout is not None else None
        if timer is not None:
            timer.start()
        try:
            _send(proc, produce, f'\n(echo "{mark}")\n' + ("(reset)\n" if reset else ""))
            text, ended = self._until(mark)
        except BaseException:
            self.close()
            raise
        finally:
            if timer is not None:
                timer.cancel()
        if expired.is_set():
            self.close()
            raise SolverError(f"solver {self.name} timed out after {timeout:g} s")
        if ended:
            self._died(proc, text)
        return text

    def _until(self, mark: str) -> tuple[str, bool]:
        """What the solver prints up to the line its echo of `mark` prints (quoted by some
        solvers), and whether it closed its output first."""
        seen = ""
        while (chunk := self.chunks.get()) is not None:
            seen += chunk
            for found in _MARK.finditer(seen):
                if found.group(1) == mark:
                    return seen[: found.start()], False  # after it: the reply to (reset), if any
        return seen, True

    def _died(self, proc: subprocess.Popen[str], text: str) -> NoReturn:
        """The solver ended before the mark: say how, from what it printed."""
        returncode = proc.wait()
        err = "".join(self.err)
        self.close()
        if not text.strip():
            code = f"signal {-returncode}" if returncode < 0 else f"exit code {returncode}"
            raise SolverError(f"solver {self.name} ended without answering ({code}){_last(err)}")
        parse_answer(self.name, text, err, returncode if returncode < 0 else 0, [])
        raise SolverError(f"solver {self.name} ended before its answer was complete{_last(err)}")


def _send(proc: subprocess.Popen[str], produce: Produce, ending: str) -> None:
    """The script, each piece flushed at once (the solver parses as planc prints), then
    `ending`.  A solver that stops reading is not an error here: its output says why."""
    stdin = proc.stdin
    assert stdin is not None

    def write(text: str) -> None:
        stdin.write(text)
        stdin.flush()

    try:
        produce(write)
        write(ending)
    except OSError:
        pass


def _chunks(stream: IO[str], sink: queue.Queue[str | None]) -> None:
    """What the solver prints, as it arrives; None once it has closed its output."""
    fd = stream.fileno()
    try:
        while data := os.read(fd, 1 << 16):
            sink.put(data.decode("utf-8", errors="replace"))
    finally:
        sink.put(None)
        stream.close()


def _tail(stream: IO[str], sink: collections.deque[str]) -> None:
    with stream:
        for line in stream:
            sink.append(line)


def _last(text: str) -> str:
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    return f": {lines[-1][:200]}" if lines else ""


_SESSIONS: dict[tuple[str, ...], PipeSession] = {}
_SESSIONS_LOCK = threading.Lock()


def session(name: str, argv: list[str]) -> PipeSession:
    """The process's one session for `argv` (one per worker process of a benchmark)."""
    with _SESSIONS_LOCK:
        key = tuple(argv)
        if key not in _SESSIONS:
            _SESSIONS[key] = PipeSession(name, argv)
        return _SESSIONS[key]


@atexit.register
def close_all() -> None:
    for s in list(_SESSIONS.values()):
        s.close()


class SessionSolver:
    """An adapter that answers each job through the shared session of its binary."""

    def __init__(self, name: str, argv: list[str], preamble: str = "") -> None:
        self.name = name
        self.argv = argv
        self.preamble = preamble  # sent before each script, e.g. to silence `success`

    def available(self) -> bool:
        return find_command(self.argv[0]) is not None

    def prepare(self, job: Job) -> None:
        """Nothing: the formula is encoded and printed while it streams to the solver."""

    def discard(self) -> None:
        """Stop the process: its last answer failed a check, so it is not trusted again."""
        session(self.name, self.argv).close()

    def check(self, job: Job, timeout: float | None) -> Answer:
        pipe = session(self.name, self.argv)

        def produce(write: Callable[[str], object]) -> None:
            write(self.preamble)
            job.write_script(write, chunk_size=FLUSH_EVERY)

        out = pipe.exchange(produce, timeout)
        try:
            return parse_answer(self.name, out, "".join(pipe.err), 0, job.names())
        except SolverError:
            pipe.close()  # whatever went wrong, the next script gets a new process
            raise
