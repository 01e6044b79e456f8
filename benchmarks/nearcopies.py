"""The near-copy groups of a written family (`bench/nearcopy.py`): files of one logic whose
formulas differ in a few lines only, with each group's files.  A pair's own twins (L* and
L* - 1, one line apart by design) are one question, not two: they are not counted.

    python benchmarks/nearcopies.py FAMILY_DIR
"""

from __future__ import annotations

import os
import sys

from smtlib_planner.family import nearcopy
from smtlib_planner.family.build import read_manifest


def main() -> None:
    out = sys.argv[1]
    rows = [r for r in read_manifest(out) if r.get("check", "") in ("", "1")]
    profiles = []
    for r in rows:
        with open(os.path.join(out, r["path"]), encoding="ascii") as f:
            profiles.append((r["path"], r["logic"], nearcopy.profile(f.read())))
    twins = {r["path"]: (r["family"], r["name"].rsplit("-N", 1)[0]) for r in rows}
    groups = [g for g in nearcopy.groups(profiles) if len({twins[p] for p in g}) > 1]
    inside = sum(len(g) for g in groups)
    print(f"# python benchmarks/nearcopies.py {out}")
    print(f"{len(rows)} files; {inside} of them in {len(groups)} near-copy groups")
    for g in groups:
        print("  " + ", ".join(os.path.basename(p) for p in g))


if __name__ == "__main__":
    main()
