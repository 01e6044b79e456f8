"""The fault matrix: solvers wrapped in shell scripts that fork children, as people run
solvers on clusters.  Each case asserts planc's exit code, that it ended within a bound
of its --timeout, and that no process of the case is left: every child carries a marker
unique to the test in its command line; leftovers are found by it, ended by pid, and
fail the test."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import uuid
from pathlib import Path
from typing import Any

import pytest
from helpers import ROOT

from smtlib_planner.errors import SolverError
from smtlib_planner.scene.load import read_scene
from smtlib_planner.solvers.base import Job
from smtlib_planner.solvers.process import OUTPUT_LIMIT
from smtlib_planner.solvers.session import SessionSolver

MAZE = str(ROOT / "scenes" / "maze.yaml")  # needs a solver (no direct path)
BLOCKED = str(ROOT / "scenes" / "start-blocked.yaml")  # presolved: unsat
PLANC = [sys.executable, "-m", "smtlib_planner"]


def marked(marker: str) -> list[int]:
    """The pids of live processes whose command line holds `marker`."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                cmdline = Path(f"/proc/{entry}/cmdline").read_bytes()
            except OSError:
                continue
            if marker.encode() in cmdline:
                found.append(int(entry))
    return found


def assert_none_left(marker: str) -> None:
    deadline = time.monotonic() + 2  # a killed child may take a moment to go
    while marked(marker) and time.monotonic() < deadline:
        time.sleep(0.05)
    left = marked(marker)
    for pid in left:  # end only this case's processes, by pid
        os.kill(pid, signal.SIGKILL)
    assert not left, f"processes of the case outlived planc: {left}"


@pytest.fixture
def marker() -> str:
    return f"planc-fault-{uuid.uuid4().hex}"


def wrapper(tmp_path: Path, body: str, name: str = "wrap.sh") -> str:
    """A `#!/bin/sh` solver; `$CHILD` in `body` is a command that sleeps, marked."""
    script = tmp_path / name
    script.write_text("#!/bin/sh\n" + body + "\n")
    script.chmod(0o755)
    return str(script)


def child(marker: str, seconds: int = 120) -> str:
    return f"{sys.executable} -c 'import time; time.sleep({seconds})' {marker}"


def planc(*args: str, timeout: float = 60) -> tuple[subprocess.CompletedProcess[str], float]:
    t0 = time.monotonic()
    done = subprocess.run([*PLANC, *args], capture_output=True, text=True, cwd=ROOT, timeout=timeout)
    return done, time.monotonic() - t0


def test_a_hang_in_a_forked_child_ends_at_the_timeout(tmp_path: Path, marker: str) -> None:
    solver = wrapper(tmp_path, child(marker))  # the shell waits for its child
    done, _ = planc("--solve", MAZE, "--solver-cmd", solver, "--timeout", "2")  # the child sleeps 120 s
    assert done.returncode == 3 and "timed out after 2 s" in done.stderr, done.stderr
    assert_none_left(marker)


@pytest.mark.parametrize(
    "body", ["setsid {child}", "setsid {child} &\nwait", "(setsid {child} &)\nsleep 120"]
)
def test_a_grandchild_that_left_the_group_ends_with_the_solver(
    tmp_path: Path, marker: str, body: str
) -> None:
    """`setsid` puts the grandchild beyond the solver's process group: planc adopts it as
    its subreaper when its parent dies, and ends it (no marked process outlives planc)."""
    solver = wrapper(tmp_path, body.format(child=child(marker)))
    done, _ = planc("--solve", MAZE, "--solver-cmd", solver, "--timeout", "2")
    assert done.returncode == 3 and "timed out after 2 s" in done.stderr, done.stderr
    assert_none_left(marker)


