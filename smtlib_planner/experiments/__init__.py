"""The lab: the paper's results regenerated and planc held against others.

`instances` (the paper-style instances and their statistics, on the task runner),
`table1` (Table I), `sweeps` (Figures 3-10), `peers` and `ompl_peer` (planc beside the
grid planner and OMPL's RRTConnect), `ompl_log` (OMPL's benchmark log), `selftest`
(every solver against the exact grid planner on random scenes).
"""
