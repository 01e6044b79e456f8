"""Every choice list of planc's options, once: argparse's `choices=`, the API's checks
(`planner.options.PlanOptions`) and the encoder read them from here.  Nothing but
constants, so the command line can build its parser without importing the pipeline."""

from __future__ import annotations

from typing import Literal, get_args

Strategy = Literal["auto", "full", "lazy"]
MinimizeMode = Literal["incremental", "fresh"]
Goal = Literal["segments", "length", "makespan"]  # makespan: scenes with robots
STRATEGIES: tuple[str, ...] = get_args(Strategy)
ENCODINGS = ("shared", "paper", "stair")  # `smt.encode.ENCODING` describes each
ENCODING_CHOICES = ("auto", *ENCODINGS)  # auto: stair where planar, else shared
MINIMIZE_MODES: tuple[str, ...] = get_args(MinimizeMode)
GOALS: tuple[str, ...] = get_args(Goal)
STATUSES = ("sat", "unsat", "unknown")
CATEGORIES = ("crafted", "random", "industrial")
FORMATS = ("yaml", "json")
ALL = "all"  # the solver name that asks every installed solver

# Obstacles from which `auto` is lazy (where the solver has an incremental form): fitted on
# one corpus and validated on another it never saw (benchmarks/auto_fit.py,
# benchmarks/records/auto-fit.md): within 1.09x of the better of full and lazy per family
# of the validation corpus, 1.07x in total.
LAZY_FROM = 50
