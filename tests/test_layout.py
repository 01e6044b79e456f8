"""The package's layout: imports point down the pipeline, and no module imports itself back.

The import graph is read from the source (every `import` and `from ... import`, at
module level or inside a function), so a lazy import cannot hide a cycle.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "smtlib_planner"
ROOT = "smtlib_planner"
# The layers in the order data flows; a module may import only from its own layer or
# earlier ones (the package's own __init__ and __main__ stand apart).
LAYERS = [
    ["errors", "numbers", "version", "text", "text_yaml", "files", "choices", "program", "progress"],
    ["scene"],
    ["smt"],
    ["solvers"],
    ["planner"],
    ["plot", "api"],
    ["tasks"],
    ["family", "experiments"],  # the product for solver people, and the lab: neither imports the other
    ["cli"],
]
APART_LAYERS = ("family", "experiments")
# what an adapter may import from its own folder: the base, never the registry above it
ADAPTERS = ["yices_lib", "cvc5_api", "pysmt_bridge", "grid", "process", "session", "answer", "base"]
ADAPTER_IMPORTS = {"base", "answer", "process"}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imports(path: Path) -> set[str]:
    """The planc modules `path` imports (a package's __init__ counts as the package)."""
    name = module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.split(".")[0] == ROOT)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != ROOT:
                continue
            for alias in node.names:  # `from . import x` may name a module
                sub = f"{target}.{alias.name}"
                found.add(sub if _exists(sub) else target)
    return found - {name}


def _exists(name: str) -> bool:
    rel = Path(*name.split(".")[1:])
    return (PACKAGE / rel).with_suffix(".py").exists() or (PACKAGE / rel / "__init__.py").exists()


def graph() -> dict[str, set[str]]:
    return {module_name(p): imports(p) for p in sorted(PACKAGE.rglob("*.py"))}


def test_the_graph_is_read_from_every_module() -> None:
    g = graph()
    assert "smtlib_planner.solvers.registry" in g
    assert "smtlib_planner.solvers.base" in g["smtlib_planner.solvers.registry"]
    # function-level imports count: the CLI imports the API inside a function
    assert "smtlib_planner.api" in g["smtlib_planner.cli.planc"]


def _cycle(g: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(g.get(node, ())):
            if state.get(nxt) == 1:
                return [*stack[stack.index(nxt) :], nxt]
            if nxt not in state and (found := visit(nxt)):
                return found
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(g):
        if node not in state and (found := visit(node)):
            return found
    return None


def test_every_folder_is_a_package() -> None:
    """A folder without __init__.py is left out by `pip install .` (packages.find)."""
    folders = {p.parent for p in PACKAGE.rglob("*.py")}
    assert all((folder / "__init__.py").exists() for folder in folders), sorted(map(str, folders))


def test_no_import_cycle() -> None:
    cycle = _cycle(graph())
    assert cycle is None, " -> ".join(cycle or [])


def test_the_cycle_finder_finds_cycles() -> None:
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": set(), "c": {"a", "b"}}) is None


def _layer(name: str) -> int | None:
    top = name.split(".")[1] if "." in name else ""
    return next((i for i, layer in enumerate(LAYERS) if top in layer), None)


APART = {ROOT, f"{ROOT}.__main__"}  # the package's __init__ and __main__ stand apart


@pytest.mark.parametrize("module", sorted(graph()))
def test_imports_point_down_the_pipeline(module: str) -> None:
    mine = _layer(module)
    if module in APART:
        return
    assert mine is not None, f"{module} is in no layer: add it to LAYERS"
    upward = [m for m in graph()[module] if (_layer(m) or 0) > mine]
    assert not upward, f"{module} imports {upward} from a later layer"


@pytest.mark.parametrize("module", sorted(graph()))
def test_the_product_and_the_lab_stand_apart(module: str) -> None:
    """`family/` (planc family) never imports `experiments/` (the paper's results, the
    peers, the selftest), nor the other way round."""
    top = module.split(".")[1] if "." in module else ""
    if top not in APART_LAYERS:
        return
    other = next(t for t in APART_LAYERS if t != top)
    crossing = [m for m in graph()[module] if m.split(".")[1:2] == [other]]
    assert not crossing, f"{module} imports {crossing}"


@pytest.mark.parametrize("adapter", ADAPTERS)
def test_adapters_import_only_the_solver_base(adapter: str) -> None:
    module = f"{ROOT}.solvers.{adapter}"
    own = {m.rsplit(".", 1)[1] for m in graph()[module] if m.startswith(f"{ROOT}.solvers.")}
    assert own <= ADAPTER_IMPORTS, f"{module} imports {sorted(own - ADAPTER_IMPORTS)}"


def test_the_package_map_names_every_module() -> None:
    """docs/development.md's table of the package names each module (a newcomer's map)."""
    text = (PACKAGE.parent / "docs" / "development.md").read_text()
    table = text.split("### The package, in the order data flows", 1)[1].split("One `planc --solve`", 1)[0]
    missing = [
        name for name in sorted(graph())
        if name != ROOT and not any(f"`{part}" in table for part in _names(name))
    ]  # fmt: skip
    assert not missing, f"docs/development.md does not name {missing}"


def _names(module: str) -> tuple[str, ...]:
    """How the table may name a module: `text.py`, `scene/`'s `cover`, `__main__.py`."""
    last = module.rsplit(".", 1)[1]
    return (f"{last}.py`", f"{last}`", f"{last}/`")
