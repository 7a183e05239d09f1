"""Small array functions of rigid-body kinematics: the one home of every such helper.

Units and cross products, angle wraps, rotations and homogeneous frames, quaternions, the
exponential of a revolute twist, and the two legs of a loop between two of its links. Everything
else in :mod:`overcon_cli.kinematics` (screws, continuation, constructions, the RRRS closure) and
the exporters above it are built on these.

>>> import numpy as np
>>> T = twist_exp(np.array([0.0, 0, 1, 0, 0, 0]), np.pi / 2)   # a quarter turn about z
>>> (T[:3, :3] @ [1.0, 0, 0]).round(12).tolist()
[0.0, 1.0, 0.0]
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "TWO_PI",
    "Array",
    "angle_gap",
    "apply_rigid",
    "cross",
    "frame_on_axis",
    "leg_links",
    "legs",
    "legs_from_ground",
    "line_frame",
    "link_poses",
    "model_size",
    "quat_from_matrix",
    "random_rigid",
    "rot_x",
    "rot_z",
    "skew",
    "translation",
    "twist_exp",
    "unit",
    "wrap_angle",
    "wrap_deg",
    "wrap_pi",
]

Array = NDArray[np.float64]
TWO_PI = 2.0 * math.pi


# ----------------------------------------------------------------------------- vectors


def unit(v: ArrayLike, *, check: bool = False) -> Array:
    """Normalise along the last axis.

    Parameters
    ----------
    v : array_like
        Vectors along the last axis.
    check : bool
        Raise :class:`ValueError` for a vector of (nearly) zero length instead of returning
        non-finite values.

    Returns
    -------
    array
        The unit vectors, same shape.

    Examples
    --------
    >>> unit(np.array([3.0, 4.0, 0.0])).tolist()
    [0.6, 0.8, 0.0]
    >>> unit([0.0, 0.0, 0.0], check=True)
    Traceback (most recent call last):
    ...
    ValueError: zero-length direction
    """
    a = np.asarray(v, dtype=float)
    n = np.linalg.norm(a, axis=-1, keepdims=True)
    if check and np.any(n < 1e-12):
        raise ValueError("zero-length direction")
    out: Array = a / n
    return out


def model_size(points: ArrayLike) -> float:
    """Characteristic size of a mechanism: the largest distance between two of its points.

    Falls back to 1 when all points coincide (a purely spherical loop).

    Examples
    --------
    >>> model_size([[0.0, 0, 0], [3, 4, 0], [1, 1, 0]]), model_size(np.zeros((3, 3)))
    (5.0, 1.0)
    """
    p = np.asarray(points, dtype=float).reshape(-1, 3)
    diff = p[:, None, :] - p[None, :, :]
    size = float(np.sqrt((diff**2).sum(-1)).max()) if len(p) > 1 else 0.0
    return size if size > 1e-9 else 1.0


def cross(a: Array, b: Array) -> Array:
    """Cross product of 3-vectors along the last axis (``np.cross`` without its axis handling).

    ``np.cross`` spends most of its time moving axes; the continuation calls this thousands of
    times per loop on arrays of a dozen rows, where the explicit components are several times
    faster.

    Parameters
    ----------
    a, b : (..., 3) arrays
        Vectors along the last axis; the leading shapes broadcast.

    Returns
    -------
    (..., 3) array
        ``a x b``.

    Examples
    --------
    >>> cross(np.array([1.0, 0, 0]), np.array([0.0, 1, 0])).tolist()
    [0.0, 0.0, 1.0]
    """
    a1, a2, a3 = a[..., 0], a[..., 1], a[..., 2]
    b1, b2, b3 = b[..., 0], b[..., 1], b[..., 2]
    out: Array = np.stack([a2 * b3 - a3 * b2, a3 * b1 - a1 * b3, a1 * b2 - a2 * b1], axis=-1)
    return out


def skew(w: ArrayLike) -> Array:
    """The 3 x 3 matrix ``[w]`` with ``[w] v = w x v``.

    Examples
    --------
    >>> skew([1.0, 2.0, 3.0]).tolist()
    [[0.0, -3.0, 2.0], [3.0, 0.0, -1.0], [-2.0, 1.0, 0.0]]
    """
    x, y, z = (float(c) for c in np.asarray(w, dtype=float))
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


# ----------------------------------------------------------------------------- angles


def wrap_pi(x: ArrayLike) -> Array:
    """Angles (rad) into ``(-pi, pi]``.

    Examples
    --------
    >>> wrap_pi([np.pi, -np.pi, 3 * np.pi / 2]).round(12).tolist()
    [3.14159265359, 3.14159265359, -1.570796326795]
    """
    y = np.mod(np.asarray(x, dtype=float) + math.pi, TWO_PI) - math.pi
    return np.asarray(np.where(y <= -math.pi, y + TWO_PI, y))


def wrap_angle(x: float) -> float:
    """One angle (rad) into ``(-pi, pi]``.

    Examples
    --------
    >>> wrap_angle(-np.pi), round(wrap_angle(7.0), 12)
    (3.141592653589793, 0.71681469282)
    """
    # wrap_pi's arithmetic on one float: Python's % is numpy's mod (fmod, then the divisor's sign)
    y = (float(x) + math.pi) % TWO_PI - math.pi
    return y + TWO_PI if y <= -math.pi else y


def wrap_deg(x: ArrayLike) -> Array:
    """Angles (degrees) into ``[-180, 180)``.

    Examples
    --------
    >>> wrap_deg([180.0, 190.0, -190.0]).tolist()
    [-180.0, -170.0, 170.0]
    """
    out: Array = (np.asarray(x, dtype=float) + 180.0) % 360.0 - 180.0
    return out


def angle_gap(a: ArrayLike) -> Array:
    """Size of each angle difference (rad) on the circle, in ``[0, pi]``.

    Examples
    --------
    >>> angle_gap([0.5, 2 * np.pi - 0.5]).round(12).tolist()
    [0.5, 0.5]
    """
    out: Array = np.abs(np.angle(np.exp(1j * np.asarray(a, dtype=float))))
    return out


# ----------------------------------------------------------------------------- rotations and frames


def rot_z(t: float) -> Array:
    """Homogeneous rotation by ``t`` (rad) about z.

    Examples
    --------
    >>> (rot_z(np.pi / 2) @ [1.0, 0, 0, 1]).round(12).tolist()
    [0.0, 1.0, 0.0, 1.0]
    """
    c, s = math.cos(t), math.sin(t)
    m = np.eye(4)
    m[:2, :2] = [[c, -s], [s, c]]
    return m


def rot_x(t: float) -> Array:
    """Homogeneous rotation by ``t`` (rad) about x.

    Examples
    --------
    >>> (rot_x(np.pi / 2) @ [0.0, 1, 0, 1]).round(12).tolist()
    [0.0, 0.0, 1.0, 1.0]
    """
    c, s = math.cos(t), math.sin(t)
    m = np.eye(4)
    m[1:3, 1:3] = [[c, -s], [s, c]]
    return m


def translation(x: float = 0.0, y: float = 0.0, z: float = 0.0) -> Array:
    """Homogeneous translation.

    Examples
    --------
    >>> translation(z=2.0)[:3, 3].tolist()
    [0.0, 0.0, 2.0]
    """
    m = np.eye(4)
    m[:3, 3] = x, y, z
    return m


def frame_on_axis(origin: Array, z: Array, toward: Array | None = None) -> Array:
    """Pose with the given origin and z axis, its x axis pointing as far as possible ``toward``.

    Without ``toward`` (or when it lies on the axis) x is perpendicular to z and to the
    coordinate axis least aligned with z.

    Parameters
    ----------
    origin, z : (3,) arrays
        Origin and z direction (any length).
    toward : (3,) array, optional
        A point the x axis should face.

    Returns
    -------
    (4, 4) array
        Homogeneous, right-handed frame.

    Examples
    --------
    >>> T = frame_on_axis(np.zeros(3), np.array([0.0, 0, 2]), np.array([0.0, 5, 1]))
    >>> T[:3, 0].round(12).tolist(), T[:3, 2].tolist()
    ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0])
    """
    z = z / np.linalg.norm(z)
    x = None
    if toward is not None:
        v = toward - origin
        v = v - np.dot(v, z) * z
        if np.linalg.norm(v) > 1e-9 * max(1.0, float(np.linalg.norm(toward - origin))):
            x = v / np.linalg.norm(v)
    if x is None:
        a = np.eye(3)[int(np.argmin(np.abs(z)))]
        x = np.cross(z, a)
        x /= np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, y, z, origin
    return T


def line_frame(p: Array, w: Array, hint: Array) -> Array:
    """A frame with origin ``p``, ``z`` along ``w`` and ``x`` along ``w x hint``.

    Parameters
    ----------
    p : (3,) array
        Origin.
    w : (3,) array
        Direction of ``z`` (any length).
    hint : (3,) array
        A direction not parallel to ``w``.

    Returns
    -------
    (4, 4) array
        Homogeneous, right-handed frame.

    Examples
    --------
    >>> m = line_frame(np.array([1.0, 2, 3]), np.array([0.0, 0, 2]), np.array([1.0, 0, 0]))
    >>> m[:3, 0].tolist(), m[:3, 3].tolist()
    ([0.0, 1.0, 0.0], [1.0, 2.0, 3.0])
    """
    z = unit(w)
    x = unit(np.cross(z, hint))
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = x, np.cross(z, x), z, p
    return m


def quat_from_matrix(R: Array) -> Array:
    """Unit quaternion ``(w, x, y, z)`` of a rotation matrix (Shepperd's method).

    Examples
    --------
    >>> quat_from_matrix(rot_z(np.pi / 2)[:3, :3]).round(12).tolist()
    [0.707106781187, 0.0, 0.0, 0.707106781187]
    """
    t = np.trace(R)
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = math.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k]) * 2
        q = [0.0] * 4
        q[0] = (R[k, j] - R[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (R[j, i] + R[i, j]) / s
        q[1 + k] = (R[k, i] + R[i, k]) / s
    qa = np.array(q)
    out: Array = qa / np.linalg.norm(qa)
    return out


def random_rigid(rng: np.random.Generator, scale: float = 1.0) -> Array:
    """A random rigid motion (homogeneous 4 x 4).

    Parameters
    ----------
    rng : numpy.random.Generator
        Source of the rotation and translation.
    scale : float
        The translation's coordinates are uniform in ``[-scale, scale]``.

    Returns
    -------
    (4, 4) array
        A proper rotation and a translation.

    Examples
    --------
    >>> m = random_rigid(np.random.default_rng(0))
    >>> bool(np.isclose(np.linalg.det(m[:3, :3]), 1.0))
    True
    """
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    m = np.eye(4)
    m[:3, :3] = q
    m[:3, 3] = rng.uniform(-scale, scale, 3)
    return m


def apply_rigid(m: Array, pts: Array, dirs: Array) -> tuple[Array, Array]:
    """Apply a rigid motion to axis lines.

    Parameters
    ----------
    m : (4, 4) array
        Homogeneous rigid motion.
    pts, dirs : (k, 3) arrays
        A point and a direction of each line.

    Returns
    -------
    points, dirs : (k, 3) arrays
        The moved points and turned directions.

    Examples
    --------
    >>> m = np.eye(4); m[:3, 3] = [1.0, 2.0, 3.0]
    >>> [x.tolist() for x in apply_rigid(m, np.zeros((1, 3)), np.array([[1.0, 0, 0]]))]
    [[[1.0, 2.0, 3.0]], [[1.0, 0.0, 0.0]]]
    """
    return pts @ m[:3, :3].T + m[:3, 3], dirs @ m[:3, :3].T


# ----------------------------------------------------------------------------- exponentials


def twist_exp(xi: Array, t: float) -> Array:
    """4 x 4 rigid motion of the unit revolute twist ``xi = (w, p x w)`` turned by ``t`` (rad).

    Rodrigues' formula for the rotation; the axis point nearest the origin stays fixed.

    Examples
    --------
    >>> xi = np.array([0.0, 0, 1, 0, -1, 0])          # the z axis through (1, 0, 0)
    >>> ((twist_exp(xi, np.pi) @ [0.0, 0, 0, 1]).round(12) + 0.0).tolist()
    [2.0, 0.0, 0.0, 1.0]
    """
    w, v = xi[:3], xi[3:]
    W = skew(w)
    R = np.eye(3) + math.sin(t) * W + (1.0 - math.cos(t)) * (W @ W)
    q = np.cross(w, v)  # the point of the axis nearest the origin
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, q - R @ q
    return T


def link_poses(xis: Array, th: Sequence[float] | Array) -> list[Array]:
    """Poses ``g_1 ... g_i`` (``i = 0 .. n``) of the product of exponentials of a serial chain.

    Entry ``i`` is the pose of link ``i`` relative to its reference configuration (entry 0 is the
    identity, the base); for a closed loop entry ``n`` is the identity again.

    Examples
    --------
    >>> xis = np.array([[0.0, 0, 1, 0, 0, 0], [0.0, 0, 1, 0, -1, 0]])
    >>> [(T[:3, 3].round(12) + 0.0).tolist() for T in link_poses(xis, [0.0, np.pi])]
    [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [2.0, 0.0, 0.0]]
    """
    poses = [np.eye(4)]
    for xi, t in zip(xis, th, strict=True):
        poses.append(poses[-1] @ twist_exp(xi, float(t)))
    return poses


# ----------------------------------------------------------------------------- legs


def legs(n: int, ee_link: int, ground_link: int) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """The joints of the two legs from the end-effector link to the ground link.

    Link ``k`` joins joints ``k`` and ``k + 1``.

    Parameters
    ----------
    n : int
        Number of joints of the loop.
    ee_link, ground_link : int
        The end-effector and the ground link.

    Returns
    -------
    tuple of tuple of int
        The joints from the end effector to the ground, forward and backward along the loop.

    Raises
    ------
    ValueError
        If the two links are the same or not links of the loop.

    Examples
    --------
    >>> legs(7, 1, 3)
    ((2, 3), (4, 5, 6, 7, 1))
    """
    if not (1 <= ee_link <= n and 1 <= ground_link <= n):
        raise ValueError(f"links must be in 1..{n}, got {ee_link} and {ground_link}")
    if ee_link == ground_link:
        raise ValueError("the ground link must differ from the end-effector link")
    leg1 = tuple((ee_link + k - 1) % n + 1 for k in range(1, (ground_link - ee_link) % n + 1))
    leg2 = tuple((ground_link + k) % n + 1 for k in range((ee_link - ground_link) % n))
    return leg1, leg2


def legs_from_ground(n: int, ground_link: int, ee_link: int) -> tuple[list[int], list[int]]:
    """The same two legs seen from the ground: each starts at its joint on the ground link.

    Leg 1 runs forward (joints ``g+1, ..., e``), leg 2 backward (``g, g-1, ..., e+1``); the first
    joint of each is a base-mounted joint.

    Examples
    --------
    >>> legs_from_ground(7, 7, 3)
    ([1, 2, 3], [7, 6, 5, 4])
    """
    to_ground, from_ground = legs(n, ee_link, ground_link)
    return list(from_ground), list(reversed(to_ground))


def leg_links(n: int, ground_link: int, ee_link: int) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """The links of each leg strictly between the ground and the end-effector link.

    Leg 1 runs forward from the ground (links ``g+1, ..., e-1``), leg 2 backward
    (``g-1, ..., e+1``), as in :func:`legs_from_ground`.

    Examples
    --------
    >>> leg_links(7, 7, 3)
    ((1, 2), (6, 5, 4))
    """
    fwd, bwd = legs_from_ground(n, ground_link, ee_link)
    return tuple(fwd[:-1]), tuple((j - 2) % n + 1 for j in bwd[:-1])
