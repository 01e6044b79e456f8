"""Grid maps in: Moving AI `.map` files with their `.scen` problem lists, and ROS
map_server maps (a YAML file naming a PGM or PNG image), as scenes on the cell lattice.

Cell (column c, row r; row 0 is the map file's first row, the image's top row) is the
lattice point (c, r) of a scene with `domain: int`, `clearance: 1` and `space: [W-1, H-1]`;
its obstacles are boxes over rectangles of blocked cells (`cover.py`) that together
cover exactly the blocked cells.  A clearance zone is open, so with d = 1 a path may run
through every free cell and no other point: it keeps to the lattice lines (its vertices
are integers), never enters a blocked cell, never cuts a corner between two blocked cells
(the corner point is one of them) and never leaves the map.  A path with at most N
segments exists iff the free cells hold a 4-connected walk from start to goal with at
most N straight runs; clearance k > 1 keeps k - 1 free cells between path and walls.
"""

from __future__ import annotations

import os
import warnings
from typing import Any, NamedTuple

from ..errors import SceneError, SceneProblem, UsageError
from ..files import note_input, read_input
from .cover import cover
from .model import Box, Frame, Scene

# Moving AI terrain (movingai.com/benchmarks/formats.html): '.' and 'G' passable, 'S'
# swamp passable from regular terrain; '@' and 'O' out of bounds, 'T' trees, 'W' water
# (not passable from terrain): blocked for a robot on the ground.
PASSABLE = frozenset(".GS")
TERRAIN = frozenset(".GS@OTW")
MAX_CELLS = 10**8  # map cells or image pixels read, checked from the header before any allocation


IMAGE_ROWS = Frame((0, 0), (1, 1), "down")  # cell (c, r) is the point (c, r), drawn with row 0 on top


class GridMap(NamedTuple):
    """A map's blocked cells (`blocked[r][c]`, a numpy bool array of H rows, W columns)."""

    blocked: Any
    source: str
    kind: str  # "movingai" or "ros"
    note: str = ""  # what the map file says beyond the cells (a ROS map's resolution)
    frame: Frame | None = None  # the map frame (a ROS map with a resolution and an unrotated origin)

    @property
    def width(self) -> int:
        return int(self.blocked.shape[1])

    @property
    def height(self) -> int:
        return int(self.blocked.shape[0])


class Problem(NamedTuple):
    """A start and goal cell (column, row), where they were read, and the problem list's
    optimal length (8-connected, diagonals sqrt 2) when it gives one."""

    start: tuple[int, int]
    goal: tuple[int, int]
    source: str
    line: int = 0
    optimal: float | None = None
    size: tuple[int, int] | None = None  # the map's width and height, as the problem list gives it


def _fail(source: str, line: int, field: str, message: str) -> SceneError:
    return SceneError([SceneProblem(source, line, 1 if line else 0, field, message)])


def read_map(path: str) -> GridMap:
    """A Moving AI `.map`, or a ROS map_server `.yaml` (by its first line: `type octile`)."""
    try:
        with open(path, "rb") as f:
            note_input(path, os.fstat(f.fileno()))
            head = f.read(1 << 12).decode("utf-8", errors="replace")
            if head.lstrip().startswith("type "):
                height, width = _movingai_size(head, path)  # refused here when too large
                rest = f.read(height * (width + 2) + (1 << 16))  # the rows, CRLF, a blank tail
            else:
                rest = f.read(1 << 20)  # a map YAML is a few lines
            if f.read(1):
                raise _fail(path, 0, "", "has more text than its header says (or is not a map)")
    except OSError as exc:
        raise _fail(path, 0, "", f"cannot read: {exc.strerror}") from None
    text = head + rest.decode("utf-8", errors="replace")
    if head.lstrip().startswith("type "):
        return read_movingai(text, path)
    return read_ros(text, path)


