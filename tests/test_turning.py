"""A robot that turns (`poses:`, `turns:`): the scene's fields, the plans and their proofs.

The reference is an exact breadth-first search written here, sharing nothing with planc
(`fewest`): on an int scene a path's waypoints are integer points, and a straight move
between two of them meets an open zone with integer bounds exactly when one of the points
at half-unit steps along it lies strictly inside the zone.  The search counts segments
over states (point, pose): a segment in pose b leaves a point where the robot is in pose
a when a = b or a turn of the scene joins them there, and runs along one axis (or not at
all) while every half-step point keeps out of pose b's zones.
"""

from __future__ import annotations

import itertools
import json
import random
import re
from collections.abc import Iterator
from fractions import Fraction
from typing import Any

import pytest
from helpers import SOLVER_CMDS, planc, run_solver

import smtlib_planner as api
from smtlib_planner.errors import PlancError, SceneError
from smtlib_planner.planner.path import length
from smtlib_planner.planner.turning import tidied, turning_violations
from smtlib_planner.scene.load import load_scene

# pose 0 cannot pass the wall at x = 4..5, pose 1 can, through its gap at y = 2..4; pose
# 1 cannot stand in the room's left part (its box at x = 0..1), and no turn is made there
# either (the turn's box)
GATE = """space: [10, 6]
start: [0, 3]
goal: [10, 3]
clearance: 1
segments: {n}
obstacles:
  - [[4, 0], [5, 6]]
poses:
  - {{rotation: [1, 0, 0, 0]}}
  - rotation: [0.7071067811865476, 0, 0, 0.7071067811865476]
    obstacles:
      - [[4, 0], [5, 1]]
      - [[4, 5], [5, 6]]
      - [[0, 0], [1, 6]]
turns:
  - between: [0, 1]
    obstacles: [[[0, 0], [1, 6]]]
{extra}"""


def gate(n: int, extra: str = "") -> str:
    return GATE.format(n=n, extra=extra)


def shut(n: int) -> str:
    """The gate without its turn."""
    text = gate(n)
    return text[: text.index("turns:")]


def inside(point: tuple[Fraction, ...], zones: list[tuple[tuple, tuple]]) -> bool:
    return any(all(lo < v < hi for v, lo, hi in zip(point, zl, zh, strict=True)) for zl, zh in zones)


def zones_of(boxes, d) -> list[tuple[tuple, tuple]]:
    return [(tuple(v - d for v in box.lo), tuple(v + d for v in box.hi)) for box in boxes]


def searched(scene) -> tuple[list, Any]:
    """Each pose's zones, and whether a turn from pose a to pose b may be made at a point."""
    d = scene.clearance
    count = len(scene.poses)
    pose_zones = [zones_of(scene.obstacles if p == 0 else scene.poses[p].obstacles, d) for p in range(count)]
    turn_zones = {}
    for turn in scene.turns:
        a, b = turn.between
        turn_zones[(a, b)] = turn_zones[(b, a)] = zones_of(turn.obstacles, d)

    def turnable(a: int, b: int, p: tuple) -> bool:
        return a == b or ((a, b) in turn_zones and not inside(p, turn_zones[(a, b)]))

    return pose_zones, turnable


def runs(scene, zone_list: list, p: tuple) -> Iterator[tuple]:
    """The integer points one straight run from p reaches, clear of `zone_list` (checked
    at every half unit)."""
    for axis, sign in itertools.product(range(len(p)), (1, -1)):
        q = list(p)
        while True:
            half = list(q)
            half[axis] += Fraction(sign, 2)
            q[axis] += sign
            if not 0 <= q[axis] <= scene.space[axis]:
                break
            if inside(tuple(half), zone_list) or inside(tuple(q), zone_list):
                break
            yield tuple(q)


def fewest(scene) -> int | None:
    """The fewest segments of a plan in the int `scene`, or None (module doc)."""
    count = len(scene.poses)
    pose_zones, turnable = searched(scene)
    start, goal = tuple(scene.start), tuple(scene.goal)
    if inside(start, pose_zones[0]):
        return None
    dist = {(start, 0): 0}
    layer = [(start, 0)]
    best = None
    cost = 0
    while layer:
        for p, a in layer:
            g = scene.goal_pose
            if p == goal and (g is None or (turnable(a, g, p) and not inside(p, pose_zones[g]))):
                best = cost if best is None else min(best, cost)
        if best is not None:
            return best
        nxt = []
        for p, a in layer:
            for b in range(count):
                if not turnable(a, b, p) or inside(p, pose_zones[b]):
                    continue
                for q in [p, *runs(scene, pose_zones[b], p)]:
                    if (q, b) not in dist:
                        dist[(q, b)] = cost + 1
                        nxt.append((q, b))
        layer = nxt
        cost += 1
    return None


