"""Where an instance's time goes: the pieces BENCHMARKS.md quotes, each measured alone.

    python benchmarks/costs.py > benchmarks/records/costs.txt

Means over the same scenes: 100 of Table I's 20^3, M = 2, N = 6 row for the small
figures, 20 of 640^3, M = 512, N = 18 for the large ones.
"""

from __future__ import annotations

import statistics
import subprocess
import time
from collections.abc import Callable, Iterable
from typing import Any

from _common import ROOT  # noqa: F401 - puts this checkout on the path

from smtlib_planner.planner.path import blocked_reason
from smtlib_planner.planner.runner import checked_path, run
from smtlib_planner.scene.generate import random_scene
from smtlib_planner.smt.encode import encode
from smtlib_planner.smt.zones import zones
from smtlib_planner.solvers.answer import parse_answer
from smtlib_planner.solvers.base import Job
from smtlib_planner.solvers.process import find_command
from smtlib_planner.solvers.registry import batch_solver

QUIET = "(set-option :print-success false)\n"


def mean_ms(items: Iterable[Any], work: Callable[[Any], object]) -> float:
    times = []
    for item in items:
        t0 = time.perf_counter()
        work(item)
        times.append(time.perf_counter() - t0)
    return 1000 * statistics.mean(times)


def bare_pipe_ms(argv: list[str], scripts: list[str], preamble: str = "") -> float:
    """A solver fed each script on its own pipe, answer read up to an echo: no planc."""
    exe = find_command(argv[0])
    assert exe is not None, f"{argv[0]} is not installed"
    proc = subprocess.Popen([exe, *argv[1:]], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    assert proc.stdin is not None and proc.stdout is not None
    count = 0

    def one(script: str) -> None:
        nonlocal count
        count += 1
        proc.stdin.write(f'{preamble}{script}\n(echo "m{count}")\n(reset)\n')  # type: ignore[union-attr]
        proc.stdin.flush()  # type: ignore[union-attr]
        while f"m{count}" not in proc.stdout.readline():  # type: ignore[union-attr]
            pass

    one(scripts[0])
    try:
        return mean_ms(scripts, one)
    finally:
        proc.kill()
        proc.wait()


def main() -> None:
    small = [random_scene((20, 20, 20), 2, 6, seed, clearance=1) for seed in range(100)]
    large = [random_scene((640, 640, 640), 512, 18, seed, clearance=1) for seed in range(20)]
    texts = [Job(s).text for s in small]
    yices = batch_solver("yices")
    rows: list[tuple[str, float]] = []
    t0 = time.perf_counter()  # this process's first solve: the session starts, modules load
    run(small[1], yices, presolve=False)
    rows.append(("yices session, first script", 1000 * (time.perf_counter() - t0)))
    rows.append(("yices, bare pipe, per script", bare_pipe_ms(["yices-smt2", "--interactive"], texts, QUIET)))
    rows.append(("planc encode and print", mean_ms(small, lambda s: Job(s).text)))
    answers = []
    for s, text in zip(small, texts, strict=True):
        job = Job(s)
        job.text  # noqa: B018 - the problem to decode against
        out = subprocess.run([str(find_command("yices-smt2"))], input=text, capture_output=True, text=True)
        answers.append((s, job, out.stdout))

    def decode_and_check(item: tuple[Any, Job, str]) -> None:
        s, job, out = item
        checked_path(s, yices, job.problem, parse_answer("yices", out, "", 0, job.names()))

    rows.append(("planc read the model, decode, check", mean_ms(answers, decode_and_check)))
    rows.append(("planc end to end, solver only", mean_ms(small, lambda s: run(s, yices, presolve=False))))
    trivial = ["(set-logic QF_IDL)\n(declare-fun x () Int)\n(assert (> x 0))\n(check-sat)\n"] * 50
    rows.append(("z3, bare pipe, trivial script", bare_pipe_ms(["z3", "-in"], trivial)))
    print("# 20^3, M = 2, N = 6 (100 scenes), ms per scene")
    for label, ms in rows:
        print(f"{label:40s} {ms:8.3f}")
    blocked = [s for s in large if blocked_reason(s) is not None]
    large_texts = [Job(s).text for s in large]
    rows = [
        ("presolve of a blocked scene", mean_ms(blocked, lambda s: run(s, yices, direct=True))),
        ("zones (inner ones dropped)", mean_ms(large, zones)),
        ("encode", mean_ms(large, encode)),
        ("encode and print", mean_ms(large, lambda s: Job(s).text)),
        ("yices, bare pipe, per script", bare_pipe_ms(["yices-smt2", "--interactive"], large_texts, QUIET)),
    ]
    print(f"# 640^3, M = 512, N = 18 ({len(large)} scenes, {len(blocked)} blocked), ms per scene")
    for label, ms in rows:
        print(f"{label:40s} {ms:8.3f}")


if __name__ == "__main__":
    main()
