"""The README's sample output is what the command prints (times aside), so the two cannot
drift apart; every page the README sends a reader to exists."""

from __future__ import annotations

import re

import pytest
import yaml
from conftest import ROOT, planc

SAMPLES = [  # (page, the text before its sample, the command that prints it)
    ("README.md", "`planc --solve` prints the result", ["--solve", "scenes/maze.yaml"]),
    ("docs/command-line.md", "| ![warehouse aisles]", ["--solve", "scenes/maze.yaml"]),
    (
        "docs/encodings-and-strategies.md",
        "## Explaining",
        ["--solve", "--explain", "--solver", "yices", "scenes/walled-in.yaml"],
    ),
]


@pytest.mark.parametrize(("page", "before", "command"), SAMPLES)
def test_a_sample_result_is_what_planc_prints(page: str, before: str, command: list[str]) -> None:
    """Every line a sample shows is printed, in order ("..." elides lines; times aside)."""
    text = (ROOT / page).read_text()
    sample = re.search(re.escape(before) + r".*?```yaml\n(.*?)```", text, re.S)
    assert sample is not None, page
    shown = [line for line in sample.group(1).splitlines() if line != "..."]
    done = planc(*command)
    assert done.returncode in (0, 1), done.stderr
    printed = done.stdout.splitlines()
    lines = iter(printed)
    for line in shown:
        if line.startswith("time:"):
            assert any(p.startswith("time: {compile: ") for p in printed)
            continue
        assert line in lines, f"{page}: {line!r} is not what planc prints:\n{done.stdout}"
    assert yaml.safe_load(done.stdout)["status"] in ("sat", "unsat")


def test_the_pages_the_readme_names_exist() -> None:
    text = (ROOT / "README.md").read_text()
    named = set(re.findall(r"`((?:docs/)?[\w-]+\.md)`", text))
    assert {"docs/scene-format.md", "docs/python-api.md", "BENCHMARKS.md"} <= named
    assert all((ROOT / name).exists() for name in named), sorted(n for n in named if not (ROOT / n).exists())
    for image in re.findall(r"\]\((docs/[\w-]+\.png)\)", text):
        assert (ROOT / image).exists(), image
