from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import pytest
from helpers import planc

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("scene", ["warehouse-aisles", "drone-building", "gridless", "sealed-room"])
def test_solve_plot_png_is_a_picture(tmp_path: Path, scene: str) -> None:
    import matplotlib.image

    png = tmp_path / f"{scene}.png"
    done = planc("--solve", str(ROOT / "scenes" / f"{scene}.yaml"), "--plot", str(png))
    assert done.returncode in (0, 1), done.stderr
    assert done.stderr == f"wrote {png}\n"  # stdout holds the result
    image = matplotlib.image.imread(png)
    assert image.shape[0] > 200 and image.std() > 0.05  # opens as an image, not blank
    assert [p.name for p in tmp_path.iterdir()] == [png.name]  # no temporary left


def test_the_blocking_obstacles_have_their_own_colour(tmp_path: Path) -> None:
    from smtlib_planner.plot import BLOCKING, OBSTACLE

    scene = str(ROOT / "scenes" / "walled-in.yaml")
    plain, explained = tmp_path / "plain.svg", tmp_path / "explained.svg"
    assert planc("--solve", scene, "--plot", str(plain)).returncode == 1
    assert planc("--solve", "--explain", scene, "--plot", str(explained)).returncode == 1
    assert BLOCKING[0] not in plain.read_text()
    text = explained.read_text()
    assert text.count(BLOCKING[0]) >= 7 and OBSTACLE[0] in text  # the ring, and the other crates
    assert "blocked by 7 obstacles" in text or "blocking" in text


def test_plot_saved_result_as_svg(tmp_path: Path) -> None:
    result = tmp_path / "maze.json"
    done = planc("--solve", str(ROOT / "scenes" / "maze.yaml"), "--format", "json")
    result.write_text(done.stdout)
    svg = tmp_path / "maze.svg"
    drawn = planc("plot", str(ROOT / "scenes" / "maze.yaml"), str(result), "-o", str(svg))
    assert drawn.returncode == 0, drawn.stderr
    text = svg.read_text()
    assert text.lstrip().startswith("<?xml") and "<svg" in text
    default = planc("plot", str(ROOT / "scenes" / "maze.yaml"), str(result))
    assert default.returncode == 0 and (tmp_path / "maze.png").exists()
    assert json.loads(done.stdout)["status"] == "sat"


@pytest.mark.parametrize(
    ("args", "phrase"),
    [
        (("--solve", "scenes/maze.yaml", "--plot", "out.jpg"), "must end in .png, .svg or .html"),
        (("scenes/maze.yaml", "--plot", "out.png"), "--plot needs --solve"),
        (("plot", "scenes/maze.yaml", "missing.json"), "missing.json: cannot read"),
        (("plot", "scenes/maze.yaml", "scenes/maze.yaml"), "not JSON"),
    ],
)
def test_plot_errors_exit_2(args: tuple[str, ...], phrase: str) -> None:
    done = planc(*args)
    assert done.returncode == 2
    assert phrase in done.stderr and "Traceback" not in done.stderr
    assert not (ROOT / "out.jpg").exists() and not (ROOT / "out.png").exists()


def test_plot_refuses_a_result_of_another_scene(tmp_path: Path) -> None:
    maze = tmp_path / "maze.json"
    maze.write_text(planc("--solve", str(ROOT / "scenes" / "maze.yaml"), "--format", "json").stdout)
    walled = tmp_path / "walled.json"
    walled.write_text(
        planc("--solve", "--explain", str(ROOT / "scenes" / "walled-in.yaml"), "--format", "json").stdout
    )
    for scene, result, phrase in (
        ("warehouse-aisles", maze, "its path starts at [2, 2], the scene at [0, 0]"),
        ("sealed-room", walled, "it names obstacle 4, and the scene has 4"),
        ("office-floor", walled, "its blocking obstacle"),
    ):
        out = tmp_path / f"{scene}.png"
        done = planc("plot", str(ROOT / "scenes" / f"{scene}.yaml"), str(result), "-o", str(out))
        assert done.returncode == 2 and phrase in done.stderr and "not a result of" in done.stderr, (
            done.stderr
        )
        assert not out.exists()


