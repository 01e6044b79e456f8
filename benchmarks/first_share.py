"""Where is `auto` better full than lazy?  By the lazy loop's policy and the share of the
obstacles its first round loads, measured the way a user runs planc, fitted on one split
and checked on the other.

    PLANC_MAPS=../shared/maps python benchmarks/first_share.py measure [ROUNDS [LOW]] > ROWS.tsv
    python benchmarks/first_share.py table ROWS.tsv > OUT.md

The scenes: `auto_corpus.corpus(split)`'s maps, gen2d and table1 families with at least
LAZY_FROM obstacles (where `auto` was lazy) whose first-round share (`lazy.first_round`) is
at least LOW (0: all of them).  gen3d is left out: its k takes minutes a scene to find,
and its shares are at most 0.04 (`first_round` on each of its scenes, printed), so no rule
below changes it.  Each scene is run as `planc --solve --solver yices --strategy
full|lazy SCENE`, one process per run, wall clock, best of ROUNDS taken in turn, statuses
checked to agree.

`table` scores the rules "lazy, but full where the policy is `near` and the share is at
least S" (and the same for every policy) by total seconds over sum(better of full and
lazy per scene), picks S on the fit split (ties: the largest S), and reports it on the
validation split, which the fit never saw (other maps, other seeds), per family.
"""

from __future__ import annotations

import csv
import os
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

from _common import PLANC, planc_env, warm_up
from auto_corpus import corpus

from smtlib_planner.choices import LAZY_FROM
from smtlib_planner.planner.lazy import first_round

FAMILIES = ("maps", "gen2d", "table1")
FIELDS = ("split", "family", "scene", "obstacles", "policy", "share", "full", "lazy")


def wall(scene_file: str, strategy: str) -> tuple[float, str]:
    argv = [*PLANC, "--solve", "--solver", "yices", "--strategy", strategy, scene_file]
    t0 = time.perf_counter()
    done = subprocess.run(argv, capture_output=True, text=True, env=planc_env())
    seconds = time.perf_counter() - t0
    if done.returncode not in (0, 1):
        raise SystemExit(f"{argv}: exit {done.returncode}: {done.stderr[-300:]}")
    return seconds, "sat" if done.returncode == 0 else "unsat"


def measure(rounds: int, low: float) -> None:
    warm_up()
    out = csv.writer(sys.stdout, delimiter="\t")
    out.writerow(FIELDS)
    with tempfile.TemporaryDirectory() as tmp:
        for split in ("fit", "validate"):
            for family in FAMILIES:
                for fam, label, scene in corpus(split, family):
                    if len(scene.obstacles) < LAZY_FROM:
                        continue
                    policy, share = first_round(scene)
                    if share < low:
                        continue
                    path = Path(tmp) / "scene.yaml"
                    path.write_text(scene.to_yaml())
                    best = {"full": float("inf"), "lazy": float("inf")}
                    statuses = set()
                    for _ in range(rounds):
                        for strategy in best:
                            seconds, status = wall(str(path), strategy)
                            best[strategy] = min(best[strategy], seconds)
                            statuses.add(status)
                    if len(statuses) != 1:
                        raise SystemExit(f"{label}: full and lazy disagree ({statuses})")
                    row = (split, fam, label, len(scene.obstacles), policy, f"{share:.4f}")
                    out.writerow((*row, f"{best['full']:.4f}", f"{best['lazy']:.4f}"))
                    sys.stdout.flush()
            for _, label, scene in corpus(split, "gen3d") if os.environ.get("PLANC_GEN3D") else ():
                print(f"gen3d {label}: first round {first_round(scene)}", file=sys.stderr)


Row = dict[str, str]


def pick(row: Row, threshold: float | None, near_only: bool) -> float:
    """The seconds of the rule's pick (`threshold` None: lazy always, the old rule)."""
    full, lazy = float(row["full"]), float(row["lazy"])
    if threshold is None or (near_only and row["policy"] != "near"):
        return lazy
    return full if float(row["share"]) >= threshold else lazy


