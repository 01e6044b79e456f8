"""Fit `auto`'s strategy rule on the fit split, and score it on the validation split that the
fitting never saw (both measured by `benchmarks/auto.py measure`).

    python benchmarks/auto_fit.py benchmarks/records/auto-fit.tsv benchmarks/records/auto-validate.tsv \
        > benchmarks/records/auto-fit.md

A rule picks lazy or full from a scene's features (`auto.features`).  The
candidates: lazy from T obstacles (one T, or one per dimension), optionally only where the
zones' coverage is at most C.  A rule's score on a split is the worst, over the families
and the whole split, of sum(seconds of the strategy it picks) / sum(seconds of the better
of full and lazy per scene): 1.0 is an oracle.  Among the rules within 2% of the best
score on the fit split, the simplest (fewest conditions) is taken, and of those the one
with the smallest geometric mean of the per-scene ratios (sums weigh the slow scenes; the
mean counts a small scene as much as a large one).
"""

from __future__ import annotations

import itertools
import math
import sys
from collections import defaultdict
from collections.abc import Callable

from auto import read

Row = dict[str, str]
Rule = Callable[[Row], bool]  # True: lazy

THRESHOLDS = (0, 50, 100, 200, 300, 400, 600, 800, 1000, 1500, 2000, 3000, 5000, 10**9)
COVERAGES = (0.1, 0.3, 0.5, 0.8, 1.0, 1.5, 10**9)


def score(rows: list[Row], lazy: Rule) -> tuple[float, dict[str, float]]:
    picked: dict[str, float] = defaultdict(float)
    best: dict[str, float] = defaultdict(float)
    for r in rows:
        t_full, t_lazy = float(r["full"]), float(r["lazy"])
        t = t_lazy if lazy(r) else t_full
        for key in (r["family"], "all"):
            picked[key] += t
            best[key] += min(t_full, t_lazy)
    ratios = {k: picked[k] / best[k] for k in picked}
    return max(ratios.values()), ratios


def per_scene(rows: list[Row], lazy: Rule) -> float:
    """The geometric mean over the scenes of picked / best."""
    logs = [
        math.log((float(r["lazy"] if lazy(r) else r["full"])) / min(float(r["full"]), float(r["lazy"])))
        for r in rows
    ]
    return math.exp(sum(logs) / len(logs))


def candidates() -> list[tuple[int, str, Rule]]:
    """(conditions, description, rule), simplest first."""
    out: list[tuple[int, str, Rule]] = []
    for t in THRESHOLDS:
        out.append((1, f"lazy from {t} obstacles", lambda r, t=t: int(r["obstacles"]) >= t))
    for t2, t3 in itertools.product(THRESHOLDS, THRESHOLDS):
        out.append((
            2, f"lazy from {t2} obstacles in 2D, {t3} in 3D",
            lambda r, t2=t2, t3=t3: int(r["obstacles"]) >= (t2 if r["dim"] == "2" else t3),
        ))  # fmt: skip
    for t, c in itertools.product(THRESHOLDS, COVERAGES):
        out.append((
            2, f"lazy from {t} obstacles where coverage <= {c}",
            lambda r, t=t, c=c: int(r["obstacles"]) >= t and float(r["coverage"]) <= c,
        ))  # fmt: skip
    return out


def main() -> None:
    fit, validate = read(sys.argv[1]), read(sys.argv[2])
    scored = [(score(fit, rule)[0], n, text, rule) for n, text, rule in candidates()]
    top = min(s for s, *_ in scored)
    near = [(per_scene(fit, rule), n, s, text, rule) for s, n, text, rule in scored if s <= top * 1.02]
    _, _, _, text, rule = min(near, key=lambda x: (x[1], x[0]))  # fewest conditions, then per scene
    chosen = (0, 0, text, rule)
    current = next(c for c in candidates() if c[1] == "lazy from 400 obstacles")
    print(f"<!-- python benchmarks/auto_fit.py {sys.argv[1]} {sys.argv[2]} -->")
    print(f"fit split: {len(fit)} scenes; validation split: {len(validate)} scenes")
    print(f"best score on the fit split: {top:.3f}; chosen: {chosen[2]}")
    print()
    keys = sorted({r["family"] for r in fit + validate} | {"all"})
    print("| rule | split | " + " | ".join(keys) + " | worst | per scene (geometric mean) |")
    print("|---|---|" + "---:|" * (len(keys) + 2))
    for text, rule in ((chosen[2], chosen[3]), (current[1], current[2]), ("always full", lambda r: False),
                       ("always lazy", lambda r: True)):  # fmt: skip
        for name, rows in (("fit", fit), ("validate", validate)):
            worst, ratios = score(rows, rule)
            cells = " | ".join(f"{ratios[k]:.2f}" if k in ratios else "" for k in keys)
            print(f"| {text} | {name} | {cells} | {worst:.2f} | {per_scene(rows, rule):.3f} |")


if __name__ == "__main__":
    main()
