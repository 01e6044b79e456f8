"""`planc import`: grid maps as scenes.  Every answer is held against an independent
fewest-turns search over the free cells (breadth-first over cell and heading, in plain
Python on the map's characters): sat at the fewest straight runs k, unsat at k - 1."""

from __future__ import annotations

import collections
import itertools
import json
from pathlib import Path

import numpy as np
import pytest
from helpers import examples, planc
from hypothesis import given
from hypothesis import strategies as st

from smtlib_planner import api
from smtlib_planner.errors import SceneError
from smtlib_planner.scene.cover import cover, runs
from smtlib_planner.scene.maps import Problem, read_map, read_scen, to_scene
from smtlib_planner.scene.model import Frame

ROOT = Path(__file__).resolve().parent.parent
MAPS = ROOT / "scenes" / "maps"  # four Moving AI maps, bundled (scenes/maps/README.md)


def free_cells(lines: list[str], clearance: int = 1) -> set[tuple[int, int]]:
    """Cells (c, r) at Chebyshev distance >= clearance from every blocked cell."""
    blocked = {(c, r) for r, row in enumerate(lines) for c, ch in enumerate(row) if ch not in ".GS"}
    k = clearance - 1
    return {
        (c, r)
        for r, row in enumerate(lines)
        for c in range(len(row))
        if not any((c + i, r + j) in blocked for i in range(-k, k + 1) for j in range(-k, k + 1))
    }


def fewest_runs(free: set[tuple[int, int]], start: tuple[int, int], goal: tuple[int, int]) -> int | None:
    """The fewest straight runs of a 4-connected walk through `free` (0-1 breadth-first)."""
    if start not in free or goal not in free:
        return None
    if start == goal:
        return 0
    steps = ((1, 0), (-1, 0), (0, 1), (0, -1))
    best: dict[tuple[tuple[int, int], int], int] = {}
    queue: collections.deque[tuple[int, tuple[int, int], int]] = collections.deque()
    for h in range(4):
        best[(start, h)] = 1
        queue.append((1, start, h))
    while queue:
        runs_, cell, h = queue.popleft()
        if best.get((cell, h), 1 << 30) < runs_:
            continue
        if cell == goal:
            return runs_
        for h2, (dc, dr) in enumerate(steps):
            nxt = (cell[0] + dc, cell[1] + dr) if h2 == h else cell
            cost = runs_ if h2 == h else runs_ + 1
            if nxt not in free or best.get((nxt, h2), 1 << 30) <= cost:
                continue
            best[(nxt, h2)] = cost
            (queue.appendleft if cost == runs_ else queue.append)((cost, nxt, h2))
    return None


def map_lines(path: Path) -> list[str]:
    lines = path.read_text().splitlines()
    return lines[lines.index("map") + 1 :]


