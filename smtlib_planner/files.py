"""Writing an output file whole or not at all, without destroying what is there.

- A regular file (or a new one) is written to a temporary file beside it and renamed
  into place: a failure, an interrupt or SIGTERM leaves the old file as it was and no
  temporary file behind.  The new file keeps the old one's mode, or gets the umask's.
- A symlink is followed: its target is written, the link stays.
- Anything else that exists (a character device such as /dev/null, a FIFO) is written
  in place: renaming over it would replace the device by a regular file.
- A path that cannot be written (no such folder, a directory, read-only, disk full,
  file size limit) is a `UsageError` naming it: exit 2, one line.
"""

from __future__ import annotations

import contextlib
import os
import stat
from collections.abc import Iterator
from contextlib import contextmanager
from typing import IO, Any

from .errors import UsageError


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
    fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".planc-tmp", dir=folder)
    try:
        os.fchmod(fd, stat.S_IMODE(old.st_mode) if old is not None else 0o666 & ~umask())
        yield fd
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
