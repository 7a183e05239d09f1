"""The passive screw matrices of every set of held joints of a loop, measured along a path.

Holding a set of ``M`` joints of a loop leaves the other ``n - M`` (passive) joints; their screws
(columns of the loop's spatial Jacobian) form the passive screw matrix ``J_P``. These functions
measure it for every set at once (batched over the sets): whether it has full column rank, its
smallest singular value, and the sign of ``det [J_P | W]`` with ``W`` the loop's reciprocal
(constraint) wrenches carried continuously along a path -- zero exactly where ``J_P`` loses rank,
so a change of sign between two closed points brackets a singularity of that set.
:mod:`overcon_cli.design.actuation` builds the actuation analysis on them.

>>> sets, passive = all_sets(4, 1)
>>> sets.ravel().tolist(), passive.tolist()
([1, 2, 3, 4], [[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]])
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from overcon_cli.kinematics.screws import RANK_TOL, centred, closure_and_jacobian

if TYPE_CHECKING:
    from overcon_cli.kinematics.se3 import Array

__all__ = [
    "SIGMA_TOL",
    "IArray",
    "PathMeasure",
    "all_sets",
    "full_rank",
    "measure_path",
    "singularity_dets",
    "smallest_sigmas",
    "wrenches",
]

IArray = NDArray[np.intp]
SIGMA_TOL = 1e-6
"""A scale-free smallest singular value below this counts as zero (a singularity)."""


def all_sets(n: int, m: int) -> tuple[IArray, IArray]:
    """Every set of ``m`` joints (1-based, increasing) and its passive joints (0-based)."""
    sets = np.array(list(itertools.combinations(range(1, n + 1), m)), dtype=np.intp).reshape(-1, m)
    held = np.zeros((len(sets), n), dtype=bool)
    held[np.arange(len(sets))[:, None], sets - 1] = True
    passive: IArray = np.nonzero(~held)[1].reshape(len(sets), n - m)
    return sets, passive


def _stack(J: Array, passive: IArray) -> Array:
    out: Array = np.transpose(J[:, passive], (1, 0, 2))  # (sets, 6, n - M)
    return out


def smallest_sigmas(J: Array, passive: IArray) -> Array:
    """Smallest singular value of every passive screw matrix, from its Gram matrix (good to
    about 1e-8, enough to rank the sets; the recommended set's is recomputed by SVD)."""
    mats = _stack(J, passive)
    lam = np.linalg.eigvalsh(np.transpose(mats, (0, 2, 1)) @ mats)[:, 0]
    out: Array = np.sqrt(np.maximum(lam, 0.0))
    return out


def full_rank(J: Array, passive: IArray) -> Array:
    """Mask of the sets whose passive screw matrix has full column rank."""
    s = np.linalg.svd(_stack(J, passive), compute_uv=False)
    out: Array = (s > RANK_TOL * np.maximum(1.0, s[:, :1])).sum(axis=1) == passive.shape[1]
    return out


def wrenches(J: Array, rank: int, prev: Array | None) -> Array:
    """A basis of the reciprocal wrenches (the left null space of ``J``), oriented like ``prev``."""
    u: Array = np.linalg.svd(J)[0][:, rank:].copy()
    if prev is not None and u.shape[1] and float(np.linalg.det(prev.T @ u)) < 0:
        u[:, 0] = -u[:, 0]
    return u


def singularity_dets(J: Array, passive: IArray, w: Array) -> Array:
    """``det [J_P | W]`` of every set: zero exactly where ``J_P`` loses rank (``W`` is orthogonal
    to every twist of the loop)."""
    pad = np.broadcast_to(w, (len(passive), *w.shape))
    out: Array = np.linalg.det(np.concatenate([_stack(J, passive), pad], axis=2))
    return out


@dataclass(frozen=True, eq=False)
class PathMeasure:
    """What one path shows (:func:`measure_path`): per set the smallest sigma, the sign changes
    of the singularity determinant and the near-zero points; the centred Jacobians."""

    low: Array
    flips: list[tuple[int, IArray, Array]]  # (point index, sets, fraction of the step)
    near: list[tuple[int, IArray]]  # (point index, sets)
    jacobians: Array  # (points, 6, n), centred


def measure_path(xis: Array, rank: int, path: Array, passive: IArray, tol: float = SIGMA_TOL) -> PathMeasure:
    """Measure every set at each closed point of one path from the witness (``th = 0``).

    Parameters
    ----------
    xis : (n, 6) array
        Scale-free joint twists at the witness (:func:`~overcon_cli.kinematics.screws.scaled_twists`).
    rank : int
        The loop's screw rank along the motion.
    path : (k, n) array
        Closed configurations in order (joint angles from the witness).
    passive : (sets, n - M) int array
        The passive joints of each set (:func:`all_sets`).
    tol : float
        A smallest singular value below this is a near-zero.

    Returns
    -------
    PathMeasure
        Per set the smallest sigma, the sign changes of :func:`singularity_dets` between
        consecutive points (with the fraction of the step where it is zero by linear
        interpolation) and the near-zero points; the centred Jacobian at each point.
    """
    J = closure_and_jacobian(xis, np.zeros(len(xis)))[1]
    w = wrenches(J, rank, None)
    d_prev = singularity_dets(J, passive, w)
    low = np.full(len(passive), np.inf)
    out = PathMeasure(low, [], [], np.empty((len(path), 6, len(xis))))
    for i, th in enumerate(path):
        J = closure_and_jacobian(xis, th)[1]
        w = wrenches(J, rank, w)
        d = singularity_dets(J, passive, w)
        out.jacobians[i] = centred(J)
        s = smallest_sigmas(out.jacobians[i], passive)
        np.minimum(low, s, out=low)
        changed = np.flatnonzero(np.sign(d) * np.sign(d_prev) < 0)
        if changed.size:
            out.flips.append((i, changed, d_prev[changed] / (d_prev[changed] - d[changed])))
        small = np.flatnonzero(s < tol)
        if small.size:
            out.near.append((i, small))
        d_prev = d
    return out
