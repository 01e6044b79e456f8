"""At the edge: benchmarks and differential tests that run many scenes.

`tasks` (one task runner: here in worker processes or on a dask cluster; the paper-style
instances and their statistics), `table1` (the paper's Table I), `sweeps` (its Figures
3-10), `peers` and `ompl_peer` (planc beside other planners), `selftest` (every solver
against the exact grid planner on random scenes).
"""
