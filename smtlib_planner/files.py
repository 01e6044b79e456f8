"""Writing an output file whole or not at all, without destroying what is there.

- A regular file (or a new one) is written to a temporary file beside it and renamed
  into place: a failure, an interrupt or SIGTERM leaves the old file as it was and no
  temporary file behind.  The new file keeps the old one's mode, or gets the umask's.
- A symlink is followed: its target is written, the link stays.
- Anything else that exists (a character device such as /dev/null, a FIFO) is written
  in place: renaming over it would replace the device by a regular file.
- A path that cannot be written (no such folder, a directory, read-only, disk full,
  file size limit) is a `UsageError` naming it: exit 2, one line.  A read-only file is
  respected as `cp` respects it: refused unless the process may write it (root may).
- An output that is the same file as an input of this run (`read_input`, `note_input`:
  the same device and inode, so through a symlink or a hard link too) is refused before
  anything is written: `planc s.yaml -o s.yaml` must not destroy the scene.  A run is
  `one_run()`'s block: a planc command, or one `api.compile_scene` call (so a program that
  imports planc keeps no record of its inputs from one call to the next).

Inputs are read through `read_input`, which stops at a documented size cap (`CAPS`)
while reading, so `/dev/zero` or an endless pipe is one line and exit 2, not all memory.
"""

from __future__ import annotations

import contextlib
import os
import stat
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from typing import IO, Any

from .errors import UsageError

MiB = 1 << 20
CAPS = {  # the most planc reads of each kind of input (docs/reliability.md)
    "scene": 256 * MiB,  # 10^6 boxes with names are ~60 MB
    "scen": 64 * MiB,  # Moving AI's largest problem lists are ~1 MB
    "cfg": 1 * MiB,  # an OMPL.app problem is a few hundred bytes
    "result": 256 * MiB,  # a result JSON (its path, its blocking set)
}
# the running `one_run`'s inputs: (device, inode) -> the name an input was read by
_INPUTS: ContextVar[dict[tuple[int, int], str] | None] = ContextVar("planc_inputs", default=None)


@contextmanager
def one_run() -> Iterator[None]:
    """A run whose outputs may not replace its inputs; inside another run, that run."""
    if _INPUTS.get() is not None:
        yield
        return
    token = _INPUTS.set({})
    try:
        yield
    finally:
        _INPUTS.reset(token)


def note_input(path: str, info: os.stat_result | None = None) -> None:
    """Remember `path` as an input of the running `one_run`, so no output replaces it."""
    inputs = _INPUTS.get()
    if inputs is None:
        return
    try:
        info = info or os.stat(path)
    except OSError:
        return
    if stat.S_ISREG(info.st_mode):
        inputs.setdefault((info.st_dev, info.st_ino), path)


def read_input(path: str, kind: str, what: str | None = None) -> bytes:
    """The bytes of input `path` ('-': standard input), at most `CAPS[kind]`: more is a
    `UsageError` raised while reading (an endless device or pipe never fills memory);
    an unreadable path is one too, both naming `what` (default `path`)."""
    import sys

    cap, name = CAPS[kind], what or path
    try:
        if path == "-":
            stream: IO[bytes] = sys.stdin.buffer
            with contextlib.suppress(OSError, ValueError):
                note_input("<stdin>", os.fstat(stream.fileno()))
            data = stream.read(cap + 1)
        else:
            with open(path, "rb") as f:
                info = os.fstat(f.fileno())
                if stat.S_ISDIR(info.st_mode):
                    raise UsageError(f"{name}: cannot read: it is a directory")
                note_input(path, info)
                data = f.read(cap + 1)
    except OSError as exc:
        raise UsageError(f"{name}: cannot read: {exc.strerror or exc}") from None
    if len(data) > cap:
        raise UsageError(f"{name}: larger than {cap // MiB} MB, the most planc reads of a {kind} file")
    return data


