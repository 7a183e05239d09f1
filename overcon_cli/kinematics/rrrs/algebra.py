"""The overconstraint of the RRRS closure as trigonometric polynomials with rounding bounds.

Eqs. (21)-(25) with a first-order error bound carried through every operation
(:class:`~overcon_cli.kinematics.numeric.Bounded`), so that "this coefficient is zero" is
decided against the rounding of the data and the arithmetic; :func:`structure` says which closed
form applies and which polynomials decide closure.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from overcon_cli.kinematics.numeric import Bounded, TrigPoly, datum, sin_cos
from overcon_cli.kinematics.rrrs.params import FloatArray, RRRSParams, U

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

# ------------------------------------------------------------------------------ terms of Eqs. (21)-(25)


@dataclass(frozen=True)
class Terms:
    """Inputs and intermediate quantities of Eqs. (21)-(25) with error bounds.

    Parameters
    ----------
    a24, a35, a46, a57, a68 : Bounded
        Link lengths and offsets.
    h, R : Bounded
        ``zc - a13`` and the distance of the S centre from hinge 1.
    S24, C24, S46, C46 : Bounded
        Sines and cosines of the twists.
    r3, r4 : Bounded
        The ``r3`` and ``r4`` of Eqs. (21)-(22).
    """

    a24: Bounded
    a35: Bounded
    a46: Bounded
    a57: Bounded
    a68: Bounded
    h: Bounded
    R: Bounded
    S24: Bounded
    C24: Bounded
    S46: Bounded
    C46: Bounded
    r3: Bounded
    r4: Bounded

    @classmethod
    def of(cls, p: RRRSParams) -> Terms:
        """Build the bounded terms of ``p``.

        Parameters
        ----------
        p : RRRSParams
            The linkage; every input is taken as uncertain by half an ulp.

        Returns
        -------
        Terms
            The terms with their error bounds.

        Examples
        --------
        >>> Terms.of(RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)).h.v
        0.5
        """
        a24, a35, a46, a57, a68 = (datum(v) for v in (p.a24, p.a35, p.a46, p.a57, p.a68))
        h = Bounded(p.h, U * (abs(p.zc) + abs(p.a13) + abs(p.h)))
        R = Bounded(p.R, 2.0 * U * p.R)
        S24, C24 = sin_cos(p.alpha24)
        S46, C46 = sin_cos(p.alpha46)
        r3 = R * R + h * h + a24 * a24 + a35 * a35 - a46 * a46 - a57 * a57 - a68 * a68 - 2 * a35 * h * C24
        r4 = C24 * h - a57 * C46 - a35
        return cls(a24, a35, a46, a57, a68, h, R, S24, C24, S46, C46, r3, r4)


# ------------------------------------------------------------------------------ polynomials


def p_poly(t: Terms) -> TrigPoly:
    """P(psi) = r3 - 2 a35 S24 R sin psi - 2 a24 R cos psi  (2 a46 a68 C57 = P, Eq. 21)."""
    return TrigPoly(t.r3, -2 * t.a24 * t.R, -2 * t.a35 * t.S24 * t.R)


def q_poly(t: Terms) -> TrigPoly:
    """Q(psi) = r4 + S24 R sin psi  (a68 S46 S57 = Q, Eq. 22)."""
    return TrigPoly(t.r4, Bounded(0.0, 0.0), t.S24 * t.R)


def _abcde(t: Terms) -> dict[str, Bounded]:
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
    k = _abcde(t)
    R2 = t.R * t.R
    return TrigPoly(
        k["E"] + 0.5 * k["A"] * R2, k["C"] * t.R, k["B"] * t.R, -0.5 * k["A"] * R2, 0.5 * k["D"] * R2
    )


def coefficients(p: RRRSParams) -> dict[str, float]:
    """Coefficients A..E of the overconstraint polynomial Eq. (24), re-derived from Eqs. (8), (10).

    ``A alpha^2 + B alpha + C beta + D alpha beta + E = 0`` with ``alpha = xc S13 - yc C13``,
    ``beta = xc C13 + yc S13``. Compared with the OCR copy, B and C carry a minus sign on their
    ``r3`` terms and Eq. (23) has ``S46^2`` (not ``S46``) on its second term.

    Parameters
    ----------
    p : RRRSParams
        The linkage.

    Returns
    -------
    dict
        ``{"A": ..., "B": ..., "C": ..., "D": ..., "E": ...}``.

    Examples
    --------
    >>> p = RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)
    >>> all(abs(v) < 1e-12 for v in coefficients(p).values())
    True
    """
    return {k: v.v for k, v in _abcde(Terms.of(p)).items()}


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
        The bounded terms of the linkage.
    conditions : tuple of TrigPoly
        Polynomials in ``psi = alpha13 - phi`` that must vanish for closure.
    inequality : (TrigPoly, Bounded) or None
        For two branches, ``(X, xmax)``: closure needs ``|X| <= |xmax|``.
    phi : float
        Azimuth of the S centre (0 when ``R = 0``), radians.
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


def structure(p: RRRSParams) -> Structure:
    """Case analysis of ``p`` (see :class:`Structure`).

    Parameters
    ----------
    p : RRRSParams
        The linkage.

    Returns
    -------
    Structure
        The case, its closure polynomials (F of Eq. 24, or P, Q of Eqs. 21-22) and inequality.

    Examples
    --------
    >>> st = structure(RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5))
    >>> st.case, st.n_branches, st.identity
    ('a46=0', 2, True)
    """
    t = Terms.of(p)
    tiny = 4.0 * U * p.scale
    zero46, zero68 = abs(p.a46) <= tiny, abs(p.a68) <= tiny
    s46zero = t.S46.zero()
    flags = []
    if abs(p.a24) <= tiny and t.S24.zero():
        flags.append("coaxial-12")
    if tiny >= p.R:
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
        case, conds, ineq = "a46=0", (P,), (Q, t.a68 * t.S46)
    elif s46zero:
        case, conds, ineq = "S46=0", (Q,), (P, 2 * t.a46 * t.a68)
    else:
        case, conds = "generic", (_f_poly(t),)
    return Structure(case, t, conds, ineq, p.phi if p.R > 0 else 0.0, tuple(flags))
