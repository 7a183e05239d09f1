"""The ``overcon`` command line: parse, call the core, render. Nothing else."""

from overcon_cli.cli.app import cli, main

__all__ = ["cli", "main"]
