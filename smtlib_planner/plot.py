"""Pictures of a scene and its result (matplotlib, imported only here).

Planar scenes: obstacles filled, clearance zones outlined, start and goal marked, the
path drawn (dotted under the smoothed path, when the result has one).  3D scenes:
translucent boxes and the path in 3D.  The blocking obstacles of an explained unsat
result (`--explain`) are drawn in their own colour.  The title names the scene, the
status, the segments and the length (or the size of the blocking set).
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from fractions import Fraction
from typing import TYPE_CHECKING, Any

from . import numbers
from .errors import UsageError
from .numbers import Num
from .planner.path import length
from .planner.smooth import arc_points
from .scene.model import Scene

if TYPE_CHECKING:
    from .planner.runner import Result

FORMATS = (".png", ".svg", ".html")  # .html: an interactive view (plotly, self-contained)


def check_target(path: str) -> None:
    """Refuse an unsupported picture format before any work is done."""
    if os.path.splitext(path)[1].lower() not in FORMATS:
        raise UsageError(f"--plot: {path!r} must end in .png, .svg or .html")


OBSTACLE = ("#8c8c8c", "#555555")  # face, edge
BLOCKING = ("#d9412b", "#8a1c0c")


def _colours(result: Result | None) -> dict[int, tuple[str, str]]:
    """The blocking obstacles' colours, by index (the others are `OBSTACLE`)."""
    return {b.index: BLOCKING for b in (result.blocking if result else None) or ()}


def _f(v: Num | str) -> float:
    return float(Fraction(v))


def _title(scene: Scene, result: Result | None) -> str:
    name = scene.name or os.path.basename(scene.source)
    if result is None:  # the scene alone
        return f"{name}: {numbers.count(len(scene.obstacles), 'obstacle')}, N = {scene.segments}"
    text = f"{name}: {result.status}"
    if scene.robots:
        text += f", {len(scene.robots)} robots"
        if result.robots:
            text += f", makespan {numbers.json_number(max(plan.times[-1] for plan in result.robots))}"
    if result.path is not None:
        text += f", {result.segments} segments, length {numbers.json_number(length(result.path))}"
    if result.blocking is not None:
        count = len(result.blocking)
        text += f", blocked by {count} obstacle{'s' * (count != 1)}"
    smooth = result.smooth
    if smooth is not None and smooth.clearance != math.inf:
        text += f"\nsmoothed: length {smooth.length:.4g}, clearance >= {smooth.clearance:.4g}"
    return text


def _path_points(result: Result | None) -> list[list[float]]:
    return [[_f(v) for v in p] for p in (result.path if result else None) or ()]


def _smooth_points(result: Result | None, points: list[list[float]]) -> list[list[float]]:
    """The smoothed path as a polyline: straight pieces and each arc sampled."""
    arcs = list(result.smooth.arcs) if result is not None and result.smooth is not None else []
    if not arcs or not points:
        return []
    out = [points[0]]
    k = 0
    for p in points[1:-1]:
        arc = arcs[k] if k < len(arcs) else None
        if arc is None or [float(v) for v in arc.corner] != p:
            out.append(p)
            continue
        k += 1
        out.extend(arc_points(arc.center, arc.start, arc.end, 32).tolist())
    out.append(points[-1])
    return out


