"""z3 with its default strategy for the logic, or with `tactic.default_tactic smt` (the
SMT core alone), as planc sends it.  Side by side on the same scenes, interleaved per
scene, solver only (no presolve), each way through its own z3 session (the option
outlives `(reset)`); answers compared.

    python benchmarks/z3_tactic.py [ROWS] [SEEDS] > benchmarks/z3_tactic.txt    (30 seeds)
"""

from __future__ import annotations

import sys

from _common import side_by_side, warm

from smtlib_planner.bench import parse_rows
from smtlib_planner.generate import random_scene
from smtlib_planner.session import SessionSolver
from smtlib_planner.solvers import Z3_OPTIONS, batch_solver

ROWS = "10:2:6,20:4:8,40:16:10,160:32:12,320:128:14,640:512:18"


def main() -> None:
    rows = parse_rows(sys.argv[1] if len(sys.argv) > 1 else ROWS)
    seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 30
    planc = batch_solver("z3")
    assert getattr(planc, "preamble", None) == Z3_OPTIONS, "planc's z3 session sends the option"
    ways = {"default strategy": SessionSolver("z3", ["z3", "-in", "-smt2"]), "SMT core (planc)": planc}
    warm(ways)
    print(f"z3 session, {seeds} seeds per row (and with L = 3W), mean s per instance (ratio to default)")
    print("| W | M | N | L | " + " | ".join(ways) + " |")
    print("|---|---|---|---|" + "---|" * len(ways))
    for w, m, n in rows:
        for limit in (None, 3 * w):
            scenes = (random_scene((w, w, w), m, n, s, clearance=1, max_length=limit) for s in range(seeds))
            cells = side_by_side(ways, scenes, presolve=False)
            print(f"| {w} | {m} | {n} | {limit or '-'} | {cells} |", flush=True)


if __name__ == "__main__":
    main()
