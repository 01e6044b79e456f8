"""--smooth: arcs at the turns, never touching an obstacle; the reported clearance is a
true lower bound, checked by dense sampling written independently of smooth.py."""

from __future__ import annotations

import itertools
import json
import math
from fractions import Fraction
from pathlib import Path

from helpers import examples, planc
from hypothesis import given
from hypothesis import strategies as st
from strategies import small_scenes

from smtlib_planner.planner.smooth import arcs, smooth
from smtlib_planner.scene.model import Box, Scene
from smtlib_planner.solvers.grid import solve_grid

ROOT = Path(__file__).resolve().parent.parent


def _dense(path, arc_list, per_unit=200):
    """Points of the smoothed path: straight runs between arcs, arcs by angle."""
    at = {}
    for a in arc_list:
        at.setdefault(a.corner, []).append(a)
    pts = []
    current = [float(v) for v in path[0]]
    for p in path[1:-1]:
        arc = at[p].pop(0) if at.get(p) else None
        target = [float(v) for v in (arc.start if arc else p)]
        steps = max(2, int(math.dist(current, target) * per_unit))
        pts += [
            [c + (t - c) * j / steps for c, t in zip(current, target, strict=True)] for j in range(steps + 1)
        ]
        if arc:
            c = [float(v) for v in arc.center]
            r = float(arc.radius)
            u = [(float(s) - ci) / r for s, ci in zip(arc.start, c, strict=True)]
            v = [(float(e) - ci) / r for e, ci in zip(arc.end, c, strict=True)]
            for j in range(2001):
                t = math.pi / 2 * j / 2000
                pts.append(
                    [ci + r * (math.cos(t) * a + math.sin(t) * b) for ci, a, b in zip(c, u, v, strict=True)]
                )
            current = [float(v) for v in arc.end]
        else:
            current = target
    end = [float(v) for v in path[-1]]
    steps = max(2, int(math.dist(current, end) * per_unit))
    pts += [[c + (t - c) * j / steps for c, t in zip(current, end, strict=True)] for j in range(steps + 1)]
    return pts


def _distance(q, box: Box) -> float:
    return math.sqrt(
        sum(max(float(lo) - x, 0.0, x - float(hi)) ** 2 for x, lo, hi in zip(q, box.lo, box.hi, strict=True))
    )


def _l1(path) -> Fraction:
    return sum(
        (
            abs(Fraction(a) - Fraction(b))
            for p, q in itertools.pairwise(path)
            for a, b in zip(p, q, strict=True)
        ),
        Fraction(0),
    )


SCENES = st.one_of(*(small_scenes(domain, max_boxes=6, max_segments=8) for domain in ("int", "real")))


@examples(150)
@given(SCENES)
def test_smoothed_paths_never_touch_an_obstacle(scene: Scene) -> None:
    answer = solve_grid(scene)
    if answer.status != "sat" or scene.clearance == 0:
        return
    path = answer.path
    result = smooth(scene, path)
    d = float(scene.clearance)
    for a in result.arcs:
        assert 0 < a.radius <= scene.clearance
        # the arc starts on the incoming segment and ends on the outgoing one, r from the corner
        assert sum(abs(Fraction(x) - Fraction(y)) for x, y in zip(a.start, a.corner, strict=True)) == a.radius
        assert sum(abs(Fraction(x) - Fraction(y)) for x, y in zip(a.end, a.corner, strict=True)) == a.radius
    saved = sum((2 - math.pi / 2) * float(a.radius) for a in result.arcs)
    assert math.isclose(result.length, float(_l1(path)) - saved, rel_tol=1e-9, abs_tol=1e-9)
    if not scene.obstacles:
        assert math.isinf(result.clearance)
        return
    sampled = min(_distance(q, b) for q in _dense(path, result.arcs) for b in scene.obstacles)
    assert result.clearance > 0
    assert result.clearance >= 0.7 * d - 1e-9  # the bound of smooth.py's argument
    assert result.clearance <= sampled + 1e-9  # a lower bound, not a guess
    assert sampled - result.clearance <= 0.01 * d + 1e-9  # and a tight one


def test_arcs_shrink_on_short_segments_and_skip_reversals() -> None:
    path = [(0, 0), (10, 0), (10, 1), (20, 1), (20, 5), (5, 5)]
    found = arcs(path, 2)
    assert [a.corner for a in found] == path[1:-1]
    assert [a.radius for a in found] == [Fraction(1, 2), Fraction(1, 2), 2, 2]  # (10, 0)-(10, 1) is 1 long
    assert found[0].center == (Fraction(19, 2), Fraction(1, 2))
    assert arcs([(0, 0), (5, 0), (2, 0), (2, 4)], 1)[0].corner == (2, 0)  # (5, 0) reverses
    assert arcs(path, 0) == []


def test_cli_reports_the_smoothed_path(tmp_path: Path) -> None:
    picture = tmp_path / "fig.png"
    scene = "scenes/paper-figure1.yaml"
    done = planc("--solve", scene, "--smooth", "--format", "json", "--plot", str(picture))
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    smooth_ = out["smooth"]
    assert len(smooth_["arcs"]) == out["segments"] - 1
    assert 0 < smooth_["clearance"] <= 1 and smooth_["length"] < out["length"]
    assert set(smooth_["arcs"][0]) == {"corner", "center", "radius", "start", "end"}
    assert picture.stat().st_size > 10_000


def test_smooth_needs_solve() -> None:
    done = planc("scenes/paper-figure1.yaml", "--smooth")
    assert done.returncode == 2 and "--smooth needs --solve" in done.stderr


def test_many_random_scenes_get_arcs_and_keep_clearance() -> None:
    """Not vacuous: the selftest's random scenes give paths with arcs."""
    from smtlib_planner.experiments.selftest import case

    smoothed = 0
    for i in range(400):
        scene = case(1, i)
        answer = solve_grid(scene)
        if answer.status != "sat" or scene.clearance == 0 or not scene.obstacles:
            continue
        result = smooth(scene, answer.path)
        assert result.clearance >= 0.7 * float(scene.clearance)
        smoothed += bool(result.arcs)
    assert smoothed >= 20
