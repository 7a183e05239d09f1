"""How far a linkage is from closing over its inputs: the closure gap.

At an input alpha13 the smallest residual of Eq. (8) over the other two hinge angles is the
distance by which the chain misses the S centre however hinges 2 and 3 are set. A turn about
hinge 2 keeps the component of the reach ``W(alpha57)`` along that hinge and its distance from
it, so minimising over alpha35 leaves the distance in the plane (along ``u``, across ``u``)
between the point of the S centre, ``(t_u, |t_perp|)``, and the curve
``(w_u(alpha57), |w_perp(alpha57)|)``; the minimum over alpha57 is found on a grid and refined by
Newton's method on the distance to the curve.

The *closure gap* is the largest of these smallest residuals over the inputs the linkage has to
run through (every alpha13 for one closed-form branch; where two branches exist, the arcs on
which they are real), in units of the link scale, with the input where it occurs. It is 0 (within
rounding) for a linkage that closes on all of them, and for one that does not it is the play
(joint clearance, or compliance) that would let it run through them: at every input the chain
can be set to within the gap of the S centre.

>>> from overcon_cli.kinematics.rrrs.algebra import structure
>>> p = RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)   # Bennett's spherical hybrid
>>> g, at = closure_gap(p, structure(p))
>>> g < 1e-13   # 0 within rounding: it closes on every input it has to run through
True
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from overcon_cli.kinematics.rrrs.arcs import Arc, arcs_within
from overcon_cli.kinematics.rrrs.chain import Geo, geo, perp_norm, target, w_vector
from overcon_cli.kinematics.rrrs.params import TWO_PI, FloatArray, RRRSParams, Vec
from overcon_cli.kinematics.se3 import wrap_angle, wrap_pi

if TYPE_CHECKING:
    from overcon_cli.kinematics.rrrs.algebra import Structure

__all__ = ["GAP_POINTS", "closure_gap", "gap_domain", "smallest_residual"]

GAP_POINTS = 120  #: inputs per turn at which the smallest residual is evaluated
_GRID57 = 16  #: alpha57 grid of the first guess
_STEPS = 6  #: Newton steps on the distance to the curve


def gap_domain(st: Structure) -> tuple[Arc, ...]:
    """The inputs a linkage has to run through: every alpha13, or, for two closed-form branches,
    the arcs where they are real (whether or not the linkage closes there)."""
    if st.inequality is not None:
        arcs = arcs_within(*st.inequality, st.phi).arcs
        if arcs:
            return arcs
    return (Arc(-math.pi, TWO_PI),)


def _in_plane(g: Geo, v: Vec) -> tuple[FloatArray, FloatArray]:
    """Component along hinge 2 and distance from it."""
    return np.asarray(v[1] * -g.s24 + v[2] * g.c24), perp_norm(g, v)


def smallest_residual(p: RRRSParams, alpha13: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The smallest residual of Eq. (8) over alpha35 and alpha57 at each input, and the alpha57.

    Parameters
    ----------
    p : RRRSParams
        The linkage.
    alpha13 : ndarray
        Inputs, radians.

    Returns
    -------
    residual : ndarray
        ``min |Eq. 8| / scale``, same shape as ``alpha13``.
    alpha57 : ndarray
        Where the minimum is, radians.

    Examples
    --------
    >>> p = RRRSParams(0, 1, 0, 0, 0, 0, 0, 0, 3.0, 0, 0)   # one link of length 1, the centre 3 away
    >>> [round(float(x), 12) for x in smallest_residual(p, np.array([0.0, math.pi / 2]))[0]]
    [0.666666666667, 1.054092553389]
    """
    g = geo(p)
    shape = np.shape(alpha13)
    th = np.asarray(alpha13, dtype=float).ravel()
    tu, tp = _in_plane(g, target(p, g, th)[0])
    grid = np.linspace(-math.pi, math.pi, _GRID57, endpoint=False)
    wu, wp = _in_plane(g, w_vector(p, g, np.cos(grid), np.sin(grid))[0])
    d2 = (wu[None, :] - tu[:, None]) ** 2 + (wp[None, :] - tp[:, None]) ** 2
    a57 = grid[np.argsort(d2, axis=1)[:, :2].T]  # from the two nearest grid points (2, n)
    for _ in range(_STEPS):
        a57 = _newton_step(p, g, a57, tu, tp)
    d = _distance(p, g, a57, tu, tp)
    k = np.argmin(d, axis=0)
    idx = np.arange(th.size)
    return d[k, idx].reshape(shape) / p.scale, wrap_pi(a57[k, idx]).reshape(shape)


