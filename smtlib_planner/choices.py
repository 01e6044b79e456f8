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
# ... unless the zones do not pile up (the lazy loop's `near` policy) and its first round
# would load this share of them or more (`lazy.first_round`): there the loop goes on to
# load most of the rest, a round at a time, and the full formula is faster, end to end
# (benchmarks/first_share.py, benchmarks/records/first-share.md: fitted on one split, 1.05x
# the better of full and lazy in total; 1.03x on the other, where lazy always took 1.24x).
FIRST_SHARE = 0.09