def refuse_input(path: str) -> None:
    """A `UsageError` when output `path` is the same file as an input of this run."""
    inputs = _INPUTS.get()
    if not inputs:
        return
    try:
        info = os.stat(path)
    except OSError:
        return
    seen = inputs.get((info.st_dev, info.st_ino))
    if seen is not None:
        raise UsageError(f"cannot write {path}: it is the input {seen}; nothing written")


def umask() -> int:
    """The process's umask, read without changing it where Linux tells it."""
    with contextlib.suppress(OSError, ValueError, StopIteration), open("/proc/self/status") as status:
        line = next(line for line in status if line.startswith("Umask:"))
        return int(line.split()[1], 8)
    mask = os.umask(0o022)  # pragma: no cover - not Linux
    os.umask(mask)  # pragma: no cover
    return mask  # pragma: no cover


def cannot_write(path: str, exc: OSError) -> UsageError:
    return UsageError(f"cannot write {path}: {exc.strerror or exc}")


@contextmanager
def output(path: str, mode: str = "w", **open_args: Any) -> Iterator[IO[Any]]:
    """An open stream whose text becomes `path` when the block ends without an error
    (`mode` "w" or "wb"; `open_args` as for `open`)."""
    target = os.path.realpath(path)  # a symlink's target, not the link
    try:
        info = os.stat(target)
    except FileNotFoundError:
        info = None
    except OSError as exc:
        raise cannot_write(path, exc) from None
    if info is not None and stat.S_ISDIR(info.st_mode):
        raise UsageError(f"cannot write {path}: it is a directory")
    refuse_input(path)
    if info is not None and stat.S_ISREG(info.st_mode) and not os.access(target, os.W_OK):
        raise UsageError(f"cannot write {path}: it is read-only (Permission denied)")
    if info is not None and not stat.S_ISREG(info.st_mode):  # a device, a FIFO: in place
        with _writing(path), open(target, mode, **open_args) as stream:
            yield stream
        return
    with _writing(path), _replacing(target, info) as fd, os.fdopen(fd, mode, **open_args) as stream:
        yield stream


@contextmanager
def _writing(path: str) -> Iterator[None]:
    """OSError while writing `path` -> a `UsageError` naming it."""
    try:
        yield
    except OSError as exc:
        raise cannot_write(path, exc) from None


@contextmanager
def _replacing(target: str, old: os.stat_result | None) -> Iterator[int]:
    """A temporary file descriptor beside `target`, renamed over it at the end; removed
    on any other end (BaseException: interrupts and planc's SIGTERM included)."""
    import tempfile  # 8 ms to import: only when writing a file

    folder = os.path.dirname(target)
    name = os.path.basename(target)
    # the signals that unwind planc wait while the file is made and its name is not yet
    # held: one that came just after mkstemp made the file would leave it behind (seen in
    # CI: SIGTERM on a loaded machine, `test_sigterm_during_a_large_compile_leaves_nothing`)
    previous = _block_signals()
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".planc-tmp", dir=folder)
    except BaseException:
        _restore_signals(previous)
        raise
    try:
        _restore_signals(previous)  # a signal held meanwhile is handled here, inside the try
        os.fchmod(fd, stat.S_IMODE(old.st_mode) if old is not None else 0o666 & ~umask())
        yield fd
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def _block_signals() -> Any:
    """Hold SIGTERM, SIGHUP and SIGINT (this thread); the mask before, or None where signal
    masks do not exist."""
    import signal

    if not hasattr(signal, "pthread_sigmask"):  # pragma: no cover - POSIX has it
        return None
    return signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGTERM, signal.SIGHUP, signal.SIGINT})


def _restore_signals(previous: Any) -> None:
    import signal

    if previous is not None:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


LEDGER = ".planc-files.jsonl"  # OUT's record of the files planc wrote there, with their hashes


