"""Long-lived solver processes: one process for many scripts, or for incremental questions.

Each exchange streams a script, then `(echo "planc-K")` (and `(reset)` between scripts);
the answer is what the solver printed before the line `planc-K`.  The echo marks the end
of one answer without guessing from its shape.  A solver that errs, dies or runs past
the deadline is killed with its process group and started afresh for the next exchange:
a session never carries doubt from one script into the next.
"""

from __future__ import annotations

import atexit
import collections
import os
import queue
import re
import subprocess
import threading
from collections.abc import Sequence
from typing import IO, NoReturn

from ..errors import SolverError
from ..smt.formula import Node
from ..smt.printer import get_value, question
from .answer import bounded, last_line, parse_answer
from .base import Answer, IncrementalForm, Job, Write
from .process import (
    ERR_KEEP,
    GRACE,
    OUTPUT_LIMIT,
    POLL,
    Produce,
    end_group,
    find_command,
    kill_group,
    start_solver,
)

# assertions per write, each write flushed: the solver starts parsing while planc is
# still printing (docs/decisions.md: 16 beat 512 by 8-22% end to end, and a flush
# per write beat one per 4 kB by 0-9%)
FLUSH_EVERY = 16
# sent first, before set-logic, by incremental forms asked for unsat cores
CORES = "(set-option :produce-unsat-assumptions true)\n"
# the line that each script's (echo "planc-K") prints, quoted by some solvers
_MARK = re.compile(r'(?m)^"?(planc-\d+)"?\r?$')


class PipeSession:
    """One long-lived solver process on a pipe."""

    def __init__(self, name: str, argv: Sequence[str]) -> None:
        self.name = name
        self.argv = list(argv)
        self.proc: subprocess.Popen[str] | None = None
        self.chunks: queue.Queue[str | None] = queue.Queue()
        self.err: collections.deque[bytes] = collections.deque()
        self.count = 0

    def _start(self) -> subprocess.Popen[str]:
        proc = start_solver(self.name, self.argv, bufsize=1 << 16)
        self.chunks = queue.Queue()
        self.err = collections.deque()
        threading.Thread(target=_chunks, args=(proc.stdout, self.chunks), daemon=True).start()
        threading.Thread(target=_tail, args=(proc.stderr, self.err), daemon=True).start()
        self.proc = proc
        return proc

    def stderr(self) -> str:
        """The last `ERR_KEEP` bytes (about) the solver wrote to stderr."""
        return b"".join(self.err).decode("utf-8", errors="replace")

    def close(self) -> None:
        """Stop the process and its group (if any) and reap it.  Its stdout and stderr
        are closed by their reader threads at end of file: closing them here could free
        a descriptor that a reader is still reading."""
        proc, self.proc = self.proc, None
        if proc is not None:
            end_group(proc)

    def exchange(self, produce: Produce, timeout: float | None, reset: bool = True) -> str:
        """Send one script; return what the solver printed for it.  With `reset=False`
        the solver keeps its assertions (incremental use: the caller closes it)."""
        proc = self.proc if self.proc is not None and self.proc.poll() is None else self._start()
        self.count += 1
        mark = f"planc-{self.count}"
        expired = threading.Event()

        def expire() -> None:
            expired.set()
            kill_group(proc)

        timer = threading.Timer(timeout, expire) if timeout is not None else None
        if timer is not None:
            timer.start()
        try:
            _send(proc, produce, f'\n(echo "{mark}")\n' + ("(reset)\n" if reset else ""))
            text, ended = self._until(mark, proc)
        except BaseException:
            self.close()
            raise
        finally:
            if timer is not None:
                timer.cancel()
        if expired.is_set():
            self.close()
            raise SolverError(f"solver {self.name} timed out after {timeout:g} s", bounded(self.stderr()))
        if ended:
            self._died(proc, text)
        if len(text) > OUTPUT_LIMIT:
            self.close()
            raise SolverError(f"solver {self.name} printed more than {OUTPUT_LIMIT >> 20} MB; stopped")
        return text

    def _until(self, mark: str, proc: subprocess.Popen[str]) -> tuple[str, bool]:
        """What the solver prints up to the line its echo of `mark` prints (quoted by some
        solvers), and whether it ended first (closed its output, or exited and left a
        straggler holding it past the grace period, or printed past `OUTPUT_LIMIT`)."""
        seen = ""
        while True:
            try:
                chunk = self.chunks.get(timeout=POLL)
            except queue.Empty:
                if proc.poll() is None:
                    continue
                try:  # exited: what is still in the pipe, within the grace period
                    chunk = self.chunks.get(timeout=GRACE)
                except queue.Empty:
                    return seen, True
            if chunk is None:
                return seen, True
            start = max(0, len(seen) - 64)  # a mark split between two chunks is found too
            seen += chunk
            for found in _MARK.finditer(seen, start):
                if found.group(1) == mark:
                    return seen[: found.start()], False  # after it: the reply to (reset), if any
            if len(seen) > OUTPUT_LIMIT:
                return seen, False

    def _died(self, proc: subprocess.Popen[str], text: str) -> NoReturn:
        """The solver ended before the mark: say how, from what it printed."""
        self.close()
        returncode = proc.returncode
        err = self.stderr()
        if not text.strip():
            code = f"signal {-returncode}" if returncode < 0 else f"exit code {returncode}"
            message = f"solver {self.name} ended without answering ({code}){last_line(err)}"
            raise SolverError(message, bounded(err))
        parse_answer(self.name, text, err, returncode if returncode < 0 else 0, [])
        message = f"solver {self.name} ended before its answer was complete{last_line(err)}"
        raise SolverError(message, bounded(err))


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


