"""The README's sample output is what the command prints (times aside), so the two cannot
drift apart; every page the README sends a reader to exists."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from helpers import ROOT, planc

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


IMPORTS = "docs/imports.md"
STDERR_SAMPLES = [  # (page, the text before its sample, the command that says it on stderr)
    (
        IMPORTS,
        "The import says on stderr what it made",
        ["import", "scenes/maps/maze-32-32-4.map", "--scen", "scenes/maps/maze-32-32-4-random-1.scen",
         "--index", "1", "-o", "{out}"],
    ),
    (
        IMPORTS,
        "The first command says on stderr",
        ["import", "scenes/meshes/3storybuilding.glb", "--resolution", "1.1", "--start=-12,10.5,20",
         "--goal=-12,1.5,60", "--robot-size", "0.4,0.4,0.4", "--bounds=-30,-1,-5,40,12,70", "-o", "{out}"],
    ),
]  # fmt: skip


@pytest.mark.parametrize(("page", "before", "command"), STDERR_SAMPLES)
def test_a_sample_note_is_what_planc_says(page: str, before: str, command: list[str], tmp_path: Path) -> None:
    """The stderr a page shows is what the command says, to the letter (times aside), and
    the command is the page's own (its first bash block above the sample)."""
    text = (ROOT / page).read_text()
    sample = re.search(re.escape(before) + r".*?```text\n(.*?)```", text, re.S)
    assert sample is not None, page
    argv = [a.replace("{out}", str(tmp_path / "out.yaml")) for a in command]
    shown_command = " ".join(a if a != str(tmp_path / "out.yaml") else "X" for a in argv)
    block = text[: sample.start()].rsplit("```bash\n", 1)[1]
    assert any(
        re.sub(r"-o \S+", "-o X", " ".join(line.split("#")[0].replace("\\\n", " ").split())).startswith(
            "planc " + shown_command
        )
        for line in block.replace("\\\n", " ").splitlines()
    ), f"{page}: the sample's command is not on the page"
    done = planc(*argv)
    assert done.returncode == 0, done.stderr

    def timeless(s: str) -> str:
        return re.sub(r"\b\d+(\.\d+)? s\b", "T s", s.strip())

    assert timeless(done.stderr) == timeless(sample.group(1)), done.stderr


def test_the_readme_api_prints_what_its_comments_say(capsys: pytest.CaptureFixture[str]) -> None:
    """Each `print(...)  # shown` line of the README's API example prints what it shows."""
    import os

    text = (ROOT / "README.md").read_text()
    block = re.search(r"## Python API\n.*?```python\n(.*?)```", text, re.S)
    assert block is not None
    shown = [line.split("#", 1)[1].strip() for line in block.group(1).splitlines()
             if line.lstrip().startswith("print(") and "#" in line]  # fmt: skip
    assert len(shown) >= 2
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        exec(compile(block.group(1), "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    printed = capsys.readouterr().out.splitlines()
    for line in shown:
        assert line in printed, f"README.md shows {line!r}; the example printed {printed}"


def test_the_python_api_page_prints_what_its_comments_say(
    capsys: pytest.CaptureFixture[str],
) -> None:
    """Every python block of docs/python-api.md, in order, in one namespace (a later block
    uses an earlier one's names); each `print(...)  # shown` prints what it shows."""
    import os

    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "docs" / "python-api.md").read_text(), re.S)
    assert len(blocks) >= 2
    shown = [line.split("#", 1)[1].strip() for block in blocks for line in block.splitlines()
             if line.lstrip().startswith("print(") and "#" in line]  # fmt: skip
    namespace: dict[str, object] = {}
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        for block in blocks:
            exec(compile(block, "docs/python-api.md", "exec"), namespace)
    finally:
        os.chdir(cwd)
    printed = capsys.readouterr().out.splitlines()
    for line in shown:
        assert line in printed, f"docs/python-api.md shows {line!r}; it printed {printed}"


def test_the_pages_the_readme_names_exist() -> None:
    text = (ROOT / "README.md").read_text()
    named = set(re.findall(r"`((?:docs/)?[\w-]+\.md)`", text))
    assert {"docs/scene-format.md", "docs/python-api.md", "BENCHMARKS.md"} <= named
    assert all((ROOT / name).exists() for name in named), sorted(n for n in named if not (ROOT / n).exists())
    for image in re.findall(r"\]\((docs/[\w-]+\.png)\)", text):
        assert (ROOT / image).exists(), image


def test_the_path_of_one_solve_is_at_most_twelve_hops_through_modules_that_exist() -> None:
    """docs/development.md's hop list of `planc --solve`: 12 hops or fewer, each naming
    files of the package that exist."""
    import re

    text = (ROOT / "docs" / "development.md").read_text()
    section = text.split("One `planc --solve scene.yaml` call, hop by hop", 1)[1].split("\n\n", 2)[1]
    hops = re.findall(r"^(\d+)\. ", section, flags=re.M)
    assert hops == [str(i) for i in range(1, len(hops) + 1)] and 5 <= len(hops) <= 12, hops
    named = set(re.findall(r"`((?:[a-z_]+/)?[a-z_]+\.py)`", section))
    missing = [p for p in named if not (ROOT / "smtlib_planner" / p).exists()]
    assert named and not missing, missing
