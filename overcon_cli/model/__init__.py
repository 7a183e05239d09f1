"""The pure domain model: blocks, loops, their graphs, notation and the mobility formulas.

Nothing here reads files or prints; every other layer builds on it.
"""

__all__: list[str] = []
