"""What planc adds to yices through a pipe, checkouts side by side in one run.

    python benchmarks/pipe_overhead.py ROUNDS NAME=CHECKOUT [NAME=CHECKOUT ...] > OUT.md

The scenes are `small_boxes_scene(640, 512, 18, seed)` for seeds 0 and 1: 512 small boxes in
640^3, N = 18, the issue's measure (`bench_pipe.Pipe` is the same in asv).  Per seed, taken in
turn ROUNDS times, best of each:
- wall: `yices-smt2 FILE` on planc's own text, and each checkout's
  `planc --solve --solver yices --no-presolve --strategy full SCENE` (the same formula,
  through the pipe), start-up included;
- cpu: each checkout's own CPU seconds (user + system) for the same command with a solver
  that answers at once (`--solver-cmd`: a shell script that reads the text and replays
  yices' answer), so the count is planc's alone and the machine's noise mostly drops out.

A CHECKOUT is a folder with planc's sources (`git worktree add /tmp/old REV`); each runs
with this Python and its bytecode cached, an editable install's finder set aside.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import ROOT, planc_env

SEEDS = (0, 1)
FLAGS = ["--solve", "--no-presolve", "--strategy", "full"]
RUN = (
    "import sys\n"
    "sys.meta_path[:] = [f for f in sys.meta_path if 'editable' not in repr(f)]\n"
    "sys.path.insert(0, sys.argv.pop(1))\n"
    "import importlib\n"
    "cli = importlib.import_module('smtlib_planner.cli.main')\n"
    "cli.entry() if hasattr(cli, 'entry') else sys.exit(cli.main())  # `planc`'s own entry point\n"
)


def _planc(checkout: str, args: list[str]) -> list[str]:
    return [sys.executable, "-c", RUN, checkout, *args]


def _wall(argv: list[str], env: dict[str, str]) -> float:
    t0 = time.perf_counter()
    done = subprocess.run(argv, capture_output=True, env=env)
    seconds = time.perf_counter() - t0
    if done.returncode != 0:
        raise SystemExit(f"{argv}: exit {done.returncode}: {done.stderr.decode()[-300:]}")
    return seconds


def _cpu(argv: list[str], env: dict[str, str]) -> float:
    """CPU seconds of `argv` and what it waited for (its fake solver: a few ms, the same for all)."""
    with open(os.devnull, "wb") as null:
        proc = subprocess.Popen(argv, stdout=null, stderr=null, env=env)
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise SystemExit(f"{argv}: exit {proc.returncode}")
    return usage.ru_utime + usage.ru_stime


def main(argv: list[str]) -> None:
    rounds = int(argv[0])
    checkouts = dict(a.split("=", 1) for a in argv[1:]) or {"this": str(ROOT)}
    env = planc_env()
    bin_dir = os.path.dirname(sys.executable)
    env["PATH"] = bin_dir + os.pathsep + env.get("PATH", "")
    yices = os.path.join(bin_dir, "yices-smt2")
    for path in checkouts.values():  # bytecode written once
        subprocess.run([sys.executable, "-m", "compileall", "-q", f"{path}/smtlib_planner"], check=True)
    names = list(checkouts)
    print(f"# python benchmarks/pipe_overhead.py {' '.join(argv)}: best of {rounds}, taken in turn")
    print()
    columns = " | ".join(f"{n} s | {n} / yices | {n} cpu ms" for n in names)
    print(f"| seed | yices-smt2 FILE s | {columns} |")
    print("|---|---:|" + "---:|---:|---:|" * len(names))
    with tempfile.TemporaryDirectory() as tmp:
        for seed in SEEDS:
            scene, smt2, answer = (Path(tmp) / f"s{seed}.{ext}" for ext in ("yaml", "smt2", "answer"))
            make = (
                "from smtlib_planner.scene.generate import small_boxes_scene\n"
                f"open({str(scene)!r}, 'w').write(small_boxes_scene(640, 512, 18, {seed}).to_yaml())\n"
            )
            subprocess.run([sys.executable, "-c", make], check=True, env=env)
            subprocess.run(_planc(str(ROOT), [str(scene), "-o", str(smt2)]), check=True, env=env)
            answer.write_bytes(subprocess.run([yices, str(smt2)], capture_output=True, check=True).stdout)
            fake = Path(tmp) / f"replay{seed}"
            fake.write_text(f"#!/bin/sh\ncat > /dev/null\ncat {answer}\n")
            fake.chmod(0o755)
            wall = {n: float("inf") for n in ["yices", *names]}
            cpu = {n: float("inf") for n in names}
            for _ in range(rounds):
                wall["yices"] = min(wall["yices"], _wall([yices, str(smt2)], env))
                for n, path in checkouts.items():
                    solve = _planc(path, [*FLAGS, "--solver", "yices", str(scene)])
                    replay = _planc(path, [*FLAGS, "--solver-cmd", str(fake), str(scene)])
                    wall[n] = min(wall[n], _wall(solve, env))
                    cpu[n] = min(cpu[n], _cpu(replay, env))
            y = wall["yices"]
            cells = " | ".join(f"{wall[n]:.3f} | {wall[n] / y:.2f} | {1000 * cpu[n]:.1f}" for n in names)
            print(f"| {seed} | {y:.3f} | {cells} |", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
