"""Solvers: a compiled job in, an answer (and a model) out.

`base` (Answer, Job, the Adapter and Incremental protocols), `answer` (reading what a
solver printed), `process` (finding and running binaries: one-shot pipes, long-lived
sessions), the in-process adapters `yices_lib`, `cvc5_api`, `pysmt_bridge`, the exact
`grid` planner, and above them all `registry`: the one table of what each solver can do.
"""
