"""The product for solver people: `planc family`, SMT-LIB benchmark families with known status.

`build` (the families: Table I pairs, phase, length, incremental, maps, scenes, each at
its least N (sat) and one below (unsat), written with a ledger), `curated` (the default
family's candidates and its selection by hardness), `measure` (a file run as it is, CPU
seconds, its verdict), `nearcopy` (near-copies found by their formulas' lines).
"""
