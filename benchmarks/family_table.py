"""The family's solver table, the way SMT-COMP reports: per family and logic, each
solver's solved count, time and disagreements with the file's :status.

    python benchmarks/family_table.py [SEEDS] > benchmarks/records/family.txt
    python benchmarks/family_table.py --maps MAP... > benchmarks/records/family-maps.txt
    python benchmarks/family_table.py --family OUT > benchmarks/records/family-curated.md

With `--family OUT`, the family already written in OUT (`planc family OUT`, the curated
one) is read from its manifest: each file's CPU seconds per solver as the family measured
them (the file as it is; `timeout` past the status time limit), the difficulty histogram
by the fastest solver per family and per solver, solved counts, statuses, and the
near-copy groups (`nearcopy`) across pairs, as SMT-COMP reports.

Writes the family (`planc family`, the default rows) to a temporary folder, then runs
every file as it is through yices-smt2 --incremental and z3 -in (binaries), cvc5 (its
Python API in incremental mode, the wheel has no binary) and, when Debian's packages are
installed (`apt-get install cvc4 cvc5`), the cvc4 and cvc5 binaries, 60 s each; an
incremental file's answers must all match its statuses.  With `--maps`, only the maps
families of the given Moving AI maps (`planc family --maps`).
"""

from __future__ import annotations

import collections
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable

from _common import PLANC, planc_env

from smtlib_planner.family.build import read_manifest
from smtlib_planner.family.measure import measure
from smtlib_planner.solvers.process import find_command

TIMEOUT = 60


def binary(argv: list[str], text: str) -> tuple[str, float]:
    """The answers (joined by commas: an incremental file has one per check) and seconds."""
    exe = find_command(argv[0])
    assert exe is not None, argv[0]
    t0 = time.perf_counter()
    try:
        done = subprocess.run(
            [exe, *argv[1:]], input=text, capture_output=True, text=True, errors="replace", timeout=TIMEOUT
        )
    except subprocess.TimeoutExpired:
        return "timeout", TIMEOUT
    return ",".join(done.stdout.split()) or "none", time.perf_counter() - t0


def measured(name: str) -> Callable[[str], tuple[str, float]]:
    """One of planc's three solvers on the text as it is (`family.measure`: CPU seconds)."""

    def solve(text: str) -> tuple[str, float]:
        run = measure(name, text, TIMEOUT)
        return run.answer, run.cpu

    return solve


SOLVERS = {"yices": measured("yices"), "z3": measured("z3"), "cvc5 (API)": measured("cvc5")}
for name, argv in (("cvc4 (Debian)", ["cvc4"]), ("cvc5 (Debian)", ["/usr/bin/cvc5"])):
    if find_command(argv[0]) is not None:  # the binaries of Debian's packages, when installed
        SOLVERS[name] = lambda text, argv=argv: binary([*argv, "--lang", "smt2", "--incremental"], text)


def contradicts(answer: str, status: str) -> bool:
    """A sat where the status says unsat or the other way round (a crash or an error
    is only "not solved")."""
    said, expected = answer.split(","), status.split(",")
    pairs = zip(said, expected, strict=False)
    return any(a in ("sat", "unsat") and e in ("sat", "unsat") and a != e for a, e in pairs)


def line(cells: list[object]) -> None:
    print("| " + " | ".join(str(c) for c in cells) + " |")


def table(head: list[str]) -> None:
    line(head)
    print("|" + "---|" * len(head))


