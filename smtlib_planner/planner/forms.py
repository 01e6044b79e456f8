"""Whether a solver can answer incremental questions here (the lazy strategy, incremental
minimising, explaining): below `options` and `lazy`, which both ask, so neither imports
the other to know.  `options` gives them to direct callers."""

from __future__ import annotations

from ..smt.encode import ENCODING
from ..solvers.base import Adapter, IncrementalForm, incremental_form


def refinement(adapter: Adapter, encoding: str) -> str | None:
    """Why `adapter` on `encoding` cannot answer incremental questions (the lazy strategy,
    incremental minimising and explaining), or None when it can: it must be an SMT solver
    with an incremental form here (the registry's solvers; not a `--solver-cmd` binary,
    whose protocol planc cannot know), and the encoding must allow them."""
    if not adapter.uses_smt:
        return f"{adapter.name} is not an SMT solver"
    if incremental_form(adapter) is None:
        kind = "a --solver-cmd binary" if adapter.foreign else "as it runs here"
        return (
            f"{adapter.name} ({kind}) has no incremental form: the yices, z3 and cvc5 binaries "
            "on PATH and yices-lib have one"
        )
    return ENCODING[encoding].not_incremental


def incremental_for(adapter: Adapter, encoding: str = "shared") -> IncrementalForm | None:
    """`adapter`'s incremental form on `encoding`, when it can refine (`refinement`)."""
    return incremental_form(adapter) if refinement(adapter, encoding) is None else None
