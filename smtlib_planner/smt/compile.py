"""Scene -> SMT-LIB2 script, streamed to a file or a stream; atomic file output."""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager
from types import ModuleType
from typing import IO

from ..scene.model import Scene
from .encode import SHARED, EncodeOptions, declared_logic, describe, encode, encode_stream
from .formula import Node, Problem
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


def _fleet() -> ModuleType:
    """`smt.fleet`, imported for the first scene with robots (not at every start)."""
    from . import fleet

    return fleet


def _whole(scene: Scene) -> Problem:
    """The formula of a scene with robots or with poses, built whole."""
    if scene.robots:
        problem: Problem = _fleet().encode_fleet(scene)
        return problem
    from .turning import encode_turning

    return encode_turning(scene)


def build(scene: Scene, options: EncodeOptions = SHARED) -> Problem:
    """The formula of `scene` (one robot: `encode.encode`; robots: `fleet.encode_fleet`; a
    robot that turns: `turning.encode_turning`)."""
    with no_gc():
        return _whole(scene) if scene.robots or scene.poses else encode(scene, options)


def header(scene: Scene, options: EncodeOptions = SHARED) -> list[str]:
    """The script's header comment lines (`encode.describe`, `fleet.describe_fleet`,
    `turning.describe_turning`)."""
    if scene.poses:
        from .turning import describe_turning

        return describe_turning(scene)
    return _fleet().describe_fleet(scene) if scene.robots else describe(scene, options)


def stream(
    scene: Scene, options: EncodeOptions = SHARED, keep: bool = True
) -> tuple[Problem, Iterator[tuple[str, Node]]]:
    """`encode.encode_stream`; a scene with robots is built whole (its pairs of two robots'
    pieces outnumber its obstacles), and so is one with poses, then handed out the same way."""
    if not scene.robots and not scene.poses:
        return encode_stream(scene, options, keep)
    problem = _whole(scene)
    items = problem.assertions
    if not keep:
        return problem, iter(items)
    problem.assertions = []
    store = problem.assertions.append

    def stored() -> Iterator[tuple[str, Node]]:
        for item in items:
            store(item)
            yield item

    return problem, stored()


def emit(
    scene: Scene, out: IO[str], options: EncodeOptions = SHARED, benchmark: BenchmarkInfo | None = None
) -> str:
    """Write the script for `scene` to `out` as it is built; returns its logic.  With
    `benchmark`, an SMT-LIB benchmark file (`printer.BenchmarkInfo`).

    Assertions are printed and dropped one by one, so memory stays proportional to one
    vertex's clearance atoms, not to the whole formula."""
    with no_gc():
        problem, assertions = stream(scene, options, keep=False)
        logic = declared_logic(scene)
        return write_problem(
            problem, header(scene, options), out.write, logic, assertions, benchmark=benchmark
        )


def emit_file(
    scene: Scene, path: str, options: EncodeOptions = SHARED, benchmark: BenchmarkInfo | None = None
) -> str:
    """Write the script to `path` whole or not at all (`files.output`)."""
    from ..files import output

    with output(path, encoding="ascii", newline="\n") as out:
        logic = emit(scene, out, options, benchmark)
    return logic
