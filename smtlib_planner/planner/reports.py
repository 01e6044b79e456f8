"""The result's reports, as frozen values: each knows its JSON form (`to_dict`) and is read
back from it (`from_dict`), so JSON exists only at the edge (`Result.to_dict`,
`Result.from_dict`), and nothing downstream turns text back into numbers.

`Lazy` (how the lazy strategy went), `Goal` and `Minimized` (`--minimize`), `Blocking` and
`Explained` (`--explain`); seconds per phase are `timings.Times`.  The smoothing report is
`smooth.Smoothed`.  Each reads like the dict it prints as well (`report["rounds"]`, `keyed`),
as the Python API has always offered.
"""

from __future__ import annotations

from collections.abc import Mapping
from fractions import Fraction
from types import MappingProxyType
from typing import Any, NamedTuple

from ..numbers import Num, exact, json_number


def keyed(cls: Any) -> Any:
    """A report class (a NamedTuple) read by key as well as by attribute and position
    (`report["mode"]`, `report.mode`): a key is a field its JSON form has.  A decorator,
    not a base class: a NamedTuple takes none (and `dataclasses` costs start-up)."""

    def item(self: Any, key: Any) -> Any:
        if not isinstance(key, str):
            return tuple.__getitem__(self, key)
        shown = self.to_dict()
        if key not in shown:
            raise KeyError(key)
        return getattr(self, key) if hasattr(type(self), key) else shown[key]  # `Explained.limits`' keys

    def get(self: Any, key: str, default: Any = None) -> Any:
        try:
            return item(self, key)
        except KeyError:
            return default

    cls.__getitem__ = item
    cls.get = get
    return cls


@keyed
class Lazy(NamedTuple):
    """How the lazy strategy went: questions asked, obstacles loaded of all, its policy."""

    rounds: int
    obstacles: int
    of: int
    policy: str

    def to_dict(self) -> dict[str, Any]:
        return dict(self._asdict())

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Lazy:
        return cls(int(data["rounds"]), int(data["obstacles"]), int(data["of"]), str(data["policy"]))


@keyed
class Goal(NamedTuple):
    """One minimised goal: its optimum (exact), the solves it took, what proves it optimal."""

    value: Num
    solves: int
    proof: str | None = None

    def to_dict(self) -> dict[str, Any]:
        value = self.value
        shown = value if isinstance(value, int) else str(value)  # JSON: exact text
        out: dict[str, Any] = {"value": shown, "solves": self.solves}
        if self.proof is not None:
            out["proof"] = self.proof
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Goal:
        return cls(exact(Fraction(str(data["value"]))), int(data["solves"]), data.get("proof"))


@keyed
class Minimized(NamedTuple):
    """`--minimize`: each goal in the order it was optimised, the seconds of every solve
    and whether one incremental solver answered them ("incremental") or fresh ones."""

    goals: tuple[tuple[str, Goal], ...]
    seconds: float | None = None
    mode: str | None = None

    @property
    def segments(self) -> Goal | None:
        return dict(self.goals).get("segments")

    @property
    def length(self) -> Goal | None:
        return dict(self.goals).get("length")

    @property
    def makespan(self) -> Goal | None:
        return dict(self.goals).get("makespan")

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {name: goal.to_dict() for name, goal in self.goals}
        if self.seconds is not None:
            out["seconds"] = self.seconds
        if self.mode is not None:
            out["mode"] = self.mode
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Minimized:
        goals = tuple((k, Goal.from_dict(data[k])) for k in data if k in ("segments", "length", "makespan"))
        return cls(goals, data.get("seconds"), data.get("mode"))


@keyed
class Blocking(NamedTuple):
    """One obstacle of an irreducible blocking set: its index in the scene, name and box."""

    index: int  # type: ignore[assignment]  # the field, in place of tuple.index
    lo: tuple[Num, ...]
    hi: tuple[Num, ...]
    name: str | None = None
    pose: int | None = None  # a robot that turns: the pose whose list `index` counts in
    turn: tuple[int, int] | None = None  # or the turn's (its `between`)

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"index": self.index}
        if self.name:
            out["name"] = self.name
        if self.pose is not None:
            out["pose"] = self.pose
        if self.turn is not None:
            out["turn"] = list(self.turn)
        out["lo"] = [json_number(v) for v in self.lo]
        out["hi"] = [json_number(v) for v in self.hi]
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Blocking:
        def point(key: str) -> tuple[Num, ...]:
            return tuple(exact(Fraction(str(v))) for v in data[key])

        index = data["index"]
        if not isinstance(index, int) or isinstance(index, bool):
            raise TypeError(f"obstacle index {index!r} is not a whole number")
        turn = data.get("turn")
        between = None if turn is None else (int(turn[0]), int(turn[1]))
        return cls(index, point("lo"), point("hi"), data.get("name"), data.get("pose"), between)


@keyed
class Explained(NamedTuple):
    """How a blocking set was found and checked, and what the grid planner says of the
    limits (`fewest_segments`, `shortest_length`, `note`; empty when it cannot say)."""

    method: str
    checked: str
    checks: int
    candidates: int
    limits: Mapping[str, Any] = MappingProxyType({})

    def to_dict(self) -> dict[str, Any]:
        out = {"method": self.method, "checked": self.checked, "checks": self.checks}
        return {**out, "candidates": self.candidates, **self.limits}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Explained:
        own = ("method", "checked", "checks", "candidates")
        limits = MappingProxyType({k: v for k, v in data.items() if k not in own})
        return cls(
            str(data["method"]), str(data["checked"]), int(data["checks"]), int(data["candidates"]), limits
        )


def _exact_list(values: Any) -> tuple[Num, ...]:
    return tuple(exact(Fraction(str(v))) for v in values)


@keyed
class RobotPlan(NamedTuple):
    """One robot's part of a joint plan: its waypoints, and when it is at each (it moves
    linearly between them; `times[0]` is 0, and it stays at its goal after the last)."""

    name: str
    path: tuple[tuple[Num, ...], ...]
    times: tuple[Num, ...]

    @property
    def makespan(self) -> Num:
        return self.times[-1]

    def to_dict(self, exact_too: bool = False, frame: Any = None) -> dict[str, Any]:
        """Its JSON form (`exact_too`: also exact text; `frame`: also world coordinates)."""
        out: dict[str, Any] = {
            "name": self.name,
            "path": [[json_number(v) for v in p] for p in self.path],
            "times": [json_number(t) for t in self.times],
        }
        if exact_too:
            out["path_exact"] = [[str(v) for v in p] for p in self.path]
            out["times_exact"] = [str(t) for t in self.times]
        if frame is not None:
            out["path_world"] = [[json_number(v) for v in frame.world(p)] for p in self.path]
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> RobotPlan:
        path = tuple(_exact_list(p) for p in data.get("path_exact") or data["path"])
        times = _exact_list(data.get("times_exact") or data["times"])
        return cls(str(data["name"]), path, times)


@keyed
class Pairs(NamedTuple):
    """How the lazy strategy of a scene with robots went: questions asked, and the pairs of
    two robots' pieces kept apart, of all there are."""

    rounds: int
    added: int
    of: int

    def to_dict(self) -> dict[str, Any]:
        return dict(self._asdict())

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Pairs:
        return cls(int(data["rounds"]), int(data["added"]), int(data["of"]))