def _distance(p: RRRSParams, g: Geo, a57: FloatArray, tu: FloatArray, tp: FloatArray) -> FloatArray:
    wu, wp = _in_plane(g, w_vector(p, g, np.cos(a57), np.sin(a57))[0])
    return np.asarray(np.hypot(wu - tu, wp - tp))


def _newton_step(p: RRRSParams, g: Geo, a57: FloatArray, tu: FloatArray, tp: FloatArray) -> FloatArray:
    """One safeguarded Newton step on the squared distance from ``(tu, tp)`` to the curve
    ``(w_u, |w_perp|)(alpha57)`` (Gauss-Newton where the curvature term makes it non-convex),
    at most 0.1 rad."""
    c, s = np.cos(a57), np.sin(a57)
    W, dW = w_vector(p, g, c, s)
    ddW = (-p.a68 * c, -p.a68 * g.fz * s, p.a68 * g.fy * s)
    uy, uz = -g.s24, g.c24

    def split(v: Vec) -> tuple[FloatArray, Vec]:
        vu = v[1] * uy + v[2] * uz
        return np.asarray(vu), (v[0], v[1] - vu * uy, v[2] - vu * uz)

    wu, perp = split(W)
    du, dperp = split(dW)
    ddu, ddperp = split(ddW)
    wp = np.sqrt(perp[0] ** 2 + perp[1] ** 2 + perp[2] ** 2)
    safe = np.where(wp > 0, wp, 1.0)
    pd = perp[0] * dperp[0] + perp[1] * dperp[1] + perp[2] * dperp[2]
    dp = np.where(wp > 0, pd / safe, 0.0)
    dd = (
        dperp[0] ** 2
        + dperp[1] ** 2
        + dperp[2] ** 2
        + perp[0] * ddperp[0]
        + perp[1] * ddperp[1]
        + perp[2] * ddperp[2]
    )
    ddp = np.where(wp > 0, dd / safe - pd * pd / safe**3, 0.0)
    eu, ep = wu - tu, wp - tp
    grad = eu * du + ep * dp
    gn = du * du + dp * dp
    hess = gn + eu * ddu + ep * ddp
    h = np.where(hess > 0, hess, gn)
    step = np.where(h > 0, -grad / np.where(h > 0, h, 1.0), 0.0)
    return np.asarray(a57 + np.clip(step, -0.1, 0.1))


def closure_gap(p: RRRSParams, st: Structure, points: int = GAP_POINTS) -> tuple[float, float]:
    """The closure gap of ``p`` and the input where it occurs (see the module docstring).

    Parameters
    ----------
    p : RRRSParams
        The linkage.
    st : Structure
        Its closed form (which inputs it has to run through).
    points : int
        Inputs per turn (the peak is refined between them by the parabola through three).

    Returns
    -------
    gap : float
        The largest over the inputs of the smallest residual of Eq. (8), relative to the link scale.
    alpha13 : float
        Where it occurs, radians.
    """
    th = np.concatenate([_points(arc, points) for arc in gap_domain(st)])
    res, _ = smallest_residual(p, th)
    i = int(np.argmax(res))
    best, at = float(res[i]), float(th[i])
    if 0 < i < th.size - 1 and th[i - 1] < th[i] < th[i + 1]:  # the peak of the parabola through 3
        y0, y1, y2 = float(res[i - 1]), best, float(res[i + 1])
        den = y0 - 2 * y1 + y2
        if den < 0:
            best = max(best, y1 - (y0 - y2) ** 2 / (8 * den))
            at = float(th[i] + 0.5 * (y0 - y2) / den * (th[i + 1] - th[i]))
    return best, wrap_angle(at)


def _points(arc: Arc, per_turn: int) -> FloatArray:
    """Midpoints of equal cells of the arc (the ends of a partial arc are folds, where the chain
    touches the S centre tangentially: closed, but a minimum rounding cannot locate well)."""
    n = max(8, math.ceil(per_turn * arc.length / TWO_PI))
    return np.asarray(arc.start + arc.length * (np.arange(n) + 0.5) / n)
