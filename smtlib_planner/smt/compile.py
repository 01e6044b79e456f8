"""Scene -> SMT-LIB2 script, streamed to a file or a stream; atomic file output."""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager
from typing import IO

from ..scene.model import Scene
from .encode import SHARED, EncodeOptions, declared_logic, describe, encode, encode_stream
from .formula import Problem
from .printer import BenchmarkInfo, write_problem


@contextmanager
def no_gc() -> Iterator[None]:
    """Pause the cycle collector: encoding allocates ~10^5 acyclic tuples, and the
    collector's passes over them would cost as much as the encoding itself."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


def build(scene: Scene, options: EncodeOptions = SHARED) -> Problem:
    with no_gc():
        return encode(scene, options)


def emit(
    scene: Scene, stream: IO[str], options: EncodeOptions = SHARED, benchmark: BenchmarkInfo | None = None
) -> str:
    """Write the script for `scene` to `stream` as it is built; returns its logic.  With
    `benchmark`, an SMT-LIB benchmark file (`printer.BenchmarkInfo`).

    Assertions are printed and dropped one by one, so memory stays proportional to one
    vertex's clearance atoms, not to the whole formula."""
    with no_gc():
        problem, assertions = encode_stream(scene, options, keep=False)
        header = describe(scene, options)
        logic = declared_logic(scene)
        return write_problem(problem, header, stream.write, logic, assertions, benchmark=benchmark)


def emit_file(
    scene: Scene, path: str, options: EncodeOptions = SHARED, benchmark: BenchmarkInfo | None = None
) -> str:
    """Write the script to `path` whole or not at all (`files.output`)."""
    from ..files import output

    with output(path, encoding="ascii", newline="\n") as out:
        logic = emit(scene, out, options, benchmark)
    return logic
