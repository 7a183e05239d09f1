"""The optional plotting dependency: matplotlib with the Agg backend, or the install hint."""

from __future__ import annotations

from typing import Any

from overcon_cli.model.errors import DependencyError

__all__ = ["require_matplotlib"]


def require_matplotlib() -> Any:
    """Import matplotlib (Agg) or raise :class:`DependencyError` with the install hint."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise DependencyError("--plot needs matplotlib: pip install 'overcon[plot]'") from None
    return plt
