"""The command line: `main` dispatches to the command modules of this package.

`planc` (`planc SCENE` compiles, `planc --solve SCENE` plans), `bench`, `selftest`, `plot`;
`common` holds what several of them share.  Each command module owns its arguments
(`add_arguments`) and its work (`run`); heavy imports happen inside `run`, so `planc
scene.yaml` starts fast.
"""

from .main import entry, main

__all__ = ["entry", "main"]