def check_size(width: int, height: int, source: str, line: int, field: str) -> None:
    """A map of at least 2 x 2 cells (its scene's space is [W-1, H-1]) and at most
    `MAX_CELLS`."""
    if width < 2 or height < 2:
        message = f"a map needs 2 columns and 2 rows at least (space [W-1, H-1]), got {width} x {height}"
        raise _fail(source, line, field, message)
    if width * height > MAX_CELLS:
        message = f"{width} x {height} cells is more than planc reads ({MAX_CELLS:.0e})"
        raise _fail(source, line, field, message)


def _header(lines: list[str], source: str) -> tuple[int, int, int]:
    """A Moving AI header's height and width, and the index of the first map row."""
    header: dict[str, tuple[str, int]] = {}
    for i, line in enumerate(lines):
        words = line.split()
        if not words:
            continue
        if words[0] == "map" and len(words) == 1:
            size = []
            for key in ("height", "width"):
                value, at = header.get(key, ("", 0))
                if not (value.isascii() and value.isdigit()) or int(value) < 1:
                    raise _fail(source, at, key, f"must be a positive integer, got {value or 'nothing'}")
                size.append(int(value))
            check_size(size[1], size[0], source, header["height"][1], "height")
            return size[0], size[1], i + 1
        if len(words) != 2 or words[0] not in ("type", "height", "width"):
            raise _fail(source, i + 1, "header", f"expected 'type', 'height', 'width' or 'map', got {line!r}")
        if words[0] in header:
            raise _fail(source, i + 1, "header", f"a second {words[0]!r} line")
        header[words[0]] = (words[1], i + 1)
    raise _fail(source, len(lines), "header", "no 'map' line")


def _movingai_size(head: str, source: str) -> tuple[int, int]:
    """Height and width from the first bytes of a `.map` (its header is 4 short lines)."""
    lines = head.splitlines()
    if not head.endswith(("\n", "\r")):
        lines = lines[:-1]  # the last line may be cut
    height, width, _ = _header(lines, source)
    return height, width


def read_movingai(text: str, source: str) -> GridMap:
    """The `type octile / height H / width W / map` header, then H rows of W characters."""
    import numpy as np

    lines = text.splitlines()
    height, width, row0 = _header(lines, source)
    rows = lines[row0 : row0 + height]
    if len(rows) < height:
        raise _fail(source, len(lines), "map", f"{len(rows)} rows, the header says height {height}")
    extra = next((i for i in range(row0 + height, len(lines)) if lines[i].strip()), None)
    if extra is not None:
        raise _fail(source, extra + 1, "map", f"more than {height} rows, the header says height {height}")
    for r, row in enumerate(rows):
        row = row.rstrip("\r")
        bad = next((c for c, ch in enumerate(row) if ch not in TERRAIN), None)
        if len(row) != width or bad is not None:
            column = bad if bad is not None else min(len(row), width)
            what = (
                f"unknown terrain {row[bad]!r}" if bad is not None else f"{len(row)} cells, width is {width}"
            )
            raise SceneError([SceneProblem(source, row0 + r + 1, column + 1, f"map row {r}", what)])
    cells = np.frombuffer("".join(r.rstrip("\r") for r in rows).encode("ascii"), dtype=np.uint8)
    passable = np.isin(cells, np.frombuffer("".join(sorted(PASSABLE)).encode(), dtype=np.uint8))
    return GridMap(~passable.reshape(height, width), source, "movingai", frame=IMAGE_ROWS)


def scen_of(path: str) -> str:
    """The Moving AI problem list beside a `.map`: `<name>.map.scen`, else the first
    `<name>*.scen` in its folder."""
    if os.path.exists(path + ".scen"):
        return path + ".scen"
    folder, stem = os.path.split(os.path.splitext(path)[0])
    found = sorted(f for f in os.listdir(folder or ".") if f.startswith(stem) and f.endswith(".scen"))
    if not found:
        give = "give --scen FILE, or --start and --goal"
        raise UsageError(f"{path}: no {stem}*.scen problem list beside it: {give}")
    return os.path.join(folder, found[0])


