"""Several robots on the Moving AI maps, beside a grid MAPF solver (pymapf) on the same agents.

    python benchmarks/fleet.py [MAPS] [--agents 2,4,8,16] [--timeout S] [--maps a,b] \
        > benchmarks/records/fleet.md

For each map and K: the first K problems of its `-random-1.scen` as K robots
(`planc import MAP --agents K`, each robot's N its own fewest + 2), then in this process:

- planc, default strategy (lazy robot pairs on yices' incremental form): the time to a
  checked plan, its makespan, the pairs of robots kept apart;
- planc `--minimize makespan`: the least makespan within the N's and the time to prove it;
- pymapf's CBS (optimal sum of costs) and LaCAM (fast, suboptimal) on the same agents as a
  discrete problem (vertex and swap conflicts; pymapf allows following, planc does not),
  each in a child process stopped at the timeout: solved, makespan, time.

Times are wall-clock seconds of the whole call, each in a child process stopped at the
timeout (import excluded). `-` is a timeout.
"""

from __future__ import annotations

import time
from typing import Any

from _common import bounded, mapf_arguments, mapf_scenarios

import smtlib_planner as planc
from smtlib_planner.errors import SolverError


def _timed(scene: Any, minimize: str | None) -> tuple[Any, ...] | None:
    t0 = time.perf_counter()
    try:
        result = planc.plan(scene, minimize=minimize)
    except SolverError:
        return None
    pairs = (result.pairs.added, result.pairs.of) if result.pairs else (None, None)
    return result.status, result.makespan, *pairs, time.perf_counter() - t0


def planc_runs(scene: Any, timeout: float) -> dict[str, Any]:
    """planc's plan and its least makespan, each in a child process bounded by `timeout`."""
    out: dict[str, Any] = {"status": "timeout"}
    first = bounded(_timed, (scene, None), timeout)
    if first is None:
        return out
    out["status"], out["makespan"], out["pairs"], out["of"], out["plan"] = first
    if out["status"] == "sat":
        best = bounded(_timed, (scene, "makespan"), timeout)
        if best is not None:
            out["least"], out["prove"] = best[1], best[4]
    return out


def _peer(algorithm: str, rows: list[list[int]], agents: list[tuple[Any, Any]]) -> tuple[Any, Any, Any]:
    import pymapf

    problem = pymapf.MAPFProblem(
        pymapf.GridMap(rows), [pymapf.Agent(f"a{i}", s, g) for i, (s, g) in enumerate(agents)]
    )
    t0 = time.perf_counter()
    solution = pymapf.solve(problem, algorithm)
    solved = solution is not None and bool(solution.paths)
    return solved, getattr(solution, "makespan", None), time.perf_counter() - t0


def peer(algorithm: str, scene: Any, grid: Any, timeout: float) -> tuple[Any, Any, Any]:
    """(solved, makespan, seconds) of pymapf's `algorithm`, or ("-", "-", "-") at the timeout."""
    rows = [[int(v) for v in row] for row in grid.blocked.tolist()]
    agents = [((r.start[1], r.start[0]), (r.goal[1], r.goal[0])) for r in scene.robots]  # (row, column)
    found = bounded(_peer, (algorithm, rows, agents), timeout)
    return ("-", "-", "-") if found is None else found


def show(value: Any) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.2f}"
    return str(value)


def main() -> None:
    args = mapf_arguments(__doc__.splitlines()[0], "2,4,8,16")
    print("| map | K | planc plan s | makespan | pairs kept apart | least makespan | proved in s |"
          " CBS solved | CBS makespan | CBS s | LaCAM solved | LaCAM makespan | LaCAM s |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, k, grid, make in mapf_scenarios(args):
        scene = make()
        ours = planc_runs(scene, args.timeout)
        cbs = peer("cbs", scene, grid, args.timeout)
        lacam = peer("lacam", scene, grid, args.timeout)
        plan = show(ours.get("plan")) if ours["status"] != "timeout" else "-"
        pairs = f"{ours.get('pairs')} of {ours.get('of')}" if ours.get("pairs") is not None else "-"
        cells = [
            name,
            k,
            plan,
            show(ours.get("makespan")),
            pairs,
            show(ours.get("least")),
            show(ours.get("prove")),
        ]
        cells += [show(v) for v in (*cbs, *lacam)]
        print("| " + " | ".join(str(c) for c in cells) + " |", flush=True)
    print()
    print(
        f"Each call bounded by {args.timeout:g} s of wall clock (planc: the plan, then the least makespan)."
    )


if __name__ == "__main__":
    main()