def _sha256(path: str) -> str | None:
    import hashlib

    digest = hashlib.sha256()
    try:
        with open(path, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                digest.update(chunk)
    except OSError:
        return None
    return digest.hexdigest()


class Ledger:
    """What planc wrote into an output folder: each file's path (relative to the folder)
    and the SHA-256 of what it wrote, appended as it goes.  A file is planc's to replace
    or remove only while it holds exactly what planc wrote (`owned`); a user's own file at
    a path planc writes, or one planc wrote and the user changed, is refused (`claim`).
    Only the process that holds the Ledger writes it (workers' files are recorded by it)."""

    def __init__(self, folder: str) -> None:
        import json

        self.folder = folder
        self.path = os.path.join(folder, LEDGER)
        self.files: dict[str, str] = {}
        try:
            with open(self.path, encoding="utf-8") as f:
                lines = f.read(CAPS["scene"]).splitlines()
        except OSError:
            lines = []
        for line in lines:
            try:
                entry = json.loads(line)
                rel, digest = entry["path"], entry.get("sha256")
            except (ValueError, KeyError, TypeError):
                continue  # a line cut short by an interruption
            if not isinstance(rel, str) or self.inside(rel) is None:
                continue
            if isinstance(digest, str):
                self.files[rel] = digest
            else:
                self.files.pop(rel, None)

    def inside(self, rel: str) -> str | None:
        """The absolute path of `rel` when it is a plain relative path that stays inside
        the folder (no '..', not absolute, no symlink out of it); else None."""
        if os.path.isabs(rel) or not rel or os.path.normpath(rel).split(os.sep)[0] in ("..", "."):
            return None
        full = os.path.join(self.folder, rel)
        root = os.path.realpath(self.folder)
        return full if os.path.realpath(full).startswith(root + os.sep) else None

    def owned(self, rel: str) -> bool:
        full = self.inside(rel)
        return full is not None and rel in self.files and _sha256(full) == self.files[rel]

    def claim(self, rel: str) -> None:
        """Refuse to write `rel` over a file planc did not write there (`UsageError`)."""
        full = os.path.join(self.folder, rel)
        if os.path.lexists(full) and not self.owned(rel):
            raise UsageError(
                f"{full} exists and planc did not write it (or it changed since); "
                "remove it or choose another folder: nothing written"
            )

    def _append(self, entry: dict[str, object]) -> None:
        import json

        os.makedirs(self.folder, exist_ok=True)
        with open(self.path, "a", encoding="utf-8") as f:
            f.write(json.dumps(entry) + "\n")

    def record(self, rel: str) -> None:
        """`rel` was just written by planc: remember what it holds."""
        digest = _sha256(os.path.join(self.folder, rel))
        if digest is not None:
            self.files[rel] = digest
            self._append({"path": rel, "sha256": digest})

    def compact(self) -> None:
        """The record rewritten with one line per file planc holds there now."""
        import json

        lines = "".join(json.dumps({"path": p, "sha256": h}) + "\n" for p, h in sorted(self.files.items()))
        with output(self.path, encoding="utf-8") as f:
            f.write(lines)

    def remove(self, rel: str) -> bool:
        """Remove `rel` if planc wrote it and it is unchanged (and its folders left empty
        inside the folder); whether it was removed."""
        if not self.owned(rel):
            return False
        full = os.path.join(self.folder, rel)
        with contextlib.suppress(FileNotFoundError):
            os.remove(full)
        self.files.pop(rel, None)
        self._append({"path": rel, "removed": True})
        parent, root = os.path.dirname(full), os.path.realpath(self.folder)
        while os.path.realpath(parent).startswith(root + os.sep):
            try:
                os.rmdir(parent)
            except OSError:
                break
            parent = os.path.dirname(parent)
        return True


@contextmanager
def folder_output(ledger: Ledger, rel: str, mode: str = "w", **open_args: Any) -> Iterator[IO[Any]]:
    """`output` of `rel` inside the ledger's folder: refused over a file planc did not
    write, recorded once written."""
    ledger.claim(rel)
    path = os.path.join(ledger.folder, rel)
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with output(path, mode, **open_args) as stream:
        yield stream
    ledger.record(rel)