def test_a_child_left_holding_stdout_does_not_hold_planc(tmp_path: Path, marker: str) -> None:
    """The shell answers and exits; its background child keeps stdout open."""
    solver = wrapper(tmp_path, f"cat > /dev/null\n{child(marker)} &\necho unsat")
    walled = str(ROOT / "scenes" / "walled-in.yaml")  # truly unsat: the grid planner confirms it
    done, _ = planc("--solve", walled, "--solver-cmd", solver)  # waiting for the child: 120 s, past 60
    assert done.returncode == 1 and "status: unsat" in done.stdout, done.stderr
    assert_none_left(marker)


def solving(tmp_path: Path, marker: str, sigint: Any = signal.SIG_DFL) -> subprocess.Popen[bytes]:
    """planc solving with a solver that hangs, once the solver's child runs.

    `sigint` is the SIGINT disposition planc inherits.  A shell without job control starts
    background commands (`cmd &`, and so test suites run by such a CI) with SIGINT ignored,
    and Python keeps an inherited SIG_IGN: without setting it here, the SIGINT case failed
    whenever the suite itself ran that way (the flaky 20 s time-out)."""
    proc = subprocess.Popen(
        [*PLANC, "--solve", MAZE, "--solver-cmd", wrapper(tmp_path, child(marker))],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        preexec_fn=lambda: signal.signal(signal.SIGINT, sigint),
    )
    deadline = time.monotonic() + 20
    while not marked(marker) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert marked(marker), "the solver's child never started"
    return proc


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
@pytest.mark.parametrize(
    "inherited", [signal.SIG_DFL, signal.SIG_IGN], ids=["sigint-default", "sigint-ignored"]
)
def test_a_signal_to_planc_ends_the_solver_group(
    tmp_path: Path, marker: str, signum: int, code: int, inherited: Any
) -> None:
    proc = solving(tmp_path, marker, inherited)
    proc.send_signal(signum)
    if signum == signal.SIGINT and inherited == signal.SIG_IGN:
        # POSIX convention (nohup, `planc ... &` in a script): an ignored SIGINT stays
        # ignored; planc goes on, and SIGTERM still ends it and its solver
        with pytest.raises(subprocess.TimeoutExpired):
            proc.wait(timeout=1)
        proc.send_signal(signal.SIGTERM)
        code = 143
    _, err = proc.communicate(timeout=20)  # the solver sleeps 120 s: ending sooner is planc's doing
    assert proc.returncode == code, err
    assert_none_left(marker)


def test_a_multi_line_error_reaches_the_user_whole_and_bounded(tmp_path: Path, marker: str) -> None:
    lines = "".join(f"echo 'stderr line {i}: the reason, in detail' >&2\n" for i in range(1, 101))
    body = f"cat > /dev/null\necho '(error \"Parse Error: <stdin>:3.12: not declared\")'\n{lines}exit 1"
    done, _ = planc("--solve", MAZE, "--solver-cmd", wrapper(tmp_path, body), "--timeout", "10")
    assert done.returncode == 3
    err = done.stderr.splitlines()
    assert err[0].startswith("planc: solver wrap.sh reported an error before answering: (error"), err[0]
    assert '  (error "Parse Error: <stdin>:3.12: not declared")' in err
    assert "  stderr line 1: the reason, in detail" in err
    assert len(err) <= 1 + 20 + 1 and err[-1].startswith("  ... (") and "more lines)" in err[-1]
    assert len(done.stderr) < 3000


def test_a_known_solver_invoked_without_its_stdin_flag_is_named(tmp_path: Path) -> None:
    body = "cat > /dev/null\necho '(error \"Parse Error: Symbol switchback not declared as a type\")'\nexit 1"
    cvc5 = wrapper(tmp_path, body, name="cvc5")
    done, _ = planc("--solve", MAZE, "--solver-cmd", cvc5)
    assert done.returncode == 3
    assert "cvc5 reads SMT-LIB2 on stdin only with --lang smt2" in done.stderr.splitlines()[0]


