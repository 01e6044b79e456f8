"""Which program planc runs in: its own command line, or a program that imports planc.

Only the command line owns its process: it makes itself the subreaper of the solvers it
starts and ends their descendants that escaped their process group (`solvers/process.py`
`sweep`).  A program that imports planc keeps its own children, whatever their session.
"""

from __future__ import annotations

COMMAND_LINE = [False]  # set once by `cli.main.main`, before any solver starts
