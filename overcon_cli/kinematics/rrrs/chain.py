"""Forward kinematics of the RRRS chain (Eqs. 7, 10) and its closed-form inverse (Eqs. 19-22)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from overcon_cli.kinematics.rrrs.algebra import Structure, structure
from overcon_cli.kinematics.rrrs.params import (
    AMBIGUOUS,
    GN_STEPS,
    RESIDUAL_FACTOR,
    FloatArray,
    RRRSParams,
    U,
    Vec,
)
from overcon_cli.kinematics.se3 import wrap_pi

if TYPE_CHECKING:
    from numpy.typing import NDArray

__all__ = [
    "Geo",
    "Trig",
    "branch_angles",
    "closure_residual",
    "geo",
    "hinge_axes",
    "perp_norm",
    "rot_u",
    "solve_points",
    "target",
    "unit_vectors",
    "w_vector",
]

# ------------------------------------------------------------------------------ kinematics

Trig = tuple[FloatArray, FloatArray]  #: ``(sin, cos)`` of an array of angles


@dataclass(frozen=True)
class Geo:
    """Sines and cosines of the twists, and the direction ``(fy, fz)`` of hinge 3 at alpha35 = 0.

    Parameters
    ----------
    s24, c24, s46, c46 : float
        ``sin``/``cos`` of alpha24 and alpha46.
    fy, fz : float
        ``-sin(alpha24 + alpha46)`` and ``cos(alpha24 + alpha46)``.
    """

    s24: float
    c24: float
    s46: float
    c46: float
    fy: float
    fz: float


def geo(p: RRRSParams) -> Geo:
    """The constant vectors of the link-1 frame of ``p`` (see :class:`Geo`).

    Examples
    --------
    >>> geo(RRRSParams(0, 1, 0, 0, 0, 0, math.pi / 2, 0, 1, 0, 0)).s24
    1.0
    """
    s24, c24, s46, c46 = math.sin(p.alpha24), math.cos(p.alpha24), math.sin(p.alpha46), math.cos(p.alpha46)
    return Geo(s24, c24, s46, c46, -(c24 * s46 + s24 * c46), c24 * c46 - s24 * s46)


def _dot(a: Vec, b: Vec) -> FloatArray:
    return np.asarray(a[0] * b[0] + a[1] * b[1] + a[2] * b[2])


def _cross(a: Vec, b: Vec) -> Vec:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def target(
    p: RRRSParams, g: Geo, th: FloatArray, trig: Trig | None = None
) -> tuple[Vec, FloatArray, FloatArray]:
    """The S centre seen from the foot of hinge 2 in the link-1 frame: ``T(alpha13)``, alpha, beta.

    Parameters
    ----------
    p : RRRSParams
        The linkage.
    g : Geo
        :func:`geo` of ``p``.
    th : ndarray
        Inputs alpha13, radians.
    trig : (ndarray, ndarray), optional
        ``(sin(th), cos(th))`` when already known (computed when omitted).

    Returns
    -------
    T : Vec
        ``(beta - a24, -alpha + a35 S24, h - a35 C24)``.
    alpha, beta : ndarray
        ``xc S13 - yc C13`` and ``xc C13 + yc S13``.
    """
    s, c = trig if trig is not None else (np.sin(th), np.cos(th))
    al = p.xc * s - p.yc * c
    be = p.xc * c + p.yc * s
    T = (be - p.a24, -al + p.a35 * g.s24, np.full_like(th, p.h - p.a35 * g.c24))
    return T, al, be


def w_vector(p: RRRSParams, g: Geo, c57: FloatArray, s57: FloatArray) -> tuple[Vec, Vec]:
    """W(alpha57) and dW/dalpha57 in the link-1 frame at alpha35 = 0.

    Parameters
    ----------
    p : RRRSParams
        The linkage.
    g : Geo
        :func:`geo` of ``p``.
    c57, s57 : ndarray
        Cosine and sine of alpha57.

    Returns
    -------
    W, dW : Vec
        The reach of the chain beyond hinge 2 and its derivative by alpha57.
    """
    dW = (-p.a68 * s57, p.a68 * g.fz * c57, -p.a68 * g.fy * c57)
    return _reach(p, g, c57, s57), dW


def _reach(p: RRRSParams, g: Geo, c57: FloatArray, s57: FloatArray) -> Vec:
    """W(alpha57) of :func:`w_vector` alone."""
    return (p.a46 + p.a68 * c57, p.a57 * g.fy + p.a68 * g.fz * s57, p.a57 * g.fz - p.a68 * g.fy * s57)


def rot_u(g: Geo, v: Vec, c: FloatArray, s: FloatArray) -> Vec:
    """Rotation of ``v`` about hinge 2, ``u = (0, -S24, C24)``, by the angle with cosine c, sine s.

    Parameters
    ----------
    g : Geo
        :func:`geo` of the linkage.
    v : Vec
        Vectors in the link-1 frame.
    c, s : ndarray
        Cosine and sine of the turn.

    Returns
    -------
    Vec
        The turned vectors.
    """
    uy, uz = -g.s24, g.c24
    ud = v[1] * uy + v[2] * uz
    ux_v = (uy * v[2] - uz * v[1], uz * v[0], -uy * v[0])
    k = ud * (1.0 - c)
    return (v[0] * c + ux_v[0] * s, v[1] * c + ux_v[1] * s + k * uy, v[2] * c + ux_v[2] * s + k * uz)


def _alpha35(g: Geo, W: Vec, T: Vec) -> FloatArray:
    """Eq. (19): the angle about u that turns the projection of W onto that of T."""
    uy, uz = -g.s24, g.c24
    wu, tu = W[1] * uy + W[2] * uz, T[1] * uy + T[2] * uz
    wp = (W[0], W[1] - wu * uy, W[2] - wu * uz)
    tp = (T[0], T[1] - tu * uy, T[2] - tu * uz)
    cr = _cross(wp, tp)
    return np.arctan2(cr[1] * uy + cr[2] * uz, _dot(wp, tp))


def perp_norm(g: Geo, v: Vec) -> FloatArray:
    """Length of the part of ``v`` perpendicular to hinge 2 (``u = (0, -S24, C24)``).

    Parameters
    ----------
    g : Geo
        :func:`geo` of the linkage.
    v : Vec
        Vectors in the link-1 frame.

    Returns
    -------
    ndarray
        ``|v - (u . v) u|``.
    """
    uy, uz = -g.s24, g.c24
    vu = v[1] * uy + v[2] * uz
    return np.sqrt(v[0] ** 2 + (v[1] - vu * uy) ** 2 + (v[2] - vu * uz) ** 2)


def _closed_form57(
    p: RRRSParams, st: Structure, g: Geo, labels: NDArray[np.int_], al: FloatArray, be: FloatArray
) -> list[FloatArray]:
    """alpha57 from Eqs. (21)-(22); ``labels`` picks the +root (0) or -root (1) where there are two.

    ``P`` and ``Q`` are evaluated from ``p``'s own floats (the case and the conditioning of the
    two equations come from ``st``, scale-free).
    """
    if st.case in ("a68=0", "coaxial-23"):
        return [np.zeros_like(al)]
    h = p.h
    r3 = p.R**2 + h * h + p.a24**2 + p.a35**2 - p.a46**2 - p.a57**2 - p.a68**2 - 2 * p.a35 * h * g.c24
    r4 = g.c24 * h - p.a57 * g.c46 - p.a35
    if st.case == "a46=0":
        s = np.clip((g.s24 * al + r4) / (p.a68 * g.s46), -1.0, 1.0)
        return [np.asarray(np.arctan2(s, np.where(labels == 0, 1.0, -1.0) * np.sqrt(1.0 - s * s)))]
    P = r3 - 2 * p.a35 * g.s24 * al - 2 * p.a24 * be
    if st.case == "S46=0":
        c = np.clip(P / (2 * p.a46 * p.a68), -1.0, 1.0)
        return [np.asarray(np.arctan2(np.where(labels == 0, 1.0, -1.0) * np.sqrt(1.0 - c * c), c))]
    c = P / (2 * p.a46 * p.a68)
    s = (g.s24 * al + r4) / (p.a68 * g.s46)
    err_c, err_s = st.conditioning
    if max(err_c, err_s) <= AMBIGUOUS:
        return [np.asarray(np.arctan2(s, c))]
    # one of Eqs. (21), (22) is ill-conditioned (a small link or twist): take the angle from the
    # other and try both signs of the square root; the caller keeps the better closure
    if err_c > err_s:
        r = np.sqrt(np.clip(1.0 - s * s, 0.0, None))
        return [np.asarray(np.arctan2(s, r)), np.asarray(np.arctan2(s, -r))]
    r = np.sqrt(np.clip(1.0 - c * c, 0.0, None))
    return [np.asarray(np.arctan2(r, c)), np.asarray(np.arctan2(-r, c))]


def _gauss_newton(
    p: RRRSParams, g: Geo, T: Vec, a35: FloatArray, a57: FloatArray, steps: int = GN_STEPS
) -> tuple[FloatArray, FloatArray]:
    """Gauss-Newton steps on Rot_u(a35) W(a57) = T (Eq. 8 in the link-1 frame), vectorised."""
    uy, uz = -g.s24, g.c24
    for _ in range(steps):
        c35, s35, c57, s57 = np.cos(a35), np.sin(a35), np.cos(a57), np.sin(a57)
        W, dW = w_vector(p, g, c57, s57)
        V = rot_u(g, W, c35, s35)
        r = (V[0] - T[0], V[1] - T[1], V[2] - T[2])
        J1 = (uy * V[2] - uz * V[1], uz * V[0], -uy * V[0])
        J2 = rot_u(g, dW, c35, s35)
        a, b, c = _dot(J1, J1), _dot(J1, J2), _dot(J2, J2)
        g1, g2 = _dot(J1, r), _dot(J2, r)
        mu = 1e-13 * (a + c) + 1e-300
        a, c = a + mu, c + mu
        det = a * c - b * b
        a35 = a35 - (c * g1 - b * g2) / det
        a57 = a57 - (a * g2 - b * g1) / det
    return wrap_pi(a35), wrap_pi(a57)


def unit_vectors(p: RRRSParams, alpha13: FloatArray, alpha35: FloatArray, alpha57: FloatArray) -> list[Vec]:
    """e3..e7 in the ground frame by the recurrent equation (Eq. 7), i.e. Eq. (10).

    Parameters
    ----------
    p : RRRSParams
        The linkage (only its twists are used).
    alpha13, alpha35, alpha57 : ndarray
        Hinge angles, radians (same shape).

    Returns
    -------
    list of Vec
        ``[e3, e4, e5, e6, e7]``, each a tuple of three arrays.

    Examples
    --------
    >>> p = RRRSParams(0, 1, 0, 0, 0, 0, math.pi / 2, 0, 1, 0, 0)
    >>> e3, e4, *_ = unit_vectors(p, np.zeros(1), np.zeros(1), np.zeros(1))
    >>> [round(float(c[0]), 12) for c in e3], [round(float(c[0]), 12) for c in e4]
    ([1.0, 0.0, 0.0], [0.0, -1.0, 0.0])
    """
    th = np.asarray(alpha13, dtype=float)
    a35, a57 = np.asarray(alpha35, dtype=float), np.asarray(alpha57, dtype=float)
    return _unit_vectors(p, (np.sin(th), np.cos(th)), (np.sin(a35), np.cos(a35)), (np.sin(a57), np.cos(a57)))


def _unit_vectors(p: RRRSParams, t13: Trig, t35: Trig, t57: Trig) -> list[Vec]:
    """:func:`unit_vectors` from the sines and cosines ``(s, c)`` of the three hinge angles."""
    s13, c13 = t13
    zero = np.zeros_like(s13)
    s24, c24, s46, c46 = math.sin(p.alpha24), math.cos(p.alpha24), math.sin(p.alpha46), math.cos(p.alpha46)
    e3: Vec = (c13, s13, zero)  # e1 turned about e2 = z (e2 x e1 = y)
    e4: Vec = (s13 * s24, -c13 * s24, np.full_like(s13, c24))  # (e3 x e2) S24 + e2 C24
    e = [e3, e4]
    for s, c in (t35, (s46, c46), t57):
        ei, ej = e[-2], e[-1]
        x = _cross(ej, ei)
        e.append((x[0] * s + ei[0] * c, x[1] * s + ei[1] * c, x[2] * s + ei[2] * c))
    return e


def closure_residual(
    p: RRRSParams, alpha13: FloatArray, alpha35: FloatArray, alpha57: FloatArray
) -> FloatArray:
    """``|a24 e3 + a35 e4 + a46 e5 + a57 e6 + a68 e7 - (xc, yc, zc - a13)| / scale`` (Eq. 8).

    Parameters
    ----------
    p : RRRSParams
        The linkage.
    alpha13, alpha35, alpha57 : ndarray
        Hinge angles, radians (same shape).

    Returns
    -------
    ndarray
        The closure residual relative to ``p.scale``, same shape as the angles.

    Examples
    --------
    >>> p = RRRSParams(0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0)
    >>> float(closure_residual(p, np.zeros(1), np.zeros(1), np.zeros(1))[0])
    0.0
    """
    return _residual(p, unit_vectors(p, alpha13, alpha35, alpha57), np.shape(alpha13))


def _residual(p: RRRSParams, e: list[Vec], shape: tuple[int, ...]) -> FloatArray:
    """:func:`closure_residual` from the unit vectors ``e3 .. e7``."""
    e3, e4, e5, e6, e7 = e
    rho = (p.xc, p.yc, p.h)
    sq = np.zeros(shape)
    for i in range(3):
        d = p.a24 * e3[i] + p.a35 * e4[i] + p.a46 * e5[i] + p.a57 * e6[i] + p.a68 * e7[i] - rho[i]
        sq = sq + d * d
    return np.asarray(np.sqrt(sq) / p.scale)


def branch_angles(
    p: RRRSParams, alpha13: FloatArray, branch: int | NDArray[np.int_] = 0, st: Structure | None = None
) -> tuple[FloatArray, FloatArray]:
    """Refined (alpha35, alpha57) at the inputs ``alpha13`` (radians).

    Closed form (Eqs. 19, 21, 22) followed by :data:`GN_STEPS` Gauss-Newton steps on Eq. (8).

    Parameters
    ----------
    p : RRRSParams
    alpha13 : ndarray
    branch : int or ndarray of int
        0 for the +root, 1 for the -root of the square root (where there are two), per sample.
    st : Structure, optional
        :func:`structure` of ``p`` (computed when omitted).

    Returns
    -------
    alpha35, alpha57 : ndarray
        Hinge angles, radians, wrapped into (-pi, pi], same shape as ``alpha13``.

    Examples
    --------
    >>> p = RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)   # Bennett's spherical hybrid
    >>> a35, a57 = branch_angles(p, np.array([0.3]))
    >>> float(closure_residual(p, np.array([0.3]), a35, a57)[0]) < 1e-12
    True
    """
    a35, a57, _ = solve_points(p, alpha13, branch, st)
    return a35, a57


def solve_points(
    p: RRRSParams,
    alpha13: FloatArray,
    branch: int | NDArray[np.int_] = 0,
    st: Structure | None = None,
    trig: Trig | None = None,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """(alpha35, alpha57, residual) at the inputs ``alpha13``: see :func:`branch_angles`.

    The closed form is kept where its residual of Eq. (8) (forward kinematics, Eq. 10) is at the
    rounding floor; elsewhere :data:`GN_STEPS` Gauss-Newton steps refine it (kept if better).
    The residual is relative to ``p.scale``.

    Parameters
    ----------
    p : RRRSParams
        The linkage.
    alpha13 : ndarray
        Input angles, radians (in order along alpha13 where two roots may be ambiguous).
    branch : int or ndarray of int
        0 for the +root, 1 for the -root of the square root (where there are two), per sample.
    st : Structure, optional
        :func:`structure` of ``p`` (computed when omitted).
    trig : (ndarray, ndarray), optional
        ``(sin(alpha13), cos(alpha13))`` when already known (the same samples serve every branch
        and every linkage).

    Returns
    -------
    alpha35, alpha57, residual : ndarray
        Hinge angles (radians) and the residual of Eq. (8), same shape as ``alpha13``.

    Examples
    --------
    >>> p = RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)
    >>> *_, res = solve_points(p, np.array([0.3, 1.0]), 1)
    >>> bool(res.max() < 1e-12)
    True
    """
    st = st or structure(p)
    g = geo(p)
    th = np.asarray(alpha13, dtype=float)
    labels = np.broadcast_to(np.asarray(branch, dtype=int), th.shape)
    t13 = trig if trig is not None else (np.sin(th), np.cos(th))
    T, al, be = target(p, g, th, t13)
    floor = RESIDUAL_FACTOR * U * p.magnitude / p.scale
    xs, rs = [], []
    for a57 in _closed_form57(p, st, g, labels, al, be):
        c57, s57 = np.cos(a57), np.sin(a57)
        a35 = _alpha35(g, _reach(p, g, c57, s57), T)
        res = _residual(p, _unit_vectors(p, t13, (np.sin(a35), np.cos(a35)), (s57, c57)), th.shape)
        bad = np.flatnonzero(res > floor)
        if bad.size:
            b35, b57 = _gauss_newton(p, g, (T[0][bad], T[1][bad], T[2][bad]), a35[bad], a57[bad])
            rb = closure_residual(p, th[bad], b35, b57)
            ok = rb < res[bad]
            idx = bad[ok]
            a35, a57, res = a35.copy(), a57.copy(), res.copy()
            a35[idx], a57[idx], res[idx] = b35[ok], b57[ok], rb[ok]
        xs.append((a35, a57))
        rs.append(res)
    if len(xs) == 1:
        return xs[0][0], xs[0][1], rs[0]
    return _select(xs, rs, floor)


def _select(
    xs: Sequence[tuple[FloatArray, FloatArray]], rs: Sequence[FloatArray], tol: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Per point, the candidate with the smaller residual; where several are at rounding level
    (``<= tol``: two solutions rounding cannot tell apart, near the crossing of two curves), the
    one continuing the previous point (the points are in order along alpha13)."""
    r = np.stack(rs)
    pick = np.argmin(r, axis=0)
    good = r <= tol
    amb = np.flatnonzero(good.sum(axis=0) > 1)
    if amb.size and amb.size < pick.size:
        a35 = np.stack([x[0] for x in xs])
        a57 = np.stack([x[1] for x in xs])
        n = pick.size
        start = int(np.flatnonzero(good.sum(axis=0) <= 1)[0])
        for j in range(1, n):
            i = (start + j) % n
            if good[:, i].sum() <= 1:
                continue
            prev = (i - 1) % n
            d = np.abs(wrap_pi(a35[:, i] - a35[pick[prev], prev])) + np.abs(
                wrap_pi(a57[:, i] - a57[pick[prev], prev])
            )
            d = np.where(good[:, i], d, np.inf)
            pick[i] = int(np.argmin(d))
    idx = np.arange(pick.size)
    return (
        np.asarray(np.stack([x[0] for x in xs])[pick, idx]),
        np.asarray(np.stack([x[1] for x in xs])[pick, idx]),
        np.asarray(r[pick, idx]),
    )


def hinge_axes(
    p: RRRSParams, a13: float, a35: float, a57: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Hinge points (3, 3), hinge directions (3, 3) and ball centre (3,) at the given angles (rad).

    The hinge points are the feet of the common normals (``a13 e2``, ``a13 e2 + a24 e3``,
    ``a13 e2 + a24 e3 + a35 e4 + a46 e5``), so the link segments between them are the links.
    """
    e3, e4, e5, e6, _ = (
        np.array([float(c[0]) for c in v])
        for v in unit_vectors(p, np.array([a13]), np.array([a35]), np.array([a57]))
    )
    e2 = np.array([0.0, 0.0, 1.0])
    h1 = p.a13 * e2
    h2 = h1 + p.a24 * e3
    h3 = h2 + p.a35 * e4 + p.a46 * e5
    hp = np.vstack([h1, h2, h3])
    hd = np.vstack([e2, e4, e6])
    return hp, hd, np.array([p.xc, p.yc, p.zc])
