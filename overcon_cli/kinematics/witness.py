"""A cheap re-check of a stored witness: its screw rank, its closure to second order, its ee DoF.

A certificate (:func:`~overcon_cli.kinematics.certify.certify`) follows paths of the loop for a
radian or more; re-checking a certificate read back from disk must cost far less. At the witness
configuration (the axes as stored) three things are quick to recompute and together say what the
certificate claims there:

* the rank ``r`` of the joint twists, so the instantaneous mobility ``n - r``;
* the closure to second order: along a kernel direction ``k`` the loop's product of exponentials
  stays the identity to second order only if ``sum_{i<j} [xi_i, xi_j] k_i k_j`` lies in the span
  of the twists (else the loop is only infinitesimally mobile, "shaky"). The residual is the
  largest component of that quadratic form against the annihilating wrenches, on the geometry
  scaled to size 1 (0 within rounding for a loop that moves);
* the end-effector DoF relative to a ground link: the rank of the map from the loop's motion to
  the ee link's twist relative to the ground (as :func:`~overcon_cli.kinematics.certify.ee_dof_per_ground`
  at the witness), and whether each of the two legs has dependent screws.

>>> import numpy as np
>>> z = np.tile([0.0, 0, 1], (4, 1))
>>> w = check_witness(np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]), z, 1, [3])
>>> w.mobility, w.second_order < 1e-12, w.ee_dof
(1, True, {3: 1})
>>> check_witness(np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]), z).second_order > 0.1
True
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from overcon_cli.kinematics.screws import RANK_TOL, scaled_twists, twist_bracket
from overcon_cli.kinematics.se3 import Array, legs

__all__ = ["SECOND_ORDER_TOL", "WitnessCheck", "check_witness"]

SECOND_ORDER_TOL = 1e-8
"""Largest second-order closure residual of a loop that moves (geometry of size 1)."""


@dataclass(frozen=True)
class WitnessCheck:
    """What the witness shows at its own configuration.

    Parameters
    ----------
    mobility : int
        Instantaneous mobility ``n - rank`` of the joint twists.
    second_order : float
        Second-order closure residual along the kernel (see the module docstring).
    ee_dof : dict of int to int
        End-effector DoF relative to each ground link asked for.
    redundant : dict of int to (bool, bool)
        Per ground link, whether each leg's screws are dependent (the leg has a self-motion).
    """

    mobility: int
    second_order: float
    ee_dof: dict[int, int] = field(default_factory=dict)
    redundant: dict[int, tuple[bool, bool]] = field(default_factory=dict)


def _ranks(stack: Array) -> list[int]:
    """Numerical rank of each matrix of a stack (the tolerance of ``rank_and_kernel``)."""
    if stack.size == 0:
        return [0] * len(stack)
    s = np.linalg.svd(stack, compute_uv=False)
    top = np.maximum(1.0, s[:, :1])
    return [int(x) for x in (s > RANK_TOL * top).sum(axis=1)]


def _second_order(xis: Array, K: Array, annihilators: Array) -> float:
    if K.shape[1] == 0 or annihilators.shape[1] == 0:
        return 0.0
    B = twist_bracket(xis[:, None, :], xis[None, :, :]) @ annihilators  # (n, n, w)
    A = np.triu(np.moveaxis(B, -1, 0), 1)  # pairs i < j, one matrix per annihilating wrench
    Q = K.T @ (A + np.swapaxes(A, 1, 2)) @ K / 2
    return float(np.abs(Q).max())


def check_witness(
    points: Array, dirs: Array, ee_link: int | None = None, grounds: Sequence[int] = ()
) -> WitnessCheck:
    """Rank, second-order closure and ee DoF of a loop at its witness configuration.

    Everything is computed on the geometry moved to its centroid and scaled to size 1, so the
    numbers do not depend on the units or the placement of the witness.

    Parameters
    ----------
    points, dirs : (n, 3) arrays
        A point and a direction of each joint axis, in loop order.
    ee_link : int, optional
        The end-effector link (needed for ``grounds``).
    grounds : sequence of int
        Ground links whose ee DoF and leg redundancy to compute.

    Returns
    -------
    WitnessCheck
        The instantaneous mobility, the second-order residual, and per ground the ee DoF and
        whether each leg is redundant.
    """
    points = np.asarray(points, dtype=float)
    n = len(points)
    X = scaled_twists(points, dirs)
    u, s, vt = np.linalg.svd(X.T)  # at the witness the Jacobian's columns are the twists
    r = int((s > RANK_TOL * max(1.0, float(s[0]))).sum()) if s.size else 0
    K = vt[r:].T
    second = _second_order(X, K, u[:, r:])
    if ee_link is None or not grounds:
        return WitnessCheck(n - r, second)
    pairs = [legs(n, ee_link, g) for g in grounds]
    ee = _ranks(np.stack([X[i].T @ K[i] for i in (np.array(a) - 1 for a, _ in pairs)]))
    # each leg's twists, padded with zero columns to n (which keeps the rank)
    flat = [leg for pair in pairs for leg in pair]
    padded = np.zeros((len(flat), 6, n))
    for k, leg in enumerate(flat):
        padded[k, :, : len(leg)] = X[np.array(leg) - 1].T
    dep = [rank < len(leg) for rank, leg in zip(_ranks(padded), flat, strict=True)]
    red = {g: (dep[2 * k], dep[2 * k + 1]) for k, g in enumerate(grounds)}
    return WitnessCheck(n - r, second, dict(zip(grounds, ee, strict=True)), red)
