"""Exact numbers: planc computes with int and Fraction, never float, until it prints."""

from __future__ import annotations

from collections.abc import Iterable
from fractions import Fraction

Num = int | Fraction


def exact(v: Num) -> Num:
    """`v` as an int when it is whole (models are mostly integers, and ints are cheaper)."""
    return v.numerator if v.denominator == 1 else v


def json_number(v: Num) -> int | float:
    """`v` as JSON writes it: an int when whole, else the nearest float."""
    if isinstance(v, Fraction):
        return v.numerator if v.denominator == 1 else float(v)
    return v


def show_point(point: Iterable[object]) -> str:
    """A point or a vector for messages and comments: ``[1, 5/2]``."""
    return "[" + ", ".join(map(str, point)) + "]"


def decimal(v: Num) -> str:
    """Exact decimal text of `v` (``2.5``); ValueError when it has no finite decimal form."""
    if isinstance(v, int) or v.denominator == 1:
        return str(int(v))
    den, twos, fives = v.denominator, 0, 0
    while den % 2 == 0:
        den //= 2
        twos += 1
    while den % 5 == 0:
        den //= 5
        fives += 1
    if den != 1:
        raise ValueError(f"{v} has no finite decimal form")
    digits = max(twos, fives)
    scaled = abs(v.numerator) * (10**digits // v.denominator)
    text = str(scaled).rjust(digits + 1, "0")
    sign = "-" if v < 0 else ""
    return f"{sign}{text[:-digits]}.{text[-digits:]}"


def count(n: int, noun: str) -> str:
    """`n` and `noun`, plural unless n is 1: "1 segment", "16,384 obstacles"."""
    return f"{n:,} {noun}{'s' * (n != 1)}"


def simplest_between(low: Num, high: Num | None, low_open: bool, high_open: bool) -> Fraction:
    """The fraction of least denominator (then least value) between `low` and `high`
    (None: no upper end), each end open or closed; 0 <= low, and the interval not empty.
    By continued fractions: an integer if one lies inside, else n + 1/r for the simplest r
    between the reciprocals of the ends' fractional parts (whose ends swap)."""
    low = Fraction(low)
    n = low.numerator // low.denominator
    first = n if (n == low and not low_open) else n + 1  # the least integer inside from below
    if high is None or first < high or (first == high and not high_open):
        return Fraction(first)
    high = Fraction(high)
    far = None if low == n else 1 / (low - n)  # low == n (open): the reciprocals reach infinity
    return n + 1 / simplest_between(1 / (high - n), far, high_open, low_open)
