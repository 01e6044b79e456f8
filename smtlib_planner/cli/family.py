"""`planc family OUT`: SMT-LIB benchmark files in the library's layout, with a manifest."""

from __future__ import annotations

import argparse
import collections

from ..errors import UsageError
from .common import seconds

DESCRIPTION = (
    "Write a family of SMT-LIB benchmark files (OUT/non-incremental/<LOGIC>/<YYYYMMDD>-planc-"
    "<family>/*.smt2) and OUT/manifest.csv: Table I instances, the phase transition (N = the "
    "fewest segments and one less), length-bounded pairs (QF_LIA), --scenes files and --maps "
    "Moving AI maps (at the fewest segments and one less, in both planar encodings); every "
    "status decided by solving (yices and z3 agree, the path checked, the grid planner too)."
)
DEFAULT_ROWS = "20:4:8,40:16:10,80:32:12,160:64:14,320:128:14"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("out", metavar="OUT", help="output folder")
    p.add_argument("--rows", metavar="W:M:N,...", help=f"Table I rows ({DEFAULT_ROWS})")
    p.add_argument("--seeds", type=int, default=3, help="scenes per row (3)")
    p.add_argument("--scenes", nargs="*", default=[], metavar="FILE", help="scene files: the crafted family")
    p.add_argument(
        "--maps",
        nargs="*",
        default=[],
        metavar="MAP",
        help="Moving AI .map files, each with its .scen beside it: the maps and maps-stair families",
    )
    p.add_argument(
        "--families",
        default="tablei,phase,length,incremental",
        help="which families (tablei,phase,length,incremental)",
    )
    p.add_argument("--jobs", type=int, default=1, help="worker processes (1)")
    p.add_argument(
        "--quiet", action="store_true", help="no progress (a bar on a terminal, else a line every 30 s)"
    )
    p.add_argument("--scheduler", metavar="ADDRESS", help="a dask.distributed cluster instead of --jobs")
    p.add_argument("--timeout", type=seconds, default=60.0, help="limit on each status solve (60 s)")
    p.add_argument(
        "--fresh",
        action="store_true",
        help="start over: ignore what an interrupted run on OUT finished (by default it is kept)",
    )


def run(args: argparse.Namespace) -> int:
    return _run(args)


def _run(args: argparse.Namespace) -> int:
    from ..bench.family import FAMILIES, family
    from ..bench.table1 import parse_rows

    if args.seeds < 0 or args.jobs < 1:
        raise UsageError("--seeds must be >= 0 and --jobs >= 1")
    chosen = [f.strip() for f in args.families.split(",") if f.strip()]
    unknown = [f for f in chosen if f not in FAMILIES]
    if unknown:
        raise UsageError(f"--families: {unknown[0]!r} is not one of {', '.join(FAMILIES)}")
    rows = parse_rows(args.rows or DEFAULT_ROWS)
    manifest = family(
        args.out, rows, seeds=args.seeds, scenes=args.scenes, maps=args.maps, families=chosen,
        jobs=args.jobs, scheduler=args.scheduler, timeout=args.timeout, fresh=args.fresh,
        progress=not args.quiet,
    )  # fmt: skip
    counts = collections.Counter((r["family"], r["logic"], _status(r["status"])) for r in manifest)
    shown = ", ".join(f"{f}/{lg} {st} {n}" for (f, lg, st), n in sorted(counts.items()))
    print(f"family: {len(manifest)} files in {args.out} ({shown}); manifest {args.out}/manifest.csv")
    return 0


def _status(text: str) -> str:
    """A file's status, or an incremental file's count of checks."""
    return text if "," not in text else f"{text.count(',') + 1} checks"