def random_scene(
    rng: random.Random, most: int = 4, segments: tuple[int, int] = (1, 5), across: bool = False
) -> str:
    """A random int scene of 1-3 poses (`most` boxes at most in pose 0, N in `segments`;
    `across`: the start on the left side, the goal on the right)."""
    w, h = rng.randint(3, 6), rng.randint(3, 6)
    count = rng.randint(1, 3)

    def boxes(k: int) -> str:
        out = []
        for _ in range(k):
            x0, y0 = rng.randint(0, w - 1), rng.randint(0, h - 1)
            x1, y1 = rng.randint(x0, min(w, x0 + 3)), rng.randint(y0, min(h, y0 + 3))
            out.append(f"[[{x0}, {y0}], [{x1}, {y1}]]")
        return "[" + ", ".join(out) + "]"

    lines = [
        f"space: [{w}, {h}]",
        f"start: [{0 if across else rng.randint(0, w)}, {rng.randint(0, h)}]",
        f"goal: [{w if across else rng.randint(0, w)}, {rng.randint(0, h)}]",
        f"clearance: {rng.choice([0, 0, 1])}",
        f"segments: {rng.randint(*segments)}",
        f"obstacles: {boxes(rng.randint(1, most))}",
        "poses:",
        "  - {}",
    ]
    lines += [f"  - {{obstacles: {boxes(rng.randint(0, 4))}}}" for _ in range(count - 1)]
    pairs = [p for p in itertools.combinations(range(count), 2) if rng.random() < 0.7]
    if pairs:
        lines.append("turns:")
        lines += [f"  - {{between: [{a}, {b}], obstacles: {boxes(rng.randint(0, 2))}}}" for a, b in pairs]
    if rng.random() < 0.4:
        lines.append(f"goal_pose: {rng.randrange(count)}")
    return "\n".join(lines) + "\n"


def test_the_gate_needs_a_turn_and_gets_one() -> None:
    result = api.plan(load_scene(gate(4), "gate.yaml"), solver="yices")
    assert result.status == "sat"
    assert result.poses == (0, 1) and result.path[1][0] >= 2  # turned once, clear of the boxes
    assert turning_violations(result.scene, (result.path, list(result.poses))) == []
    # without the turn the gap stays shut: pose 0 alone is a wall
    assert api.plan(load_scene(shut(4), "shut.yaml"), solver="yices").status == "unsat"
    assert fewest(load_scene(shut(4), "shut.yaml")) is None


def test_the_gate_fewest_segments_agree_with_the_search() -> None:
    scene = load_scene(gate(1), "gate.yaml")
    least = fewest(scene)
    assert least is not None and least > 1
    for n in range(1, least + 2):
        result = api.plan(scene, solver="yices", segments=n)
        assert result.status == ("sat" if n >= least else "unsat"), n


def test_a_turn_at_the_goal_to_the_goal_pose() -> None:
    # pose 1 at the goal: the turn there is free (its box is at the start's side)
    result = api.plan(load_scene(gate(4, "goal_pose: 0\n"), "gate.yaml"), solver="yices")
    assert result.status == "sat"
    assert result.poses[-1] in (0, 1)
    assert turning_violations(result.scene, (result.path, list(result.poses))) == []


@pytest.mark.parametrize("seed", range(6))
def test_random_scenes_agree_with_the_exact_search(seed: int) -> None:
    rng = random.Random(seed)
    asked = [("yices", "full"), ("z3", "full"), ("yices", "lazy"), ("z3", "lazy")]
    statuses = []
    for case in range(25):
        text = random_scene(rng)
        scene = load_scene(text, f"random-{seed}-{case}.yaml")
        least = fewest(scene)
        expected = "sat" if least is not None and least <= scene.segments else "unsat"
        for solver, strategy in asked:
            result = api.plan(scene, solver=solver, strategy=strategy)
            assert result.status == expected, (solver, strategy, text, least)
            statuses.append(expected)
            if result.status == "sat":
                assert turning_violations(scene, (result.path, list(result.poses))) == []
                assert len(result.poses) <= scene.segments
    assert {"sat", "unsat"} <= set(statuses)  # both answers are tested


