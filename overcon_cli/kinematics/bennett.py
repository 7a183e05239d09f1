"""Denavit-Hartenberg chains, the Bennett 4R linkage and mirror-symmetric axis triples.

DH convention: frame ``F_i`` has its origin at the foot, on axis ``i``, of the common normal of
axes ``i - 1`` and ``i``, its ``z`` along axis ``i`` and its ``x`` along that normal, and
``F_{i+1} = F_i Rz(theta_i) Tz(d_i) Tx(a_{i,i+1}) Rx(alpha_{i,i+1})``: ``a`` the common-normal
length, ``alpha`` the signed twist about it, ``d`` the offset along the axis, ``theta`` the joint
variable.

The Bennett 4R (``a12 = a34 = a``, ``a23 = a41 = b``, ``alpha12 = alpha34 = alpha``,
``alpha23 = alpha41 = beta``, ``a / sin(alpha) = b / sin(beta)``, every ``d = 0``) moves with one
degree of freedom, ``tan(theta1/2) tan(theta2/2) = sin((beta + alpha)/2) / sin((beta - alpha)/2)``,
``theta3 = -theta1``, ``theta4 = -theta2``; its four axes span a 3-system of screws.

>>> import numpy as np
>>> a, al, be = 1.0, 0.7, 1.9
>>> pts, dirs = bennett_axes(a, al, bennett_b(a, al, be), be, 0.8)
>>> from overcon_cli.kinematics.screws import screw_rank
>>> screw_rank(pts, dirs)
3
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from overcon_cli.kinematics.se3 import Array, rot_x, rot_z, translation, unit
from overcon_cli.model.errors import DomainError

__all__ = [
    "MIRROR",
    "bennett_axes",
    "bennett_b",
    "bennett_theta2",
    "dh_axes",
    "mirror_triple",
    "random_bennett",
]

MIRROR = np.diag([1.0, 1.0, -1.0])  # reflection in the plane z = 0


def dh_axes(
    a: Sequence[float],
    alpha: Sequence[float],
    d: Sequence[float],
    theta: Sequence[float],
    base: Array | None = None,
) -> tuple[Array, Array]:
    """Axes (frame origins and z directions) of the frames ``F_1 .. F_k`` of a DH chain.

    ``a[i]``, ``alpha[i]`` are the link after joint ``i + 1``; ``d[i]``, ``theta[i]`` its joint.

    Parameters
    ----------
    a, alpha : sequence of float
        Common-normal lengths and signed twists (radians) of the links.
    d, theta : sequence of float
        Offsets and joint angles (radians) of the joints; ``len(theta)`` sets the number of axes.
    base : (4, 4) array, optional
        The frame ``F_1`` (default: the identity).

    Returns
    -------
    points, dirs : (k, 3) arrays
        Origin and ``z`` direction of each frame ``F_1 .. F_k``.

    Examples
    --------
    >>> pts, dirs = dh_axes([1.0, 1.0], [0.0, np.pi / 2], [0.0, 0.5], [np.pi / 2, 0.0])
    >>> pts.round(12).tolist(), dirs.round(12).tolist()
    ([[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0]])
    """
    f = np.eye(4) if base is None else np.asarray(base, dtype=float)
    pts, dirs = [], []
    for i in range(len(theta)):
        pts.append(f[:3, 3].copy())
        dirs.append(f[:3, 2].copy())
        f = f @ rot_z(theta[i]) @ translation(z=d[i]) @ translation(x=a[i]) @ rot_x(alpha[i])
    return np.array(pts), np.array(dirs)


def bennett_theta2(alpha: float, beta: float, theta1: float) -> float:
    """Joint angle 2 of a Bennett 4R at joint angle 1.

    From ``tan(theta1/2) tan(theta2/2) = sin((beta + alpha)/2) / sin((beta - alpha)/2)``.

    Parameters
    ----------
    alpha, beta : float
        Twists of the links ``a`` and ``b``, radians.
    theta1 : float
        Joint angle 1, radians.

    Returns
    -------
    float
        Joint angle 2, radians, in (-2 pi, 2 pi].

    Examples
    --------
    >>> round(bennett_theta2(0.7, 1.9, 0.8), 6)
    2.655862
    """
    k = np.sin((beta + alpha) / 2.0) / np.sin((beta - alpha) / 2.0)
    return float(2.0 * np.arctan2(k, np.tan(theta1 / 2.0)))


def bennett_b(a: float, alpha: float, beta: float) -> float:
    """Second link length of a Bennett 4R: ``b = a sin(beta) / sin(alpha)``.

    Parameters
    ----------
    a : float
        First link length.
    alpha, beta : float
        Twists of the links ``a`` and ``b``, radians.

    Returns
    -------
    float
        The length ``b`` that meets the Bennett ratio.

    Examples
    --------
    >>> round(bennett_b(1.0, np.pi / 6, np.pi / 2), 12)
    2.0
    """
    return float(a * np.sin(beta) / np.sin(alpha))


def bennett_axes(
    a: float, alpha: float, b: float, beta: float, theta: float, base: Array | None = None
) -> tuple[Array, Array]:
    """The four axes of a Bennett 4R at joint angle ``theta`` (joint 1), a closed configuration.

    Parameters
    ----------
    a, b : float
        Link lengths (``a12 = a34 = a``, ``a23 = a41 = b``).
    alpha, beta : float
        Twists, radians (``alpha12 = alpha34 = alpha``, ``alpha23 = alpha41 = beta``).
    theta : float
        Joint angle 1, radians.
    base : (4, 4) array, optional
        The frame of joint 1 (default: the identity).

    Returns
    -------
    points, dirs : (4, 3) arrays
        A point and the direction of each axis, in loop order.

    Raises
    ------
    DomainError
        If the Bennett ratio ``a / sin(alpha) = b / sin(beta)`` does not hold.

    Examples
    --------
    >>> pts, dirs = bennett_axes(1.0, 0.7, bennett_b(1.0, 0.7, 1.9), 1.9, 0.8)
    >>> pts.shape, dirs[0].tolist()
    ((4, 3), [0.0, 0.0, 1.0])
    """
    if abs(a * np.sin(beta) - b * np.sin(alpha)) > 1e-9 * max(1.0, abs(a), abs(b)):
        raise DomainError("Bennett ratio a/sin(alpha) = b/sin(beta) violated")
    t2 = bennett_theta2(alpha, beta, theta)
    return dh_axes([a, b, a, b], [alpha, beta, alpha, beta], [0.0] * 4, [theta, t2, -theta, -t2], base)


def random_bennett(rng: np.random.Generator) -> tuple[float, float, float, float, float]:
    """Random non-degenerate Bennett dimensions and pose ``(a, alpha, b, beta, theta)``.

    Twists stay away from 0, pi and from folding (``alpha = beta``, ``alpha + beta = pi``); the
    joint angle away from the folded poses.

    Parameters
    ----------
    rng : numpy.random.Generator
        Source of the dimensions and the pose.

    Returns
    -------
    tuple of float
        ``(a, alpha, b, beta, theta)``, the arguments of :func:`bennett_axes`.
    """
    while True:
        alpha, beta = rng.uniform(0.35, np.pi - 0.35, 2)
        if abs(alpha - beta) > 0.3 and abs(alpha + beta - np.pi) > 0.3:
            break
    a = float(rng.uniform(0.6, 1.6))
    theta = float(rng.choice([-1.0, 1.0]) * rng.uniform(0.4, np.pi - 0.4))
    return a, float(alpha), bennett_b(a, alpha, beta), float(beta), theta


def mirror_triple(rng: np.random.Generator, alpha: float | None = None) -> tuple[Array, Array]:
    """Three axes symmetric in the plane ``z = 0``: axis 2 in it, axis 3 the mirror of axis 1.

    Intrinsically ``a12 = a23``, ``d2 = 0`` and ``alpha23 = -alpha12`` (signed DH twists);
    ``alpha = +-pi/2`` is the skew-perpendicular (T) triple.

    Parameters
    ----------
    rng : numpy.random.Generator
        Source of the free dimensions.
    alpha : float, optional
        The twist ``alpha12``, radians (default: random in [0.35, pi - 0.35]).

    Returns
    -------
    points, dirs : (3, 3) arrays
        A point and a unit direction of each axis, in order.
    """
    p2 = np.r_[rng.uniform(-1.0, 1.0, 2), 0.0]
    z2 = np.r_[unit(rng.normal(size=2)), 0.0]
    ang = rng.uniform(-np.pi, np.pi)
    e3 = np.array([0.0, 0.0, 1.0])
    nrm = np.cos(ang) * e3 + np.sin(ang) * np.cross(z2, e3)
    a = float(rng.uniform(0.6, 1.4))
    al = float(rng.uniform(0.35, np.pi - 0.35)) if alpha is None else alpha
    q = p2 + a * nrm
    w = np.cos(al) * z2 + np.sin(al) * np.cross(nrm, z2)
    return np.array([q, p2, MIRROR @ q]), np.array([w, z2, MIRROR @ w])
