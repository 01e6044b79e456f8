"""Regenerate smt2_out/NAME.smt2 from scenes/NAME.yaml (run from the repo root).

python scripts/regen_smt2.py          # rewrite every file
python scripts/regen_smt2.py --check  # exit 1 and name the stale files
"""

from __future__ import annotations

import argparse
import io
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # this checkout's planc

from smtlib_planner.scene.load import read_scene
from smtlib_planner.smt.compile import emit

ROOT = Path(__file__).resolve().parent.parent


def golden_pairs() -> list[tuple[Path, Path]]:
    return [(s, ROOT / "smt2_out" / (s.stem + ".smt2")) for s in sorted((ROOT / "scenes").glob("*.yaml"))]


def render(scene_path: Path) -> str:
    """The script planc emits for a bundled scene, named by its repo-relative path."""
    out = io.StringIO()
    emit(read_scene(str(scene_path.relative_to(ROOT))), out)
    return out.getvalue()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only report stale files")
    args = parser.parse_args()
    stale = []
    for scene_path, smt2_path in golden_pairs():
        text = render(scene_path)
        if not smt2_path.exists() or smt2_path.read_text() != text:
            stale.append(smt2_path.name)
            if not args.check:
                smt2_path.write_text(text)
    gone = {p.name for p in (ROOT / "smt2_out").glob("*.smt2")} - {p.name for _, p in golden_pairs()}
    for name in sorted(gone):
        stale.append(name)
        if not args.check:
            (ROOT / "smt2_out" / name).unlink()
    if stale:
        print(("stale: " if args.check else "rewrote: ") + ", ".join(stale))
    return 1 if stale and args.check else 0


if __name__ == "__main__":
    sys.exit(main())