def curated_report(out: str) -> None:
    from smtlib_planner.family import nearcopy
    from smtlib_planner.family.curated import BUCKETS, bucket

    rows = read_manifest(out)
    files = [r for r in rows if not r["check"] or r["check"] == "1"]
    solvers = ("yices", "z3", "cvc5")

    def seconds(row: dict[str, str], name: str) -> float | None:
        value = row[f"{name}_s"]
        return None if value in ("", "timeout") else float(value)

    def fastest(row: dict[str, str]) -> float:
        return min((t for n in solvers if (t := seconds(row, n)) is not None), default=float("inf"))

    total = sum(int(r["bytes"]) for r in files)
    print(f"# python benchmarks/family_table.py --family {out}")
    statuses = collections.Counter(r["status"] for r in rows)
    checks = sum(1 for r in rows if r["check"])
    said = ", ".join(f"{n} {s}" for s, n in sorted(statuses.items()))
    print(f"{len(files)} files ({checks} checks in incremental ones), {total / 1e6:.0f} MB; statuses: {said}")
    print()
    print("## Difficulty: files by the fastest solver's CPU seconds")
    print()
    table(["family", "logic", "files", *(b for b, _, _ in BUCKETS)])
    groups: dict[tuple[str, str], list[dict[str, str]]] = collections.defaultdict(list)
    for r in files:
        groups[(r["family"], r["logic"])].append(r)
    every = collections.Counter(bucket(fastest(r)) for r in files)
    for (fam, logic), members in sorted(groups.items()):
        counts = collections.Counter(bucket(fastest(r)) for r in members)
        line([fam, logic, len(members), *(counts[i] for i in range(len(BUCKETS)))])
    shares = " | ".join(f"{every[i]} ({every[i] / len(files):.0%})" for i in range(len(BUCKETS)))
    print(f"| all | | {len(files)} | {shares} |")
    hard = sum(1 for r in files if fastest(r) >= 10)
    print()
    print(f"{hard} of {len(files)} files ({hard / len(files):.0%}) take the fastest solver 10 s or more.")
    print()
    print("## Each solver: solved (within the status time limit), CPU seconds, histogram")
    print()
    table(["solver", "solved", "time-outs", "CPU s (solved)", *(b for b, _, _ in BUCKETS)])
    for name in solvers:
        times = [t for r in files if (t := seconds(r, name)) is not None]
        outs = sum(1 for r in files if r[f"{name}_s"] == "timeout")
        counts = collections.Counter(bucket(t) for t in times)
        line([name, len(times), outs, f"{sum(times):.1f}", *(counts[i] for i in range(len(BUCKETS)))])
    print()
    print("Every answer a solver gave agreed with the file's status (a disagreement stops the family).")
    profiles = []
    for r in files:
        with open(os.path.join(out, r["path"]), encoding="ascii") as f:
            profiles.append((r["path"], r["logic"], nearcopy.profile(f.read())))
    pair_of = {r["path"]: (r["family"], r["name"].rsplit("-N", 1)[0]) for r in files}  # twins share it
    across = [g for g in nearcopy.groups(profiles) if len({pair_of[p] for p in g}) > 1]
    print(
        f"Near-copy groups across pairs: {len(across)} (twins L* and L* - 1 differ in one line, by design)."
    )


def main() -> None:
    if "--family" in sys.argv:
        curated_report(sys.argv[sys.argv.index("--family") + 1])
        return
    maps = sys.argv[sys.argv.index("--maps") + 1 :] if "--maps" in sys.argv else []
    seeds = sys.argv[1] if len(sys.argv) > 1 and not maps else "5"
    with tempfile.TemporaryDirectory() as out:
        argv = [*PLANC, "family", out, "--jobs", "2"]
        if maps:  # no random family: phase with no seeds has no instance
            argv += ["--seeds", "0", "--families", "phase", "--maps", *maps]
        else:
            argv += ["--seeds", seeds, "--families", "tablei,phase,length,incremental,large", "--scenes"]
            argv += [os.path.join("scenes", name) for name in sorted(os.listdir("scenes"))]
        t0 = time.perf_counter()
        done = subprocess.run(argv, env=planc_env(), check=True, capture_output=True, text=True)
        made = time.perf_counter() - t0
        rows = read_manifest(out)
        shown = f"--maps {' '.join(maps)}" if maps else seeds
        print(f"# python benchmarks/family_table.py {shown}: {len(rows)} files, written in {made:.1f} s")
        print(f"# {done.stdout.strip()}")
        table: dict[tuple[str, str], dict[str, list[float]]] = collections.defaultdict(dict)
        wrong: collections.Counter[tuple[str, str, str]] = collections.Counter()
        counts: collections.Counter[tuple[str, str, str]] = collections.Counter()
        for row in rows:
            with open(os.path.join(out, row["path"])) as f:
                text = f.read()
            key = (row["family"], row["logic"])
            counts[(*key, "files")] += 1
            statuses = row["status"].split(",")
            counts[(*key, "sat")] += statuses.count("sat")
            counts[(*key, "unsat")] += statuses.count("unsat")
            for name, solve in SOLVERS.items():
                answer, seconds = solve(text)
                times = table[key].setdefault(name, [])
                if answer == row["status"]:
                    times.append(seconds)
                elif contradicts(answer, row["status"]):
                    wrong[(*key, name)] += 1
    head = "| family | logic | files (checks: sat / unsat) | "
    print(head + " | ".join(f"{n}: solved, s" for n in SOLVERS) + " |")
    print("|---|---|---|" + "---|" * len(SOLVERS))
    for key in sorted(table):
        sat, unsat = counts[(*key, "sat")], counts[(*key, "unsat")]
        files = f"{counts[(*key, 'files')]} ({sat} / {unsat})"
        cells = []
        for name in SOLVERS:
            times = table[key].get(name, [])
            bad = f", {wrong[(*key, name)]} WRONG" if wrong[(*key, name)] else ""
            cells.append(f"{len(times)}, {sum(times):.2f}{bad}")
        print(f"| {key[0]} | {key[1]} | {files} | " + " | ".join(cells) + " |")
    print(f"disagreements with :status: {sum(wrong.values())}")


if __name__ == "__main__":
    main()