@pytest.mark.parametrize("scene", ["maze", "drone-building"])
def test_the_notebook_api_draws_scenes_and_results(scene: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.figure import Figure

    import smtlib_planner as planc

    loaded = planc.load_scene(ROOT / "scenes" / f"{scene}.yaml")
    result = planc.plan(loaded, solver="yices")
    fig = result.plot()
    assert isinstance(fig, Figure) and result.status in fig.texts[0].get_text()
    assert isinstance(loaded.plot(), Figure)
    assert result._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n" == loaded._repr_png_()[:8]
    own, ax = plt.subplots(subplot_kw={"projection": "3d"} if loaded.dim == 3 else {})
    assert result.plot(ax=ax) is own and result.status in ax.get_title()
    plt.close(own)
    with pytest.raises(ValueError, match="no scene"):
        result._replace(scene=None).plot()


def test_a_moving_ai_map_is_drawn_row_0_on_top_and_a_ros_map_in_its_frame(tmp_path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    from smtlib_planner import api
    from smtlib_planner.scene.model import Frame

    maze = api.load_scene(str(ROOT / "scenes" / "maze-32-32-4-1.yaml"))  # imported from a .map
    assert maze.frame is not None and maze.frame.y_axis == "down"
    ax = maze.plot().axes[0]
    assert ax.yaxis_inverted() and ax.get_ylabel() == "y (row)"
    top = ax.get_ylim()[1]  # the upper edge of the picture: row 0, the .map's first row
    assert top < 0 < 31 < ax.get_ylim()[0]
    s = Fraction(1, 20)
    ros = maze._replace(frame=Frame((0, 31 * s), (s, -s)))  # a map frame: y up, as ROS maps
    ax = ros.plot().axes[0]
    assert not ax.yaxis_inverted() and ax.get_ylabel() == "y (world)"
    (tmp_path / "again.yaml").write_text(maze.to_yaml())
    again = api.load_scene(str(tmp_path / "again.yaml"))
    assert again.frame == maze.frame  # y_axis: down is written and read back


def test_every_obstacle_of_a_map_is_drawn_as_its_cells(tmp_path: Path) -> None:
    """random-64-64-20's single cells and one-cell walls are flat boxes: each is drawn."""
    import numpy as np

    import smtlib_planner as api

    out = tmp_path / "r.yaml"
    made = planc(
        "import", str(ROOT / "scenes" / "maps" / "random-64-64-20.map"), "--index", "3", "-o", str(out)
    )
    assert made.returncode == 0, made.stderr
    scene = api.load_scene(str(out))
    flat = sum(any(a == b for a, b in zip(box.lo, box.hi, strict=True)) for box in scene.obstacles)
    assert flat > len(scene.obstacles) / 2  # the case that was drawn empty
    obstacles = scene.plot().axes[0].collections[0]
    areas = [np.ptp(p.vertices[:, 0]) * np.ptp(p.vertices[:, 1]) for p in obstacles.get_paths()]
    assert len(areas) == len(scene.obstacles) and min(areas) >= 1.0  # every cell a unit square


def test_a_flat_box_is_a_line_and_a_point_box_a_mark() -> None:
    import smtlib_planner as api

    boxes = [[[5, 0], [5, 15]], [[12, 3], [18, 3]], [[10, 10], [10, 10]], [[2, 2], [4, 4]]]
    many = boxes + [[[i, 19], [i, 19]] for i in range(0, 20, 2)] * 40  # past the count that drops edges
    for obstacles, points in ((boxes, 1), (many, 401)):
        scene = api.load_scene({"space": [20, 20], "start": [0, 0], "goal": [20, 20], "segments": 4,
                                "obstacles": obstacles})  # fmt: skip
        ax = scene.plot().axes[0]
        widths = ax.collections[0].get_linewidths()
        assert min(widths[:2]) > 0  # the two lines have an edge to be seen by
        marks = [
            line for line in ax.get_lines() if line.get_marker() == "s" and line.get_label().startswith("_")
        ]
        assert sum(len(line.get_xdata()) for line in marks) == points


def test_a_figure_shows_itself_in_a_notebook_without_inline_matplotlib() -> None:
    import smtlib_planner as api

    fig = api.plan(str(ROOT / "scenes" / "maze.yaml")).plot()
    assert fig._repr_png_().startswith(b"\x89PNG")
