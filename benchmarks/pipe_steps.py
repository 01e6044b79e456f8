"""Where `planc --solve` spends its own CPU on the pipe's measure, and whether yices parses
as the text arrives (`records/pipe_overhead.md`).

    python benchmarks/pipe_steps.py [ROUNDS]

`steps`: planc runs in a child Python whose entry marks `time.process_time()` (CPU since
the process started) at each step: `cli.main` imported, the scene about to be read and
read, the solver started, the text written, the answer in, the result printed; the solver
replays yices' answer at once (`--solver-cmd`), so the CPU is planc's.  Best of ROUNDS per
step.  `timeline`: the same steps in wall time since the process was started, with yices
itself behind the pipe, beside yices alone on the file.  `feed`: planc's text fed to
`yices-smt2` in 20 pieces 20 ms apart; the time from the last byte to the answer, against
yices on the whole file.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from _common import ROOT, planc_env

CHILD = r"""
import importlib, sys, time
clock = sys.argv.pop(1)  # "cpu": CPU since the process began; else the parent's monotonic time at the start
began = None if clock == "cpu" else float(clock)
marks = []
def mark(name):
    marks.append((name, time.process_time() if began is None else time.monotonic() - began))
main = importlib.import_module("smtlib_planner.cli.main")
mark("the interpreter, cli.main imported")
planc = importlib.import_module("smtlib_planner.cli.planc")
process = importlib.import_module("smtlib_planner.solvers.process")
load, start, settle, show = planc.load, process.start_solver, process._settle, planc.print_result
def timed_load(args):
    mark("the parser, the arguments, api and the planner imported, the solver found")
    scene = load(args)
    mark("the scene read and checked")
    return scene
def timed_start(*a, **k):
    mark("the solver about to start")
    proc = start(*a, **k)
    write = proc.stdin.write
    def first(text):
        mark("the first byte written")
        proc.stdin.write = write
        return write(text)
    proc.stdin.write = first
    return proc
def timed_settle(*a):
    mark("the text encoded and written into the pipe")
    settle(*a)
    mark("the answer in")
def timed_show(*a):
    mark("the answer decoded, the path checked and tidied")
    show(*a)
    mark("the result printed")
planc.load, process.start_solver, process._settle, planc.print_result = (
    timed_load, timed_start, timed_settle, timed_show)
main.main(sys.argv[1:])
print("\n".join(f"{name}\t{1000 * t:.1f}" for name, t in marks), file=sys.stderr)
"""


def steps(scene: Path, replay: Path, rounds: int) -> None:
    best: dict[str, float] = {}
    order: list[str] = []
    argv = [sys.executable, "-c", CHILD, "cpu", "--solve", "--no-presolve", "--strategy", "full",
            "--solver-cmd", str(replay), str(scene)]  # fmt: skip
    for _ in range(rounds):
        done = subprocess.run(argv, capture_output=True, text=True, env=planc_env(), check=True)
        for line in done.stderr.splitlines():
            name, ms = line.split("\t")
            if name not in best:
                order.append(name)
            best[name] = min(best.get(name, float("inf")), float(ms))
    print("| step | CPU ms since the process began, best of", rounds, "| ms |")
    print("|---|---:|---:|")
    last = 0.0
    for name in order:
        print(f"| {name} | {best[name]:.1f} | {best[name] - last:.1f} |")
        last = best[name]


def timeline(yices: str, scene: Path, smt2: Path, rounds: int) -> None:
    """The same steps in wall time since the process was started, with yices itself behind
    the pipe, beside yices alone on the file; best of ROUNDS each, taken in turn."""
    best: dict[str, float] = {}
    order: list[str] = []
    for _ in range(rounds):
        t0 = time.monotonic()
        argv = [sys.executable, "-c", CHILD, repr(t0), "--solve", "--no-presolve", "--strategy", "full",
                "--solver", "yices", str(scene)]  # fmt: skip
        done = subprocess.run(argv, capture_output=True, text=True, env=planc_env(), check=True)
        ended = time.monotonic() - t0
        t1 = time.monotonic()
        subprocess.run([yices, str(smt2)], capture_output=True, check=True)
        alone = time.monotonic() - t1
        for line in [
            *done.stderr.splitlines(),
            f"the process ended\t{1000 * ended}",
            f"yices-smt2 FILE alone\t{1000 * alone}",
        ]:
            name, ms = line.split("\t")
            if name not in best:
                order.append(name)
            best[name] = min(best.get(name, float("inf")), float(ms))
    print(f"\n| step, with yices behind the pipe | wall ms since the process was started, best of {rounds} |")
    print("|---|---:|")
    for name in order:
        print(f"| {name} | {best[name]:.1f} |")


def feed(yices: str, smt2: Path, rounds: int) -> None:
    text = smt2.read_text()
    whole, tail = float("inf"), float("inf")
    for _ in range(rounds):
        t0 = time.perf_counter()
        subprocess.run([yices, str(smt2)], capture_output=True, check=True)
        whole = min(whole, time.perf_counter() - t0)
        proc = subprocess.Popen([yices], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        assert proc.stdin is not None and proc.stdout is not None
        out: list[str] = []
        reader = threading.Thread(target=_read, args=(proc.stdout, out))
        reader.start()
        step = len(text) // 20 + 1
        for i in range(0, len(text), step):
            proc.stdin.write(text[i : i + step])
            proc.stdin.flush()
            time.sleep(0.02)
        t0 = time.perf_counter()
        proc.stdin.close()
        proc.wait()
        reader.join()
        tail = min(tail, time.perf_counter() - t0)
        assert out[0].startswith("sat")
    print(f"\nyices-smt2 on the file: {1000 * whole:.0f} ms; fed in 20 pieces 20 ms apart, it answers "
          f"{1000 * tail:.0f} ms after the last byte (best of {rounds})")  # fmt: skip


def _read(stream: object, into: list[str]) -> None:
    into.append(stream.read())  # type: ignore[attr-defined]


def main() -> None:
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 15
    env = planc_env()
    yices = os.path.join(os.path.dirname(sys.executable), "yices-smt2")
    with tempfile.TemporaryDirectory() as tmp:
        scene, smt2, answer = (Path(tmp) / name for name in ("s.yaml", "s.smt2", "s.answer"))
        make = (
            "from smtlib_planner.scene.generate import small_boxes_scene\n"
            f"open({str(scene)!r}, 'w').write(small_boxes_scene(640, 512, 18, 0).to_yaml())\n"
        )
        subprocess.run([sys.executable, "-c", make], check=True, env=env, cwd=ROOT)
        subprocess.run(
            [sys.executable, "-m", "smtlib_planner", str(scene), "-o", str(smt2)], check=True, env=env
        )
        answer.write_bytes(subprocess.run([yices, str(smt2)], capture_output=True, check=True).stdout)
        replay = Path(tmp) / "replay"
        replay.write_text(f"#!/bin/sh\ncat > /dev/null\ncat {answer}\n")
        replay.chmod(0o755)
        print(f"# python benchmarks/pipe_steps.py {rounds}: small_boxes_scene(640, 512, 18, 0)\n")
        steps(scene, replay, rounds)
        timeline(yices, scene, smt2, rounds)
        feed(yices, smt2, max(3, rounds // 3))


if __name__ == "__main__":
    main()
