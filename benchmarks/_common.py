"""Shared by the benchmark scripts: run this checkout's planc as an installed one would."""

from __future__ import annotations

import contextlib
import functools
import os
import subprocess
import sys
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
        [
            sys.executable,
            "-c",
            "import smtlib_planner.planner.runner, smtlib_planner.smt.compile, smtlib_planner.cli.planc",
        ],
        env=planc_env(),
        check=True,
    )


def maps_folder(argv: list[str] | None = None) -> Path:
    """The folder of Moving AI maps an experiment reads: its first argument, else
    PLANC_MAPS, else the maps bundled in `scenes/maps` (never a folder outside the
    repository that a checkout may not have)."""
    argv = sys.argv[1:] if argv is None else argv
    given = argv[0] if argv else os.environ.get("PLANC_MAPS")
    folder = Path(given) if given else ROOT / "scenes" / "maps"
    if not folder.is_dir():
        raise SystemExit(f"{folder}: no such folder of .map files (an argument, or PLANC_MAPS)")
    return folder


def bounded(work: Any, args: tuple[Any, ...], seconds: float) -> Any:
    """`work(*args)` in a child process stopped (with what it started) after `seconds` of wall
    clock: its return value, or None when it ran out of time.  A benchmark's bound on a
    whole call, where planc's `timeout` bounds each solver call."""
    import multiprocessing
    import signal

    box: Any = multiprocessing.Queue()

    def child() -> None:
        os.setsid()  # its solvers in its own process group: stopped with it
        box.put(work(*args))

    process = multiprocessing.get_context("fork").Process(target=child)
    process.start()
    process.join(seconds)
    if process.is_alive():
        with contextlib.suppress(ProcessLookupError):  # it ended just now
            os.killpg(process.pid, signal.SIGKILL)
        process.join()
        return None
    return box.get() if not box.empty() else None


MAPF_MAPS = ("maze-32-32-4", "empty-48-48", "random-64-64-20", "room-64-64-16", "warehouse-20-40-10-2-1")


def mapf_arguments(description: str, agents: str) -> Any:
    """The fleet benchmarks' arguments: the maps' folder, --agents K,K, --timeout S, --maps."""
    import argparse

    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("maps", nargs="?", help="the Moving AI maps' folder (PLANC_MAPS, else scenes/maps)")
    parser.add_argument("--agents", default=agents)
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("--margins", default="1,2,3,4,6")
    parser.add_argument("--maps", dest="names", default=",".join(MAPF_MAPS))
    return parser.parse_args()


def mapf_scenarios(args: Any) -> Any:
    """(map name, K, a function of no argument that makes the scene) for each map of
    `args.names` in the maps' folder that has its `-random-1.scen`, and each K: the first
    K agents as robots (`planc import --agents`; made when called, so a caller may set
    `importer.AGENT_MARGIN` first)."""
    from smtlib_planner.cli.importer import agents_scene
    from smtlib_planner.scene.maps import read_map

    folder = maps_folder([args.maps] if args.maps else [])
    for name in args.names.split(","):
        path, scen = folder / f"{name}.map", folder / f"{name}-random-1.scen"
        if not path.exists() or not scen.exists():
            continue
        grid = read_map(str(path))
        for k in (int(v) for v in args.agents.split(",")):
            made = functools.partial(agents_scene, str(path), grid, str(scen), 0, k)
            yield name, k, grid, (lambda made=made: made()[0])
