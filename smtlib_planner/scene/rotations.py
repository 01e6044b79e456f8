"""A 3D robot that turns: rotation sets, the robot covered by a few boxes per orientation,
and the boxes that cover a turn's sweep (`planc import --rotations`).

- **Sets** (`rotation_set`): `none`, `yaw:K` (K equal turns about the up axis), `cube`
  (the 24 rotations that map axes onto axes).  Each rotation is composed with the start
  orientation: the robot's vertices are given at the start orientation, and pose k's are
  ``M_k @ v``.
- **Neighbours** (`neighbours`): two orientations are joined by a turn when one is the
  other turned by the set's least angle about one axis (yaw:K: 360/K about up; cube: 90
  degrees about x, y or z).  Larger turns are made of these, at one waypoint, with
  segments of length 0 between them.
- **The robot's boxes** (`robot_boxes`): its triangles at the orientation are cut into
  cells (the world's own `mesh.blocked_cells`, `ROBOT_CELLS` along its longest side,
  solid inside its closed parts), merged, tightened, then joined pairwise, the join that
  adds the least volume first, down to `ROBOT_BOXES` boxes.  A table stays a top and its
  legs' block, not one box.  Every point of the robot lies in a box.
- **A turn's sweep** (`turn_boxes`): the orientations along the shortest arc, at most
  `TURN_STEP` apart; at each, the first pose's boxes turned (a turned box lies in the box
  of its turned corners), grown by ``2 r sin(step / 4)`` per axis, where r is the robot's
  largest distance from its reference point: a point at distance r from the axis moves
  along an arc, and is at most that far from where it is at the nearest sample.  So the
  turn's swept volume lies in the union of those boxes, which are then joined down to
  `TURN_BOXES`.  (The robot's mesh is cut into cells once per pose, not once per sample:
  on cube's 72 turns that was 20 s of a 21 s cover.)
"""

from __future__ import annotations

import itertools
import math
from typing import Any, NamedTuple

from ..numbers import exact
from .mesh import Lattice, World, _tight, blocked_cells, merge
from .model import Frame, Pose, Scene, Turn

ROBOT_CELLS = 8  # cells along the robot's longest side when it is covered by boxes
ROBOT_BOXES = 4  # boxes per orientation
TURN_BOXES = 8  # boxes per turn (its sampled orientations' boxes, joined)
TURN_STEP = math.radians(15)  # the largest angle between two sampled orientations of a turn
SETS = ("none", "yaw:K", "cube", "auto")
AUTO = ("none", "yaw:4", "yaw:8", "cube")  # `auto`: the sets in turn, cheapest first
AXIS = {"x": 0, "y": 1, "z": 2}


def parse_set(text: str) -> str:
    """A `--rotations` value checked: none, yaw:K (2 <= K <= 64), cube or auto (ValueError)."""
    if text in ("none", "cube", "auto"):
        return text
    if text.startswith("yaw:"):
        count = text[4:]
        if count.isdigit() and 2 <= int(count) <= 64:
            return f"yaw:{int(count)}"
        raise ValueError(f"yaw:K takes K from 2 to 64, got {count!r}")
    raise ValueError(f"choose none, yaw:K, cube or auto, got {text!r}")


def matrices(name: str, up: int) -> list[Any]:
    """The set's rotations (3 x 3), the identity first."""
    import numpy as np

    if name == "none":
        return [np.eye(3)]
    if name == "cube":
        out = []
        for perm in itertools.permutations(range(3)):
            for signs in itertools.product((1, -1), repeat=3):
                m = np.zeros((3, 3))
                for row, (col, sign) in enumerate(zip(perm, signs, strict=True)):
                    m[row, col] = sign
                if round(np.linalg.det(m)) == 1:
                    out.append(m)
        out.sort(key=lambda m: (not np.allclose(m, np.eye(3)),))
        return out
    count = int(name[4:])
    axis = np.eye(3)[up]
    return [axis_angle(axis, 2 * math.pi * k / count) for k in range(count)]


def axis_angle(axis: Any, angle: float) -> Any:
    """The rotation by `angle` about the unit `axis` (Rodrigues)."""
    import numpy as np

    x, y, z = axis
    k = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


