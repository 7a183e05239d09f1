"""Where each joint of a loop is drawn on its axis (shared by the MJCF export and the animations).

>>> import numpy as np
>>> pts = np.array([[0.0, 0, 0], [0, 0, 0], [2, 0, 0], [2, 1, 0]])
>>> dirs = np.array([[0.0, 0, 1], [1.0, 0, 0], [0, 0, 1], [0, 0, 1]])
>>> joint_sites(pts, dirs).round(3).tolist()[:2]
[[0.0, 0.0, 0.671], [0.671, 0.0, 0.0]]
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from overcon_cli.kinematics.se3 import model_size, unit

__all__ = ["SHARED_TOL", "joint_sites", "site_shifts"]

FArray = NDArray[np.float64]
SHARED_TOL = 1e-6
"""Two given points closer than this (relative to the model size) are one point."""


def site_shifts(points: ArrayLike, dirs: ArrayLike, offset: float = 0.3) -> FArray:
    """The signed distance each joint's site lies from its given point along its axis.

    Zero for a joint whose point no other joint shares; ``± offset * size`` for joints sharing
    one point (axes through one point, an S block or a hinge triad), on the side facing the
    centroid of the points, so that the links of a spherical chain become visible chords
    instead of collapsing to a point.

    Parameters
    ----------
    points, dirs : array_like, shape (n, 3)
        Axis points and directions.
    offset : float
        Offset of shared points along the axis, relative to :func:`~overcon_cli.kinematics.se3.model_size`.

    Returns
    -------
    ndarray, shape (n,)
        The shift of each site along its unit axis.
    """
    p = np.asarray(points, dtype=float)
    d = unit(dirs, check=True)
    size = model_size(p)
    centre = p.mean(axis=0)
    shift = np.zeros(len(p))
    for i in range(len(p)):
        if (np.linalg.norm(p - p[i], axis=1) < SHARED_TOL * size).sum() < 2:
            continue
        shift[i] = offset * size * (1.0 if float(np.dot(centre - p[i], d[i])) >= -1e-12 * size else -1.0)
    return shift


def joint_sites(points: ArrayLike, dirs: ArrayLike, offset: float = 0.3) -> FArray:
    """One point on each axis where the joint is drawn: the given point moved by :func:`site_shifts`.

    Parameters
    ----------
    points, dirs : array_like, shape (n, 3)
        Axis points and directions.
    offset : float
        See :func:`site_shifts`.

    Returns
    -------
    ndarray, shape (n, 3)
        One point on each axis.
    """
    p = np.asarray(points, dtype=float)
    out: FArray = p + site_shifts(p, dirs, offset)[:, None] * unit(dirs, check=True)
    return out
