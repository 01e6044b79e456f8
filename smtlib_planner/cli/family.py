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
    print(f"family: {len(manifest)} files in {args.out}; manifest {args.out}/manifest.csv")
    for line in summary(manifest):
        print(f"  {line}")
    return 0


def summary(manifest: list[dict[str, str]]) -> list[str]:
    """Per family, in words: how many files of each status (an incremental file: how many
    checks), in which logics."""
    by_family: dict[str, list[dict[str, str]]] = collections.defaultdict(list)
    for row in manifest:
        by_family[row["family"]].append(row)
    out = []
    for name, rows in sorted(by_family.items()):
        logics = ", ".join(sorted({r["logic"] for r in rows}))
        checks = [r["status"].count(",") + 1 for r in rows if "," in r["status"]]
        if checks:
            words = f"{len(rows)} files of {min(checks)}-{max(checks)} checks each"
        else:
            statuses = collections.Counter(r["status"] for r in rows)
            words = ", ".join(f"{n} {s}" for s, n in sorted(statuses.items()))
        out.append(f"{name}: {words} ({logics})")
    return out
