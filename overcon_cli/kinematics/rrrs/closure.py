"""RRRS loop closure of Section 3 (Fig. 2, Eqs. 7-26): mobile, idle, rigid or unassemblable.

Geometry
--------
Hinge 1 is the ground axis ``e2 = z`` (``e1 = x``); the unit vectors follow the recurrent equation
(Eq. 7) ``e_k = (e_j x e_i) sin(alpha_ik) + e_i cos(alpha_ik)`` and the loop closes when (Eq. 8)

    a13 e2 + a24 e3 + a35 e4 + a46 e5 + a57 e6 + a68 e7 = (xc, yc, zc).

Every ``e_k`` (k >= 3) is ``Rz(alpha13)`` applied to its value at ``alpha13 = 0``, and the distal
chain ``e5, e6, e7`` is turned by ``alpha35`` about the hinge-2 axis ``u = (0, -S24, C24)`` of
that frame. With ``h = zc - a13``, ``alpha = xc S13 - yc C13`` and ``beta = xc C13 + yc S13``
the closure in the frame of link 1 reads ``Rot_u(alpha35) W(alpha57) = T(alpha13)`` with

    W = (a46 + a68 C57, a57 fy + a68 fz S57, a57 fz - a68 fy S57),
    T = (beta - a24, -alpha + a35 S24, h - a35 C24),
    fy = -sin(alpha24 + alpha46), fz = cos(alpha24 + alpha46).

A rotation about ``u`` keeps ``u . W`` and ``|W|``, so the closure is equivalent to (Eqs. 21, 22)

    2 a46 a68 C57 = P := r3 - 2 a35 S24 alpha - 2 a24 beta,
    a68 S46 S57   = Q := S24 alpha + r4,
    r3 = R^2 + h^2 + a24^2 + a35^2 - a46^2 - a57^2 - a68^2 - 2 a35 h C24,
    r4 = C24 h - a57 C46 - a35,

plus alpha35 = the angle about ``u`` from the projection of ``W`` to that of ``T`` (Eq. 19).
Eliminating alpha57 (C57^2 + S57^2 = 1) gives the overconstraint (Eq. 23, with the square on S46
that the OCR copy lost) ``F = S46^2 P^2 + 4 a46^2 (Q^2 - a68^2 S46^2) = 0``, i.e. Eq. (24)
``A alpha^2 + B alpha + C beta + D alpha beta + E = 0`` with (signs of B and C as re-derived)

    A = 4 a46^2 S24^2 + 4 a35^2 S24^2 S46^2 - 4 a24^2 S46^2
    B = 8 a46^2 r4 S24 - 4 a35 r3 S24 S46^2
    C = -4 a24 r3 S46^2
    D = 8 a24 a35 S24 S46^2
    E = 4 a46^2 r4^2 + S46^2 r3^2 - 4 a46^2 a68^2 S46^2 + 4 a24^2 R^2 S46^2.

With ``psi = alpha13 - phi`` (``phi`` the azimuth of the S centre) F is a trigonometric polynomial
of degree 2 in psi. Where ``a46 S46 a68 != 0`` each alpha13 has at most one closure, so the
linkage closes on an interval exactly when F vanishes identically (and then at every alpha13),
and a rigid linkage closes at the (at most 4) roots of F. Where ``a46 = 0`` (or ``S46 = 0``) the
resultant degenerates to ``P = 0`` (``Q = 0``), a trigonometric polynomial of degree 1, and
alpha57 has two branches ``C57 = +-sqrt(1 - S57^2)`` (``S57 = +-sqrt(1 - C57^2)``), defined where
``|Q| <= a68 |S46|`` (``|P| <= 2 a46 a68``); the branches meet at the ends of those intervals.

Decision rule
-------------
0. *Frame-free data.* Everything below is computed from the exact frame-free dimensions of the
   file's numbers (:mod:`~overcon_cli.kinematics.rrrs.intrinsic`) over the link scale: an exact
   shift of ``a13`` and ``zc``, an exact scaling or a turn about hinge 1 changes nothing but the
   azimuth the inputs are reported in.
1. *Algebra.* The identity "closes on an interval" is decided on the trigonometric coefficients
   of the relevant polynomial (F, P or Q, and P and Q where alpha57 is free), computed to 60
   digits: a coefficient counts as zero when ``|c| <= IDENTITY_FACTOR * err(c)``, ``err`` a
   first-order bound of what rounding every frame-free dimension by half an ulp can do to it.
   A miss that changes the overconstraint by less than that is called mobile (the reason says
   how deep inside the band it is); that is the limit of what the numbers of a file can say.
2. *Certification by forward kinematics.* Every sample, and 62 fixed points inside every interval,
   gets the closed-form root, refined by :data:`GN_STEPS` Gauss-Newton steps on Eq. (8) wherever
   its residual is above the rounding floor (where Eq. 21 or 22 is ill-conditioned, both signs
   of the other are tried and the one that closes, or continues the previous point, is kept).
   An interval of motion is certified when the residual of Eq. (8), from the unit vectors of
   Eq. (7)/(10), is ``<= max(DEFAULT_TOL, 64 u M) * scale`` at its fixed points (``u`` the unit
   round-off, ``M`` the sum of the frame-free dimensions over the scale), so the verdict depends
   neither on ``samples`` nor on ``tol``; ``tol`` says which samples are reported closed.
   Isolated assemblies of a rigid linkage are the roots of the polynomial (with its extrema that
   vanish within the rounding band: tangential assemblies), refined by Gauss-Newton on the full
   3 x 3 system; roots a rounding band apart are one assembly. Two-branch closed forms swap
   labels at interior tangencies, so that every branch is an analytic curve, and the ends of the
   intervals are branch points where the motion passes from one branch to the other.
3. *Genuine motion.* A branch moves genuinely on an interval of alpha13 when alpha35 and alpha57
   both vary there (:mod:`~overcon_cli.kinematics.rrrs.branches`). A free hinge angle (S centre
   on the axis of hinge 3, coaxial hinges 2 and 3) counts as locked.
4. *How far from closing.* The closure gap (:mod:`~overcon_cli.kinematics.rrrs.gap`) is computed
   for every linkage.

>>> p = RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5, name="bennett-spherical")
>>> c = solve(p, samples=720)
>>> c.verdict, len(c.branches), c.full_rotation
('mobile', 2, False)
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from overcon_cli.kinematics.rrrs.algebra import structure
from overcon_cli.kinematics.rrrs.arcs import closure_set, sample_grid, sample_grid_trig
from overcon_cli.kinematics.rrrs.assemblies import assemblies, distinct_inputs
from overcon_cli.kinematics.rrrs.branches import trace_branch
from overcon_cli.kinematics.rrrs.gap import closure_gap
from overcon_cli.kinematics.rrrs.intrinsic import Intrinsic, intrinsic
from overcon_cli.kinematics.rrrs.params import DEFAULT_TOL, RESIDUAL_FACTOR, RRRSParams, U
from overcon_cli.kinematics.rrrs.result import Closure
from overcon_cli.kinematics.rrrs.verdict import decide
from overcon_cli.kinematics.se3 import wrap_angle

__all__ = ["rounding_floor", "sample_grid", "solve", "tolerance"]


def rounding_floor(ip: Intrinsic) -> float:
    """The rounding floor of a residual relative to the link scale: ``RESIDUAL_FACTOR * u * M``,
    ``M`` the sum of the frame-free dimensions over the scale (a frame shift changes nothing).

    Examples
    --------
    >>> from overcon_cli.kinematics.rrrs.intrinsic import intrinsic
    >>> rounding_floor(intrinsic(RRRSParams(1e9, 1, 0, 0, 0, 0, 0, 0, 1, 0, 1e9))) < 1e-13
    True
    """
    return RESIDUAL_FACTOR * U * ip.magnitude()


def tolerance(p: RRRSParams, tol: float) -> float:
    """The tolerance applied to the samples: ``max(tol, rounding_floor)``.

    Examples
    --------
    >>> tolerance(RRRSParams(0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0), 1e-9)
    1e-09
    """
    return max(tol, rounding_floor(intrinsic(p)))


def _check_arguments(samples: object, tol: object) -> None:
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 3:
        raise ValueError(f"samples must be an integer >= 3, got {samples!r}")
    if isinstance(tol, bool) or not isinstance(tol, (int, float)) or not math.isfinite(tol) or tol <= 0:
        raise ValueError(f"tol must be finite and > 0, got {tol!r}")


def solve(p: RRRSParams, samples: int = 3600, tol: float = DEFAULT_TOL) -> Closure:
    """Classify the loop closure of an RRRS linkage and follow every assembly branch.

    The verdict, families, intervals of motion and assemblies depend only on the exact frame-free
    dimensions of ``p`` (see :mod:`~overcon_cli.kinematics.rrrs.intrinsic`): an exact shift of
    ``a13`` and ``zc`` together or an exact scaling changes none of them, a turn of the S centre
    about hinge 1 turns the inputs alpha13 with it.

    Parameters
    ----------
    p : RRRSParams
        The linkage.
    samples : int
        Number of equally spaced alpha13 in (-180, 180] at which the branches are reported
        (the verdict does not depend on it).
    tol : float
        Certification tolerance of the *samples*: a sample of the motion counts as closed when its
        residual of Eq. (8) is at most ``max(tol, rounding floor)`` of the link scale. It never
        changes the verdict, which is certified at ``max(DEFAULT_TOL, rounding floor)``. Finite, > 0.

    Returns
    -------
    Closure
        The verdict with its reason, the branches over the samples, the isolated assemblies and
        the closure gap.

    Raises
    ------
    ValueError
        If ``samples < 3`` or ``tol`` is not finite and > 0.
    """
    _check_arguments(samples, tol)
    ip = intrinsic(p)
    st = structure(ip)
    st0 = replace(st, phi=0.0)  # the same polynomials; inputs psi = alpha13 - phi
    q = ip.kinematic(p.name)  # link scale 1, a13 = 0: what the floats are computed on
    q0 = ip.kinematic(p.name, turned=False)  # the same at azimuth 0: isolated closures and the gap
    theta, trig = sample_grid_trig(int(samples))
    floor = rounding_floor(ip)
    tol_used, cert_tol = max(float(tol), floor), max(DEFAULT_TOL, floor)
    cs = closure_set(st)
    traced = [trace_branch(q, st, cs, k, theta, tol_used, cert_tol, trig) for k in range(st.n_branches)]
    branches = tuple(b for b, _ in traced)
    moving = any(b.motion for b in branches)
    found = [] if moving else assemblies(q0, st0, closure_set(st0), cert_tol)
    asm_deg = tuple(
        sorted(
            (math.degrees(wrap_angle(a[0] + st.phi)), math.degrees(a[1]), math.degrees(a[2])) for a in found
        )
    )
    th_deg = distinct_inputs(sorted(a[0] for a in asm_deg))
    verdict, reason = decide(q0, st0, branches, theta - st.phi, found, th_deg)
    gap, gap_at = closure_gap(q0, st0)
    bp = tuple(math.degrees(x) for x in cs.branch_points) if moving and st.n_branches == 2 else ()
    return Closure(
        params=p,
        alpha13=theta,
        verdict=verdict,
        reason=reason,
        assembly_deg=th_deg,
        assemblies=asm_deg,
        branches=branches,
        branch_points_deg=bp,
        full_rotation=any(b.full_rotation for b in branches),
        tol=float(tol),
        tol_used=tol_used,
        case=st.case,
        identity=st.identity,
        closure_gap=gap,
        closure_gap_at_deg=math.degrees(wrap_angle(gap_at + st.phi)),
        notes=tuple(n for _, ns in traced for n in ns),
    )
