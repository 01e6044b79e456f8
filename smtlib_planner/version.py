"""planc's version: one place, imported by the package, the CLI and what it writes."""

__version__ = "0.1.0"