def _box_faces(lo: Sequence[float], hi: Sequence[float]) -> list[list[tuple[float, float, float]]]:
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    corners = [(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
    faces = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
    return [[corners[i] for i in face] for face in faces]


ZONES_SHOWN = 300  # obstacles up to which a plan draws the clearance zones' outlines too


def _quads(scene: Scene, indices: Sequence[int], grow: float = 0.0) -> Any:
    """The obstacles' rectangles as an (n, 4, 2) array of corners in world units, made at
    once (a patch per obstacle costs half a second on a map's thousands)."""
    import numpy as np

    boxes = [scene.obstacles[i] for i in indices]
    lo = np.array([[_f(v) for v in b.lo] for b in boxes], dtype=float).reshape(-1, 2) - grow
    hi = np.array([[_f(v) for v in b.hi] for b in boxes], dtype=float).reshape(-1, 2) + grow
    if scene.frame is not None:
        origin = np.array([_f(v) for v in scene.frame.origin])
        step = np.array([_f(v) for v in scene.frame.step])
        lo, hi = origin + step * lo, origin + step * hi
    (x0, y0), (x1, y1) = np.minimum(lo, hi).T, np.maximum(lo, hi).T
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    return np.stack([np.stack(c, axis=1) for c in corners], axis=1)


def _boxes(
    ax: Any,
    scene: Scene,
    indices: Sequence[int],
    colour: tuple[str, str],
    zorder: float,
    cells: float,
    many: bool,
) -> None:
    """The obstacles at `indices`, grown by `cells` (a grid map's cells); elsewhere a flat
    one (a line) drawn by its edge and a point by a mark; `many`: no edges on the others."""
    from matplotlib.collections import PolyCollection

    face, edge = colour
    world = _to_world(scene)
    chosen = [scene.obstacles[i] for i in indices]
    flat = [any(lo == hi for lo, hi in zip(b.lo, b.hi, strict=True)) and not cells for b in chosen]
    widths = [1.2 if f else (0 if many else 0.5) for f in flat]
    edges = [(face if many else edge) if f else edge for f in flat]
    ax.add_collection(PolyCollection(_quads(scene, indices, cells), facecolor=face, edgecolors=edges or edge,
                                     linewidths=widths or 0, zorder=zorder))  # fmt: skip
    points = [world(b.lo) for b in chosen if b.lo == b.hi and not cells]
    if points:  # a box that is a point has no edge to draw: a mark
        ax.plot(*zip(*points, strict=True), marker="s", markersize=3, linestyle="", color=face, zorder=zorder)


def _planar(
    ax: Any,
    scene: Scene,
    points: list[list[float]],
    smooth: list[list[float]],
    colours: dict[int, tuple[str, str]],
    fleet: Any = None,
) -> None:
    """A planar scene in world units when it has a frame (a ROS map's y points up): the
    obstacles as one collection (the blocking ones as another), the zones' outlines up to
    ZONES_SHOWN obstacles, then the path, start and goal on top; the legend outside."""
    from matplotlib.collections import PolyCollection
    from matplotlib.patches import Rectangle

    world = _to_world(scene)
    d = _f(scene.clearance)

    def rect(lo: Sequence[Num], hi: Sequence[Num], grow: float = 0.0) -> Rectangle:
        a, b = world([_f(v) - grow for v in lo]), world([_f(v) + grow for v in hi])
        x0, y0, x1, y1 = min(a[0], b[0]), min(a[1], b[1]), max(a[0], b[0]), max(a[1], b[1])
        return Rectangle((x0, y0), x1 - x0, y1 - y0)

    # A grid map's box covers its cells: drawn as the cells (half a cell beyond its points),
    # so a single blocked cell or a wall one cell thick shows as the map shows it.
    cells = 0.5 if scene.frame is not None else 0.0
    ax.add_patch(_outline(rect((0, 0), scene.space, cells)))
    plain = [i for i in range(len(scene.obstacles)) if i not in colours]
    many = len(scene.obstacles) > ZONES_SHOWN  # a map's thousands of rectangles: no edges either

    _boxes(ax, scene, plain, OBSTACLE, 1, cells, many)
    if colours:
        face, edge = next(iter(colours.values()))
        _boxes(ax, scene, sorted(colours), (face, edge), 2, cells, many)
        ax.plot([], [], marker="s", linestyle="", color=face, label="blocking")
    if len(scene.obstacles) <= ZONES_SHOWN and d > 0:
        zones = _quads(scene, range(len(scene.obstacles)), d)
        ax.add_collection(PolyCollection(zones, facecolor="none", edgecolor="#d08c00", linestyle="--",
                                         linewidth=0.8, zorder=1.5))  # fmt: skip
    if scene.robots:
        _robots(ax, scene, fleet)
    else:
        _planar_path(ax, scene, [world(p) for p in points], [world(p) for p in smooth])
    _planar_axes(ax, scene)


ROBOT_COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2",
                 "#7f7f7f", "#bcbd22")  # fmt: skip


def _robots(ax: Any, scene: Scene, fleet: Any) -> None:
    """Each robot in its own colour: its path with the time at each waypoint, its start
    (a circle) and goal (a star); the scene alone: the starts and goals."""
    world = _to_world(scene)
    plans = {plan.name: plan for plan in fleet or ()}
    unit = min(abs(_f(v)) for v in scene.frame.step) if scene.frame is not None else 1.0
    count = len(scene.robots)
    for i, robot in enumerate(scene.robots):
        colour = ROBOT_COLOURS[i % len(ROBOT_COLOURS)]
        plan = plans.get(robot.name)
        shift = (i - (count - 1) / 2) * min(0.25, 0.6 / count) * unit  # robots on one lane side by side
        if plan is not None:
            points = [[v + shift for v in world(p)] for p in plan.path]
            ax.plot(
                *zip(*points, strict=True), color=colour, linewidth=2, marker=".", label=robot.name, zorder=3
            )
            shown: dict[tuple[float, ...], list[str]] = {}
            for point, t in zip(points, plan.times, strict=True):
                shown.setdefault(tuple(point), []).append(str(numbers.json_number(t)))
            for at, ticks in shown.items():
                label = "t=" + ",".join(dict.fromkeys(ticks))
                ax.annotate(
                    label,
                    at,
                    textcoords="offset points",
                    xytext=(4, 4 - 12 * (i % 2)),
                    fontsize=7,
                    color=colour,
                    zorder=5,
                )
        else:
            ax.plot([], [], color=colour, linewidth=2, label=robot.name)
        start, goal = ([v + shift for v in world(p)] for p in (robot.start, robot.goal))
        ax.plot(*start, marker="o", color=colour, markersize=8, linestyle="", zorder=4)
        ax.plot(*goal, marker="*", color=colour, markersize=12, linestyle="", zorder=4)


def _planar_path(ax: Any, scene: Scene, points: list[list[float]], smooth: list[list[float]]) -> None:
    """The path (dotted under the smoothed one, when there is one), start and goal, in world units."""
    world = _to_world(scene)
    if points and smooth:
        ax.plot(
            *zip(*points, strict=True), color="#1f5fbf", linewidth=1, linestyle=":", label="path", zorder=3
        )
        ax.plot(*zip(*smooth, strict=True), color="#1f5fbf", linewidth=2, label="smoothed", zorder=3)
    elif points:
        ax.plot(*zip(*points, strict=True), color="#1f5fbf", linewidth=2, marker=".", label="path", zorder=3)
    ax.plot(
        *world(scene.start), marker="o", color="green", markersize=9, linestyle="", label="start", zorder=4
    )
    ax.plot(*world(scene.goal), marker="*", color="red", markersize=13, linestyle="", label="goal", zorder=4)


def _planar_axes(ax: Any, scene: Scene) -> None:
    """The space's extent with a margin, rows downward for an image map, equal aspect,
    the axes' titles and the legend outside."""
    world = _to_world(scene)
    cells = 0.5 if scene.frame is not None else 0.0  # a grid map's cells reach half a cell beyond
    corners = [world((-cells, -cells)), world([_f(w) + cells for w in scene.space])]
    (x0, x1), (y0, y1) = (sorted(c[k] for c in corners) for k in range(2))
    pad_x, pad_y = 0.02 * (x1 - x0), 0.02 * (y1 - y0)
    ax.set_xlim(x0 - pad_x, x1 + pad_x)
    ax.set_ylim(y0 - pad_y, y1 + pad_y)
    if scene.frame is not None and scene.frame.y_axis == "down":
        ax.invert_yaxis()  # image rows: row 0 on top, as the map file and its image show it
    ax.set_aspect("equal")
    if scene.frame is not None and scene.frame.y_axis == "down":
        ax.set_xlabel("x (column)")
        ax.set_ylabel("y (row)")
    else:
        unit = " (world)" if scene.frame is not None else ""
        ax.set_xlabel("x" + unit)
        ax.set_ylabel("y" + unit)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, borderaxespad=0)


