"""z3's own optimizer, `(minimize (+ len1 ... lenN))`, on the --minimize length scenes.

    python benchmarks/z3_optimize.py [K] > benchmarks/z3_optimize.txt

The first K (default 15) scenes of benchmarks/minimize.py (160^3, M = 8, N = 10, start
and goal free).  Per scene: planc's formula with the trivial length bound N x 160 and
formula (6)'s variables, then z3 -in with (minimize ...) and (check-sat), a 60 s limit;
its optimum is compared with the grid planner's exact one.  planc's own search
(--minimize length, fresh, with the grid hint, z3) is timed on the same scene.
Cited by the issue as an option to measure; planc does not offer it (cvc5 and yices
do not parse `minimize`).
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time

from _common import ROOT  # noqa: F401 - puts this checkout on the path

from smtlib_planner.generate import random_scene
from smtlib_planner.grid import solve_grid
from smtlib_planner.optimize import minimize
from smtlib_planner.path import blocked_reason
from smtlib_planner.runner import run
from smtlib_planner.sexpr import parse_all, to_number
from smtlib_planner.solvers import Job, get_solver, search_path


def main() -> None:
    count = int(sys.argv[1]) if len(sys.argv) > 1 else 15
    scenes = [random_scene((160, 160, 160), 8, 10, seed) for seed in range(100)]
    scenes = [s for s in scenes if blocked_reason(s) is None][:count]
    import shutil

    z3 = shutil.which("z3", path=search_path())
    assert z3 is not None
    adapter = get_solver("z3")
    print(f"# {len(scenes)} scenes 160^3, M=8, N=10; seconds per scene")
    print("| scene | optimum | z3 (minimize) s | z3's value | planc --minimize length (z3) s |")
    print("|---|---|---|---|---|")
    ours, theirs = [], []
    for scene in scenes:
        base = scene._replace(max_length=scene.segments * 160)
        job = Job(base)
        lengths = " ".join(v for v in job.problem.variables if v.startswith("len"))
        head = job.text.rsplit("(check-sat)", 1)[0]
        text = head + f"(minimize (+ {lengths}))\n(check-sat)\n(get-value ((+ {lengths})))\n"
        best = solve_grid(base).length
        t0 = time.perf_counter()
        try:
            argv = [z3, "-in", "-T:60"]
            done = subprocess.run(argv, input=text, capture_output=True, text=True, timeout=90)
            items = parse_all(done.stdout)
            value = str(to_number(items[1][0][1])) if items[:1] == ["sat"] else " ".join(map(str, items))[:20]
        except subprocess.TimeoutExpired:
            value = "timeout"
        t_z3 = time.perf_counter() - t0
        t0 = time.perf_counter()
        result = minimize(scene, ["length"], lambda s: run(s, adapter, Job(s), timeout=120))
        t_ours = time.perf_counter() - t0
        assert str(result.extra["minimize"]["length"]["value"]) == str(best)
        ours.append(t_ours)
        theirs.append(t_z3)
        print(f"| {scene.name} | {best} | {t_z3:.3f} | {value} | {t_ours:.3f} |", flush=True)
    mine, z3s = statistics.mean(ours), statistics.mean(theirs)
    print(f"\nmeans: z3 (minimize) {z3s:.3f} s, planc's search {mine:.3f} s")


if __name__ == "__main__":
    main()
