"""Shared by the benchmark scripts: run this checkout's planc as an installed one would."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

PLANC = [sys.executable, "-m", "smtlib_planner"]


def planc_env() -> dict[str, str]:
    """This checkout first on the path, with bytecode caching on (as after pip install),
    whatever PYTHONDONTWRITEBYTECODE the shell has."""
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def warm_up() -> None:
    """One run that writes the bytecode caches, so timed runs do not compile."""
    subprocess.run([*PLANC, "--version"], env=planc_env(), check=True, capture_output=True)
    subprocess.run(
        [
            sys.executable,
            "-c",
            "import smtlib_planner.planner.runner, smtlib_planner.smt.compile, smtlib_planner.cli.planc",
        ],
        env=planc_env(),
        check=True,
    )