def read_scen(path: str) -> list[Problem]:
    """A Moving AI `.scen`: `version 1`, then per line bucket, map, width, height, start x,
    start y, goal x, goal y, optimal length (tab-separated)."""
    try:
        lines = read_input(path, "scen").decode("utf-8", errors="replace").splitlines()
    except UsageError as exc:
        raise _fail(path, 0, "", str(exc).removeprefix(f"{path}: ")) from None
    if not lines or not lines[0].lower().startswith("version"):
        raise _fail(path, 1, "version", "a .scen file starts with 'version 1'")
    out = []
    for i, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        fields = line.split("\t") if "\t" in line else line.split()
        if len(fields) != 9:
            raise _fail(path, i, "problem", f"{len(fields)} fields, expected 9")
        try:
            width, height, sx, sy, gx, gy = (int(v) for v in fields[2:8])
            optimal = float(fields[8])
        except ValueError:
            raise _fail(
                path, i, "problem", "width, height, start and goal must be integers, then a length"
            ) from None
        out.append(Problem((sx, sy), (gx, gy), path, i, optimal, (width, height)))
    return out


def read_ros(text: str, source: str) -> GridMap:
    """A map_server YAML: `image` (relative to the YAML file), `negate`, `occupied_thresh`,
    `free_thresh`, `mode` (trinary, scale or raw).  A pixel x (its colour channels
    averaged) is occupied with probability p = (255 - x) / 255 (x / 255 with `negate`);
    free when p < free_thresh, else occupied or unknown, and both are blocked here.  In
    scale mode a transparent pixel is unknown; in raw mode x itself is the occupancy (0 free)."""
    import numpy as np
    import yaml

    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark is not None else 0
        raise _fail(source, line, "", "neither a Moving AI map ('type octile') nor a ROS map YAML") from None
    if not isinstance(data, dict) or "image" not in data:
        raise _fail(source, 1, "image", "a ROS map YAML names its image ('image: map.pgm')")
    lines = {
        key: i + 1 for i, line in enumerate(text.splitlines()) for key in data if line.startswith(f"{key}:")
    }

    def number(key: str, default: float | None) -> float:
        value = data.get(key, default)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value <= 1:
            raise _fail(source, lines.get(key, 0), key, f"must be a number in [0, 1], got {value!r}")
        return float(value)

    free = number("free_thresh", 0.196)  # map_server requires both; its examples' values
    number("occupied_thresh", 0.65)
    negate = data.get("negate", 0)
    if negate not in (0, 1, True, False):
        raise _fail(source, lines.get("negate", 0), "negate", f"must be 0 or 1, got {negate!r}")
    mode = data.get("mode", "trinary")
    if mode not in ("trinary", "scale", "raw"):
        raise _fail(source, lines.get("mode", 0), "mode", f"must be trinary, scale or raw, got {mode!r}")
    image = os.path.join(os.path.dirname(source), str(data["image"]))
    pixels, alpha = _pixels(image, source, lines.get("image", 0))
    if mode == "raw":
        blocked = pixels != 0
    else:
        p = pixels / 255.0 if negate else (255 - pixels) / 255.0
        blocked = ~(p < free)
        if mode == "scale" and alpha is not None:
            blocked |= alpha < 255
    resolution = data.get("resolution")
    if resolution is not None and (
        isinstance(resolution, bool) or not isinstance(resolution, (int, float)) or not 0 < resolution < 1e300
    ):
        where = lines.get("resolution", 0)
        raise _fail(source, where, "resolution", f"must be a positive number of metres, got {resolution!r}")
    note = (
        f"resolution {resolution} m per cell, origin {data.get('origin')}" if resolution is not None else ""
    )
    frame = _map_frame(resolution, data.get("origin"), blocked.shape[0])
    return GridMap(np.asarray(blocked, dtype=bool), source, "ros", note, frame)


