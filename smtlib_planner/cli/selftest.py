"""`planc selftest`: random scenes, every installed SMT solver and both encodings against
the exact grid planner."""

from __future__ import annotations

import argparse

from ..errors import UsageError
from .common import seconds

DESCRIPTION = (
    "Differential test: random scenes, every installed SMT solver and both encodings against "
    "the exact grid planner; disagreements are written out as minimal scene files."
)
EPILOG = "Exit codes: 0 all agree, 3 some disagreement (see the files written)."


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--count", type=int, default=1000, help="number of random scenes (1000)")
    p.add_argument("--seed", type=int, default=0, help="random seed (0)")
    p.add_argument("--solver", metavar="NAMES", help="comma-separated solvers (default: every installed)")
    p.add_argument("--timeout", type=seconds, default=60.0, help="limit on each solver call (60 s)")
    p.add_argument("--out", default="selftest-failures", help="folder for disagreement scenes")
    p.add_argument("--jobs", type=int, default=1, help="worker processes (1)")
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run the scenes on a dask.distributed cluster (e.g. tcp://host:8786) instead of --jobs "
        "local processes; its workers need planc and the solvers installed (pip install 'planc[dask]')",
    )
    p.add_argument(
        "--quiet", action="store_true", help="no progress (a bar on a terminal, else a line every 30 s)"
    )


def run(args: argparse.Namespace) -> int:
    return _run(args)


def _run(args: argparse.Namespace) -> int:
    from ..experiments.selftest import selftest
    from ..solvers.registry import spec_of

    names = [n.strip() for n in args.solver.split(",")] if args.solver else None
    for name in names or []:
        spec_of(name)  # unknown names fail now, with a hint
    if args.count < 1 or args.jobs < 1:
        raise UsageError("--count and --jobs must be >= 1")
    counts, written = selftest(
        args.count,
        args.out,
        seed=args.seed,
        solver_names=names,
        timeout=args.timeout,
        progress=not args.quiet,
        jobs=args.jobs,
        scheduler=args.scheduler,
    )
    shown = ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
    print(f"selftest: {args.count} scenes, seed {args.seed}: {shown}")
    for path in written:
        print(f"disagreement written to {path}")
    return 3 if written else 0
