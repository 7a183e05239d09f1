"""Plots of RRRS closure traces: one panel per joint angle and a residual panel.

Input, per file: the ``alpha13`` samples (rad) and, per assembly branch, ``alpha35``, ``alpha57``
(rad), the closure ``residual`` and the ``closed`` mask.  Anything with those attributes works
(``overcon``'s ``Closure``/``Branch`` objects, or :class:`Trace`/:class:`BranchTrace` here).

* angles are drawn only where the loop closes (NaN elsewhere: gaps, not lines) and are
  unwrapped within each closed run, so a branch that turns past 180 degrees stays one curve;
* the residual is drawn everywhere (log scale) with the closure tolerance, and the alpha13
  ranges where no branch closes are shaded in every panel;
* a linkage that closes only at isolated inputs (``assemblies``: (alpha13, alpha35, alpha57) in
  degrees, with its ``verdict``, as :class:`~overcon_cli.kinematics.rrrs.Closure` has them) gets
  its assemblies marked as diamonds, and the title says where it closes;
* one file: a figure of three stacked panels with a title and legends; several files: a
  small-multiples grid, one row per file, one column per quantity, shared axes per column
  (``layout="per-file"`` writes one figure per file instead).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from numpy.typing import NDArray

from overcon_cli.kinematics.se3 import wrap_deg
from overcon_cli.model.text import plot_text

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["BranchTrace", "Trace", "angle_runs", "plot_rrrs"]

FArray = NDArray[np.float64]
BRANCH_COLOURS = ("#2b6cb0", "#dd6b20", "#2f855a", "#805ad5")
OPEN_SHADE = "#e2e8f0"
SUFFIXES = {".png", ".svg", ".pdf"}


@dataclass(frozen=True)
class BranchTrace:
    """One assembly branch: angles (rad), residual and closed mask over the alpha13 samples."""

    alpha35: FArray
    alpha57: FArray
    residual: FArray
    closed: NDArray[np.bool_]


@dataclass(frozen=True)
class Trace:
    """Closure trace of one file."""

    alpha13: FArray
    branches: tuple[BranchTrace, ...]
    tol: float | None = None
    notes: tuple[str, ...] = field(default=())
    verdict: str = ""
    assemblies: tuple[tuple[float, float, float], ...] = ()


def angle_runs(values: FArray, closed: NDArray[np.bool_]) -> FArray:
    """Angles in degrees, NaN where not closed, unwrapped within each closed run.

    Each run is shifted by a multiple of 360 so that the middle of its range lies in (-180, 180].

    >>> import numpy as np
    >>> v = np.radians([170, 178, -176, -170, 0, 10])
    >>> angle_runs(v, np.array([1, 1, 1, 1, 0, 1], bool)).round(1).tolist()
    [170.0, 178.0, 184.0, 190.0, nan, 10.0]
    """
    v = np.asarray(values, dtype=float)
    ok = np.asarray(closed, dtype=bool) & np.isfinite(v)
    out = np.full(v.shape, np.nan)
    i, n = 0, len(v)
    while i < n:
        if not ok[i]:
            i += 1
            continue
        j = i
        while j < n and ok[j]:
            j += 1
        run = np.degrees(np.unwrap(v[i:j]))
        mid = 0.5 * (float(run.min()) + float(run.max()))
        run -= 360.0 * np.round((mid - 1e-9) / 360.0)  # middle of the range in (-180, 180]
        out[i:j] = run
        i = j
    return out


def _spans(x: FArray, mask: NDArray[np.bool_]) -> list[tuple[float, float]]:
    """x ranges (half a sample wider each side) where mask is True."""
    out = []
    dx = float(np.median(np.diff(x))) if len(x) > 1 else 1.0
    i, n = 0, len(x)
    while i < n:
        if not mask[i]:
            i += 1
            continue
        j = i
        while j < n and mask[j]:
            j += 1
        out.append((float(x[i] - dx / 2), float(x[j - 1] + dx / 2)))
        i = j
    return out


def _isolated(y: FArray) -> NDArray[np.bool_]:
    """Finite samples whose neighbours are both NaN (a line would not show them)."""
    f = np.isfinite(y)
    left = np.concatenate([[False], f[:-1]])
    right = np.concatenate([f[1:], [False]])
    out: NDArray[np.bool_] = f & ~left & ~right
    return out


def _check(name: str, tr: Any) -> None:
    a = np.asarray(tr.alpha13)
    if a.ndim != 1 or not len(tr.branches):
        raise ValueError(f"{name}: alpha13 must be 1-D and there must be at least one branch")
    for b in tr.branches:
        for attr in ("alpha35", "alpha57", "residual", "closed"):
            if np.shape(getattr(b, attr)) != a.shape:
                raise ValueError(f"{name}: branch {attr} does not match alpha13")


def _assemblies(tr: Any) -> list[tuple[float, float, float]]:
    """Isolated closed configurations (degrees) of a linkage that closes only there, if given."""
    out = []
    for a in getattr(tr, "assemblies", ()) or ():
        if len(a) == 3 and all(np.isfinite(a)):
            out.append((float(a[0]), float(a[1]), float(a[2])))
    return out


def _summary(tr: Any) -> str:
    closed_any = np.zeros(len(tr.alpha13), bool)
    for b in tr.branches:
        closed_any |= np.asarray(b.closed, bool)
    verdict = str(getattr(tr, "verdict", "") or "")
    lead = f"{verdict}: " if verdict else ""
    frac = closed_any.mean()
    if frac == 1:
        return lead + "closes for every α13"
    asm = _assemblies(tr)
    if frac == 0:
        if asm:
            where = ", ".join(f"{a[0]:.1f}°" for a in asm)
            return lead + f"closes only at α13 = {where}"
        return lead + "never closes"
    x = np.degrees(np.asarray(tr.alpha13))
    if closed_any.sum() <= 2 and not (closed_any[1:] & closed_any[:-1]).any():
        return lead + "closes only at " + ", ".join(f"{v:.0f}°" for v in x[closed_any])
    spans = _spans(x, closed_any)
    lo_x, hi_x = float(x.min()), float(x.max())
    return lead + "closes on " + ", ".join(f"{max(lo, lo_x):.0f}…{min(hi, hi_x):.0f}°" for lo, hi in spans)


def _ticks(x: FArray, step: float) -> FArray:
    """Ticks every ``step`` degrees over the sampled range (-180..180 or 0..360)."""
    lo = -180.0 if float(np.min(x)) < -1e-9 else 0.0
    out: FArray = np.arange(lo, lo + 360.0 + 1e-9, step)
    return out


def _panel_row(axes: Sequence[Axes], tr: Any, show_labels: bool) -> None:
    x = np.degrees(np.asarray(tr.alpha13, dtype=float))
    closed_any = np.zeros(len(x), bool)
    for b in tr.branches:
        closed_any |= np.asarray(b.closed, bool)
    for ax in axes:
        for lo, hi in _spans(x, ~closed_any):
            ax.axvspan(lo, hi, color=OPEN_SHADE, lw=0, zorder=0)
        ax.grid(True, lw=0.4, alpha=0.6)
        ax.set_xlim(x.min(), x.max())
    ax35, ax57, axr = axes
    drawn = False
    for bi, b in enumerate(tr.branches):
        col = BRANCH_COLOURS[bi % len(BRANCH_COLOURS)]
        ok = np.asarray(b.closed, bool)
        for ax, vals in ((ax35, b.alpha35), (ax57, b.alpha57)):
            y = angle_runs(vals, ok)
            drawn = drawn or bool(np.isfinite(y).any())
            ax.plot(x, y, color=col, lw=1.6, label=f"branch {bi + 1}")
            alone = _isolated(y)
            if alone.any():  # closed at single samples only: show them as dots
                ax.plot(x[alone], y[alone], "o", color=col, ms=4)
        res = np.asarray(b.residual, float)
        res = np.where(np.isfinite(res), np.maximum(res, 1e-17), np.nan)
        axr.semilogy(x, res, color=col, lw=1.2, label=f"branch {bi + 1}")
    asm = _assemblies(tr)
    for a13, a35, a57 in asm:
        at = float(wrap_deg(a13)) if x.min() < 0 else a13 % 360
        ax35.plot([at], [float(wrap_deg(a35))], "D", color="k", ms=6)
        ax57.plot([at], [float(wrap_deg(a57))], "D", color="k", ms=6)
        for ax in axes:
            ax.axvline(at, color="k", lw=0.6, ls=":")
    if not drawn:
        for ax in (ax35, ax57):
            ax.set_ylim(-180, 180)
            ax.set_yticks([-180, -90, 0, 90, 180])
            if not asm:
                ax.text(
                    0.5,
                    0.5,
                    "does not close",
                    transform=ax.transAxes,
                    ha="center",
                    va="center",
                    color="#4a5568",
                    fontsize=9,
                    style="italic",
                )
    if getattr(tr, "tol", None):
        axr.axhline(tr.tol, color="k", ls="--", lw=0.9, label="tolerance")
    if show_labels:
        ax35.set_ylabel("α35 (deg)")
        ax57.set_ylabel("α57 (deg)")
        axr.set_ylabel("residual / scale")


def _legend_handles(ntraces_branches: int, tol: bool, assemblies: bool = False) -> list[Any]:
    h: list[Any] = [
        Line2D([], [], color=BRANCH_COLOURS[i % 4], lw=1.8, label=f"branch {i + 1}")
        for i in range(ntraces_branches)
    ]
    if tol:
        h.append(Line2D([], [], color="k", ls="--", lw=0.9, label="closure tolerance"))
    if assemblies:
        h.append(Line2D([], [], color="k", marker="D", ls="", ms=6, label="isolated assembly"))
    h.append(Patch(color=OPEN_SHADE, label="loop does not close"))
    return h


def _save(fig: Figure, path: Path) -> Path:
    if path.suffix.lower() not in SUFFIXES:
        plt.close(fig)
        raise ValueError(f"unsupported plot format {path.suffix!r}: use .png, .svg or .pdf")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _single(name: str, tr: Any, path: Path, title: str | None) -> Path:
    fig, axes = plt.subplots(3, 1, figsize=(8.0, 7.5), sharex=True)
    _panel_row(axes, tr, True)
    axes[-1].set_xlabel("α13 (deg)")
    axes[-1].set_xticks(_ticks(np.degrees(np.asarray(tr.alpha13, dtype=float)), 45))
    nb = len(tr.branches)
    axes[0].legend(
        handles=_legend_handles(nb, bool(getattr(tr, "tol", None)), bool(_assemblies(tr))),
        fontsize=8,
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
        frameon=False,
    )
    axes[0].set_title("joint angle α35")
    axes[1].set_title("joint angle α57")
    axes[2].set_title("closure residual")
    head = plot_text(f"{title or 'RRRS closure'} — {name}: {_summary(tr)}")
    fig.suptitle(head, fontsize=12, parse_math=False, usetex=False)  # file names as they are
    fig.tight_layout()
    return _save(fig, path)


def plot_rrrs(
    closures: Sequence[tuple[str, Any]],
    path: str | Path,
    title: str | None = None,
    layout: Literal["auto", "grid", "per-file"] = "auto",
) -> list[Path]:
    """Plot RRRS closure traces.

    Parameters
    ----------
    closures : sequence of (name, trace)
        ``trace`` has ``alpha13`` (rad), ``branches`` (each with ``alpha35``, ``alpha57`` in rad,
        ``residual``, ``closed``) and optionally ``tol``.
    path : str or Path
        Output picture (.png, .svg, .pdf).  With ``layout="per-file"`` one file per trace is
        written next to it, named ``<stem>-<k>-<name><suffix>``.
    title : str, optional
        Head of the figure title (default ``RRRS closure``); the title goes on to name the file
        and where it closes (one file) or how many files the grid shows.
    layout : {"auto", "grid", "per-file"}
        ``auto``: three stacked panels for one file, a small-multiples grid for several.

    Returns
    -------
    list of Path
        The written files.
    """
    if not closures:
        raise ValueError("nothing to plot")
    for name, tr in closures:
        _check(name, tr)
    path = Path(path)
    if layout == "per-file":
        out = []
        for k, (name, tr) in enumerate(closures, 1):
            safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in Path(name).stem)
            out.append(_single(name, tr, path.with_name(f"{path.stem}-{k}-{safe}{path.suffix}"), title))
        return out
    if layout == "auto" and len(closures) == 1:
        name, tr = closures[0]
        return [_single(name, tr, path, title)]
    rows = len(closures)
    fig, axes = plt.subplots(rows, 3, figsize=(12.0, 1.9 * rows + 1.3), sharex=True, squeeze=False)
    for r, (name, tr) in enumerate(closures):
        _panel_row(axes[r], tr, False)
        axes[r, 0].set_ylabel(
            plot_text(f"{name}\n{_summary(tr)}"),
            fontsize=8,
            rotation=0,
            ha="right",
            va="center",
            labelpad=8,
            parse_math=False,
            usetex=False,
        )
        for c in range(3):
            axes[r, c].tick_params(labelsize=7)
    for c, t in enumerate(("α35 (deg)", "α57 (deg)", "residual / scale")):
        axes[0, c].set_title(t, fontsize=10)
        axes[-1, c].set_xlabel("α13 (deg)", fontsize=9)
        axes[-1, c].set_xticks(_ticks(np.degrees(np.asarray(closures[0][1].alpha13, dtype=float)), 90))
    nb = max(len(tr.branches) for _, tr in closures)
    tol = any(getattr(tr, "tol", None) for _, tr in closures)
    asm = any(_assemblies(tr) for _, tr in closures)
    handles = _legend_handles(nb, tol, asm)
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=9, frameon=False)
    head = plot_text(f"{title or 'RRRS closure'} of {rows} linkages (one row per file)")
    fig.suptitle(head, fontsize=12, parse_math=False, usetex=False)
    fig.tight_layout(rect=(0.0, 0.05, 1.0, 1.0))
    return [_save(fig, path)]
