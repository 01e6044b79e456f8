"""Near-copies among benchmark files: two files whose formulas differ in a few lines only
(two problems of one map at the same N differ in the two lines that fix the start and
the goal), which a library should not hold twice.

A file's profile is the multiset of its formula's lines (comments and `set-info` lines
left out, each line's blanks collapsed), kept as a Counter of line hashes; two files
are near-copies when they declare one logic and their profiles differ in at most
`NEAR_LINES` lines or `NEAR_SHARE` of the larger one, whichever is more.  planc's
names are already canonical (x0, y0, ...), so a renaming changes nothing here; the
constants stay, since two scenes of random boxes differ only in constants too.
"""

from __future__ import annotations

import collections
import hashlib
from collections.abc import Iterable, Sequence

NEAR_LINES = 8  # two start and goal lines moved, with room for their clearance lines
NEAR_SHARE = 0.002  # of the larger file's lines

Profile = collections.Counter[bytes]


def profile(text: str) -> Profile:
    """The multiset of the formula's lines of an SMT-LIB text (hashed)."""
    out: Profile = collections.Counter()
    quoted = False  # inside a multi-line `(set-info :source |...|)`
    for line in text.splitlines():
        line = " ".join(line.split())
        if quoted:
            quoted = not line.endswith("|)")
            continue
        if line.startswith("(set-info"):
            quoted = line.count("|") == 1  # opened here, closed on a later line
            continue
        if not line or line.startswith(";"):
            continue
        out[hashlib.blake2b(line.encode(), digest_size=8).digest()] += 1
    return out


def differ(a: Profile, b: Profile) -> int:
    """How many lines the two profiles do not share (each side's extra ones)."""
    return sum(((a - b) + (b - a)).values())


def near(a: Profile, b: Profile) -> bool:
    size_a, size_b = sum(a.values()), sum(b.values())
    allowed = max(NEAR_LINES, int(NEAR_SHARE * max(size_a, size_b)))
    if abs(size_a - size_b) > allowed:  # cheap: line counts too far apart
        return False
    return differ(a, b) <= allowed


def groups(files: Sequence[tuple[str, str, Profile]]) -> list[list[str]]:
    """The near-copy groups among `files` (key, logic, profile), each in the files' order
    (the first is the one to keep); files with no near-copy are in no group."""
    parent = list(range(len(files)))

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i, j in _pairs(files):
        if near(files[i][2], files[j][2]):
            a, b = root(i), root(j)
            parent[max(a, b)] = min(a, b)
    by_root: dict[int, list[str]] = collections.defaultdict(list)
    for i, (key, _, _) in enumerate(files):
        by_root[root(i)].append(key)
    return [keys for keys in by_root.values() if len(keys) > 1]


def _pairs(files: Sequence[tuple[str, str, Profile]]) -> Iterable[tuple[int, int]]:
    """Pairs of one logic whose line counts are close, sorted by size (a sweep)."""
    sizes = [sum(p.values()) for _, _, p in files]
    order = sorted(range(len(files)), key=lambda i: (files[i][1], sizes[i]))
    for n, i in enumerate(order):
        allowed = max(NEAR_LINES, int(NEAR_SHARE * sizes[i]))
        for j in order[n + 1 :]:
            if files[j][1] != files[i][1] or sizes[j] - sizes[i] > allowed + NEAR_SHARE * sizes[j]:
                break
            yield (min(i, j), max(i, j))
