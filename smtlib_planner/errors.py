"""One exception tree: the CLI turns each into one line and an exit code."""

from __future__ import annotations


class PlancError(Exception):
    """Root of every error planc reports to a user."""

    exit_code = 2


class UsageError(PlancError):
    """A bad command line."""


class SceneError(PlancError):
    """A malformed scene file; carries every problem found, each located."""

    def __init__(self, problems: list[str]) -> None:
        super().__init__("\n".join(problems))
        self.problems = problems


class SolverError(PlancError):
    """A solver that failed: missing, crashed, timed out, unknown, error or lied."""

    exit_code = 3


class SolverUnavailable(SolverError):
    """The named solver is not installed or not known."""
