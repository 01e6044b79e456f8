from __future__ import annotations

import csv
from pathlib import Path

from smtlib_planner.experiments.sweeps import SWEEPS, Sweep, run_sweep


def test_sweeps_follow_the_paper() -> None:
    assert SWEEPS["sweep-n"].values == tuple(range(2, 21))
    assert [r[:2] for r in SWEEPS["sweep-n"].rows] == [(80, 32), (160, 8), (40, 32)]
    assert SWEEPS["sweep-d"].values == tuple(range(1, 21))
    assert SWEEPS["sweep-length"].values[0] == 10 and SWEEPS["sweep-length"].values[-1] == 480


def test_small_sweeps_write_csv_and_a_picture(tmp_path: Path) -> None:
    import matplotlib.image

    for param, values in (("N", (2, 8)), ("L", (10, 400))):
        sweep = Sweep(f"t-{param}", ((40, 4, 8),), param, values, "test")
        csv_path = run_sweep(sweep, seeds=3, solver="yices", jobs=1, out_dir=str(tmp_path), timeout=60)
        with open(csv_path, newline="") as f:
            rows = list(csv.DictReader(f))
        assert [int(r["value"]) for r in rows] == list(values)
        assert all(int(r["total_count"]) == 3 for r in rows)
        if param == "L":  # a longer limit can only make more scenes reachable
            assert int(rows[0]["reach_count"]) <= int(rows[1]["reach_count"])
        image = matplotlib.image.imread(csv_path[:-4] + ".png")
        assert image.shape[0] > 100 and image.std() > 0.01  # a real, non-blank picture