def _outline(r: Any) -> Any:
    r.set_fill(False)
    r.set_edgecolor("black")
    r.set_linewidth(1)
    return r


def _spatial(
    ax: Any,
    scene: Scene,
    points: list[list[float]],
    smooth: list[list[float]],
    colours: dict[int, tuple[str, str]],
    fleet: Any = None,
) -> None:
    """A 3D scene in world units when it has a frame: the obstacles as one collection (the
    blocking ones, when there are, as another on top), the path, start and goal (each
    robot's path in its own colour, of a scene with robots)."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    world = _to_world(scene)
    plain: list[Any] = []
    for i, box in enumerate(scene.obstacles):
        lo, hi = world(box.lo), world(box.hi)
        faces = _box_faces(
            [min(a, b) for a, b in zip(lo, hi, strict=True)], [max(a, b) for a, b in zip(lo, hi, strict=True)]
        )
        if i in colours:
            face, edge = colours[i]
            ax.add_collection3d(Poly3DCollection(faces, facecolor=face, edgecolor=edge, alpha=0.6))
        else:
            plain += faces
    if plain:
        face, edge = OBSTACLE
        ax.add_collection3d(
            Poly3DCollection(plain, facecolor=face, edgecolor=edge, alpha=0.25, linewidths=0.3)
        )
    points = [world(p) for p in points]
    smooth = [world(p) for p in smooth]
    for i, plan in enumerate(fleet or ()):
        path = [world(p) for p in plan.path]
        ax.plot(
            *zip(*path, strict=True),
            color=ROBOT_COLOURS[i % len(ROBOT_COLOURS)],
            linewidth=2,
            label=plan.name,
        )
    if fleet:
        points = []  # the robots' paths are drawn
    if points and smooth:
        ax.plot(*zip(*points, strict=True), color="#1f5fbf", linewidth=1, linestyle=":", label="path")
        ax.plot(*zip(*smooth, strict=True), color="#1f5fbf", linewidth=2, label="smoothed")
    elif points:
        ax.plot(*zip(*points, strict=True), color="#1f5fbf", linewidth=2, marker=".")
    for robot in scene.robots or (None,):
        start, goal = (scene.start, scene.goal) if robot is None else (robot.start, robot.goal)
        named = robot is None or robot is scene.robots[0]
        ax.scatter(*[[v] for v in world(start)], color="green", s=60, label="start" if named else None)
        ax.scatter(
            *[[v] for v in world(goal)], color="red", marker="*", s=120, label="goal" if named else None
        )
    corners = [world((0, 0, 0)), world(scene.space)]
    for axis, setter in enumerate((ax.set_xlim, ax.set_ylim, ax.set_zlim)):
        setter(min(c[axis] for c in corners), max(c[axis] for c in corners))
    ax.set_box_aspect([abs(corners[1][k] - corners[0][k]) or 1 for k in range(3)])
    unit = " (world)" if scene.frame is not None else ""
    ax.set_xlabel("x" + unit)
    ax.set_ylabel("y" + unit)
    ax.set_zlabel("z" + unit)
    ax.legend(loc="upper left", fontsize=8)


def _to_world(scene: Scene) -> Any:
    """Scene coordinates to what a plot shows: world units through the frame, if any."""
    frame = scene.frame
    if frame is None:
        return lambda p: [_f(v) for v in p]
    return lambda p: [_f(v) for v in frame.world(p)]


def figure(scene: Scene, result: Result | None = None, ax: Any = None) -> Any:
    """The picture of `scene` (and of `result`'s path and reports) as a
    matplotlib `Figure`, made without pyplot (no window, no global state); with `ax`, drawn
    on it (a 3D scene needs 3D axes) and its figure returned."""
    Figure = _picture_class()
    points = _path_points(result)
    smooth = _smooth_points(result, points)
    if ax is None:
        w, h = (_f(v) for v in scene.space[:2])
        tall = 6.0 if scene.dim == 3 else min(max(6.0 * h / w + 1.0, 3.0), 9.0)  # a wide map: a low figure
        fig = Figure(figsize=(7.5, tall), layout="constrained")
        ax = fig.add_subplot(1, 1, 1, **({"projection": "3d"} if scene.dim == 3 else {}))
        fig.suptitle(_title(scene, result))
    else:
        fig = ax.figure
        ax.set_title(_title(scene, result))
    fleet = None if result is None else result.robots
    if scene.dim == 2:
        _planar(ax, scene, points, smooth, _colours(result), fleet)
    else:
        _spatial(ax, scene, points, smooth, _colours(result), fleet)
    return fig


_PICTURE: list[Any] = []


def _picture_class() -> Any:
    """matplotlib's `Figure` that a notebook shows as its picture on its own (`fig` in a
    cell), with or without `%matplotlib inline`: a Figure made without pyplot is shown by
    no backend, so it says what PNG it is (`_repr_png_`)."""
    if not _PICTURE:
        import io

        from matplotlib.figure import Figure

        class Picture(Figure):
            def _repr_png_(self) -> bytes:
                out = io.BytesIO()
                self.savefig(out, dpi=80, format="png")
                return out.getvalue()

        _PICTURE.append(Picture)
    return _PICTURE[0]


def png(scene: Scene, result: Result | None = None) -> bytes:
    """The picture as PNG bytes (what a notebook shows: `Scene._repr_png_`, `Result._repr_png_`)."""
    import io

    out = io.BytesIO()
    figure(scene, result).savefig(out, dpi=80, format="png")
    return out.getvalue()


def plot(scene: Scene, result: Result | None, path: str) -> None:
    """Draw `scene` with the path of `result` (None: the scene alone) into `path` (a
    picture, or with .html the interactive view, `view`)."""
    check_target(path)
    from .files import output

    if path.lower().endswith(".html"):
        text = view(scene, result)
        with output(path, encoding="utf-8") as out:
            out.write(text)
        return
    fig = figure(scene, result)

    with output(path, "wb") as out:
        fig.savefig(out, dpi=110, format=os.path.splitext(path)[1][1:].lower())


def view(scene: Scene, result: Result | None = None) -> str:
    """One self-contained HTML page (plotly.js inlined: no network when it is opened) of
    `view_figure`."""
    return str(view_figure(scene, result).to_html(include_plotlyjs=True, full_html=True))


def view_figure(scene: Scene, result: Result | None = None) -> Any:
    """The plotly figure of the HTML view, where a 3D scene turns and zooms and a 2D one
    pans: the space's outline and axis titles (2D), the obstacles, the blocking ones, the
    path, start and goal, and the clearance zones on demand (click "zones" in the legend,
    in 2D and 3D); in world units when the scene has a frame."""
    import plotly.graph_objects as go

    world = _to_world(scene)
    colours = _colours(result)
    points = [world(p) for p in _path_points(result)]
    d = _f(scene.clearance)
    fig = go.Figure()
    groups = [("obstacles", [i for i in range(len(scene.obstacles)) if i not in colours], OBSTACLE, True)]
    groups.append(("blocking", sorted(colours), BLOCKING, True))
    draw = _view_planar if scene.dim == 2 else _view_spatial
    draw(go, fig, scene, groups, points, d)
    if result is not None and result.robots and scene.dim == 2:
        _view_robots(go, fig, scene, result.robots)
    fig.update_layout(title=_title(scene, result).replace("\n", "<br>"), template="plotly_white")
    return fig


VIEW_STEPS = 60  # the time slider's instants besides the waypoints' own


def _view_robots(go: Any, fig: Any, scene: Scene, plans: Any) -> None:
    """A joint plan in the 2D view: each robot's path, and its position at the time a
    slider (or the play button) shows, as plotly frames."""
    from .planner.fleet_check import position

    world = _to_world(scene)
    for i, plan in enumerate(plans):
        xs, ys = zip(*(world(p) for p in plan.path), strict=True)
        colour = ROBOT_COLOURS[i % len(ROBOT_COLOURS)]
        fig.add_trace(
            go.Scatter(x=xs, y=ys, mode="lines", name=f"{plan.name} path", line={"color": colour, "width": 2})
        )
    end = max(_f(plan.times[-1]) for plan in plans) or 1.0
    instants = sorted(
        {_f(t) for plan in plans for t in plan.times} | {end * k / VIEW_STEPS for k in range(VIEW_STEPS + 1)}
    )
    first = len(fig.data)

    def markers(t: float) -> list[Any]:
        out = []
        for i, plan in enumerate(plans):
            x, y = world(
                [_f(v) for v in position(plan.path, plan.times, Fraction(t).limit_denominator(10**6))]
            )
            colour = ROBOT_COLOURS[i % len(ROBOT_COLOURS)]
            out.append(go.Scatter(x=[x], y=[y], mode="markers", name=plan.name,
                                  marker={"size": 16, "color": colour, "symbol": "square"}))  # fmt: skip
        return out

    for trace in markers(0.0):
        fig.add_trace(trace)
    indices = list(range(first, first + len(plans)))
    fig.frames = [go.Frame(data=markers(t), traces=indices, name=f"{t:g}") for t in instants]
    steps = [
        {
            "method": "animate",
            "label": f"{t:g}",
            "args": [[f"{t:g}"], {"mode": "immediate", "frame": {"duration": 0}}],
        }
        for t in instants
    ]
    play = {
        "label": "play",
        "method": "animate",
        "args": [None, {"frame": {"duration": 80}, "fromcurrent": True}],
    }
    fig.update_layout(
        sliders=[{"steps": steps, "currentvalue": {"prefix": "time "}, "pad": {"t": 40}}],
        updatemenus=[{"type": "buttons", "buttons": [play], "x": 0, "y": -0.15, "xanchor": "left"}],
    )


def _view_planar(go: Any, fig: Any, scene: Scene, groups: list[Any], points: list[Any], d: float) -> None:
    """A 2D scene's traces: the space's outline, the obstacle groups, the zones on demand,
    the path, start and goal; y reversed for image rows; axis titles."""
    world = _to_world(scene)
    cells = 0.5 if scene.frame is not None else 0.0  # a grid map's boxes as their cells, as in a PNG
    (x0, y0), (x1, y1) = world([-cells, -cells]), world([_f(v) + cells for v in scene.space])
    fig.add_trace(go.Scatter(x=[x0, x1, x1, x0, x0], y=[y0, y0, y1, y1, y0], mode="lines", name="space",
                             line={"color": "black", "width": 1}, hoverinfo="name"))  # fmt: skip
    for name, indices, (face, edge), shown in groups:
        if indices:
            fig.add_trace(_rectangles(go, scene, world, indices, cells, name, face, edge, shown))
    if d > 0:
        every = list(range(len(scene.obstacles)))
        fig.add_trace(
            _rectangles(go, scene, world, every, d, "zones", "rgba(0,0,0,0)", "#d08c00", "legendonly")
        )
    if points:
        xs, ys = zip(*points, strict=True)
        fig.add_trace(
            go.Scatter(x=xs, y=ys, mode="lines+markers", name="path", line={"color": "#1f5fbf", "width": 3})
        )
    ends = [("start", scene.start, "circle", "green"), ("goal", scene.goal, "star", "red")]
    if scene.robots:
        ends = [
            (f"{robot.name} {end}", getattr(robot, end), symbol, ROBOT_COLOURS[i % len(ROBOT_COLOURS)])
            for i, robot in enumerate(scene.robots)
            for end, symbol in (("start", "circle-open"), ("goal", "star"))
        ]
    for name, p, symbol, colour in ends:
        x, y = world(p)
        fig.add_trace(
            go.Scatter(
                x=[x],
                y=[y],
                mode="markers",
                name=name,
                marker={"symbol": symbol, "size": 14, "color": colour},
            )
        )
    down = scene.frame is not None and scene.frame.y_axis == "down"
    fig.update_yaxes(scaleanchor="x", scaleratio=1, autorange="reversed" if down else True)
    unit = " (world)" if scene.frame is not None and not down else ""
    fig.update_xaxes(title_text="x (column)" if down else "x" + unit)
    fig.update_yaxes(title_text="y (row)" if down else "y" + unit)


def _view_spatial(go: Any, fig: Any, scene: Scene, groups: list[Any], points: list[Any], d: float) -> None:
    """A 3D scene's traces: the obstacle groups as meshes, the zones on demand, the path,
    start and goal."""
    world = _to_world(scene)
    for name, indices, (face, _), _shown in groups:
        if indices:
            fig.add_trace(_boxes3d(go, scene, world, indices, name, face))
    if d > 0 and scene.obstacles:  # the zones on demand, as in 2D
        every = list(range(len(scene.obstacles)))
        fig.add_trace(_boxes3d(go, scene, world, every, "zones", "#d08c00", d, "legendonly", 0.12))
    if points:
        xs, ys, zs = zip(*points, strict=True)
        fig.add_trace(
            go.Scatter3d(
                x=xs, y=ys, z=zs, mode="lines+markers", name="path", line={"color": "#1f5fbf", "width": 6}
            )
        )
    for name, p, colour in (("start", scene.start, "green"), ("goal", scene.goal, "red")):
        x, y, z = world(p)
        fig.add_trace(
            go.Scatter3d(x=[x], y=[y], z=[z], mode="markers", name=name, marker={"size": 6, "color": colour})
        )
    fig.update_layout(scene={"aspectmode": "data"})


def _rectangles(
    go: Any,
    scene: Scene,
    world: Any,
    indices: list[int],
    grow: float,
    name: str,
    face: str,
    edge: str,
    shown: Any,
) -> Any:
    """Rectangles as one filled trace (each a closed outline, None between): fast on thousands."""
    xs: list[float | None] = []
    ys: list[float | None] = []
    for i in indices:
        box = scene.obstacles[i]
        (x0, y0), (x1, y1) = world([_f(v) - grow for v in box.lo]), world([_f(v) + grow for v in box.hi])
        xs += [x0, x1, x1, x0, x0, None]
        ys += [y0, y0, y1, y1, y0, None]
    dash = "dash" if name == "zones" else "solid"
    return go.Scatter(x=xs, y=ys, mode="lines", fill="toself", fillcolor=face, name=name, visible=shown,
                      line={"color": edge, "width": 1, "dash": dash}, hoverinfo="name")  # fmt: skip


def _boxes3d(
    go: Any,
    scene: Scene,
    world: Any,
    indices: list[int],
    name: str,
    face: str,
    grow: float = 0.0,
    visible: Any = True,
    opacity: float = 0.35,
) -> Any:
    """Boxes (grown by `grow` on every side) as one mesh: 8 corners and 12 triangles each."""
    xs: list[float] = []
    ys: list[float] = []
    zs: list[float] = []
    tri: list[tuple[int, int, int]] = []
    faces = ((0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7), (2, 7, 6),
             (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3))  # fmt: skip
    for i in indices:
        box = scene.obstacles[i]
        lo, hi = world([_f(v) - grow for v in box.lo]), world([_f(v) + grow for v in box.hi])
        base = len(xs)
        for x in (lo[0], hi[0]):
            for y in (lo[1], hi[1]):
                for z in (lo[2], hi[2]):
                    xs.append(x)
                    ys.append(y)
                    zs.append(z)
        tri += [(base + a, base + b, base + c) for a, b, c in faces]
    i_, j_, k_ = zip(*tri, strict=True)
    return go.Mesh3d(x=xs, y=ys, z=zs, i=i_, j=j_, k=k_, color=face, opacity=opacity, name=name,
                     showlegend=True, flatshading=True, visible=visible)  # fmt: skip
