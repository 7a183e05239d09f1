"""What a 3-D view of a loop draws, frame by frame: joint sites, axis segments, the points where
axes meet, which leg each link belongs to. Shared by ``overcon animate`` (matplotlib) and the
atlas's interactive views (plotly).

Every joint axis is drawn as a short segment through its joint site, every link as a segment
between the sites of its two joints; the sites are the given points, except that joints sharing
one point (an S block, a hinge triad) are moved along their axis by a fixed fraction of the model
size (:func:`~overcon_cli.output.sites.site_shifts`, chosen at the first frame and kept, so the
sites stay fixed in the links when the given points move with them).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from overcon_cli.kinematics.se3 import leg_links, model_size, unit
from overcon_cli.output.sites import SHARED_TOL, site_shifts

__all__ = ["Frame", "axis_segment", "common_points", "link_legs", "loop_sites", "rrrs_loop_frames"]

FArray = NDArray[np.float64]
Frame = tuple[ArrayLike, ArrayLike]


def loop_sites(frames: Sequence[Frame], offset: float = 0.3) -> tuple[list[FArray], list[FArray], float]:
    """Joint sites and unit directions per frame, and the model size (from the first frame).

    Joints whose given points coincide at the first frame are moved ``offset * size`` along their
    axis, toward the centroid of the first frame's points; the signed offset is kept for all
    frames.
    """
    if not frames:
        raise ValueError("no frames")
    p0 = np.asarray(frames[0][0], dtype=float)
    d0 = unit(np.asarray(frames[0][1], dtype=float))
    if p0.ndim != 2 or p0.shape[1] != 3 or d0.shape != p0.shape:
        raise ValueError("each frame must be (points (n, 3), dirs (n, 3))")
    size = model_size(p0)
    shift = site_shifts(p0, d0, offset)
    sites, dirs = [], []
    for pts, ds in frames:
        p = np.asarray(pts, dtype=float)
        d = unit(np.asarray(ds, dtype=float))
        if p.shape != p0.shape or d.shape != p0.shape:
            raise ValueError("all frames must have the same number of joints")
        sites.append(p + shift[:, None] * d)
        dirs.append(d)
    return sites, dirs, size


def axis_segment(
    site: FArray, direction: FArray, given: FArray | None, half: float, size: float
) -> tuple[FArray, FArray]:
    """End points of a joint axis drawn through its site.

    ``half`` either way along the axis; a joint moved off a common point (an S block, a triad) is
    drawn from just beyond the common point ``given`` to ``half`` past its site, so that the
    drawn axes still meet there.

    Examples
    --------
    >>> z = np.array([0.0, 0.0, 1.0])
    >>> a, b = axis_segment(np.zeros(3), z, None, 0.5, 1.0)
    >>> a.tolist(), b.tolist()
    ([0.0, 0.0, -0.5], [0.0, 0.0, 0.5])
    >>> a, b = axis_segment(z, z, np.zeros(3), 0.5, 1.0)
    >>> a.tolist(), b.tolist()
    ([0.0, 0.0, -0.15], [0.0, 0.0, 1.5])
    """
    a, b = site - half * direction, site + half * direction
    if given is not None:
        v = site - given
        norm = float(np.linalg.norm(v))
        if norm > 1e-9 * size:
            a, b = given - 0.15 * v, site + half * v / norm
    return a, b


def common_points(points: FArray, size: float, ball: set[int]) -> list[list[int]]:
    """Groups (0-based) of two or more hinges whose given points coincide (an S block, a triad)."""
    out: list[list[int]] = []
    seen: set[int] = set()
    for i in range(len(points)):
        if i in seen or i + 1 in ball:
            continue
        same = [
            j
            for j in range(len(points))
            if j + 1 not in ball and np.linalg.norm(points[j] - points[i]) < SHARED_TOL * size
        ]
        if len(same) >= 2:
            out.append(same)
            seen.update(same)
    return out


def link_legs(n: int, ee: int | None, ground: int | None) -> dict[int, int]:
    """Links strictly between the ground and the ee link: 0 forward (leg 1), 1 backward (leg 2)."""
    if ee is None or ground is None or ee == ground:
        return {}
    fwd, bwd = leg_links(n, ground, ee)
    return dict.fromkeys(fwd, 0) | dict.fromkeys(bwd, 1)


def rrrs_loop_frames(frames: Sequence[tuple[ArrayLike, ArrayLike, ArrayLike]]) -> list[Frame]:
    out: list[Frame] = []
    for hp, hd, c in frames:
        hp, hd = np.asarray(hp, dtype=float), np.asarray(hd, dtype=float)
        c = np.asarray(c, dtype=float).reshape(1, 3)
        if hp.shape != (3, 3) or hd.shape != (3, 3):
            raise ValueError("each RRRS frame is (hinge_points (3, 3), hinge_dirs (3, 3), centre)")
        v = hp[0] - c[0]
        v = v if np.linalg.norm(v) > 1e-12 else np.array([0.0, 0.0, 1.0])
        out.append((np.vstack([hp, c]), np.vstack([hd, v[None, :]])))
    return out
