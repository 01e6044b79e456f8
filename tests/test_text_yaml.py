"""`text_yaml.dump` writes PyYAML's text, or leaves it to PyYAML: on every recorded result
(`tests/data/results.json`, with real times) and on random values of a result's kinds."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import yaml
from helpers import examples
from hypothesis import given
from hypothesis import strategies as st

from smtlib_planner.text_yaml import dump

RECORD = Path(__file__).resolve().parent / "data" / "results.json"


def pyyaml(value: Any) -> str:
    return yaml.safe_dump(value, sort_keys=False, default_flow_style=None, width=100)


def test_every_recorded_result_is_written_as_pyyaml_writes_it() -> None:
    texts = json.loads(RECORD.read_text())["cases"].values()
    results = [json.loads(t) for t in texts if t.startswith("{")]
    fast = 0
    for result in results:
        result["time"] = {key: 0.001234 * (i + 1) for i, key in enumerate(result["time"])}
        text = dump(result)
        assert text is None or text == pyyaml(result), result
        fast += text is not None
    assert fast >= 0.8 * len(results), fast  # most results need no PyYAML at all


SAMPLES = [
    "yes", "no", "null", "~", "2D, 4 obstacles (lazy from 50)", "a: b", "x #y", "1e3", "2026-12-21 10:00",
    "1:20", ".inf", "-", "unsat cores, then deletion", "sat", "'q'", "café", "12 boxes", "0x1F", "a:b",
    "QF_IDL", "ends:",
]  # fmt: skip
scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(10**20), max_value=10**20),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(st.characters(codec="ascii"), max_size=30),
    st.text(st.sampled_from("ab 1:,#-'"), min_size=60, max_size=140),  # about PyYAML's width of 100
    st.from_regex(r"-?[0-9]{1,3}(/[0-9]{1,3})?", fullmatch=True),
    st.sampled_from(
        [
            "yes",
            "no",
            "null",
            "~",
            "2D, 4 obstacles (lazy from 50)",
            "a: b",
            "x #y",
            "1e3",
            "2026-12-21 10:00",
            "1:20",
            ".inf",
            "-",
            "unsat cores, then deletion",
            "sat",
            "'q'",
            "café",
            "12 boxes",
            "0x1F",
            "a:b",
            "QF_IDL",
            "ends:",
        ]
    ),
)
keys = st.sampled_from(["status", "path", "time", "minimize", "segments", "value", "proof", "a b", "x"])
values = st.recursive(
    scalars,
    lambda inner: st.one_of(st.lists(inner, max_size=4), st.dictionaries(keys, inner, max_size=4)),
    max_leaves=12,
)


@examples(300)
@given(st.dictionaries(keys, values, min_size=1, max_size=6))
def test_random_values_are_written_as_pyyaml_writes_them_or_left_to_it(value: dict[str, Any]) -> None:
    text = dump(value)
    assert text is None or text == pyyaml(value)