def neighbours(mats: list[Any]) -> list[tuple[int, int, Any, float]]:
    """The turns: pairs (a, b) of orientations one least turn apart, with its axis and
    angle (from a to b; a half turn is swept both ways, `turn_boxes`)."""
    import numpy as np

    found = []
    for a, b in itertools.combinations(range(len(mats)), 2):
        d = mats[b] @ mats[a].T
        angle = math.acos(max(-1.0, min(1.0, (np.trace(d) - 1) / 2)))
        found.append((a, b, d, angle))
    if not found:
        return []
    least = min(angle for *_, angle in found)
    out = []
    for a, b, d, angle in found:
        if angle > least + 1e-9:
            continue
        if angle < math.pi - 1e-9:
            axis = np.array([d[2, 1] - d[1, 2], d[0, 2] - d[2, 0], d[1, 0] - d[0, 1]]) / (2 * math.sin(angle))
        else:  # a half turn: the axis from (d + I) / 2, its largest column
            sym = (d + np.eye(3)) / 2
            column = sym[:, int(np.argmax(np.diag(sym)))]
            axis = column / np.linalg.norm(column)
        out.append((a, b, axis / np.linalg.norm(axis), angle))
    return out


def quaternion(m: Any) -> tuple[float, float, float, float]:
    """The unit quaternion [w, x, y, z] of a rotation matrix (w >= 0), from the largest of
    its four parts (Shepperd's method): a half turn has w = 0, and the signs of the other
    three then come from the matrix's symmetric part, which the skew part (zero there)
    cannot give."""
    import numpy as np

    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 2 * math.sqrt(1 + trace)
        q = [s / 4, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    elif m[0, 0] >= m[1, 1] and m[0, 0] >= m[2, 2]:
        s = 2 * math.sqrt(1 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [(m[2, 1] - m[1, 2]) / s, s / 4, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
    elif m[1, 1] >= m[2, 2]:
        s = 2 * math.sqrt(1 - m[0, 0] + m[1, 1] - m[2, 2])
        q = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, s / 4, (m[1, 2] + m[2, 1]) / s]
    else:
        s = 2 * math.sqrt(1 - m[0, 0] - m[1, 1] + m[2, 2])
        q = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, s / 4]
    v = np.array(q, dtype=float)
    v = v / np.linalg.norm(v)
    if v[0] < 0 or (v[0] == 0 and v[np.flatnonzero(v)[0]] < 0):  # one sign for q and -q
        v = -v
    return (float(v[0]), float(v[1]), float(v[2]), float(v[3]))


def compose(q: tuple[float, ...], r: tuple[float, ...]) -> tuple[float, float, float, float]:
    """The quaternion product q r (r first, then q)."""
    w1, x1, y1, z1 = q
    w2, x2, y2, z2 = r
    return (
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    )


def orientations(name: str, up: int, start: tuple[float, ...]) -> list[tuple[Any, ...]]:
    """The world-frame orientation of each pose of the set `name` for a robot that starts at
    `start` ([w, x, y, z]), exact (each value rounded to 12 places, as a fraction)."""
    from .mesh import frac

    return [tuple(frac(round(v, 12)) for v in compose(quaternion(m), start)) for m in matrices(name, up)]


def has_orientation(rotations: list[tuple[Any, ...]], q: tuple[float, ...]) -> int | None:
    """The pose whose orientation is q (or -q, the same turn), if any."""
    for k, rotation in enumerate(rotations):
        if abs(abs(sum(float(a) * b for a, b in zip(rotation, q, strict=True))) - 1) < 1e-6:
            return k
    return None


def robot_boxes(triangles: Any, closed: Any, most: int = ROBOT_BOXES) -> list[tuple[Any, Any]]:
    """Boxes (low, high corners about the reference point) whose union holds the robot
    mesh `triangles` (T x 3 x 3, about its reference point), at most `most` of them."""
    import numpy as np

    lo, hi = triangles.reshape(-1, 3).min(axis=0), triangles.reshape(-1, 3).max(axis=0)
    side = float((hi - lo).max()) / ROBOT_CELLS or 1.0
    nx, ny, nz = (int(v) for v in np.ceil((hi - lo) / side).astype(np.int64) + 3)
    lattice = Lattice(lo - side, side, (nx, ny, nz))  # a cell of margin all round
    blocked = blocked_cells(World(triangles, np.zeros((0, 2, 3)), closed, "robot"), lattice)
    boxes = []
    for first, last in merge(blocked.cells):
        t_lo, t_hi = _tight(blocked, lattice, first, last)
        boxes.append((np.maximum(t_lo, lo), np.minimum(t_hi, hi)))
    if not boxes:
        return [(lo, hi)]
    return joined(boxes, most)


def joined(boxes: list[tuple[Any, Any]], most: int) -> list[tuple[Any, Any]]:
    """`boxes` joined pairwise, the join that adds the least volume first (the first such
    pair, in the order of `itertools.combinations`), down to `most`."""
    import numpy as np

    if len(boxes) <= most:
        return list(boxes)
    lo = np.array([b[0] for b in boxes], dtype=float)
    hi = np.array([b[1] for b in boxes], dtype=float)
    while len(lo) > most:  # every pair at once
        i, j = np.triu_indices(len(lo), 1)
        j_lo, j_hi = np.minimum(lo[i], lo[j]), np.maximum(hi[i], hi[j])
        own = np.prod(hi - lo, axis=1)
        added = np.prod(j_hi - j_lo, axis=1) - (own[i] + own[j])
        best = int(np.argmin(added))
        rest = np.ones(len(lo), dtype=bool)
        rest[[i[best], j[best]]] = False
        lo = np.concatenate([lo[rest], j_lo[best : best + 1]])
        hi = np.concatenate([hi[rest], j_hi[best : best + 1]])
    return list(zip(lo, hi, strict=True))


def turn_boxes(
    boxes: list[tuple[Any, Any]], radius: float, axis: Any, angle: float, most: int = TURN_BOXES
) -> list[tuple[Any, Any]]:
    """Boxes whose union holds every pose of the robot as it turns by `angle` about `axis`
    (both ways for a half turn), from `boxes`, which hold it at the turn's first orientation,
    and `radius`, its largest distance from its reference point: at each sampled orientation
    each box turned and boxed again (it holds the turned box), grown by the chord bound of
    the module doc; then joined down to `most`."""
    import numpy as np

    steps = max(1, math.ceil(angle / TURN_STEP - 1e-9))
    step = angle / steps
    grow = 2 * radius * math.sin(step / 4)
    signs = (1, -1) if angle > math.pi - 1e-9 else (1,)
    out = []
    for lo, hi in boxes:
        corners = np.array(list(itertools.product(*zip(lo, hi, strict=True))))
        for sign in signs:
            for j in range(steps + 1):
                turned = corners @ axis_angle(axis, sign * step * j).T
                out.append((turned.min(axis=0) - grow, turned.max(axis=0) + grow))
    return joined(out, most)


class Robot(NamedTuple):
    """A robot mesh about its reference point, at the start orientation."""

    triangles: Any  # T x 3 x 3
    closed: Any  # bool per triangle (`mesh.closed_triangles`)
    start: tuple[float, float, float, float]  # the start orientation, [w, x, y, z]


def box_robot(size: Any) -> Robot:
    """A box of sides `size`, centred, as a closed mesh of 12 triangles."""
    import numpy as np

    h = np.asarray(size, dtype=float) / 2
    corners = np.array(list(itertools.product(*((-v, v) for v in h))))
    faces = []
    for axis in range(3):
        for side in (0, 1):
            quad = [i for i, c in enumerate(itertools.product((0, 1), repeat=3)) if c[axis] == side]
            a, b, c, d = quad
            faces += [(a, b, d), (a, d, c)]
    return Robot(corners[np.array(faces)], np.ones(12, dtype=bool), (1.0, 0.0, 0.0, 0.0))


class TurningCover:
    """The cover of `world` for `robot` turning through the set `name` (module doc): pose
    k's obstacles the world grown by each of the robot's boxes at rotation k, each turn's
    the world grown by the boxes of its sweep; at most `mesh.MAX_CELLS` cells.  The world's
    part is kept as `pieces.Pieces`, to be cut finer where a proof rests on it (`refine`)."""

    def __init__(
        self,
        world: World,
        robot: Robot,
        resolution: float,
        name: str,
        up: int,
        ends: tuple[tuple[float, ...], tuple[float, ...]],
        bounds: tuple[tuple[float, ...], tuple[float, ...]] | None,
        title: str,
        report: Any = None,
        pieces: Any = None,
    ) -> None:
        """`pieces`, when given, are another set's of the same world and robot (shared: a
        piece cut for one set's proof is cut for all)."""
        import numpy as np

        from . import mesh
        from .pieces import Pieces

        say = report or (lambda step, done: None)
        self.say = say
        source = world.source
        radius = float(np.linalg.norm(robot.triangles.reshape(-1, 3), axis=1).max())
        reach = np.full(3, radius)
        mesh._robot(source, resolution, (radius,) * 3, (radius,) * 3)
        origin, space = mesh._space(world, resolution, reach, reach, bounds)
        lattice = mesh._lattice(source, resolution, origin, space, reach, reach)
        if pieces is None:
            say("covering the world", 0.0)
            blocked = mesh.blocked_cells(world, lattice, say)
            say("merging the blocked cells into boxes", None)
            pieces = Pieces(world, blocked, lattice)
        self.pieces = pieces
        self.resolution, self.origin, self.space = resolution, origin, space
        self.name, self.title, self.source = name, title, source
        mats = matrices(name, up)
        covers = []
        for k, m in enumerate(mats):
            say(f"covering pose {k + 1} of {len(mats)}", None)
            covers.append(robot_boxes(robot.triangles @ m.T, robot.closed))
        self.rotations = orientations(name, up, robot.start)
        self.extents = [[(-lo, hi) for lo, hi in boxes] for boxes in covers]  # per pose, then per turn
        self.between = []
        for a, b, axis, angle in neighbours(mats):
            say(f"covering the turn between poses {a} and {b}", None)
            self.between.append((a, b))
            self.extents.append([(-lo, hi) for lo, hi in turn_boxes(covers[a], radius, axis, angle)])
        self.ends = (
            mesh._end(source, "start", ends[0], origin, space),
            mesh._end(source, "goal", ends[1], origin, space),
        )

    def scene(self) -> tuple[Scene, list[Any]]:
        """The scene of the pieces as they are, and per part (the poses, then the turns)
        which piece each of its boxes grew from."""
        from . import mesh

        tight = self.pieces.boxes()
        parts, sources = [], []
        for extents in self.extents:
            boxes, source = mesh.grown_boxes(
                tight, extents, self.resolution, self.origin, self.space, sources=True
            )
            parts.append(tuple(boxes))
            sources.append(source)
        poses = [Pose(rotation, part) for rotation, part in zip(self.rotations, parts, strict=False)]
        turns = [Turn(pair, part) for pair, part in zip(self.between, parts[len(poses) :], strict=True)]
        space, (start, goal) = self.space, self.ends
        scene = Scene(
            space=tuple(map(exact, space)),
            start=tuple(map(exact, start)),
            goal=tuple(map(exact, goal)),
            obstacles=poses[0].obstacles,
            segments=1,
            clearance=exact(mesh.frac(self.resolution) / mesh.SUB),
            domain=mesh.domain_of([*space, *start, *goal], *parts),
            name=self.title,
            source=self.source,
            frame=Frame(self.origin, (1, 1, 1)),
            cover="conservative",
            orientation=poses[0].rotation,
            poses=tuple(poses),
            turns=tuple(turns),
            rotation_set=self.name,
        )
        return scene, sources

    def under(self, scene: Scene, sources: list[Any], loaded: tuple[dict[int, Any], dict[Any, Any]]) -> Any:
        """The pieces that the `loaded` boxes of `scene` (per pose, per turn) grew from."""
        import numpy as np

        which = []
        turn_at = {pair: len(scene.poses) + i for i, pair in enumerate(self.between)}
        for key, boxes in [*loaded[0].items(), *loaded[1].items()]:
            part = key if isinstance(key, int) else turn_at.get(key, turn_at.get((key[1], key[0])))
            if part is None or not boxes:
                continue
            n = len(scene.poses)
            own = scene.poses[part].obstacles if part < n else scene.turns[part - n].obstacles
            at = {id(box): i for i, box in enumerate(own)}
            which += [int(sources[part][at[id(box)]]) for box in boxes if id(box) in at]
        return np.unique(np.array(which, dtype=np.int64))

    def refine(self, which: Any) -> int:
        """Cut the pieces `which` finer (`Pieces.refine`); how many were cut (0: all final)."""
        return int(self.pieces.refine(which, self.say))

    def tightness(self, which: Any) -> str:
        """What the proof of no plan rests on, in words (`Pieces.words`)."""
        return f"the proof rests on {self.pieces.words(which)}"