def _tail(stream: IO[str], sink: collections.deque[bytes]) -> None:
    """Keep about the last `ERR_KEEP` bytes of the stream in `sink`."""
    fd, size = stream.fileno(), 0
    try:
        while data := os.read(fd, 1 << 16):
            sink.append(data)
            size += len(data)
            while size - len(sink[0]) >= ERR_KEEP:
                size -= len(sink.popleft())
    except OSError:
        pass
    finally:
        stream.close()


_SESSIONS: dict[tuple[str, ...], PipeSession] = {}
_SESSIONS_LOCK = threading.Lock()


def session(name: str, argv: Sequence[str]) -> PipeSession:
    """The process's one session for `argv` (one per worker process of a benchmark)."""
    with _SESSIONS_LOCK:
        key = tuple(argv)
        if key not in _SESSIONS:
            _SESSIONS[key] = PipeSession(name, argv)
        return _SESSIONS[key]


@atexit.register
def close_all() -> None:
    """Every session's process, stopped (the worker's end)."""
    for s in list(_SESSIONS.values()):
        s.close()


class SessionSolver:
    """An adapter that answers each job through the shared session of its binary."""

    uses_smt = True
    foreign = False  # a solver planc ships and tests (its unsat is not re-checked)
    incremental: IncrementalForm | None = None  # set by the registry

    def __init__(self, name: str, argv: Sequence[str], preamble: str = "") -> None:
        self.name = name
        self.argv = list(argv)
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

        def produce(write: Write) -> None:
            write(self.preamble)
            job.write_script(write, chunk_size=FLUSH_EVERY)

        out = pipe.exchange(produce, timeout)
        try:
            return parse_answer(self.name, out, pipe.stderr(), 0, job.names())
        except SolverError:
            pipe.close()  # whatever went wrong, the next script gets a new process
            raise


class PipeIncremental:
    """Incremental questions to a binary kept open, no reset: the job's script without its
    (check-sat) once, then each question's declarations, assertions and check-sat-assuming."""

    def __init__(
        self, name: str, argv: Sequence[str], job: Job, preamble: str = "", cores: bool = False
    ) -> None:
        self.name = name
        self.job = job
        self.session = PipeSession(name, argv)
        self.preamble = preamble + (CORES if cores else "")
        self.cores = cores
        self.started = False

    def ask(
        self, bools: Sequence[str], nodes: Sequence[Node], assume: Sequence[str], timeout: float | None
    ) -> Answer:
        names = self.job.names()
        tail = question(bools, nodes, assume) + get_value(names) + "\n"
        asked = self.cores and bool(assume)
        if asked:  # after the model: printed after unsat, an error after sat (ignored)
            tail += "(get-unsat-assumptions)\n"

        def produce(write: Write) -> None:
            if not self.started:
                write(self.preamble)
                self.job.write_script(write, ending=False)
            write(tail)

        out = self.session.exchange(produce, timeout, reset=False)
        self.started = True
        try:
            return parse_answer(self.name, out, self.session.stderr(), 0, names, assume if asked else None)
        except SolverError:
            self.close()
            raise

    def close(self) -> None:
        self.session.close()
