"""Closure traces of RRRS checks as CSV, and their plots (optional matplotlib)."""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from typing import Any

from overcon_cli.model.errors import DependencyError, OutputError

__all__ = ["plot_closures", "require_matplotlib", "trace_csv"]


def require_matplotlib() -> Any:
    """Import matplotlib (Agg) or raise :class:`DependencyError` with the install hint."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise DependencyError("--plot needs matplotlib: pip install 'overcon[plot]'") from None
    return plt


def trace_csv(closures: Sequence[tuple[str, Any]], path: str) -> None:
    """One row per file, branch and alpha13 sample: angles in degrees and the residual."""
    try:
        fh = open(path, "w", newline="", encoding="utf-8")  # noqa: SIM115 - closed by the with below
    except OSError as exc:
        raise OutputError(f"{path}: cannot write: {exc.strerror}") from None
    with fh:
        w = csv.writer(fh)
        w.writerow(["file", "branch", "alpha13_deg", "alpha35_deg", "alpha57_deg", "residual", "closed"])
        for file, c in closures:
            for bi, b in enumerate(c.branches):
                for t, a35, a57, r, ok in zip(
                    c.alpha13, b.alpha35, b.alpha57, b.residual, b.closed, strict=False
                ):
                    w.writerow(
                        [
                            file,
                            bi + 1,
                            f"{math.degrees(t):.6f}",
                            f"{math.degrees(a35):.6f}",
                            f"{math.degrees(a57):.6f}",
                            f"{r:.3e}",
                            int(ok),
                        ]
                    )


def plot_closures(closures: Sequence[tuple[str, Any]], path: str) -> None:
    """Residual (log) and joint angles against alpha13 for each file and branch."""
    import numpy as np

    plt = require_matplotlib()
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for file, c in closures:
        deg = np.degrees(c.alpha13)
        for bi, b in enumerate(c.branches):
            ax1.semilogy(deg, np.maximum(b.residual, 1e-18), label=f"{file} b{bi + 1}")
            ax2.plot(deg, np.degrees(b.alpha35), ".", ms=1, label=f"alpha35 {file} b{bi + 1}")
            ax2.plot(deg, np.degrees(b.alpha57), ".", ms=1, label=f"alpha57 {file} b{bi + 1}")
        ax1.axhline(c.tol, color="k", lw=0.5)
    ax1.set_ylabel("closure residual / scale")
    ax2.set_xlabel("alpha13 (deg)")
    ax2.set_ylabel("angle (deg)")
    ax1.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
