"""What several commands share: argument types, printing results, a closed stdout."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from ..errors import SolverError, StdoutClosed, StdoutFailed, Terminated


class Steps:
    """What a long command is doing, on a terminal: one line on stderr, rewritten in place
    (`planc import: covering the world: 45%`) at most every `every` seconds, and wiped when
    the command ends (its own summary line follows).  Off a terminal (a log, a pipe, CI)
    nothing: the summary says what was done."""

    def __init__(self, command: str, stream: Any = None, every: float = 0.1, clock: Any = None) -> None:
        import time

        self.stream = sys.stderr if stream is None else stream
        self.command, self.every = command, every
        self.clock = time.monotonic if clock is None else clock
        self.on = bool(getattr(self.stream, "isatty", lambda: False)())
        self.width, self.last, self.what = 0, float("-inf"), ""

    def __call__(self, what: str, done: float | None = None) -> None:
        """Now doing `what` (a new step is shown at once), `done` of it (0 to 1) if known."""
        if not self.on:
            return
        now = self.clock()
        if what == self.what and now - self.last < self.every:
            return
        self.what, self.last = what, now
        text = f"{self.command}: {what}" + (f": {done:.0%}" if done is not None else " ...")
        self._show(text)

    def _show(self, text: str) -> None:
        self.stream.write("\r" + text.ljust(self.width))
        self.stream.flush()
        self.width = len(text)

    def close(self) -> None:
        """Wipe the line (the command's own output follows on a clean line)."""
        if self.on and self.width:
            self.stream.write("\r" + " " * self.width + "\r")
            self.stream.flush()
            self.width = 0

    def __enter__(self) -> Steps:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()  # an error's line too starts on a clean line


def seconds(text: str) -> float:
    """An argparse type: a positive, finite number of seconds."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number of seconds: {text!r}") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a positive number of seconds: {text!r}")
    return value


def megabytes(text: str) -> int:
    """An argparse type: a whole number of megabytes, at least 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number of megabytes: {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1 MB: {text!r}")
    return value


def _pyyaml(result: dict[str, object]) -> str:
    import yaml

    return str(yaml.safe_dump(result, sort_keys=False, default_flow_style=None, width=100))


def print_result(result: dict[str, object], fmt: str | None) -> None:
    """The result as YAML (the default) or JSON on stdout."""
    if fmt == "json":
        import json

        text = json.dumps(result) + "\n"
    else:
        from ..text_yaml import dump

        text = dump(result) or _pyyaml(result)  # PyYAML's text, without its import where it can
    with stdout_guard():
        sys.stdout.write(text)
        sys.stdout.flush()


def print_failure(error: SolverError, fmt: str | None) -> None:
    """With --format json, a failed solve still prints a result that scripts can parse."""
    if fmt == "json":
        failed: dict[str, object] = {"status": "unknown", "error": error.message}
        print_result(failed | ({"detail": error.detail} if error.detail else {}), "json")


@contextmanager
def stdout_guard() -> Iterator[None]:
    """Tell a closed standard output apart from any other broken pipe (a solver's), and
    a standard output that cannot be written (a full disk, /dev/full) from an answer."""
    try:
        yield
    except BrokenPipeError:
        raise StdoutClosed() from None
    except OSError as exc:
        raise StdoutFailed(f"cannot write standard output: {exc.strerror or exc}") from None


@contextmanager
def unwinding_signals() -> Iterator[None]:
    """SIGTERM and SIGHUP unwind planc like Ctrl-C (`Terminated`), so the `finally`
    blocks end every solver's process group and remove every temporary file (only the
    main thread can set handlers; an ignored SIGHUP, as under nohup, stays ignored)."""
    import signal

    def terminate(signum: int, frame: Any) -> None:
        raise Terminated(signum)

    previous: dict[int, Any] = {}
    try:
        for signum in (int(signal.SIGTERM), int(signal.SIGHUP)):
            if signal.getsignal(signum) != signal.SIG_IGN:
                previous[signum] = signal.signal(signum, terminate)
    except ValueError:  # called from another thread: leave signals alone
        pass
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
