"""planc's whole `--solve` against the `yices-smt2` binary's own wall time on planc's emitted
text: a newcomer's measure of what planc adds (start-up, compile, pipe, decode, check).

    python benchmarks/pipe_overhead.py [SEEDS] > benchmarks/records/pipe_overhead.txt

Scenes: `small_boxes_scene(640, 512, 18, seed)` (512 boxes in 640^3, N = 18), written as
YAML.  Per scene, min of ROUNDS wall times, taken in turn: `yices-smt2 FILE.smt2` (the
text of `planc SCENE -o FILE.smt2`, the shared encoding), `planc --solve SCENE` (the
default: presolve, auto), `planc --solve --no-presolve SCENE` (auto), and `planc --solve
--no-presolve --strategy full SCENE` (the same formula as the file, through the pipe).
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import PLANC, planc_env, warm_up

from smtlib_planner.scene.generate import small_boxes_scene

ROUNDS = 5


def wall(argv: list[str]) -> float:
    t0 = time.perf_counter()
    done = subprocess.run(argv, env=planc_env(), capture_output=True, text=True)
    seconds = time.perf_counter() - t0
    assert done.returncode in (0, 1), (argv, done.stderr)
    return seconds


def main() -> None:
    seeds = range(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
    warm_up()
    runs = {
        "planc --solve": [],
        "--no-presolve": ["--no-presolve"],
        "--no-presolve --strategy full": ["--no-presolve", "--strategy", "full"],
    }
    print("# python benchmarks/pipe_overhead.py: min of", ROUNDS, "wall times, seconds")
    print(
        "| scene | yices-smt2 FILE | "
        + " | ".join(runs)
        + " | "
        + " | ".join(f"{r} / yices" for r in runs)
        + " |"
    )
    print("|---|---:|" + "---:|" * (2 * len(runs)))
    totals = dict.fromkeys(["yices", *runs], 0.0)
    with tempfile.TemporaryDirectory() as tmp:
        for seed in seeds:
            scene = small_boxes_scene(640, 512, 18, seed)
            yaml_path, smt2 = Path(tmp, f"s{seed}.yaml"), Path(tmp, f"s{seed}.smt2")
            yaml_path.write_text(scene.to_yaml(), encoding="utf-8")
            subprocess.run([*PLANC, str(yaml_path), "-o", str(smt2)], env=planc_env(), check=True)
            best = dict.fromkeys(["yices", *runs], float("inf"))
            for _ in range(ROUNDS):
                best["yices"] = min(best["yices"], wall(["yices-smt2", str(smt2)]))
                for name, flags in runs.items():
                    best[name] = min(best[name], wall([*PLANC, "--solve", *flags, str(yaml_path)]))
            for key in totals:
                totals[key] += best[key]
            cells = " | ".join(f"{best[r]:.3f}" for r in runs)
            ratios = " | ".join(f"{best[r] / best['yices']:.2f}" for r in runs)
            print(f"| seed {seed} | {best['yices']:.3f} | {cells} | {ratios} |", flush=True)
    cells = " | ".join(f"{totals[r]:.3f}" for r in runs)
    ratios = " | ".join(f"{totals[r] / totals['yices']:.2f}" for r in runs)
    print(f"| all | {totals['yices']:.3f} | {cells} | {ratios} |")


if __name__ == "__main__":
    main()