def test_the_checker_catches_what_breaks_a_plan() -> None:
    scene = load_scene(gate(4), "gate.yaml")
    through = [(0, 3), (10, 3)]
    assert any("enters the clearance" in p for p in turning_violations(scene, (through, [0])))
    # a turn inside the turn's zone (x < 2)
    turned = [(0, 3), (1, 3), (10, 3)]
    assert any("meets its turn's obstacles" in p for p in turning_violations(scene, (turned, [0, 1])))
    assert any("not one of the scene's turns" in p for p in turning_violations(
        load_scene(gate(4).replace("between: [0, 1]", "between: [1, 0]"), "g.yaml")._replace(turns=()),
        ([(0, 3), (2, 3), (10, 3)], [0, 1]),
    ))  # fmt: skip


def test_tidied_drops_idle_segments_and_joins_runs() -> None:
    plan = ([(0, 0), (0, 0), (2, 0), (3, 0), (3, 0), (3, 2)], [0, 0, 0, 1, 1])
    assert tidied(plan) == ([(0, 0), (3, 0), (3, 2)], [0, 1])
    # a turn through a third pose at one point keeps its idle segment
    twice = ([(0, 0), (3, 0), (3, 0), (3, 2)], [0, 2, 1])
    assert tidied(twice) == twice


def test_a_solver_that_lies_about_a_plan_is_caught(monkeypatch: pytest.MonkeyPatch) -> None:
    from smtlib_planner.planner import turning

    real = turning.decoded

    def lying(problem, values, count):  # the straight line through the wall, in pose 0
        points, _ = real(problem, values, count)
        return [points[0], *([points[-1]] * (len(points) - 1))], [0] * (len(points) - 1)

    monkeypatch.setattr(turning, "decoded", lying)
    with pytest.raises(PlancError, match="fails the check"):
        api.plan(load_scene(gate(4), "gate.yaml"), solver="yices")


def test_the_text_is_difference_logic_every_solver_reads() -> None:
    text = api.compile_scene(load_scene(gate(4), "gate.yaml"))
    assert "(set-logic QF_IDL)" in text
    for name, cmd in SOLVER_CMDS.items():
        out = run_solver(cmd, text)
        assert out.split()[0] == "sat", name
    closed = api.compile_scene(load_scene(shut(4), "g.yaml"))
    assert run_solver(SOLVER_CMDS["yices"], closed).split()[0] == "unsat"


def test_the_result_says_poses_rotations_and_the_set() -> None:
    done = planc("--solve", "--format", "json", "-", stdin=gate(4, 'rotation_set: "yaw:4"\n'))
    assert done.returncode == 0, done.stderr
    data = json.loads(done.stdout)
    assert data["rotation_set"] == "yaw:4"
    assert len(data["poses"]) == len(data["rotations"]) == data["segments"]
    assert all(abs(sum(v * v for v in q) - 1) < 1e-9 for q in data["rotations"])
    back = api.Result.from_dict(data)
    assert back.poses == tuple(data["poses"]) and back.rotation_set == "yaw:4"


def test_the_scene_round_trips_and_bad_fields_are_located() -> None:
    scene = load_scene(gate(4, "goal_pose: 1\n"), "gate.yaml")
    again = load_scene(scene.to_yaml(), "again.yaml")
    for x, y in zip(again.poses, scene.poses, strict=True):
        assert [(b.lo, b.hi) for b in x.obstacles] == [(b.lo, b.hi) for b in y.obstacles]
        assert x.rotation == y.rotation
    assert again.goal_pose == 1 and len(again.turns) == 1
    cases = {
        "between: [0, 1]": (
            "between: [0, 2]", r"gate\.yaml:\d+:\d+: turns\[0\]\.between: must name two poses"
        ),
        "  - {rotation: [1, 0, 0, 0]}": (
            "  - {rotation: [1, 0, 0, 0], obstacles: []}", r"poses\[0\]\.obstacles: pose 0 is the start's"
        ),
        "rotation: [0.7071067811865476, 0, 0, 0.7071067811865476]": (
            "rotation: [1, 1, 0, 0]", r"poses\[1\]\.rotation: must be a unit quaternion"
        ),
    }  # fmt: skip
    for old, (new, message) in cases.items():
        with pytest.raises(SceneError, match=message):
            load_scene(gate(4).replace(old, new), "gate.yaml")
    with pytest.raises(SceneError, match=r"goal_pose: is for a robot that turns"):
        load_scene("space: [2, 2]\nstart: [0, 0]\ngoal: [2, 2]\nsegments: 2\ngoal_pose: 0\n", "g.yaml")


