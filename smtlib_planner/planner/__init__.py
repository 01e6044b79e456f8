"""From a solver's answer to a checked plan.

`path` (decode a model, validate a path against the scene, tidy it), `presolve` (answers
without a solver), `smooth` (turns as arcs), `runner` (one solve, or all solvers
compared: the `Result`), `optimize` (fewest segments, shortest length, proved) and
`decider` (the same questions to one incremental solver).
"""