def score(rows: list[Row], threshold: float | None, near_only: bool) -> tuple[float, float]:
    """Total over the better per scene, and the worst scene's ratio."""
    better = sum(min(float(r["full"]), float(r["lazy"])) for r in rows)
    worst = max(pick(r, threshold, near_only) / min(float(r["full"]), float(r["lazy"])) for r in rows)
    return sum(pick(r, threshold, near_only) for r in rows) / better, worst


def table(path: str) -> None:
    with open(path, encoding="utf-8") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    fit = [r for r in rows if r["split"] == "fit"]
    validate = [r for r in rows if r["split"] == "validate"]
    print(f"# python benchmarks/first_share.py table {path}: best of its rounds, one process per run")
    print()
    print("Every rule, scored on both splits (total / sum of the better per scene; the worst scene):")
    print()
    print("| rule | fit | fit worst | validate | validate worst |")
    print("|---|---:|---:|---:|---:|")
    thresholds = sorted({round(float(r["share"]), 2) for r in fit}, reverse=True)
    chosen = {}
    for near_only in (True, False):
        what = "policy near and share from" if near_only else "share from"
        print(f"| lazy always (the old rule) | {score(fit, None, near_only)[0]:.3f} | "
              f"{score(fit, None, near_only)[1]:.2f} | {score(validate, None, near_only)[0]:.3f} | "
              f"{score(validate, None, near_only)[1]:.2f} |")  # fmt: skip
        for s in thresholds:
            (a, b), (c, d) = score(fit, s, near_only), score(validate, s, near_only)
            print(f"| full where {what} {s:.2f} | {a:.3f} | {b:.2f} | {c:.3f} | {d:.2f} |")
        # reverse order: ties go to the largest threshold
        chosen[near_only] = min(thresholds, key=lambda s, n=near_only: score(fit, s, n)[0])
    best = chosen[True]
    print()
    print(f"Chosen on the fit split: full where the policy is near and the share is {best:.2f} or more.")
    print("Per family of the validation split (seconds):")
    print()
    print(
        "| family | scenes | lazy always | the rule | the better of the two | lazy / better | rule / better |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|")
    by_family = defaultdict(list)
    for row in validate:
        by_family[row["family"]].append(row)
    for family, part in [*sorted(by_family.items()), ("all", validate)]:
        better = sum(min(float(r["full"]), float(r["lazy"])) for r in part)
        old = sum(pick(r, None, True) for r in part)
        new = sum(pick(r, best, True) for r in part)
        ratios = f"{old / better:.2f} | {new / better:.2f}"
        print(f"| {family} | {len(part)} | {old:.2f} | {new:.2f} | {better:.2f} | {ratios} |")
    print()
    print("| split | scene | obstacles | policy | share | full s | lazy s | lazy / full | the rule |")
    print("|---|---|---:|---|---:|---:|---:|---:|---|")
    for row in sorted(rows, key=lambda r: (r["split"], float(r["share"]))):
        full, lazy = float(row["full"]), float(row["lazy"])
        rule = "full" if pick(row, best, True) == full and full != lazy else "lazy"
        cells = f"{row['policy']} | {float(row['share']):.2f} | {full:.3f} | {lazy:.3f} | {lazy / full:.2f}"
        print(f"| {row['split']} | {row['scene']} | {int(row['obstacles']):,} | {cells} | {rule} |")


if __name__ == "__main__":
    if len(sys.argv) >= 2 and sys.argv[1] == "measure":
        measure(
            int(sys.argv[2]) if len(sys.argv) > 2 else 3, float(sys.argv[3]) if len(sys.argv) > 3 else 0.0
        )
    elif len(sys.argv) == 3 and sys.argv[1] == "table":
        table(sys.argv[2])
    else:
        raise SystemExit(__doc__)
