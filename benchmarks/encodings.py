"""The planar encodings side by side: yices-smt2 alone on the text planc emits for each
large Moving AI map's hardest problem, at k (sat) and k - 1 (unsat).

    python benchmarks/encodings.py [MAPS_DIR] [ROUNDS] > benchmarks/records/encodings.md

Texts: `shared` (N+1 vertices, formula (2b)), `stair` (N+1 slots alternating x and y),
and two variants of stair tried on the way: `stair+chain` adds "an empty slot after the
first is followed by an empty slot" (empty slots only at the ends: one staircase per
path), `stair+direction` writes formula (5) of a slot as two clauses, one per direction
of travel ((< b a) or b <= lo or a >= hi, and the mirror), with no conjunctions.  Each
text is compiled once; the solver runs ROUNDS times per text, the texts interleaved, and
the table gives the median seconds (parse and solve, one process per run).
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path

from _common import ROOT
from strategies import MAPS, hardest

from smtlib_planner import api
from smtlib_planner.numbers import Num
from smtlib_planner.scene.model import Scene
from smtlib_planner.smt.encode import EncodeOptions, encode
from smtlib_planner.smt.zones import zones
from smtlib_planner.solvers.process import find_command


def _slot_empty(vertices: list[tuple[str, ...]], j: int) -> str:
    axis = (j + 1) % 2
    return f"(= {vertices[j][axis]} {vertices[j - 1][axis]})"


def chain(scene: Scene, text: str) -> str:
    """The stair text with "slot j empty => slot j+1 empty" for 2 <= j < N+1."""
    vertices = encode(scene, EncodeOptions("stair")).vertices
    extra = [
        f"(assert (or (not {_slot_empty(vertices, j)}) {_slot_empty(vertices, j + 1)}))"
        for j in range(2, len(vertices) - 1)
    ]
    return text.replace("; formula (4)", "\n".join(extra) + "\n; formula (4)", 1)


def _num(c: Num) -> str:
    return str(c) if c >= 0 else f"(- {-c})"


def direction(scene: Scene, text: str) -> str:
    """The stair text with formula (5) as two clauses per slot and zone, one per direction."""
    vertices = encode(scene, EncodeOptions("stair")).vertices
    head, rest = text.split("; formula (5)\n", 1)
    tail = rest[rest.index("(check-sat)") :]
    lines = []
    table = zones(scene)
    for j in range(1, len(vertices)):
        axis = (j + 1) % 2
        other = 1 - axis
        a, b, c = vertices[j - 1][axis], vertices[j][axis], vertices[j][other]
        for lo, hi in table:
            fixed = f"(<= (- {c} o) {_num(lo[other])}) (>= (- {c} o) {_num(hi[other])})"
            low, high = _num(lo[axis]), _num(hi[axis])
            lines.append(f"(assert (or {fixed} (< {b} {a}) (<= (- {b} o) {low}) (>= (- {a} o) {high})))")
            lines.append(f"(assert (or {fixed} (< {a} {b}) (<= (- {a} o) {low}) (>= (- {b} o) {high})))")
    return head + "; formula (5)\n" + "\n".join(lines) + "\n" + tail


def solve(exe: str, text: str) -> tuple[str, float]:
    t0 = time.perf_counter()
    out = subprocess.run([exe], input=text, capture_output=True, text=True, check=False).stdout
    return (out.split() or ["(none)"])[0], time.perf_counter() - t0


def main() -> None:
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT.parent / "shared" / "maps"
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    exe = find_command("yices-smt2")  # as planc finds it (the venv's bin too)
    assert exe is not None, "yices-smt2 is not installed"
    names = ("shared", "stair", "stair+chain", "stair+direction")
    columns = " | ".join(f"{n} s" for n in names)
    print(f"| scene | status | MB shared / stair | {columns} | stair/shared |")
    print("|---|---|---|" + "---:|" * (len(names) + 1))
    for name in MAPS:
        scene, k = hardest(folder, name)
        for n in (k, k - 1):
            variant = scene._replace(segments=n)
            stair = api.compile_scene(variant, encoding="stair")
            texts = {
                "shared": api.compile_scene(variant, encoding="shared"),
                "stair": stair,
                "stair+chain": chain(variant, stair),
                "stair+direction": direction(variant, stair),
            }
            times: dict[str, list[float]] = {key: [] for key in texts}
            statuses = set()
            for _ in range(rounds):
                for key, text in texts.items():
                    status, seconds = solve(exe, text)
                    statuses.add(status)
                    times[key].append(seconds)
            assert len(statuses) == 1, (name, n, statuses)
            medians = {key: statistics.median(values) for key, values in times.items()}
            size = f"{len(texts['shared']) / 1e6:.1f} / {len(stair) / 1e6:.1f}"
            cells = " | ".join(f"{medians[key]:.2f}" for key in names)
            ratio = medians["stair"] / medians["shared"]
            print(f"| {name} N={n} (k={k}) | {statuses.pop()} | {size} | {cells} | {ratio:.2f} |", flush=True)


if __name__ == "__main__":
    main()
