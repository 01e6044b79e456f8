"""Shared by the benchmark scripts: run this checkout's planc as an installed one would,
and measure ways of solving side by side."""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from collections.abc import Iterable
from pathlib import Path
from typing import Any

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
        [sys.executable, "-c", "import smtlib_planner.runner, smtlib_planner.compile"],
        env=planc_env(),
        check=True,
    )


class Patched:
    """An adapter that runs with `owner.attr` set to `value` during each check: a variant
    of planc kept only for a side-by-side measurement (restored afterwards)."""

    def __init__(self, adapter: Any, owner: Any, attr: str, value: Any) -> None:
        self.adapter, self.owner, self.attr, self.value = adapter, owner, attr, value
        self.name = adapter.name

    def prepare(self, job: Any) -> None:
        self.adapter.prepare(job)

    def check(self, job: Any, timeout: float | None) -> Any:
        before = getattr(self.owner, self.attr)
        setattr(self.owner, self.attr, self.value)
        try:
            return self.adapter.check(job, timeout)
        finally:
            setattr(self.owner, self.attr, before)


def side_by_side(ways: dict[str, Any], scenes: Iterable[Any], presolve: bool, alternate: bool = True) -> str:
    """Each scene solved by every way (the order reversed every other scene when
    `alternate`), the answers compared; the table cells of mean seconds per scene, each
    with its ratio to the first way's."""
    from smtlib_planner.runner import run

    times: dict[str, list[float]] = {name: [] for name in ways}
    for i, scene in enumerate(scenes):
        order = list(ways.items())
        statuses = set()
        for name, adapter in reversed(order) if alternate and i % 2 == 0 else order:
            t0 = time.perf_counter()
            statuses.add(run(scene, adapter, presolve=presolve).status)
            times[name].append(time.perf_counter() - t0)
        assert len(statuses) == 1, (scene.name, statuses)
    base = statistics.mean(next(iter(times.values())))
    return " | ".join(f"{statistics.mean(t):.4f} ({statistics.mean(t) / base:.2f})" for t in times.values())


def warm(ways: dict[str, Any]) -> None:
    """One solve each: sessions started, libraries loaded, before anything is timed."""
    from smtlib_planner.generate import random_scene
    from smtlib_planner.runner import run

    for adapter in ways.values():
        run(random_scene((10, 10, 10), 2, 6, 0, clearance=1), adapter, presolve=False)
