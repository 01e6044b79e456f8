"""The package's shape: modules, lines, the longest functions, planc-internal imports
made inside functions (what issue 11 measured before and after).

    python scripts/layout_stats.py [PACKAGE_DIR]      (default: smtlib_planner)
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path


def main() -> None:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else "smtlib_planner")
    files = sorted(root.rglob("*.py"))
    lengths: list[tuple[int, str]] = []
    lines = inner = 0
    for path in files:
        source = path.read_text()
        lines += source.count("\n")
        for node in ast.walk(ast.parse(source)):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                assert node.end_lineno is not None
                lengths.append((node.end_lineno - node.lineno + 1, f"{path.relative_to(root)}:{node.name}"))
                inner += sum(isinstance(n, ast.ImportFrom) and n.level > 0 for n in ast.walk(node))
    lengths.sort(reverse=True)
    over = [n for n, _ in lengths if n > 50]
    print(f"modules {len(files)}, lines {lines}, functions {len(lengths)}, over 50 lines {len(over)}")
    print(f"planc-internal imports (from .x) inside functions: {inner}")
    for n, name in lengths[:8]:
        print(f"{n:4d} {name}")


if __name__ == "__main__":
    main()
