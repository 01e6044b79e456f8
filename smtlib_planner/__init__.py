"""planc: complete, solver-backed motion planning among box obstacles (SMT-LIB2 compiler).

    import smtlib_planner as planc
    scene = planc.load_scene("scenes/maze.yaml")      # or a mapping of the scene's fields
    result = planc.plan(scene, solver="yices")         # result.status, .path, .to_dict()
    text = planc.compile_scene(scene)                  # the SMT-LIB2 script

The names below are imported on first use, so `planc scene.yaml` does not pay for them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from .version import __version__

if TYPE_CHECKING:
    from .api import Fewest, compile_scene, decode, fewest_segments, load_scene, plan, solver_for
    from .errors import PlancError, SceneError, SceneProblem, SolverError, SolverUnavailable, UsageError
    from .planner.runner import Result
    from .scene.model import Box, Scene

_EXPORTS = {
    "load_scene": "api",
    "plan": "api",
    "compile_scene": "api",
    "decode": "api",
    "fewest_segments": "api",
    "Fewest": "api",
    "solver_for": "api",
    "Result": "planner.runner",
    "Scene": "scene.model",
    "Box": "scene.model",
    "PlancError": "errors",
    "SceneError": "errors",
    "SceneProblem": "errors",
    "SolverError": "errors",
    "SolverUnavailable": "errors",
    "UsageError": "errors",
}
__all__ = [
    "Box",
    "Fewest",
    "PlancError",
    "Result",
    "Scene",
    "SceneError",
    "SceneProblem",
    "SolverError",
    "SolverUnavailable",
    "UsageError",
    "__version__",
    "compile_scene",
    "decode",
    "fewest_segments",
    "load_scene",
    "plan",
    "solver_for",
]


def _figure(scene: Any, result: Any, ax: Any) -> Any:
    from .plot import figure

    return figure(scene, result, ax)


def _png(scene: Any, result: Any) -> bytes:
    from .plot import png

    return png(scene, result)


def _install_drawing() -> None:
    """`Scene.plot` and `Result.plot` draw with `plot` (imported on first use), a later
    layer than theirs: installed here, once, so the model imports nothing above it."""
    from .scene import model

    if not model.DRAWING:
        model.DRAWING.append(model.Drawing(_figure, _png))


_install_drawing()


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module 'smtlib_planner' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(f".{_EXPORTS[name]}", __name__), name)
    globals()[name] = value  # the next access is a plain lookup
    return value


def __dir__() -> list[str]:
    """The lazy names too, so completion offers `plan` and `Scene` before their first use."""
    return sorted(set(globals()) | set(__all__))
