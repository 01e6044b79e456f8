"""`planc bench table1|sweep-n|sweep-d|sweep-length|peers`: the paper's results, regenerated."""

from __future__ import annotations

import argparse
import os
import time

from ..errors import UsageError
from .common import seconds

DESCRIPTION = (
    "Regenerate the paper's Table I (OUT/table1.csv and OUT/table1.md, each row beside the "
    "paper's numbers) or Figures 3-10 (OUT/sweep-*.csv and .png)."
)
# peers' default rows: small to large, few and many obstacles
PEER_ROWS = "20:4:8,40:32:12,160:8:10,160:64:14,640:16:10,640:256:16"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "what",
        choices=("table1", "sweep-n", "sweep-d", "sweep-length", "peers"),
        help="table1; sweep-n (Figs 3-6: N = 2..20); sweep-d (Figs 7-8: d = 1..20); "
        "sweep-length (Figs 9-10: L = 10..480); peers (planc, the grid planner and OMPL's "
        "RRTConnect on Table I rows: OUT/peers.csv and .md)",
    )
    p.add_argument(
        "problems",
        nargs="*",
        metavar="PROBLEM.cfg",
        help="peers: OMPL.app problems, planned by planc (imported with --rotations) and by OMPL's "
        "RRTConnect in SE(3) with FCL, each path checked by FCL: OUT/peers-se3.csv and .md",
    )
    p.add_argument("--budget", type=seconds, help="peers: RRTConnect's time per scene (1 s; 30 s a .cfg)")
    p.add_argument(
        "--rotations", default="auto", metavar="SET", help="peers of a .cfg: planc's rotation set (auto)"
    )
    p.add_argument(
        "--resolution",
        type=float,
        metavar="R",
        help="peers of a .cfg: planc's cell side (the longest side / 64)",
    )
    p.add_argument(
        "--up", choices=("x", "y", "z"), default="y", help="peers of a .cfg: the up axis of yaw:K (y)"
    )
    p.add_argument(
        "--motions",
        default="0.1,1",
        metavar="P,...",
        help="peers of a .cfg: RRTConnect's motion checks, in percent of the space's extent, one run "
        "each (0.1 as OMPL.app plans, 1 OMPL's default)",
    )
    p.add_argument("--rows", metavar="W:M:N,...", help="rows to run (default: all 42 of Table I)")
    p.add_argument("--seeds", type=int, default=100, help="scenes per row (100, as the paper)")
    p.add_argument("--solver", metavar="NAME", help="solver (default: the fastest installed)")
    p.add_argument("--jobs", type=int, default=1, help="worker processes (1)")
    p.add_argument(
        "--quiet", action="store_true", help="no progress (a bar on a terminal, else a line every 30 s)"
    )
    p.add_argument("--timeout", type=seconds, help="limit on each solver call")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument(
        "--ompl-log",
        metavar="FILE",
        help="also write this run's instances in OMPL's benchmark log format (one planner per "
        "solver or peer; ompl_benchmark_statistics.py reads it for Planner Arena)",
    )
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run the scenes on a dask.distributed cluster (e.g. tcp://host:8786) instead of "
        "--jobs local processes; its workers need planc installed (pip install 'planc[dask]')",
    )


def run(args: argparse.Namespace) -> int:
    return _run(args)


def _run(args: argparse.Namespace) -> int:
    from ..scene.paper import parse_rows
    from ..solvers.registry import default_solver, get_solver

    if args.seeds < 1 or args.jobs < 1:
        raise UsageError("--seeds and --jobs must be >= 1")
    if args.budget is not None and args.what != "peers":
        raise UsageError("--budget is for peers")
    if args.rows and args.what not in ("table1", "peers"):
        raise UsageError("--rows is for table1 and peers; each sweep has the paper's rows")
    if args.problems:
        return _se3_peers(args)
    solver = get_solver(args.solver).name if args.solver else default_solver().name
    if args.what == "table1":
        return _table1(args, parse_rows(args.rows), solver)
    if args.what == "peers":
        from ..experiments.peers import peers

        rows = parse_rows(args.rows or PEER_ROWS)
        budget = args.budget or 1.0
        peers(
            rows, args.out, seeds=args.seeds, budget=budget, jobs=args.jobs, scheduler=args.scheduler,
            progress=not args.quiet, ompl_log=args.ompl_log, solver=solver, timeout=args.timeout,
        )  # fmt: skip
        print(f"wrote {os.path.join(args.out, 'peers.csv')} and {os.path.join(args.out, 'peers.md')}")
        return 0
    from ..experiments.sweeps import SWEEPS, run_sweep

    sweep = SWEEPS[args.what]
    csv_path = run_sweep(
        sweep,
        args.out,
        solver=solver,
        seeds=args.seeds,
        jobs=args.jobs,
        timeout=args.timeout,
        scheduler=args.scheduler,
        progress=not args.quiet,
        ompl_log=args.ompl_log,
    )
    print(f"wrote {csv_path} and {csv_path[:-4]}.png")
    return 0


def _se3_peers(args: argparse.Namespace) -> int:
    """`planc bench peers PROBLEM.cfg ...`: planc beside OMPL's RRTConnect in SE(3)."""
    from ..experiments import se3
    from ..scene.rotations import parse_set

    if args.what != "peers" or args.rows:
        raise UsageError("PROBLEM.cfg files are for peers, without --rows")
    try:
        rotations = parse_set(args.rotations)
    except ValueError as exc:
        raise UsageError(f"--rotations: {exc}") from None
    try:
        motions = tuple(float(v) / 100 for v in args.motions.split(","))
    except ValueError:
        raise UsageError(f"--motions: percents separated by commas, got {args.motions!r}") from None
    if not all(0 < v <= 0.5 for v in motions):
        raise UsageError(f"--motions: each share above 0 and at most 50 (percent), got {args.motions!r}")
    seeds = 1 if args.seeds == 100 else args.seeds  # the paper's 100 scenes a row are not RRT runs
    up = "xyz".index(args.up)
    rows = se3.compare(args.problems, args.budget or 30.0, rotations, args.resolution, seeds, up, motions)
    csv_path, md_path = se3.write(rows, args.out)
    print(f"wrote {csv_path} and {md_path}")
    return 0


def _table1(args: argparse.Namespace, rows: list[tuple[int, int, int]], solver: str) -> int:
    from ..experiments.table1 import summary, table1

    t0, clock = time.perf_counter(), dict[str, float]()
    results = table1(
        rows,
        args.out,
        seeds=args.seeds,
        solver=solver,
        jobs=args.jobs,
        timeout=args.timeout,
        scheduler=args.scheduler,
        progress=not args.quiet,
        clock=clock,
        ompl_log=args.ompl_log,
    )
    print(f"wrote {os.path.join(args.out, 'table1.csv')} and {os.path.join(args.out, 'table1.md')}")
    passes = "".join(f", {name} {s:.1f} s" for name, s in clock.items())
    print(f"{summary(results)}; {time.perf_counter() - t0:.1f} s wall{passes}")
    return 0