@pytest.mark.parametrize("scene", [BLOCKED, "direct"])
@pytest.mark.parametrize("flag", [("--solver-cmd", "/nonexistent/solver"), ("--solver", "no-such-solver")])
def test_a_missing_solver_fails_even_when_the_presolve_could_answer(
    tmp_path: Path, scene: str, flag: tuple[str, str]
) -> None:
    if scene == "direct":
        scene = str(tmp_path / "open.yaml")
        Path(scene).write_text("space: [10, 10]\nstart: [0, 0]\ngoal: [10, 10]\nsegments: 2\n")
    done, _ = planc("--solve", scene, *flag)
    assert done.returncode == 3, done.stdout
    assert done.stdout == "" and done.stderr.startswith("planc: "), done.stderr
    good, _ = planc("--solve", scene, "--format", "json")  # no solver named: the presolve answers
    assert good.returncode in (0, 1) and '"solver": "presolve"' in good.stdout


def test_the_memory_limit_holds_in_the_solver_only(tmp_path: Path, marker: str) -> None:
    grab = f"{sys.executable} -c 'x = bytearray(1 << 30)' {marker}"  # 1 GiB
    solver = wrapper(tmp_path, f"cat > /dev/null\n{grab}\necho sat")
    done, _ = planc("--solve", MAZE, "--solver-cmd", solver, "--memory", "200", "--timeout", "30")
    assert done.returncode == 3, done.stdout + done.stderr
    assert "memory limit of 200 MB" in done.stderr.splitlines()[0] and "MemoryError" in done.stderr
    assert_none_left(marker)
    free, _ = planc("--solve", MAZE, "--solver", "yices", "--memory", "200")  # a real solver fits
    assert free.returncode == 0, free.stderr


def test_endless_output_is_stopped_and_planc_stays_small(tmp_path: Path) -> None:
    solver = wrapper(tmp_path, "exec yes 'garbage, and more garbage'")
    # Started from a small launcher: Linux counts the parent's peak into a child's
    # ru_maxrss at exec, so planc started straight from this (large) pytest process
    # would be charged for pytest's memory.
    launcher = (
        "import resource, subprocess, sys; "
        "code = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL).returncode; "
        "print(code, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)"
    )
    done = subprocess.run(
        [sys.executable, "-c", launcher, *PLANC, "--solve", MAZE, "--solver-cmd", solver, "--timeout", "60"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    code, peak = (int(v) for v in done.stdout.split())
    assert code == 3
    assert f"printed more than {OUTPUT_LIMIT >> 20} MB; stopped" in done.stderr
    assert peak < 200_000  # KiB: planc kept 16 MB of it, not all


@pytest.mark.parametrize(
    ("body", "phrase"),
    [
        ("exec 0<&-\nsleep 0.2\nexit 0", "gave no answer (exit code 0)"),
        ("exec 0<&-\nsleep 0.2\necho sat", "answered sat but gave no model"),
        ("head -c 10 > /dev/null\nexit 0", "gave no answer (exit code 0)"),
    ],
    ids=["close-stdin-exit-0", "close-stdin-sat", "read-a-little"],
)
def test_a_solver_that_closes_early_or_says_nothing_is_a_failure(
    tmp_path: Path, body: str, phrase: str
) -> None:
    done, _ = planc("--solve", MAZE, "--solver-cmd", wrapper(tmp_path, body), "--timeout", "10")
    assert done.returncode == 3 and phrase in done.stderr, done.stderr


def test_a_session_ends_its_whole_group(tmp_path: Path, marker: str) -> None:
    """The benchmark workers' long-lived sessions: a timeout ends the group too."""
    solver = wrapper(tmp_path, child(marker))
    adapter = SessionSolver("wrapped", [solver])
    with pytest.raises(SolverError, match="timed out after 1 s"):
        adapter.check(Job(read_scene(MAZE)), timeout=1)
    assert_none_left(marker)