def shortest(scene) -> Fraction | None:
    """The least length of a plan within the int `scene`'s N segments, or None: `fewest`'s
    moves (a straight run along an axis in one pose, after a turn the list allows), layer by
    layer up to N, each state (point, pose) keeping its least length so far.  A shortest
    path's corners lie on the scene's integer coordinates, so integer points suffice."""
    count = len(scene.poses)
    pose_zones, turnable = searched(scene)

    def done(p: tuple, a: int) -> bool:
        g = scene.goal_pose
        return p == tuple(scene.goal) and (g is None or (turnable(a, g, p) and not inside(p, pose_zones[g])))

    start = tuple(scene.start)
    if inside(start, pose_zones[0]):
        return None
    layer = {(start, 0): Fraction(0)}
    best = min((v for (p, a), v in layer.items() if done(p, a)), default=None)
    for _ in range(scene.segments):
        nxt: dict = {}
        for (p, a), so_far in layer.items():
            for b in range(count):
                if not turnable(a, b, p) or inside(p, pose_zones[b]):
                    continue
                for q in runs(scene, pose_zones[b], p):
                    key, value = (q, b), so_far + sum(abs(u - v) for u, v in zip(q, p, strict=True))
                    if value < nxt.get(key, value + 1):
                        nxt[key] = value
                if so_far < nxt.get((p, b), so_far + 1):
                    nxt[(p, b)] = so_far  # a turn in place (a segment of length 0)
        layer = nxt
        found = [v for (p, a), v in layer.items() if done(p, a)]
        if found:
            best = min([*found, *([] if best is None else [best])])
    return best


def walled(text: str) -> str:
    """`text` with a wall x = w / 2 from the floor to two below the top (clearance 1), the
    start and the goal on the floor either side of it: a shortest plan goes round it."""
    w, h = (int(v) for v in re.search(r"space: \[(\d+), (\d+)\]", text).groups())
    text = re.sub(r"start: \[\d+, \d+\]", "start: [0, 0]", text)
    text = re.sub(r"goal: \[\d+, \d+\]", f"goal: [{w}, 0]", text)
    text = re.sub(r"clearance: \d+", "clearance: 1", text)  # at 0 a wall of no width stops nothing
    return text.replace("\nobstacles: [", f"\nobstacles: [[[{w // 2}, 0], [{w // 2}, {h - 2}]], ", 1)


@pytest.mark.parametrize("seed", range(3))
def test_the_least_length_of_a_turning_plan_agrees_with_the_exact_search(seed: int) -> None:
    """`--minimize length` (and `segments` then `length`) for a robot that turns: the least
    is the search's, proved by an unsat just below it, and the plan keeps to it."""
    rng = random.Random(100 + seed)
    seen = detours = 0
    for case in range(25):
        text = walled(random_scene(rng, most=6, segments=(3, 7), across=True))
        scene = load_scene(text, f"random-{seed}-{case}.yaml")
        least = shortest(scene)
        strategy = ("full", "lazy")[case % 2]
        result = api.plan(scene, solver="yices", minimize="length", strategy=strategy)
        if least is None:
            assert result.status == "unsat", text
            continue
        seen += 1
        detours += least > sum(abs(a - b) for a, b in zip(scene.start, scene.goal, strict=True))
        assert result.status == "sat", text
        assert result.minimize.length.value == least and length(result.path) == least, (text, least)
        assert turning_violations(scene, (result.path, list(result.poses))) == []
        if least > 0:
            proofs = (f"unsat with length at most {least - 1}", "equals the L1 distance from start to goal")
            assert result.minimize.length.proof in proofs
    assert seen >= 5 and detours >= 1  # plans longer than the L1 distance among them


