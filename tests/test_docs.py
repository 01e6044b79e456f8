"""The README's sample output is what the command prints (times aside), so the two cannot
drift apart; every page the README sends a reader to exists."""

from __future__ import annotations

import re

import yaml
from conftest import ROOT, planc


def test_the_readme_result_is_what_planc_prints() -> None:
    text = (ROOT / "README.md").read_text()
    sample = re.search(r"`planc --solve` prints the result.*?```yaml\n(.*?)```", text, re.S)
    assert sample is not None
    shown = [line for line in sample.group(1).splitlines() if line != "..."]
    done = planc("--solve", "scenes/maze.yaml")
    assert done.returncode == 0, done.stderr
    printed = done.stdout.splitlines()
    # the sample elides the middle of the path: every line it shows is printed, in order
    lines = iter(printed)
    for line in shown:
        if line.startswith("time:"):
            assert any(p.startswith("time: {compile: ") for p in printed)
            continue
        assert line in lines, f"{line!r} is not what planc prints:\n{done.stdout}"
    assert yaml.safe_load(done.stdout)["length"] == 178


def test_the_pages_the_readme_names_exist() -> None:
    text = (ROOT / "README.md").read_text()
    named = set(re.findall(r"`((?:docs/)?[\w-]+\.md)`", text))
    assert {"docs/scene-format.md", "docs/python-api.md", "BENCHMARKS.md"} <= named
    assert all((ROOT / name).exists() for name in named), sorted(n for n in named if not (ROOT / n).exists())
    for image in re.findall(r"\]\((docs/[\w-]+\.png)\)", text):
        assert (ROOT / image).exists(), image
