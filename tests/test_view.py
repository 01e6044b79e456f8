"""The interactive view (`--plot FILE.html`): one self-contained page, drawn by a real
headless browser (Debian's Chromium) with no error in its console.  `.ci/run` installs
Chromium and sets PLANC_REQUIRE_BROWSER, so there the browser test cannot be skipped."""

from __future__ import annotations

import os
import shutil
import subprocess
from fractions import Fraction
from pathlib import Path

import pytest
from helpers import ROOT, planc

FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--virtual-time-budget=8000", "--enable-logging=stderr", "--v=0",
]  # fmt: skip


def browser() -> str:
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if found is None:
        if os.environ.get("PLANC_REQUIRE_BROWSER"):
            pytest.fail("PLANC_REQUIRE_BROWSER is set and no chromium is installed")
        pytest.skip("no chromium here (.ci/run installs it)")
    return found


@pytest.mark.parametrize(
    ("scene", "flags"),
    [("maze", []), ("drone-building", []), ("walled-in", ["--explain"]), ("corridor-swap", [])],
)
def test_the_html_view_is_drawn_by_a_browser(tmp_path: Path, scene: str, flags: list[str]) -> None:
    page = tmp_path / f"{scene}.html"
    done = planc("--solve", str(ROOT / "scenes" / f"{scene}.yaml"), *flags, "--plot", str(page))
    assert done.returncode in (0, 1) and done.stderr == f"wrote {page}\n", done.stderr
    text = page.read_text()
    assert "Plotly.newPlot" in text  # plotly.js inlined: nothing fetched when the page opens
    assert not any(tag in text for tag in ('<script src="http', "<script src='http", '<link href="http'))
    chromium = browser()
    profile = tmp_path / "profile"
    dom = subprocess.run(
        [chromium, *FLAGS, f"--user-data-dir={profile}", "--dump-dom", page.as_uri()],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert dom.returncode == 0, dom.stderr[-2000:]
    assert 'class="main-svg"' in dom.stdout  # plotly drew its plot into the page
    assert "Uncaught" not in dom.stderr and ":ERROR:CONSOLE" not in dom.stderr, dom.stderr[-2000:]
    shot = tmp_path / "shot.png"
    window = ["--window-size=900,700", f"--screenshot={shot}"]
    subprocess.run(
        [chromium, *FLAGS, f"--user-data-dir={profile}", *window, page.as_uri()],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    import matplotlib.image

    image = matplotlib.image.imread(shot)
    assert image.shape[0] >= 600 and image.std() > 0.05  # something is drawn, not a blank page


def test_planc_plot_writes_the_view_too(tmp_path: Path) -> None:
    result = tmp_path / "maze.json"
    result.write_text(planc("--solve", str(ROOT / "scenes" / "maze.yaml"), "--format", "json").stdout)
    page = tmp_path / "maze.html"
    done = planc("plot", str(ROOT / "scenes" / "maze.yaml"), str(result), "-o", str(page))
    assert done.returncode == 0 and page.read_text().lstrip().lower().startswith("<!doctype html>")
    assert planc("--solve", "scenes/maze.yaml", "--plot", str(tmp_path / "x.gif")).returncode == 2


@pytest.mark.parametrize("scene", ["maze", "drone-building"])
def test_the_view_has_what_the_docs_say(scene: str) -> None:
    """docs/command-line.md: zones on demand (click "zones" in the legend), in 2D and 3D;
    a 2D view has its axis titles and the outline of the space."""
    import smtlib_planner as api
    from smtlib_planner.plot import view_figure

    loaded = api.load_scene(str(ROOT / "scenes" / f"{scene}.yaml"))
    fig = view_figure(loaded, api.plan(loaded))
    traces = {trace.name: trace for trace in fig.data}
    assert traces["zones"].visible == "legendonly" and {"obstacles", "path", "start", "goal"} <= set(traces)
    if loaded.dim == 2:
        assert "space" in traces
        assert fig.layout.xaxis.title.text == "x" and fig.layout.yaxis.title.text == "y"


def test_a_joint_plan_moves_on_a_time_slider() -> None:
    """docs/several-robots.md: each robot's path, and a slider of instants that moves a
    marker per robot to where the robot is then."""
    import smtlib_planner as api
    from smtlib_planner.plot import view_figure

    loaded = api.load_scene(str(ROOT / "scenes" / "corridor-swap.yaml"))
    result = api.plan(loaded, minimize="makespan")
    fig = view_figure(loaded, result)
    names = [trace.name for trace in fig.data]
    assert {"east path", "west path", "east", "west"} <= set(names)
    slider = fig.layout.sliders[0]
    assert slider.steps[0].label == "0" and slider.steps[-1].label == f"{result.makespan:g}"
    from smtlib_planner.planner.fleet_check import position

    waypoint_times = {t for plan in result.robots for t in plan.times}
    assert {f"{t:g}" for t in waypoint_times} <= {frame.name for frame in fig.frames}
    for frame in fig.frames:  # each marker where its robot is at the frame's time (named to 6 digits)
        t = Fraction(frame.name)
        for marker, plan in zip(frame.data, result.robots, strict=True):
            x, y = position(plan.path, plan.times, t)
            assert abs(marker.x[0] - x) < 1e-4 and abs(marker.y[0] - y) < 1e-4, (t, plan.name)