def _map_frame(resolution: Any, origin: Any, height: int) -> Frame | None:
    """The map frame of a ROS map: lattice point (c, r) is the centre of its cell, x = ox +
    (c + 0.5) s, y = oy + (H - 1 - r + 0.5) s; None without a resolution, or when the
    origin is not [x, y, yaw] numbers with yaw 0 (a rotated map is not a per-axis frame)."""
    from fractions import Fraction

    numbers = isinstance(origin, list) and len(origin) == 3
    numbers = numbers and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in origin)
    if resolution is None or not numbers or origin[2] != 0 or not all(abs(v) < 1e300 for v in origin):
        return None
    s = Fraction(repr(float(resolution)))
    ox, oy = (Fraction(repr(float(v))) for v in origin[:2])
    return Frame((ox + s / 2, oy + (height - Fraction(1, 2)) * s), (s, -s))


def _pixels(image: str, source: str, line: int) -> tuple[Any, Any]:
    """The image's grey values (colour channels averaged, 0..255) and its alpha channel."""
    import numpy as np

    try:
        from PIL import Image, UnidentifiedImageError
    except ImportError:  # pragma: no cover - Pillow comes with matplotlib
        raise _fail(source, line, "image", "reading map images needs Pillow: pip install pillow") from None
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)  # sizes are checked here
            opened = Image.open(image)  # reads the header only
        with opened:
            check_size(*opened.size, source, line, "image")
            opened.load()
            mode = opened.mode
            picture = opened.convert("RGBA") if mode == "P" else opened
            mode = "RGBA" if mode == "P" else mode
            values = np.asarray(picture)
    except Image.DecompressionBombError:  # its header says more than twice Pillow's limit
        raise _fail(
            source, line, "image", f"{image}: more pixels than planc reads ({MAX_CELLS:.0e})"
        ) from None
    except (OSError, UnidentifiedImageError, ValueError) as exc:
        raise _fail(source, line, "image", f"{image}: cannot read: {exc}") from None
    if mode in ("I;16", "I;16B", "I", "I;16L"):
        top = int(values.max()) if values.size else 0
        values = values.astype(np.int64) * 255 // (65535 if top > 255 else 255)
        return values, None
    if mode == "1":
        return values.astype(np.int64) * 255, None
    if values.ndim == 2:
        return values.astype(np.int64), None
    channels = values.shape[2]
    if mode in ("LA", "RGBA", "La", "RGBa"):
        colour, alpha = values[:, :, : channels - 1], values[:, :, channels - 1].astype(np.int64)
    else:
        colour, alpha = values, None
    return colour.astype(np.int64).sum(axis=2) // colour.shape[2], alpha


def problem_cells(grid: GridMap, problem: Problem) -> None:
    """SceneError naming the start or goal cell that lies outside the map or on a blocked
    cell (or a problem list written for a map of another size)."""
    out = []
    if problem.size is not None and problem.size != (grid.width, grid.height):
        w, h = problem.size
        out.append(
            SceneProblem(
                problem.source,
                problem.line,
                1,
                "problem",
                f"for a {w} x {h} map; {grid.source} is {grid.width} x {grid.height}",
            )
        )
    for field, (c, r) in (("start", problem.start), ("goal", problem.goal)):
        if not (0 <= c < grid.width and 0 <= r < grid.height):
            message = f"cell ({c}, {r}) is outside the {grid.width} x {grid.height} map"
        elif grid.blocked[r, c]:
            message = f"cell ({c}, {r}) is blocked"
        else:
            continue
        out.append(SceneProblem(problem.source, problem.line, 1 if problem.line else 0, field, message))
    if out:
        raise SceneError(out)


def to_scene(grid: GridMap, problem: Problem, segments: int, name: str | None = None) -> tuple[Scene, int]:
    """The scene of `problem` on `grid` (see the module's text), and how many blocked
    cells its rectangles cover."""
    problem_cells(grid, problem)
    boxes = tuple(Box((c0, r0), (c1, r1)) for c0, r0, c1, r1 in cover(grid.blocked))
    scene = Scene(
        space=(grid.width - 1, grid.height - 1), start=problem.start, goal=problem.goal, obstacles=boxes,
        segments=segments, clearance=1, domain="int", name=name, source=grid.source, frame=grid.frame,
    )  # fmt: skip
    return scene, int(grid.blocked.sum())
