"""The whole exception tree: the CLI turns each error into its line(s) and an exit code.

Errors carry records (a `SceneProblem` knows its file, line, column and field) and are
formatted at the edge, so a caller can act on the fields and the CLI on the text.
"""

from __future__ import annotations

from typing import NamedTuple

MAX_SHOWN = 25  # scene problems printed before "... and N more"


class PlancError(Exception):
    """Root of every error planc reports to a user."""

    exit_code = 2


class UsageError(PlancError):
    """A bad argument: of the command line, or of an API call."""


class OptionError(UsageError):
    """A bad combination or value of options.  `template` names them by `{}`: the API
    says `minimize_mode`, the command line `--minimize-mode` (`for_flags`)."""

    def __init__(self, template: str, *options: str) -> None:
        self.template = template
        self.options = options
        super().__init__(template.format(*options))

    def for_flags(self) -> UsageError:
        return UsageError(self.template.format(*("--" + o.replace("_", "-") for o in self.options)))


class SceneProblem(NamedTuple):
    """One located problem of a scene: ``source:line:col: field: message``.

    `line` 0 means no position (a command-line override, a file that cannot be read);
    `field` names the scene field (``obstacles[3].lo``) or the flag (``--segments``)."""

    source: str
    line: int
    col: int
    field: str
    message: str

    def __str__(self) -> str:
        where = f"{self.source}:{self.line}:{self.col}" if self.line else self.source
        return ": ".join(part for part in (where, self.field, self.message) if part)


class SceneError(PlancError):
    """A malformed scene: every problem found, each located."""

    def __init__(self, problems: list[SceneProblem], omitted: int = 0) -> None:
        self.problems = problems
        self.omitted = omitted  # problems found beyond those kept (a reader keeps a bounded list)
        super().__init__("\n".join(self.lines()))

    def lines(self, maximum: int = MAX_SHOWN) -> list[str]:
        """The first `maximum` problems, then how many more there are."""
        shown = [str(p) for p in self.problems[:maximum]]
        more = len(self.problems[maximum:]) + self.omitted
        if more:
            shown.append(f"... and {more} more")
        return shown


class SExprError(ValueError):
    """Text that is not a sequence of balanced s-expressions (or not a number)."""


class SolverError(PlancError):
    """A solver that failed: missing, crashed, timed out, unknown, error or lied.

    `detail` is the solver's own words (its `(error ...)` text, its stderr), bounded,
    printed under the one-line message."""

    exit_code = 3

    def __init__(self, message: str, detail: str = "") -> None:
        super().__init__(message)
        self.message = message
        self.detail = detail

    def lines(self) -> list[str]:
        return [self.message, *("  " + line for line in self.detail.splitlines())]


class SolverUnavailable(SolverError):
    """The named solver is not installed or not known."""


class GridTooLarge(SolverError):
    """The grid planner's compressed grid would not fit its memory bound."""


class Terminated(BaseException):
    """planc got SIGTERM (or SIGHUP): unwinds like an interrupt, so every solver it
    started ends and no temporary file is left; `signum` gives the exit code 128 + n."""

    def __init__(self, signum: int = 15) -> None:
        super().__init__(signum)
        self.signum = signum


class InternalError(PlancError):
    """A bug of planc's (an exception nobody foresaw): exit 4, the traceback under --debug."""

    exit_code = 4


class StdoutClosed(Exception):
    """Whoever reads planc's standard output went away before it was written whole: exit
    141 (128 + SIGPIPE, as coreutils gives), no message, never 0."""


class StdoutFailed(UsageError):
    """Standard output cannot be written (a full disk): the answer was not delivered."""
