"""The package's shape: modules, lines, the longest functions, the widest functions
(parameters), planc-internal imports made inside functions, and the copies issue 23 named
(choice lists written out more than once, `encoding ==` branches, orchestrations).

    python scripts/layout_stats.py [PACKAGE_DIR]      (default: smtlib_planner)
"""

from __future__ import annotations

import ast
import re
import sys
from pathlib import Path

# what issue 23 counted as copies: each pattern, and where it may stand once
COPIES = {
    "encoding choice lists": r"\(\s*\"(?:auto|shared)\", \"(?:shared|paper)\", \"(?:paper|stair)\"",
    "strategy choice lists": r"\(\s*\"auto\", \"full\", \"lazy\"",
    "status choice lists": r"\(\s*\"sat\", \"unsat\", \"unknown\"\s*\)",
    "category choice lists": r"\(\s*\"crafted\", \"random\", \"industrial\"\s*\)",
    "`encoding ==` / `!=` branches": r"encoding\s*[!=]=\s*\"",
    "incremental = solver_cmd ... minimize_mode": (
        r"solver_cmd is None and minimize_mode|not args.solver_cmd and args.minimize_mode"
    ),
    "has_incremental(...name) lookups": r"has_incremental\(",
}


def main() -> None:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else "smtlib_planner")
    files = sorted(root.rglob("*.py"))
    lengths: list[tuple[int, str]] = []
    widths: list[tuple[int, str]] = []
    lines = inner = 0
    text = ""
    for path in files:
        source = path.read_text()
        text += source
        lines += source.count("\n")
        for node in ast.walk(ast.parse(source)):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                assert node.end_lineno is not None
                name = f"{path.relative_to(root)}:{node.name}"
                lengths.append((node.end_lineno - node.lineno + 1, name))
                a = node.args
                count = len(a.posonlyargs) + len(a.args) + len(a.kwonlyargs) + bool(a.vararg) + bool(a.kwarg)
                widths.append((count - int(bool(a.args) and a.args[0].arg in ("self", "cls")), name))
                inner += sum(isinstance(n, ast.ImportFrom) and n.level > 0 for n in ast.walk(node))
    lengths.sort(reverse=True)
    widths.sort(reverse=True)
    over = [n for n, _ in lengths if n > 50]
    print(f"modules {len(files)}, lines {lines}, functions {len(lengths)}, over 50 lines {len(over)}")
    print(f"planc-internal imports (from .x) inside functions: {inner}")
    print("longest functions (lines):")
    for n, name in lengths[:8]:
        print(f"{n:4d} {name}")
    print("widest functions (parameters):")
    for n, name in widths[:6]:
        print(f"{n:4d} {name}")
    print("copies:")
    for what, pattern in COPIES.items():
        print(f"{len(re.findall(pattern, text)):4d} {what}")


if __name__ == "__main__":
    main()
