"""One fake SMT-LIB2 solver for every fault test: a pipe solver (one script, read to its
end) and a long-lived session (scripts that each end with planc's `(echo "planc-K")`)
alike.  It reads each script whole, then behaves as told: `fake(tmp_path, "sat-lying")`
is its command line."""

from __future__ import annotations

import sys
from pathlib import Path

PROGRAM = r"""
import os, sys, time

behaviour = sys.argv[1]
if behaviour == "close-input":  # answers a script it never read
    os.close(0)
    print("unsat", flush=True)
    sys.exit(0)


def scripts():
    lines = []
    for line in sys.stdin:
        lines.append(line)
        if line.startswith('(echo "planc-'):  # a session's script ends here
            yield "".join(lines), line.split('"')[1]
            lines = []
    if lines:  # a pipe solver's one script, read to its end
        yield "".join(lines), None


def say(*lines):
    print(*lines, sep="\n", flush=True)


for text, mark in scripts():
    names = text.split("(get-value (")[1].split(")")[0].split() if "(get-value (" in text else []
    zeros = "(" + " ".join(f"({n} 0)" for n in names) + ")"  # a model that is a lie
    end = [mark] if mark else []
    if behaviour == "crash":
        os.kill(os.getpid(), 11)
    elif behaviour == "hang":
        time.sleep(60)
    elif behaviour == "garbage":
        say("hello, I am not a solver", *end)
    elif behaviour == "error-then-sat":
        say('(error "line 12: unknown logic")', "sat", zeros, *end)
    elif behaviour == "unknown":
        say("unknown", *end)
    elif behaviour == "sat-no-model":
        say("sat", *end)
    elif behaviour == "sat-error-model":
        say("sat", '(error "model not available")', *end)
    elif behaviour == "sat-lying":
        say("sat", zeros, *end)
    elif behaviour == "unbalanced":
        say("sat", "((o 0) (x0", *end)
    elif behaviour == "silent":
        say(*end)
    elif behaviour == "deep":
        say("sat", "(" * 3000, *end)
    elif behaviour == "exit-1-sat":
        say("sat", zeros)
        sys.exit(1)
    elif behaviour == "exit-after-sat":
        say("sat", zeros)
        sys.exit(0)
    else:
        raise SystemExit(f"fake solver: no behaviour {behaviour!r}")
"""

BEHAVIOURS = (
    "crash", "hang", "garbage", "error-then-sat", "unknown", "sat-no-model", "sat-error-model",
    "sat-lying", "unbalanced", "silent", "exit-1-sat", "exit-after-sat", "deep", "close-input",
)  # fmt: skip


def fake(tmp_path: Path, behaviour: str) -> list[str]:
    """The fake solver's command line, told to behave as `behaviour`."""
    assert behaviour in BEHAVIOURS, behaviour
    program = tmp_path / "fake_solver.py"
    if not program.exists():
        program.write_text(PROGRAM)
    return [sys.executable, str(program), behaviour]