def only(scene, blocking) -> Any:
    """The scene with only the boxes `blocking` names (the test's own cut)."""
    named = {("turn", tuple(b.turn)) if b.turn is not None else ("pose", b.pose): set() for b in blocking}
    for b in blocking:
        named[("turn", tuple(b.turn)) if b.turn is not None else ("pose", b.pose)].add(b.index)

    def kept(key: tuple, boxes: tuple) -> tuple:
        return tuple(box for i, box in enumerate(boxes) if i in named.get(key, set()))

    base = kept(("pose", 0), scene.obstacles)
    poses = tuple(p._replace(obstacles=base if k == 0 else kept(("pose", k), p.obstacles))
                  for k, p in enumerate(scene.poses))  # fmt: skip
    turns = tuple(t._replace(obstacles=kept(("turn", t.between), t.obstacles)) for t in scene.turns)
    return scene._replace(obstacles=base, poses=poses, turns=turns)


@pytest.mark.parametrize("seed", range(2))
def test_explain_names_boxes_of_poses_and_turns_that_the_exact_search_finds_irreducible(seed: int) -> None:
    """An unsat turning scene's `blocking`: with only those boxes the exact search finds no
    plan within N, and without any one of them it finds one."""
    rng = random.Random(200 + seed)
    explained = 0
    for case in range(40):
        scene = load_scene(random_scene(rng), f"random-{seed}-{case}.yaml")
        least = fewest(scene)
        if least is not None and least <= scene.segments:
            continue
        result = api.plan(scene, solver="yices", explain=True, strategy=("full", "lazy")[case % 2])
        assert result.status == "unsat" and result.explain is not None and result.blocking is not None
        explained += bool(result.blocking)  # none: N (or the turns) alone leave no plan
        within = fewest(only(scene, result.blocking))
        assert within is None or within > scene.segments
        for b in result.blocking:
            fewer = fewest(only(scene, [o for o in result.blocking if o != b]))
            assert fewer is not None and fewer <= scene.segments, b
    assert explained >= 3


def test_what_a_turning_robot_does_not_take_yet_is_said() -> None:
    scene = load_scene(gate(4), "gate.yaml")
    asked = (({"smooth": True}, "smooth"),)
    for kwargs, word in asked:
        with pytest.raises(PlancError, match=word):
            api.plan(scene, solver="yices", **kwargs)
    with pytest.raises(PlancError, match="grid plans translations only"):
        api.plan(scene, solver="grid")


def test_decode_reads_a_solver_s_answer_to_the_text_and_checks_its_plan() -> None:
    scene = load_scene(gate(4), "gate.yaml")
    answer = run_solver(SOLVER_CMDS["z3"], api.compile_scene(scene))
    result = api.decode(scene, answer)
    assert result.status == "sat" and 1 in result.poses  # it passes the gap turned
    assert turning_violations(scene, (result.path, list(result.poses))) == []
    # the same values with every pose read as 0: the plan through the wall is caught
    number = r"(\(- \d+\)|\d+)"  # a value as the solver prints it; a pose is its q minus o
    origin = re.search(rf"\(o {number}\)", answer)
    assert origin is not None
    lying = re.sub(rf"\((q\d+) {number}\)", lambda m: f"({m.group(1)} {origin.group(1)})", answer)
    assert lying != answer
    with pytest.raises(PlancError, match="fails the check"):
        api.decode(scene, lying)
    closed = api.decode(load_scene(shut(4), "shut.yaml"), "unsat\n")
    assert closed.status == "unsat" and closed.unsat_checked == "none"


def test_an_unsat_says_what_it_proves() -> None:
    for strategy in ("full", "lazy"):
        result = api.plan(
            load_scene(gate(1, 'rotation_set: "yaw:4"\n'), "gate.yaml"), solver="yices", strategy=strategy
        )
        assert result.status == "unsat"
        assert result.reason == "no plan within 1 segment with 2 poses of the rotation set yaw:4 and 1 turn"


def test_the_fewest_segments_are_proved_and_every_solver_agrees() -> None:
    scene = load_scene(gate(6), "gate.yaml")
    least = fewest(scene)
    result = api.plan(scene, solver="yices", minimize="segments")
    assert result.segments == least and result.minimize.segments.value == least
    assert result.minimize.segments.proof == f"unsat with at most {least - 1} segment"
    every = api.plan(scene, solver="all")
    assert every.status == "sat" and set(every.agreement.values()) == {"sat"} and len(every.agreement) >= 2
    closed = api.plan(load_scene(shut(4), "shut.yaml"), solver="all")
    assert closed.status == "unsat" and set(closed.agreement.values()) == {"unsat"}