def walk_is_free(path: list[list[int]], free: set[tuple[int, int]]) -> bool:
    """Every lattice point on every segment of `path` is a free cell, segments axis-parallel."""
    for (x0, y0), (x1, y1) in itertools.pairwise(path):
        if x0 != x1 and y0 != y1:
            return False
        n = max(abs(x1 - x0), abs(y1 - y0))
        for t in range(n + 1):
            cell = (x0 + (x1 - x0) * t // max(n, 1), y0 + (y1 - y0) * t // max(n, 1))
            if cell not in free:
                return False
    return True


@pytest.mark.parametrize(
    ("name", "count", "solver", "encoding"),
    [
        ("maze-32-32-4", 40, "yices", "auto"),  # auto: the stair encoding
        ("room-64-64-16", 30, "yices", "auto"),
        ("random-64-64-20", 12, "yices", "auto"),
        ("empty-48-48", 5, "yices", "auto"),
        ("maze-32-32-4", 8, "z3", "auto"),
        ("room-64-64-16", 6, "cvc5", "auto"),
        ("maze-32-32-4", 12, "yices", "shared"),
        ("random-64-64-20", 4, "z3", "shared"),
    ],
)
def test_sat_at_the_fewest_runs_and_unsat_one_below(
    name: str, count: int, solver: str, encoding: str
) -> None:
    grid = read_map(str(MAPS / f"{name}.map"))
    lines = map_lines(MAPS / f"{name}.map")
    free = free_cells(lines)
    problems = [p for p in read_scen(str(MAPS / f"{name}-random-1.scen")) if p.start != p.goal]
    # the longest problems of the list (its last buckets) are the hardest
    chosen = problems[:: max(1, len(problems) // count)][:count]
    for problem in chosen:
        k = fewest_runs(free, problem.start, problem.goal)
        assert k is not None, problem  # the lists' problems are all reachable
        scene, _ = to_scene(grid, problem, k)
        found = api.plan(scene, solver=solver, encoding=encoding)
        assert found.status == "sat" and found.segments is not None and found.segments <= k, problem
        assert found.path is not None and walk_is_free([list(map(int, p)) for p in found.path], free)
        if k >= 2:
            below = api.plan(scene, solver=solver, segments=k - 1, encoding=encoding)
            assert below.status == "unsat", problem


def test_clearance_two_keeps_a_free_cell_beside_the_path() -> None:
    name = "maze-32-32-4"  # corridors 4 cells wide
    grid = read_map(str(MAPS / f"{name}.map"))
    free = free_cells(map_lines(MAPS / f"{name}.map"), clearance=2)
    problems = [p for p in read_scen(str(MAPS / f"{name}-random-1.scen")) if p.start != p.goal]
    checked = 0
    for problem in problems[::9]:
        scene, _ = to_scene(grid, problem, 1)
        scene = scene._replace(clearance=2)
        k = fewest_runs(free, problem.start, problem.goal)
        if k is None or k > 40:
            assert api.plan(scene, solver="yices", segments=40).status == "unsat"
            continue
        assert api.plan(scene, solver="yices", segments=k).status == "sat"
        if k >= 2:
            assert api.plan(scene, solver="yices", segments=k - 1).status == "unsat"
        checked += 1
    assert checked >= 5


def test_no_path_between_diagonal_blocked_cells() -> None:
    """The corner two blocked cells share is blocked: no path slips through it."""
    lines = ["@.", ".@"]
    grid = read_movingai_text(lines)
    scene, _ = to_scene(grid, Problem((1, 0), (0, 1), "test"), 4)
    assert fewest_runs(free_cells(lines), (1, 0), (0, 1)) is None
    assert api.plan(scene, solver="yices").status == "unsat"
    # and along the border of the map: nothing outside it
    lines = ["....", "@@@.", "...."]
    scene, _ = to_scene(read_movingai_text(lines), Problem((0, 0), (0, 2), "test"), 2)
    assert fewest_runs(free_cells(lines), (0, 0), (0, 2)) == 3
    assert api.plan(scene, solver="yices").status == "unsat"
    assert api.plan(scene, solver="yices", segments=3).status == "sat"


def read_movingai_text(lines: list[str]):  # type: ignore[no-untyped-def]
    from smtlib_planner.scene.maps import read_movingai

    text = f"type octile\nheight {len(lines)}\nwidth {len(lines[0])}\nmap\n" + "\n".join(lines) + "\n"
    return read_movingai(text, "test.map")


@examples(200)
@given(st.integers(1, 14), st.integers(1, 14), st.integers(0, 2**31), st.floats(0.05, 0.9))
def test_the_cover_is_exact_and_no_larger_than_the_row_runs(
    rows: int, cols: int, seed: int, p: float
) -> None:
    blocked = np.random.default_rng(seed).random((rows, cols)) < p
    rects = cover(blocked)
    union = np.zeros_like(blocked)
    for c0, r0, c1, r1 in rects:
        assert 0 <= c0 <= c1 < cols and 0 <= r0 <= r1 < rows
        assert blocked[r0 : r1 + 1, c0 : c1 + 1].all()
        union[r0 : r1 + 1, c0 : c1 + 1] = True
    assert (union == blocked).all()
    assert len(rects) <= len(runs(blocked))


def _ros_map(folder: Path, pixels: np.ndarray, **fields: object) -> Path:
    from PIL import Image

    name = str(fields.pop("image", "map.pgm"))
    Image.fromarray(pixels).save(folder / name)
    meta = {"image": name, "resolution": 0.05, "origin": [0, 0, 0], "occupied_thresh": 0.65}
    meta.update({"free_thresh": 0.196, "negate": 0}, **fields)
    text = "".join(f"{k}: {v}\n" for k, v in meta.items())
    (folder / "map.yaml").write_text(text)
    return folder / "map.yaml"


def test_ros_maps_block_occupied_and_unknown_cells(tmp_path: Path) -> None:
    # white free (254), black occupied (0), map_saver's grey unknown (205)
    pixels = np.array([[254, 254, 0], [205, 254, 254], [254, 0, 254]], dtype=np.uint8)
    grid = read_map(str(_ros_map(tmp_path, pixels)))
    assert grid.blocked.tolist() == [[False, False, True], [True, False, False], [False, True, False]]
    negated = read_map(str(_ros_map(tmp_path, 255 - pixels, negate=1)))
    assert negated.blocked.tolist() == grid.blocked.tolist()
    rgba = np.zeros((2, 2, 4), dtype=np.uint8)
    rgba[..., :3] = 255
    rgba[..., 3] = [[255, 0], [255, 255]]  # one transparent pixel: unknown in scale mode
    rgba[1, 1, :3] = 0
    scale = read_map(str(_ros_map(tmp_path, rgba, image="map.png", mode="scale")))
    assert scale.blocked.tolist() == [[False, True], [False, True]]
    raw = read_map(str(_ros_map(tmp_path, np.array([[0, 100], [255, 0]], dtype=np.uint8), mode="raw")))
    assert raw.blocked.tolist() == [[False, True], [True, False]]


def test_a_ros_map_on_the_command_line(tmp_path: Path) -> None:
    pixels = np.full((6, 8), 254, dtype=np.uint8)
    pixels[1:5, 3] = 0  # a wall, open at the top and bottom rows
    yaml_path = _ros_map(tmp_path, pixels)
    out = tmp_path / "scene.yaml"
    done = planc("import", str(yaml_path), "--start", "0,2", "--goal", "7,2", "-o", str(out))
    assert done.returncode == 0, done.stderr
    assert "1 rectangles" in done.stderr and "segments 3" in done.stderr
    solved = planc("--solve", str(out), "--solver", "yices", "--format", "json")
    assert solved.returncode == 0, solved.stderr
    result = json.loads(solved.stdout)
    # the map frame: x = ox + (c + 0.5) s, y = oy + (H - 1 - r + 0.5) s, H = 6, s = 0.05
    assert result["path_world"][0] == [0.025, 0.175] and result["path_world"][-1] == [0.375, 0.175]


def test_a_ros_map_frame_follows_its_origin_and_leaves_out_a_rotated_one(tmp_path: Path) -> None:
    pixels = np.full((4, 5), 254, dtype=np.uint8)
    grid = read_map(str(_ros_map(tmp_path, pixels, resolution=0.5, origin=[-2.0, 10, 0])))
    assert grid.frame is not None
    assert [float(v) for v in grid.frame.world((0, 3))] == [-1.75, 10.25]  # bottom-left cell
    assert [float(v) for v in grid.frame.world((4, 0))] == [0.25, 11.75]  # top-right cell
    assert read_map(str(_ros_map(tmp_path, pixels, origin=[0, 0, 0.5]))).frame is None
    cells = Frame((0, 0), (1, 1), "down")  # a Moving AI map: the cells, rows down
    assert read_map(str(MAPS / "maze-32-32-4.map")).frame == cells


def test_the_command_line_names_bad_cells_and_writes_nothing(tmp_path: Path) -> None:
    out = tmp_path / "scene.yaml"
    maze = str(MAPS / "maze-32-32-4.map")
    done = planc("import", maze, "--start", "0,0", "--goal", "1,1", "-o", str(out))
    assert done.returncode == 2 and "start: cell (0, 0) is blocked" in done.stderr and not out.exists()
    done = planc("import", maze, "--start", "1,1", "--goal", "40,2", "-o", str(out))
    assert done.returncode == 2 and "goal: cell (40, 2) is outside the 32 x 32 map" in done.stderr
    done = planc("import", maze, "--scen", str(MAPS / "maze-32-32-4-random-1.scen"), "--index", "5000")
    assert done.returncode == 2 and "has problems 0 to 394" in done.stderr
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n")
    done = planc("import", str(bad), "--start", "0,0", "--goal", "2,0")
    assert done.returncode == 2 and done.stderr.startswith(f"{bad}:6:2: map row 1: unknown terrain 'x'")
    assert done.stdout == ""
    other = planc("import", maze, "--scen", str(MAPS / "room-64-64-16-random-1.scen"), "-o", str(out))
    assert other.returncode == 2 and "for a 64 x 64 map" in other.stderr and not out.exists()


def test_import_then_solve_from_the_shell(tmp_path: Path) -> None:
    out = tmp_path / "maze.yaml"
    done = planc(
        "import", str(MAPS / "maze-32-32-4.map"), "--scen", str(MAPS / "maze-32-32-4-random-1.scen"),
        "--index", "1", "-o", str(out),
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    text = out.read_text()
    assert text.startswith("# planc import ") and "domain: int" in text and "clearance: 1" in text
    k = fewest_runs(free_cells(map_lines(MAPS / "maze-32-32-4.map")), (27, 21), (6, 2))
    assert k is not None and f"segments: {k}\n" in text
    assert planc("--solve", str(out), "--solver", "yices").returncode == 0
    assert planc("--solve", str(out), "--solver", "yices", "--segments", str(k - 1)).returncode == 1


def test_bad_problem_cells_are_scene_errors() -> None:
    grid = read_movingai_text(["..", "@."])
    with pytest.raises(SceneError, match=r"start: cell \(0, 1\) is blocked"):
        to_scene(grid, Problem((0, 1), (1, 1), "x.scen", 3), 2)


@pytest.mark.parametrize(
    ("fields", "line", "phrase"),
    [
        ({"negate": 2}, 6, "negate: must be 0 or 1, got 2"),
        ({"mode": "fuzzy"}, 7, "mode: must be trinary, scale or raw, got 'fuzzy'"),
        ({"free_thresh": 1.5}, 5, "free_thresh: must be a number in [0, 1], got 1.5"),
        ({"occupied_thresh": "high"}, 4, "occupied_thresh: must be a number in [0, 1], got 'high'"),
        ({"image": "missing.pgm", "write": False}, 1, "missing.pgm: cannot read"),
        ({"image": "garbage.pgm", "garbage": True}, 1, "garbage.pgm: cannot read"),
    ],
)
def test_a_bad_ros_map_is_one_located_line_and_no_file(
    tmp_path: Path, fields: dict, line: int, phrase: str
) -> None:
    pixels = np.full((4, 4), 254, dtype=np.uint8)
    write, garbage = fields.pop("write", True), fields.pop("garbage", False)
    meta = _ros_map(tmp_path, pixels, **fields)
    name = str(fields.get("image", "map.pgm"))
    if not write:
        (tmp_path / name).unlink()
    if garbage:
        (tmp_path / name).write_bytes(b"P5 not really an image")
    out = tmp_path / "scene.yaml"
    done = planc("import", str(meta), "--start", "0,0", "--goal", "3,3", "-o", str(out))
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"{meta}:{line}:") and phrase in lines[0], lines
    assert not out.exists()


def test_import_finds_the_problem_list_beside_the_map(tmp_path: Path) -> None:
    maze = str(MAPS / "maze-32-32-4.map")
    beside = planc("import", maze, "--index", "3")
    given = planc("import", maze, "--scen", str(MAPS / "maze-32-32-4-random-1.scen"), "--index", "3")
    assert beside.returncode == 0 and beside.stdout == given.stdout
    lonely = tmp_path / "lonely.map"
    lonely.write_text((MAPS / "maze-32-32-4.map").read_text())
    done = planc("import", str(lonely))
    assert done.returncode == 2 and "no lonely*.scen problem list beside it" in done.stderr
