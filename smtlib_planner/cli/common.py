"""What several commands share: argument types, printing results, a closed stdout."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator
from contextlib import contextmanager

from ..errors import StdoutClosed


def seconds(text: str) -> float:
    """An argparse type: a positive, finite number of seconds."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number of seconds: {text!r}") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a positive number of seconds: {text!r}")
    return value


def print_result(result: dict[str, object], fmt: str | None) -> None:
    """The result as YAML (the default) or JSON on stdout."""
    if fmt == "json":
        import json

        text = json.dumps(result) + "\n"
    else:
        import yaml

        text = yaml.safe_dump(result, sort_keys=False, default_flow_style=None, width=100)
    with stdout_guard():
        sys.stdout.write(text)
        sys.stdout.flush()


@contextmanager
def stdout_guard() -> Iterator[None]:
    """Tell a closed standard output apart from any other broken pipe (a solver's)."""
    try:
        yield
    except BrokenPipeError:
        raise StdoutClosed() from None
