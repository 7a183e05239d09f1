"""Joint screws of a single loop, their rank, and the product-of-exponentials closure.

A loop of n revolute joints is given by its n axis lines at one configuration: a point and a unit
direction each (link i is the rigid body between axes i and i+1). Its closure is the product of
exponentials ``exp(xi_1 theta_1) ... exp(xi_n theta_n) = I`` with joint twists
``xi_i = (w_i, p_i x w_i)``; the loop's instantaneous mobility is n minus the rank of the 6 x n
screw matrix.

>>> import numpy as np
>>> pts = np.zeros((3, 3)); dirs = np.eye(3)
>>> screw_rank(pts, dirs)
3
"""

from __future__ import annotations

import numpy as np

from overcon_cli.kinematics.se3 import Array, cross, model_size, unit

__all__ = [
    "RANK_TOL",
    "axes_centre",
    "centred",
    "closure_and_jacobian",
    "rank_and_kernel",
    "scaled_twists",
    "screw_rank",
    "twist_bracket",
    "twists",
]

RANK_TOL = 1e-8


def twists(pts: Array, dirs: Array) -> Array:
    """Joint twists ``(w, p x w)``, one row per joint.

    Parameters
    ----------
    pts : (n, 3) array
        A point of each axis.
    dirs : (n, 3) array
        The unit direction of each axis.

    Returns
    -------
    (n, 6) array
        Direction and moment of each axis.

    Examples
    --------
    >>> twists(np.array([[1.0, 0, 0]]), np.array([[0.0, 0, 1]])).tolist()
    [[0.0, 0.0, 1.0, 0.0, -1.0, 0.0]]
    """
    return np.hstack([dirs, cross(pts, dirs)])


def twist_bracket(a: Array, b: Array) -> Array:
    """The Lie bracket ``[a, b] = (wa x wb, wa x vb - wb x va)`` of twists ``(w, v)`` (last axis).

    The leading shapes broadcast, so ``twist_bracket(xis[:, None], xis[None])`` is every pair.

    Examples
    --------
    >>> x, y = np.array([1.0, 0, 0, 0, 0, 0]), np.array([0.0, 1, 0, 0, 0, 0])
    >>> twist_bracket(x, y).tolist()   # two rotations about the x and y axes: a rotation about z
    [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    """
    wa, va, wb, vb = a[..., :3], a[..., 3:], b[..., :3], b[..., 3:]
    return np.concatenate([cross(wa, wb), cross(wa, vb) - cross(wb, va)], axis=-1)


def screw_rank(pts: Array, dirs: Array) -> int:
    """Rank of a set of joint screws (dependent screws give a rank below their number).

    Parameters
    ----------
    pts : (n, 3) array
        A point of each axis.
    dirs : (n, 3) array
        The unit direction of each axis.

    Returns
    -------
    int
        Numerical rank of the twists (singular values above :data:`RANK_TOL`, relative); 0 for none.

    Examples
    --------
    >>> screw_rank(np.array([[0.0, 0, 0], [1, 0, 0]]), np.array([[0.0, 0, 1], [0, 0, 1]]))
    2
    """
    if len(pts) == 0:
        return 0
    s = np.linalg.svd(twists(pts, dirs), compute_uv=False)
    return int((s > RANK_TOL * max(1.0, float(s[0]))).sum())


def rank_and_kernel(J: Array) -> tuple[int, Array]:
    """Numerical rank of a Jacobian and an orthonormal basis of its kernel (columns).

    Parameters
    ----------
    J : (m, n) array
        The matrix.

    Returns
    -------
    rank : int
        Singular values above :data:`RANK_TOL` (relative to the largest, at least 1).
    kernel : (n, n - rank) array
        Orthonormal kernel basis, one vector per column.

    Examples
    --------
    >>> r, K = rank_and_kernel(np.array([[1.0, 0, 0], [0, 1, 0]]))
    >>> r, np.abs(K).ravel().tolist()
    (2, [0.0, 0.0, 1.0])
    """
    _, s, vt = np.linalg.svd(J)
    r = int((s > RANK_TOL * max(1.0, float(s[0]))).sum()) if s.size else 0
    return r, vt[r:].T


