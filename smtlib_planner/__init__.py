"""planc: complete, solver-backed motion planning among box obstacles (SMT-LIB2 compiler)."""

__version__ = "0.1.0"
