"""What ``overcon sweep`` shows: the outcome counts, and the map of outcomes over the grid.

The map has one colour per outcome (:data:`~overcon_cli.design.sweep.OUTCOMES`) over one varied
key (a strip) or two (an image, the first key along x); a third varied key gives small
multiples, one panel per value. Text of the catalog or the command line enters the picture with
mathtext off, so a ``$`` in a name is a dollar sign.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from overcon_cli.design.sweep import OUTCOMES
from overcon_cli.model.text import plot_text
from overcon_cli.output.report import Column, Report, Table

if TYPE_CHECKING:
    from overcon_cli.design.sweep import SweepSpec
    from overcon_cli.design.sweep_engine import SweepRun

__all__ = ["COLOURS", "MAX_PANELS", "NO_DATA", "check_plottable", "plot_map", "summary"]

#: One colour per outcome, in the order of OUTCOMES.
COLOURS = ("#2f855a", "#dd6b20", "#805ad5", "#c53030", "#2d3748", "#e2e8f0", "#d53f8c")
NO_DATA = 255  #: code of a point with no record (not computed)
MAX_PANELS = 36  #: values of a third varied key the map can show
SUFFIXES = (".png", ".svg", ".pdf")


def summary(spec: SweepSpec, run: SweepRun) -> Report:
    """The counts of each outcome over the grid, with where the records are."""
    rows = [[o, run.counts[o], f"{100.0 * run.counts[o] / spec.size:.1f} %"] for o in OUTCOMES]
    grid = " x ".join(f"{v.key} {v.lo:g}..{v.hi:g} ({v.n})" for v in spec.varies)
    table = Table(
        f"Sweep of {spec.family}: {grid} = {spec.size} linkages",
        [Column("outcome"), Column("linkages", justify="right"), Column("share", justify="right")],
        rows,
    )
    notes = [
        f"records in {run.directory} ({run.written} partitions written, {run.skipped} found finished); "
        f"{run.computed} linkages at {run.rate:.0f} linkages/s on {run.workers} worker(s) of {run.where}"
    ]
    return Report({"spec": spec.to_record(), **run.to_record()}, [table], notes)


def _labels(spec: SweepSpec, i: int) -> str:
    key = spec.varies[i].key
    return plot_text(f"{key} (deg)" if key.startswith("alpha") or key == "phi" else key)


def _extent(spec: SweepSpec, i: int) -> tuple[float, float]:
    v = spec.varies[i]
    half = (v.hi - v.lo) / (v.n - 1) / 2.0
    return v.lo - half, v.hi + half


def _panel(ax: Any, spec: SweepSpec, image: Any, cmap: Any, norm: Any) -> None:
    """One map: ``image`` is (values of key 0,) or (values of key 0, values of key 1)."""
    x0, x1 = _extent(spec, 0)
    if image.ndim == 1:
        ax.imshow(image[None, :], extent=(x0, x1, 0, 1), aspect="auto", cmap=cmap, norm=norm, origin="lower")
        ax.set_yticks([])
    else:
        y0, y1 = _extent(spec, 1)
        ax.imshow(image.T, extent=(x0, x1, y0, y1), aspect="auto", cmap=cmap, norm=norm, origin="lower")
        ax.set_ylabel(_labels(spec, 1))
    ax.set_xlabel(_labels(spec, 0))


def plot_map(spec: SweepSpec, codes: Any, counts: dict[str, int], path: str | Path) -> Path:
    """Draw the outcome map of a sweep.

    Parameters
    ----------
    spec : SweepSpec
        The sweep (one to three varied keys).
    codes : array of uint8
        Per grid point its outcome's index in OUTCOMES, or :data:`NO_DATA`.
    counts : dict
        Linkages per outcome (the legend shows them).
    path : path-like
        ``.png``, ``.svg`` or ``.pdf``.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch

    path = Path(path)
    if path.suffix.lower() not in SUFFIXES:
        raise ValueError(f"unsupported plot format {path.suffix!r}: use .png, .svg or .pdf")
    arr = np.asarray(codes, dtype=np.uint8).reshape(spec.shape)
    arr = np.where(arr == NO_DATA, len(OUTCOMES), arr)
    cmap = ListedColormap([*COLOURS, "#ffffff"])
    norm = BoundaryNorm(np.arange(len(OUTCOMES) + 2) - 0.5, cmap.N)
    panels = [arr] if arr.ndim < 3 else [arr[:, :, k] for k in range(spec.varies[2].n)]
    cols = min(len(panels), 6)
    rows = -(-len(panels) // cols)
    with plt.rc_context({"text.parse_math": False, "text.usetex": False}):
        height = 1.4 if arr.ndim == 1 else 2.9
        fig, axes = plt.subplots(
            rows,
            cols,
            figsize=(max(7.0, 1.0 + 3.2 * cols), 1.6 + height * rows),
            squeeze=False,
            sharex=True,
            sharey=True,
            layout="constrained",
        )
        for k, ax in enumerate(axes.flat):
            if k >= len(panels):
                ax.set_visible(False)
                continue
            _panel(ax, spec, panels[k], cmap, norm)
            if len(panels) > 1:
                ax.set_title(plot_text(f"{spec.varies[2].key} = {spec.varies[2].value(k):g}"), fontsize=9)
        shown = [(o, c) for o, c in zip(OUTCOMES, COLOURS, strict=True) if counts.get(o)]
        fig.legend(
            handles=[Patch(color=c, label=f"{o} ({counts[o]})") for o, c in shown],
            loc="outside lower center",
            ncols=min(len(shown), 3) or 1,
            fontsize=9,
        )
        fig.suptitle(plot_text(_title(spec)), fontsize=11)
        fig.savefig(path, dpi=110)
        plt.close(fig)
    return path


def _title(spec: SweepSpec) -> str:
    fixed = "".join(f"{k} = {v:g}, " for k, v in spec.sets)
    return (
        f"{spec.family}: where the input hinge turns fully\n"
        f"{spec.size} linkages; {fixed}other keys at the family's defaults"
    )


def check_plottable(spec: SweepSpec, path: str, limit: int) -> str | None:
    """Why the sweep cannot be drawn (``None`` when it can): 1 to 3 varied keys, at most
    :data:`MAX_PANELS` values of the third, at most ``limit`` points, a known picture suffix."""
    if Path(path).suffix.lower() not in SUFFIXES:
        return f"--plot {path}: unsupported picture format (use {', '.join(SUFFIXES)})"
    if len(spec.varies) > 3:
        return f"--plot: the map shows one to three varied keys, not {len(spec.varies)}"
    if len(spec.varies) == 3 and spec.varies[2].n > MAX_PANELS:
        return f"--plot: at most {MAX_PANELS} values of the third varied key (one panel each)"
    if spec.size > limit:
        return f"--plot: at most {limit} points can be drawn, the grid has {spec.size}"
    return None