def closure_and_jacobian(xis: Array, th: Array) -> tuple[Array, Array]:
    """Closure error twist (rotation vector, translation) and the spatial Jacobian at ``th``.

    Column i of the Jacobian is ``Ad(g_1 ... g_{i-1}) xi_i``; ``g_i = exp(xi_i theta_i)`` by
    Rodrigues' formula. At ``th = 0`` the loop is closed and the Jacobian's columns are the twists.

    Parameters
    ----------
    xis : (n, 6) array
        Joint twists at the reference configuration.
    th : (n,) array
        Joint angles relative to the reference configuration.

    Returns
    -------
    error : (6,) array
        Rotation vector and translation of ``g_1 ... g_n`` (zero when the loop closes).
    J : (6, n) array
        Spatial Jacobian.

    Examples
    --------
    >>> pts = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> xis = twists(pts, np.tile([0.0, 0, 1], (4, 1)))
    >>> e, J = closure_and_jacobian(xis, np.zeros(4))
    >>> float(np.linalg.norm(e)), bool(np.allclose(J, xis.T))
    (0.0, True)
    """
    n = len(th)
    w, v = xis[:, :3], xis[:, 3:]
    W = np.zeros((n, 3, 3))
    W[:, 0, 1], W[:, 0, 2], W[:, 1, 2] = -w[:, 2], w[:, 1], -w[:, 0]
    W[:, 1, 0], W[:, 2, 0], W[:, 2, 1] = w[:, 2], -w[:, 1], w[:, 0]
    Ri = np.eye(3) + np.sin(th)[:, None, None] * W + (1 - np.cos(th))[:, None, None] * (W @ W)
    c = cross(w, v)
    pi = c - np.einsum("nij,nj->ni", Ri, c) + w * np.einsum("ni,ni->n", w, v)[:, None] * th[:, None]
    Rc = np.empty((n + 1, 3, 3))  # Rc[i], pc[i]: the product g_1 ... g_i (i joints)
    pc = np.empty((n + 1, 3))
    Rc[0], pc[0] = np.eye(3), 0.0
    for i in range(n):
        pc[i + 1] = Rc[i] @ pi[i] + pc[i]
        Rc[i + 1] = Rc[i] @ Ri[i]
    Rw = np.einsum("nij,nj->ni", Rc[:n], w)
    J = np.empty((6, n))
    J[:3] = Rw.T
    J[3:] = (cross(pc[:n], Rw) + np.einsum("nij,nj->ni", Rc[:n], v)).T
    R, p = Rc[n], pc[n]
    cth = min(1.0, max(-1.0, (R[0, 0] + R[1, 1] + R[2, 2] - 1) / 2))
    ang = float(np.arccos(cth))
    vee = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    rot = vee * (ang / np.sin(ang)) if ang > 1e-9 else vee
    return np.concatenate([rot, p]), J


# ----------------------------------------------------------------------------- scale-free screws


def scaled_twists(points: Array, dirs: Array) -> Array:
    """Joint twists with lengths in units of the loop's size (its largest point distance),
    about the centroid of its points: singular values of such screws do not depend on units.

    Examples
    --------
    >>> xis = scaled_twists(np.array([[0.0, 0, 0], [4, 0, 0]]), np.array([[0.0, 0, 1], [0, 0, 1]]))
    >>> (xis[:, 3:] + 0.0).tolist()
    [[0.0, 0.5, 0.0], [0.0, -0.5, 0.0]]
    """
    p = np.asarray(points, dtype=float)
    return twists((p - p.mean(axis=0)) / model_size(p), unit(np.asarray(dirs, dtype=float)))


def axes_centre(J: Array) -> Array:
    """The point nearest to all the axes of the unit twists ``J`` (columns ``(w, p x w)``), in
    the least-squares sense. It moves with the loop, so twists measured about it do not depend
    on which link is the ground.

    Examples
    --------
    >>> J = np.array([[0, 0, 1, 0, -1, 0], [1, 0, 0, 0, 0, -1.0]]).T   # z through (1,0,0), x through (0,1,0)
    >>> axes_centre(J).round(12).tolist()
    [1.0, 0.5, 0.0]
    """
    w, m = J[:3].T, J[3:].T
    p = cross(w, m)  # the point of each axis nearest the origin
    proj = np.eye(3)[None] - w[:, :, None] * w[:, None, :]
    out: Array = np.linalg.lstsq(proj.sum(axis=0), np.einsum("kij,kj->i", proj, p), rcond=None)[0]
    return out


def centred(J: Array) -> Array:
    """The twists ``J`` (columns) taken about :func:`axes_centre` instead of the origin.

    Examples
    --------
    >>> J = np.array([[0, 0, 1, 0, -1, 0], [1, 0, 0, 0, 0, -1.0]]).T
    >>> (centred(J)[3:].T.round(12) + 0.0).tolist()
    [[-0.5, 0.0, 0.0], [0.0, 0.0, -0.5]]
    """
    c = axes_centre(J)
    out: Array = J.copy()
    out[3:] = J[3:] - cross(np.broadcast_to(c, (J.shape[1], 3)), J[:3].T).T
    return out
