"""The overconstraint of the RRRS closure as trigonometric polynomials, decided against the data.

Eqs. (21)-(25) are evaluated from the exact frame-free dimensions of the linkage
(:mod:`~overcon_cli.kinematics.rrrs.intrinsic`) over the link scale, to 60 digits, with a
first-order bound of the rounding of those dimensions (half an ulp each) carried through every
operation (:class:`~overcon_cli.kinematics.precise.Precise`): "this coefficient is zero" means
"it is within ``IDENTITY_FACTOR`` times what rounding the dimensions can do to it", never
"within the rounding of the arithmetic", and depends on nothing a frame shift, a turn about
hinge 1 or a scaling can change. :func:`structure` says which closed form applies and which
polynomials decide closure.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache
from typing import TYPE_CHECKING, Literal

import numpy as np

from overcon_cli.kinematics import precise as pr
from overcon_cli.kinematics.numeric import Bounded, TrigPoly
from overcon_cli.kinematics.rrrs.intrinsic import Intrinsic, intrinsic
from overcon_cli.kinematics.rrrs.params import FloatArray, RRRSParams, U

if TYPE_CHECKING:
    from overcon_cli.kinematics.precise import Precise

#: the closed form that applies (see :class:`Structure`)
Case = Literal["generic", "a46=0", "S46=0", "a68=0", "coaxial-23"]

__all__ = [
    "Case",
    "Structure",
    "Terms",
    "coefficients",
    "overconstraint",
    "p_poly",
    "q_poly",
    "structure",
]

_ZERO = Bounded(0.0, 0.0)

# ------------------------------------------------------------------------------ terms of Eqs. (21)-(25)


@dataclass(frozen=True)
class Terms:
    """Inputs and intermediate quantities of Eqs. (21)-(25) over the link scale, with data bounds.

    Parameters
    ----------
    a24, a35, a46, a57, a68 : Precise
        Link lengths and offsets.
    h, R : Precise
        ``zc - a13`` and the distance of the S centre from hinge 1.
    S24, C24, S46, C46 : Precise
        Sines and cosines of the twists.
    r3, r4 : Precise
        The ``r3`` and ``r4`` of Eqs. (21)-(22).
    """

    a24: Precise
    a35: Precise
    a46: Precise
    a57: Precise
    a68: Precise
    h: Precise
    R: Precise
    S24: Precise
    C24: Precise
    S46: Precise
    C46: Precise
    r3: Precise
    r4: Precise

    @classmethod
    def of(cls, p: RRRSParams | Intrinsic) -> Terms:
        """The terms of a linkage, every frame-free dimension uncertain by half an ulp.

        Parameters
        ----------
        p : RRRSParams or Intrinsic
            The linkage (or its exact dimensions).

        Returns
        -------
        Terms
            The terms over the link scale, with their data bounds.

        Examples
        --------
        >>> float(Terms.of(RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)).h.v)
        0.5
        """
        d = (p if isinstance(p, Intrinsic) else intrinsic(p)).data()
        a24, a35, a46, a57, a68, h, R = (d[k] for k in ("a24", "a35", "a46", "a57", "a68", "h", "R"))
        S24, C24, S46, C46 = d["S24"], d["C24"], d["S46"], d["C46"]
        r3 = R * R + h * h + a24 * a24 + a35 * a35 - a46 * a46 - a57 * a57 - a68 * a68 - 2 * a35 * h * C24
        r4 = C24 * h - a57 * C46 - a35
        return cls(a24, a35, a46, a57, a68, h, R, S24, C24, S46, C46, r3, r4)

    @cached_property
    def abcde(self) -> dict[str, Precise]:
        """A..E of Eq. (24) over the link scale (formed once: the closure and the record both
        ask; never change them)."""
        return _abcde(self)


# ------------------------------------------------------------------------------ polynomials


def p_poly(t: Terms) -> TrigPoly:
    """P(psi) = r3 - 2 a35 S24 R sin psi - 2 a24 R cos psi  (2 a46 a68 C57 = P, Eq. 21)."""
    return TrigPoly(t.r3.bounded(), (-2 * t.a24 * t.R).bounded(), (-2 * t.a35 * t.S24 * t.R).bounded())


def q_poly(t: Terms) -> TrigPoly:
    """Q(psi) = r4 + S24 R sin psi  (a68 S46 S57 = Q, Eq. 22)."""
    return TrigPoly(t.r4.bounded(), _ZERO, (t.S24 * t.R).bounded())


def _abcde(t: Terms) -> dict[str, Precise]:
    s24s, s46s, a46s = t.S24 * t.S24, t.S46 * t.S46, t.a46 * t.a46
    A = 4 * a46s * s24s + 4 * t.a35 * t.a35 * s24s * s46s - 4 * t.a24 * t.a24 * s46s
    B = 8 * a46s * t.r4 * t.S24 - 4 * t.a35 * t.r3 * t.S24 * s46s
    C = -4 * t.a24 * t.r3 * s46s
    D = 8 * t.a24 * t.a35 * t.S24 * s46s
    E = (
        4 * a46s * t.r4 * t.r4
        + s46s * t.r3 * t.r3
        - 4 * a46s * t.a68 * t.a68 * s46s
        + 4 * t.a24 * t.a24 * t.R * t.R * s46s
    )
    return {"A": A, "B": B, "C": C, "D": D, "E": E}


def _f_poly(t: Terms) -> TrigPoly:
    """F(psi) of Eq. (24) with alpha = R sin psi, beta = R cos psi."""
    k = t.abcde
    R2 = t.R * t.R
    half = pr.precise(0.5)
    coefs = (k["E"] + half * k["A"] * R2, k["C"] * t.R, k["B"] * t.R, -half * k["A"] * R2, half * k["D"] * R2)
    return TrigPoly(*(c.bounded() for c in coefs))


def coefficients(p: RRRSParams) -> dict[str, float]:
    """Coefficients A..E of the overconstraint polynomial Eq. (24), re-derived from Eqs. (8), (10).

    ``A alpha^2 + B alpha + C beta + D alpha beta + E = 0`` with ``alpha = xc S13 - yc C13``,
    ``beta = xc C13 + yc S13``. Compared with the OCR copy, B and C carry a minus sign on their
    ``r3`` terms and Eq. (23) has ``S46^2`` (not ``S46``) on its second term. They are formed from
    the exact frame-free dimensions (a frame shift changes none of them) and rounded once; one
    beyond the float range is infinite.

    Parameters
    ----------
    p : RRRSParams
        The linkage.

    Returns
    -------
    dict
        ``{"A": ..., "B": ..., "C": ..., "D": ..., "E": ...}`` in units of length**4 (A: **2, B
        and C: **3).

    Examples
    --------
    >>> p = RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)
    >>> all(abs(v) < 1e-12 for v in coefficients(p).values())
    True
    """
    ip = intrinsic(p)
    L = pr.sqrt(ip.L2)
    dims = {"A": 2, "B": 3, "C": 3, "D": 2, "E": 4}
    return {k: float(v.v * L ** dims[k]) for k, v in structure(ip).terms.abcde.items()}


def overconstraint(p: RRRSParams, alpha13: FloatArray | float) -> FloatArray:
    """Left side of Eq. (24) at the inputs ``alpha13`` (radians), from :func:`coefficients`.

    Parameters
    ----------
    p : RRRSParams
        The linkage.
    alpha13 : ndarray or float
        Input angles, radians.

    Returns
    -------
    ndarray
        ``A alpha^2 + B alpha + C beta + D alpha beta + E``, same shape as ``alpha13``.

    Examples
    --------
    >>> p = RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)   # Bennett's spherical hybrid
    >>> float(np.max(np.abs(overconstraint(p, np.linspace(-3.0, 3.0, 7)))))
    0.0
    """
    k = coefficients(p)
    th = np.asarray(alpha13, dtype=float)
    al = p.xc * np.sin(th) - p.yc * np.cos(th)
    be = p.xc * np.cos(th) + p.yc * np.sin(th)
    return np.asarray(k["A"] * al**2 + k["B"] * al + k["C"] * be + k["D"] * al * be + k["E"])


# ------------------------------------------------------------------------------ structure of a linkage


@dataclass(frozen=True)
class Structure:
    """Which closed form applies, and the polynomials that decide closure.

    ``case`` is one of ``generic`` (one branch, F = 0), ``a46=0`` (P = 0, two branches of C57 where
    ``|Q| <= a68 |S46|``), ``S46=0`` (Q = 0, two branches of S57 where ``|P| <= 2 a46 a68``),
    ``a68=0`` and ``coaxial-23`` (P = Q = 0, alpha57 free).

    Parameters
    ----------
    case : Case
        The closed form, as above.
    terms : Terms
        The terms of the linkage over its link scale, with data bounds.
    conditions : tuple of TrigPoly
        Polynomials in ``psi = alpha13 - phi`` that must vanish for closure.
    inequality : (TrigPoly, Bounded) or None
        For two branches, ``(X, xmax)``: closure needs ``|X| <= |xmax|``.
    phi : float
        Azimuth of the S centre (0 when ``R = 0``), radians; the polynomials are in
        ``psi = alpha13 - phi``, so they are the same for every turn of the S centre.
    flags : tuple of str
        Degenerate placements found: ``coaxial-12``, ``R=0``.
    """

    case: Case
    terms: Terms
    conditions: tuple[TrigPoly, ...]
    inequality: tuple[TrigPoly, Bounded] | None
    phi: float
    flags: tuple[str, ...]

    @property
    def n_branches(self) -> int:
        """Number of closed-form branches of alpha57."""
        return 2 if self.inequality is not None else 1

    @property
    def identity(self) -> bool:
        """True when every closure condition holds for all alpha13 (within its error bound)."""
        return all(c.identically_zero() for c in self.conditions)

    @cached_property
    def conditioning(self) -> tuple[float, float]:
        """Rounding bounds of ``C57`` from Eq. (21) and of ``S57`` from Eq. (22) (scale-free): which
        of the two determines alpha57 better."""
        t = self.terms
        pp, qq = p_poly(t), q_poly(t)
        den_c, den_s = abs(2 * t.a46.f * t.a68.f), abs(t.a68.f * t.S46.f)
        err_c = (pp.c0.e + pp.c1.e + pp.s1.e) / den_c if den_c > 0 else float("inf")
        err_s = (qq.c0.e + qq.s1.e) / den_s if den_s > 0 else float("inf")
        return err_c, err_s

    @property
    def margin(self) -> float:
        """The largest ``|c| / err(c)`` over the coefficients of the closure conditions: at most
        ``IDENTITY_FACTOR`` for an identity (how deep inside the rounding band it lies).

        Examples
        --------
        >>> structure(RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)).margin < 64
        True
        """
        return max(
            (abs(c.v) / c.e if c.e > 0 else (0.0 if c.v == 0 else float("inf")))
            for f in self.conditions
            for c in f.coefs
        )


def structure(p: RRRSParams | Intrinsic) -> Structure:
    """Case analysis of a linkage (see :class:`Structure`), from its exact frame-free dimensions.

    Parameters
    ----------
    p : RRRSParams or Intrinsic
        The linkage (or its exact dimensions).

    Returns
    -------
    Structure
        The case, its closure polynomials (F of Eq. 24, or P, Q of Eqs. 21-22) over the link
        scale, and the inequality.

    Examples
    --------
    >>> st = structure(RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5))
    >>> st.case, st.n_branches, st.identity
    ('a46=0', 2, True)
    """
    ip = p if isinstance(p, Intrinsic) else intrinsic(p)
    return _structure(ip)


@lru_cache(maxsize=16)
def _structure(ip: Intrinsic) -> Structure:
    t = Terms.of(ip)
    tiny = 4.0 * U
    zero46, zero68 = abs(t.a46.f) <= tiny, abs(t.a68.f) <= tiny
    s46zero = t.S46.zero()
    flags = []
    if abs(t.a24.f) <= tiny and t.S24.zero():
        flags.append("coaxial-12")
    if tiny >= t.R.f:
        flags.append("R=0")
    P, Q = p_poly(t), q_poly(t)
    ineq: tuple[TrigPoly, Bounded] | None = None
    conds: tuple[TrigPoly, ...]
    case: Case
    if zero68:
        case, conds = "a68=0", (P, Q)
    elif zero46 and s46zero:
        case, conds = "coaxial-23", (P, Q)
    elif zero46:
        case, conds, ineq = "a46=0", (P,), (Q, (t.a68 * t.S46).bounded())
    elif s46zero:
        case, conds, ineq = "S46=0", (Q,), (P, (2 * t.a46 * t.a68).bounded())
    else:
        case, conds = "generic", (_f_poly(t),)
    return Structure(case, t, conds, ineq, ip.phi if t.R.f > tiny else 0.0, tuple(flags))
