"""`--explain` for a robot that turns (`poses:`): an irreducible set of boxes, each one of a
pose's or of a turn's, such that the scene with only these has no plan within N, and
without any one of them it has one.

1. The candidates: with an incremental solver, the boxes the lazy strategy had loaded
   when it proved unsat (its proof rests on them alone); else every box.
2. Deletion: each candidate in turn is left out, and the scene without it asked again (the
   turning planner, lazy where the solver can, each plan it returns checked by
   `turning_violations`);
   a candidate without which there is still no plan is dropped for good.  What is left is
   irreducible: leaving out any one of them gives a checked plan (its witness).
3. The set is checked by a second solver (`explain.second_solver`) on its own formula.

Each box of the result is reported with its index in its pose's list (pose 0's: the
scene's `obstacles`) or its turn's, and `pose` or `turn` to say which.
"""

from __future__ import annotations

from typing import Any

from ..errors import SolverError
from ..scene.model import Box, Scene
from ..smt.encode import declared_logic
from ..solvers.base import Adapter
from .options import PlanOptions, incremental_for
from .reports import Blocking, Explained
from .runner import Result

Where = int | tuple[int, int]  # a pose's index, or a turn's `between`
Element = tuple[Where, int]  # (pose or turn, the box's index in its list)


def _lists(scene: Scene) -> dict[Where, tuple[Box, ...]]:
    """Every pose's boxes and every turn's (`smt.turning.all_parts`), in one mapping."""
    from ..smt.turning import all_parts

    poses, turns = all_parts(scene)
    out: dict[Where, tuple[Box, ...]] = dict(poses.items())
    out.update(turns.items())
    return out


def restricted(scene: Scene, keep: set[Element]) -> Scene:
    """The scene with only the boxes `keep` names (pose 0's in `obstacles` and in pose 0)."""

    def kept(where: Where, boxes: tuple[Box, ...]) -> tuple[Box, ...]:
        return tuple(box for i, box in enumerate(boxes) if (where, i) in keep)

    base = kept(0, scene.obstacles)
    poses = tuple(
        pose._replace(obstacles=base if k == 0 else kept(k, pose.obstacles))
        for k, pose in enumerate(scene.poses)
    )
    turns = tuple(turn._replace(obstacles=kept(turn.between, turn.obstacles)) for turn in scene.turns)
    return scene._replace(obstacles=base, poses=poses, turns=turns)


def _candidates(scene: Scene, adapter: Adapter, options: PlanOptions) -> set[Element]:
    """The boxes the lazy strategy's unsat rests on, or every box (module doc)."""
    from .turning import _solve_lazy

    lists = _lists(scene)
    form = incremental_for(adapter)
    if form is None:
        return {(where, i) for where, boxes in lists.items() for i in range(len(boxes))}
    result, (poses, turns) = _solve_lazy(scene, form, options, declared_logic(scene))
    if result.status != "unsat":
        raise SolverError(f"solver {adapter.name} found no plan, then a plan among some of the boxes")
    out: set[Element] = set()
    parts: list[tuple[Where, tuple[Box, ...]]] = [*poses.items(), *turns.items()]
    for where, loaded in parts:
        at = {id(box): i for i, box in enumerate(lists[where])}
        out.update((where, at[id(box)]) for box in loaded)
    return out


def explain_turning(
    scene: Scene, adapter: Adapter, options: PlanOptions
) -> tuple[tuple[Blocking, ...], Explained]:
    """The irreducible blocking boxes of an unsat turning scene, checked (module doc)."""
    from .explain import second_solver
    from .turning import solve_turning

    def once(solver: Adapter) -> PlanOptions:
        """One plain question; lazy where the solver can (on the door kind with yaw:4, 177
        candidates: 31 s against 164 s with full, the same 7 boxes; docs/decisions.md)."""
        lazy = "lazy" if incremental_for(solver) is not None else "full"
        return options._replace(explain=False, minimize=(), strategy=lazy)

    def status(keep: set[Element]) -> str:
        answer = solve_turning(restricted(scene, keep), once(adapter), adapter)
        if answer.status not in ("sat", "unsat"):
            raise SolverError(f"solver {adapter.name} answered {answer.status!r} while explaining")
        return answer.status

    candidates = _candidates(scene, adapter, options)
    keep, checks = set(candidates), 0
    for element in sorted(candidates, key=repr):
        checks += 1
        if status(keep - {element}) == "unsat":
            keep.discard(element)
    other = second_solver(adapter.name)
    checked = solve_turning(restricted(scene, keep), once(other), other)
    if checked.status != "unsat":
        how = f"{other.name} found a plan"
        raise SolverError(f"the blocking set of solver {adapter.name} is not blocking: {how}")
    lists = _lists(scene)
    blocking = []
    for where, i in sorted(keep, key=lambda e: (isinstance(e[0], tuple), e[0], e[1])):
        box = lists[where][i]
        place: dict[str, Any] = {"turn": where} if isinstance(where, tuple) else {"pose": where}
        blocking.append(Blocking(i, box.lo, box.hi, **place))
    method = "the lazy strategy's boxes, then deletion" if incremental_for(adapter) else "deletion"
    report = Explained(method, f"{other.name}: unsat", checks + 1, len(candidates))
    return tuple(blocking), report


def explained(result: Result, scene: Scene, adapter: Adapter, options: PlanOptions) -> Result:
    """An unsat result of a turning scene with `blocking` and `explain`."""
    from .timings import Timings

    timings = Timings()
    with timings.lap("explain"):
        blocking, report = explain_turning(scene, adapter, options)
    return result._replace(blocking=blocking, explain=report).timed(**timings.seconds)
