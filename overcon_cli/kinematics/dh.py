"""Closing a loop given by its Denavit-Hartenberg parameters: the joint angles that assemble it.

A loop of ``n`` revolute joints with link parameters ``a_i, alpha_i`` (link ``i`` from joint ``i``
to ``i + 1``) and joint offsets ``d_i`` assembles at the joint angles ``theta`` for which the
frame product ``F_1 Rz(theta_1) Tz(d_1) Tx(a_1) Rx(alpha_1) ... = F_1`` (the convention of
:func:`~overcon_cli.kinematics.bennett.dh_axes`). The angles are found by a damped Gauss-Newton
iteration from random starts; its Jacobian is exact: the derivative of the end frame by
``theta_i`` is the joint's spatial twist applied to it. A parameter set for which no start
converges is reported as not assembling (a numerical finding, with the smallest residual seen).

>>> import numpy as np
>>> a, al = [1.0, 1.0, 1.0, 1.0], [0.0] * 4   # a planar square: four unit links, parallel axes
>>> found = close_dh_loop(a, al, [0.0] * 4, np.random.default_rng(0), want=1)
>>> len(found.closures), found.residual < 1e-12
(1, True)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from overcon_cli.kinematics.se3 import Array, cross, rot_x, rot_z, translation, wrap_pi

__all__ = ["CLOSE_TOL", "DHClosure", "close_dh_loop", "dh_closure_error"]

CLOSE_TOL = 1e-12
"""Largest closure error (entries of ``F_end - I``, loop units) of an assembled loop."""


@dataclass(frozen=True)
class DHClosure:
    """The assemblies found for one DH parameter set.

    Attributes
    ----------
    closures : tuple of tuple of float
        Distinct joint-angle sets (radians, in (-pi, pi]) that close the loop.
    residual : float
        The smallest closure error reached (below :data:`CLOSE_TOL` when a closure was found).
    starts : int
        Random starts tried.
    """

    closures: tuple[tuple[float, ...], ...]
    residual: float
    starts: int


def _links(a: Sequence[float], alpha: Sequence[float], d: Sequence[float]) -> list[Array]:
    return [translation(z=d[i]) @ translation(x=a[i]) @ rot_x(alpha[i]) for i in range(len(a))]


def _walk(links: list[Array], theta: Array) -> tuple[Array, Array, Array]:
    """Axis points and directions at ``theta``, and the end frame."""
    f = np.eye(4)
    pts, dirs = np.empty((len(links), 3)), np.empty((len(links), 3))
    for i, link in enumerate(links):
        pts[i], dirs[i] = f[:3, 3], f[:3, 2]
        f = f @ rot_z(float(theta[i])) @ link
    return pts, dirs, f


def dh_closure_error(a: Sequence[float], alpha: Sequence[float], d: Sequence[float], theta: Array) -> Array:
    """``F_end - I`` (rotation rows, then translation) of the loop at ``theta``: 12 numbers.

    Parameters
    ----------
    a, alpha, d : sequence of float
        Link lengths, twists and joint offsets (one per joint).
    theta : (n,) array
        Joint angles.

    Returns
    -------
    (12,) array

    Examples
    --------
    >>> (dh_closure_error([1.0] * 4, [0.0] * 4, [0.0] * 4, np.full(4, np.pi / 2)).round(12) + 0.0).tolist()
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    """
    f = _walk(_links(a, alpha, d), np.asarray(theta, dtype=float))[2]
    return np.concatenate([(f[:3, :3] - np.eye(3)).ravel(), f[:3, 3]])


def _error_and_jacobian(links: list[Array], theta: Array) -> tuple[Array, Array]:
    pts, dirs, f = _walk(links, theta)
    rot, p = f[:3, :3], f[:3, 3]
    e = np.concatenate([(rot - np.eye(3)).ravel(), p])
    J = np.empty((12, len(theta)))
    # d(end frame)/d theta_i: the twist of axis i (through pts[i] along dirs[i]) applied to it
    J[:9] = cross(dirs[:, None, :], rot.T[None, :, :]).transpose(0, 2, 1).reshape(len(theta), 9).T
    J[9:] = cross(dirs, p[None, :] - pts).T
    return e, J


def _descend(links: list[Array], theta: Array, iters: int) -> tuple[Array, float]:
    e, J = _error_and_jacobian(links, theta)
    lam, eye = 1e-3, np.eye(len(theta))
    for _ in range(iters):
        if np.abs(e).max() < CLOSE_TOL:
            break
        step = np.linalg.solve(J.T @ J + lam * eye, J.T @ e)
        e2, J2 = _error_and_jacobian(links, theta - step)
        if e2 @ e2 < e @ e:
            theta, e, J, lam = theta - step, e2, J2, max(lam * 0.2, 1e-14)
        else:
            lam *= 8.0
            if lam > 1e6:
                break
    return theta, float(np.abs(e).max())


def close_dh_loop(
    a: Sequence[float],
    alpha: Sequence[float],
    d: Sequence[float],
    rng: np.random.Generator,
    want: int = 1,
    tries: int = 40,
    iters: int = 150,
) -> DHClosure:
    """Joint angles that assemble the loop, from random starts.

    Parameters
    ----------
    a, alpha, d : sequence of float
        Link lengths, twists (radians) and joint offsets, one per joint (link ``i`` after joint ``i``).
    rng : numpy.random.Generator
        Source of the starts.
    want : int
        Stop after this many distinct assemblies.
    tries : int
        Random starts at most.
    iters : int
        Iterations per start.

    Returns
    -------
    DHClosure
    """
    n = len(a)
    links = _links(a, alpha, d)
    found: list[Array] = []
    best = float("inf")
    k = 0
    for k in range(1, tries + 1):  # noqa: B007 - k counts the starts used
        theta, res = _descend(links, rng.uniform(-np.pi, np.pi, n), iters)
        best = min(best, res)
        if res >= CLOSE_TOL:
            continue
        theta = wrap_pi(theta)
        if all(np.abs(wrap_pi(theta - f)).max() > 1e-6 for f in found):
            found.append(theta)
            if len(found) >= want:
                break
    return DHClosure(tuple(tuple(float(x) for x in f) for f in found), best, k)
