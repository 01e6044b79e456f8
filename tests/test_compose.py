"""The simple form planc writes is read without PyYAML (`compose.simple_document`) into
the very nodes YAML composes (kinds, values, plainness, lines and columns), and anything
else is left to YAML: bundled scenes, generated and imported ones, and random edits."""

from __future__ import annotations

import functools
import random
from fractions import Fraction
from pathlib import Path
from typing import Any

import pytest
from helpers import examples
from hypothesis import given
from hypothesis import strategies as st

from smtlib_planner.errors import SceneError
from smtlib_planner.scene.compose import YNode, _compose, simple_document
from smtlib_planner.scene.generate import random_scene, small_boxes_scene
from smtlib_planner.scene.maps import read_map, read_scen, to_scene
from smtlib_planner.scene.model import Box

ROOT = Path(__file__).resolve().parent.parent


def tree(node: YNode) -> Any:
    head = (node.kind, node.tag, node.plain, node.line, node.col)
    if node.kind == "scalar":
        return (*head, node.value)
    if node.kind == "seq":
        return (*head, [tree(item) for item in node.value])
    return (*head, [(tree(k), tree(v)) for k, v in node.value])


def same_as_yaml(text: str) -> bool:
    """Whether `text` is read by the simple form (True) or left to YAML (False); either
    way, what it reads is what YAML composes, and it never reads what YAML refuses."""
    simple = simple_document(text)
    try:
        composed = _compose(text, "<text>")
    except SceneError:
        assert simple is None, text
        return False
    assert simple is None or tree(simple) == tree(composed), text
    return simple is not None


@functools.cache
def scene_texts() -> list[str]:
    texts = [path.read_text() for path in sorted((ROOT / "scenes").glob("*.yaml"))]
    rng = random.Random(3)
    for seed in range(4):
        texts.append(random_scene((40, 40), 12, 6, seed).to_yaml())
        texts.append(random_scene((30, 30, 30), 9, 8, seed).to_yaml())
        texts.append(small_boxes_scene(200, 30, 10, seed).to_yaml())
        named = small_boxes_scene(200, 5, 10, seed)
        boxes = tuple(
            Box(b.lo, b.hi, rng.choice(["wall-1", "a b", "café", "x\ty", "null", "123", 'q"r', "yes", ""]))
            for b in named.obstacles
        )
        texts.append(named._replace(obstacles=boxes).to_yaml())
        texts.append(
            random_scene((40, 40), 12, 6, seed)._replace(domain="real", clearance=Fraction(1, 2)).to_yaml()
        )
    maps = ROOT / "scenes" / "maps"
    grid, problems = (
        read_map(str(maps / "maze-32-32-4.map")),
        read_scen(str(maps / "maze-32-32-4-random-1.scen")),
    )
    for problem in problems[:3]:
        texts.append(to_scene(grid, problem, 20)[0].to_yaml())
    return texts


@pytest.mark.parametrize("index", range(len(scene_texts())))
def test_every_scene_text_reads_as_yaml_composes_it(index: int) -> None:
    same_as_yaml(scene_texts()[index])


def test_the_simple_form_reads_planc_s_own_scenes_and_the_bundled_ones() -> None:
    texts = scene_texts()
    simple = sum(same_as_yaml(t) for t in texts)
    assert simple >= 0.8 * len(texts), (simple, len(texts))


EDITS = [
    "", " ", "#", ":", ": ", "-", "'", '"', "[", "]", "{", "}", ",", "\t", "\\", "~", "null", "1e3", "!!str ",
    "&a ", "*a", "|", ">", "? ", "%", "@", "`", "0", "-0", "010", ".5", "x", "\n", "\n  ", "\u2028", "\r",
    "\ufeff", "a: b", "  - {lo: [1], hi: [2]}", "---\n", "...",
]  # fmt: skip


@examples(400)
@given(st.integers(0, 10**6), st.sampled_from(EDITS), st.booleans())
def test_a_random_edit_is_read_as_yaml_reads_it_or_left_to_it(seed: int, edit: str, replace: bool) -> None:
    texts = scene_texts()
    rng = random.Random(seed)
    text = texts[seed % len(texts)]
    at = rng.randrange(len(text) + 1)
    end = min(len(text), at + rng.randint(0, 3)) if replace else at
    same_as_yaml(text[:at] + edit + text[end:])
