"""The overconstraint of the RRRS closure as trigonometric polynomials with rounding bounds.

Eqs. (21)-(25) with a first-order error bound carried through every operation, so that "this
coefficient is zero" is decided against the rounding of the data and the arithmetic
(:class:`Bounded`), and the closure set of alpha13 (arcs and isolated roots) is exact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from overcon_cli.kinematics.rrrs.params import (
    CERT_POINTS,
    IDENTITY_FACTOR,
    TWO_PI,
    BoolArray,
    FloatArray,
    RRRSParams,
    U,
)
from overcon_cli.kinematics.se3 import wrap_angle, wrap_pi

if TYPE_CHECKING:
    from numpy.typing import NDArray

__all__ = [
    "Arc",
    "Bounded",
    "ClosureSet",
    "Num",
    "Structure",
    "Terms",
    "TrigPoly",
    "coefficients",
    "overconstraint",
    "structure",
]

# ------------------------------------------------------------------------------ error-bounded scalars


@dataclass(frozen=True)
class Bounded:
    """A float ``v`` with a first-order absolute error bound ``e`` (running error analysis).

    Parameters
    ----------
    v : float
        The computed value.
    e : float
        Bound on its absolute error; ``+``, ``-``, ``*`` and ``**`` (by an int) carry it along.

    Examples
    --------
    >>> b = Bounded(1.0, 0.0) * 3 + 2
    >>> b.v, b.e > 0.0
    (5.0, True)
    """

    v: float
    e: float

    def __add__(self, o: Num) -> Bounded:
        b = _bd(o)
        s = self.v + b.v
        return Bounded(s, self.e + b.e + U * abs(s))

    __radd__ = __add__

    def __sub__(self, o: Num) -> Bounded:
        return self + (-_bd(o))

    def __rsub__(self, o: Num) -> Bounded:
        return _bd(o) + (-self)

    def __neg__(self) -> Bounded:
        return Bounded(-self.v, self.e)

    def __mul__(self, o: Num) -> Bounded:
        b = _bd(o)
        m = self.v * b.v
        return Bounded(m, abs(self.v) * b.e + abs(b.v) * self.e + self.e * b.e + U * abs(m))

    __rmul__ = __mul__

    def __pow__(self, k: int) -> Bounded:
        if not isinstance(k, int) or k < 0:
            return NotImplemented
        out = Bounded(1.0, 0.0)
        for _ in range(k):
            out = out * self
        return out

    def zero(self, factor: float = IDENTITY_FACTOR) -> bool:
        """True when the value cannot be told from 0 within ``factor`` times its error bound.

        Parameters
        ----------
        factor : float
            Multiple of the error bound that still counts as zero.

        Returns
        -------
        bool
            ``|v| <= factor * e``.

        Examples
        --------
        >>> Bounded(1e-17, 1e-18).zero(), Bounded(1.0, 0.0).zero()
        (True, False)
        """
        return abs(self.v) <= factor * self.e


Num = Bounded | float | int


def _bd(x: Num) -> Bounded:
    return x if isinstance(x, Bounded) else Bounded(float(x), 0.0)


def _datum(x: float) -> Bounded:
    """An input value, uncertain by half an ulp."""
    return Bounded(x, U * abs(x))


def _sin_cos(a: float) -> tuple[Bounded, Bounded]:
    s, c = math.sin(a), math.cos(a)
    da = U * abs(a)
    return Bounded(s, abs(c) * da + U * abs(s)), Bounded(c, abs(s) * da + U * abs(c))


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
        a24, a35, a46, a57, a68 = (_datum(v) for v in (p.a24, p.a35, p.a46, p.a57, p.a68))
        h = Bounded(p.h, U * (abs(p.zc) + abs(p.a13) + abs(p.h)))
        R = Bounded(p.R, 2.0 * U * p.R)
        S24, C24 = _sin_cos(p.alpha24)
        S46, C46 = _sin_cos(p.alpha46)
        r3 = R * R + h * h + a24 * a24 + a35 * a35 - a46 * a46 - a57 * a57 - a68 * a68 - 2 * a35 * h * C24
        r4 = C24 * h - a57 * C46 - a35
        return cls(a24, a35, a46, a57, a68, h, R, S24, C24, S46, C46, r3, r4)


# ------------------------------------------------------------------------------ trig polynomials


@dataclass(frozen=True)
class TrigPoly:
    """``c0 + c1 cos psi + s1 sin psi + c2 cos 2psi + s2 sin 2psi`` with error bounds.

    Parameters
    ----------
    c0, c1, s1, c2, s2 : Bounded
        The coefficients (``c2``, ``s2`` zero by default: degree 1).

    Examples
    --------
    >>> f = TrigPoly(Bounded(0.0, 0.0), Bounded(1.0, 0.0), Bounded(0.0, 0.0))   # cos psi
    >>> float(f(0.0)), f.roots().round(6).tolist()
    (1.0, [-1.570796, 1.570796])
    """

    c0: Bounded
    c1: Bounded
    s1: Bounded
    c2: Bounded = Bounded(0.0, 0.0)
    s2: Bounded = Bounded(0.0, 0.0)

    @property
    def coefs(self) -> tuple[Bounded, ...]:
        """The five coefficients in the order c0, c1, s1, c2, s2."""
        return (self.c0, self.c1, self.s1, self.c2, self.s2)

    def identically_zero(self, factor: float = IDENTITY_FACTOR) -> bool:
        """True when every coefficient vanishes within ``factor`` times its error bound.

        Parameters
        ----------
        factor : float
            Multiple of the error bound that still counts as zero.

        Returns
        -------
        bool
            Whether the polynomial is zero for every psi, within the rounding.
        """
        return all(c.zero(factor) for c in self.coefs)

    def __call__(self, psi: FloatArray | float) -> FloatArray:
        """Value of the polynomial (central values of the coefficients).

        Parameters
        ----------
        psi : ndarray or float
            Angles, radians.

        Returns
        -------
        ndarray
            The values, same shape as ``psi``.
        """
        x = np.asarray(psi, dtype=float)
        return np.asarray(
            self.c0.v
            + self.c1.v * np.cos(x)
            + self.s1.v * np.sin(x)
            + self.c2.v * np.cos(2 * x)
            + self.s2.v * np.sin(2 * x)
        )

    def derivative(self, psi: FloatArray | float) -> FloatArray:
        """d/dpsi of the polynomial.

        Parameters
        ----------
        psi : ndarray or float
            Angles, radians.

        Returns
        -------
        ndarray
            The derivative, same shape as ``psi``.
        """
        x = np.asarray(psi, dtype=float)
        return np.asarray(
            -self.c1.v * np.sin(x)
            + self.s1.v * np.cos(x)
            - 2 * self.c2.v * np.sin(2 * x)
            + 2 * self.s2.v * np.cos(2 * x)
        )

    def snapped(self, factor: float = IDENTITY_FACTOR) -> TrigPoly:
        """The polynomial with every coefficient that cannot be told from 0 set to 0.

        Parameters
        ----------
        factor : float
            Multiple of the error bound that still counts as zero.

        Returns
        -------
        TrigPoly
            The snapped polynomial; a zeroed coefficient keeps its error bound.

        Examples
        --------
        >>> f = TrigPoly(Bounded(1e-20, 1e-20), Bounded(1.0, 0.0), Bounded(0.0, 0.0))
        >>> f.snapped().c0
        Bounded(v=0.0, e=1e-20)
        """
        c = [Bounded(0.0, x.e) if x.zero(factor) else x for x in self.coefs]
        return TrigPoly(c[0], c[1], c[2], c[3], c[4])

    @property
    def error(self) -> float:
        """Bound on the rounding of a value: the sum of the coefficient bounds."""
        return float(sum(c.e for c in self.coefs))

    def roots(self) -> FloatArray:
        """Candidate real roots psi in (-pi, pi].

        Coefficients below their error bound are set to zero first; besides the roots proper, the
        extrema where the value is within ``IDENTITY_FACTOR`` times its bound count (a double root
        of an exact tangency may come out of the rounding as two close roots or none).

        Returns
        -------
        ndarray
            The candidates, sorted (a double root may appear twice).
        """
        f = self.snapped()
        band = IDENTITY_FACTOR * self.error
        if f.c2.v == 0.0 and f.s2.v == 0.0:
            cand = _roots_degree1(f.c0.v, f.c1.v, f.s1.v, band)
        else:
            cand = _roots_degree2(f)
        d = TrigPoly(
            Bounded(0.0, 0.0),
            Bounded(f.s1.v, 0.0),
            Bounded(-f.c1.v, 0.0),
            Bounded(2 * f.s2.v, 0.0),
            Bounded(-2 * f.c2.v, 0.0),
        )
        ext = _roots_degree2(d) if (d.c2.v or d.s2.v) else _roots_degree1(d.c0.v, d.c1.v, d.s1.v, 0.0)
        ext = ext[np.abs(f(ext)) <= band]
        return np.sort(wrap_pi(np.concatenate([cand, ext])))


def _roots_degree2(f: TrigPoly) -> FloatArray:
    coeffs = np.array(
        [
            (f.c2.v - 1j * f.s2.v) / 2,
            (f.c1.v - 1j * f.s1.v) / 2,
            f.c0.v,
            (f.c1.v + 1j * f.s1.v) / 2,
            (f.c2.v + 1j * f.s2.v) / 2,
        ]
    )
    z = np.roots(coeffs)
    z = z[np.abs(np.abs(z) - 1.0) <= 1e-3]
    psi = np.angle(z)
    for _ in range(4):  # Newton on the polynomial itself
        d = f.derivative(psi)
        ok = np.abs(d) > 1e-300
        psi = np.where(ok, psi - f(psi) / np.where(ok, d, 1.0), psi)
    return np.asarray(psi)


def _roots_degree1(c0: float, c1: float, s1: float, band: float) -> FloatArray:
    """Roots of c0 + c1 cos psi + s1 sin psi; a miss by <= band counts as a double root."""
    rho = math.hypot(c1, s1)
    if rho == 0.0:
        return np.zeros(0)
    g = math.atan2(s1, c1)
    if abs(c0) > rho + band:
        return np.zeros(0)
    if abs(c0) >= rho - band:  # tangency: the extremum
        return np.array([g + math.pi if c0 > 0 else g])
    a = math.acos(-c0 / rho)
    return np.array([g - a, g + a])


def _p_poly(t: Terms) -> TrigPoly:
    """P(psi) = r3 - 2 a35 S24 R sin psi - 2 a24 R cos psi  (2 a46 a68 C57 = P, Eq. 21)."""
    return TrigPoly(t.r3, -2 * t.a24 * t.R, -2 * t.a35 * t.S24 * t.R)


def _q_poly(t: Terms) -> TrigPoly:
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
    case : str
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

    case: str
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
    P, Q = _p_poly(t), _q_poly(t)
    ineq: tuple[TrigPoly, Bounded] | None = None
    conds: tuple[TrigPoly, ...]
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


# ------------------------------------------------------------------------------ arcs of alpha13


@dataclass(frozen=True)
class Arc:
    """An interval of alpha13: ``start`` in (-pi, pi], ``length`` in (0, 2 pi] (2 pi: full turn).

    Parameters
    ----------
    start : float
        First angle, radians.
    length : float
        Length, radians (0 for an isolated point).
    """

    start: float
    length: float

    @property
    def full(self) -> bool:
        """True for the whole circle."""
        return self.length >= TWO_PI

    def contains(self, theta: FloatArray, slack: float = 1e-12) -> BoolArray:
        """Membership of the angles ``theta``.

        Parameters
        ----------
        theta : ndarray
            Angles, radians.
        slack : float
            Tolerance at the end of the interval, radians.

        Returns
        -------
        ndarray of bool
            Same shape as ``theta``.

        Examples
        --------
        >>> Arc(0.0, math.pi / 2).contains(np.array([0.1, 2.0])).tolist()
        [True, False]
        """
        if self.full:
            return np.ones(np.shape(theta), dtype=bool)
        return np.asarray(np.mod(theta - self.start, TWO_PI) <= self.length + slack)

    def interior(self, n: int = CERT_POINTS) -> FloatArray:
        """``n`` points strictly inside (midpoints of ``n`` equal cells).

        Parameters
        ----------
        n : int
            Number of points.

        Returns
        -------
        ndarray
            The points, radians, wrapped into (-pi, pi].

        Examples
        --------
        >>> Arc(0.0, math.pi / 2).interior(2).round(6).tolist()
        [0.392699, 1.178097]
        """
        return wrap_pi(self.start + self.length * (np.arange(n) + 0.5) / n)

    def degrees(self) -> list[tuple[float, float]]:
        """As intervals of degrees within [-180, 180], split at 180.

        Returns
        -------
        list of (float, float)
            One interval, or two when the arc crosses 180 degrees.

        Examples
        --------
        >>> Arc(0.0, math.pi / 2).degrees()
        [(0.0, 90.0)]
        """
        if self.full:
            return [(-180.0, 180.0)]
        lo = math.degrees(self.start)
        hi = lo + math.degrees(self.length)
        if hi <= 180.0 + 1e-12:
            return [(lo, min(hi, 180.0))]
        return [(lo, 180.0), (-180.0, hi - 360.0)]


@dataclass(frozen=True)
class ClosureSet:
    """The algebraic closure set of alpha13 and the points where the two branches meet.

    ``folds`` are ends of arcs (the square root of Eq. 21/22 vanishes and the motion turns back on
    the other branch); ``tangencies`` are interior points where it vanishes to second order and
    the analytic continuation of a branch passes to the other label.

    Parameters
    ----------
    arcs : tuple of Arc
        The closure set.
    folds : tuple of float
        Ends of arcs where the branches meet, radians.
    tangencies : tuple of float
        Interior points where the branches touch, radians.
    """

    arcs: tuple[Arc, ...]
    folds: tuple[float, ...] = ()
    tangencies: tuple[float, ...] = ()

    @property
    def branch_points(self) -> tuple[float, ...]:
        """Folds and tangencies, radians, sorted."""
        return tuple(sorted(self.folds + self.tangencies))


def _arcs_within(X: TrigPoly, xmax: Bounded, phi: float) -> ClosureSet:
    """Arcs of alpha13 where ``|X(alpha13 - phi)| <= xmax`` (X of degree 1: x0 + rho cos(psi - g))."""
    x0, rho = X.c0.v, math.hypot(X.c1.v, X.s1.v)
    g = math.atan2(X.s1.v, X.c1.v) + phi
    m = abs(xmax.v)
    slack = IDENTITY_FACTOR * (X.c0.e + X.c1.e + X.s1.e + xmax.e)
    if rho <= slack:  # X constant
        return ClosureSet((Arc(-math.pi, TWO_PI),)) if abs(x0) <= m + slack else ClosureSet(())
    hi, lo = (m - x0) / rho, (-m - x0) / rho  # closure where lo <= cos(psi - g) <= hi
    tol = slack / rho
    if hi < -1.0 - tol or lo > 1.0 + tol:
        return ClosureSet(())
    if abs(hi + 1.0) <= tol:  # touches from outside: one point
        return ClosureSet((Arc(wrap_angle(g + math.pi), 0.0),))
    if abs(lo - 1.0) <= tol:
        return ClosureSet((Arc(wrap_angle(g), 0.0),))
    tang: list[float] = []
    if hi >= 1.0 - tol:
        a = 0.0
        tang += [g] if hi <= 1.0 + tol else []
    else:
        a = math.acos(hi)
    if lo <= -1.0 + tol:
        b = math.pi
        tang += [g + math.pi] if lo >= -1.0 - tol else []
    else:
        b = math.acos(lo)
    tangencies = tuple(wrap_angle(x) for x in tang)
    if a == 0.0 and b == math.pi:
        return ClosureSet((Arc(-math.pi, TWO_PI),), (), tangencies)
    arcs: tuple[Arc, ...]
    folds: tuple[float, ...]
    if a == 0.0:
        arcs, folds = (Arc(wrap_angle(g - b), 2 * b),), (g - b, g + b)
    elif b == math.pi:
        arcs, folds = (Arc(wrap_angle(g + a), TWO_PI - 2 * a),), (g + a, g - a)
    else:
        arcs = (Arc(wrap_angle(g + a), b - a), Arc(wrap_angle(g - b), b - a))
        folds = (g + a, g + b, g - a, g - b)
    return ClosureSet(arcs, tuple(sorted(wrap_angle(x) for x in folds)), tangencies)


def _labels(cs: ClosureSet, k: int, th: FloatArray) -> NDArray[np.int_]:
    """Closed-form label (0: +root, 1: -root) of branch ``k`` at ``th``: it swaps at tangencies."""
    if not cs.tangencies:
        return np.full(th.shape, k, dtype=int)
    parity = np.zeros(th.shape, dtype=int)
    for arc in cs.arcs:
        inside = arc.contains(th)
        off = np.mod(th - arc.start, TWO_PI)
        for t in cs.tangencies:
            t_off = math.fmod(t - arc.start + 2 * TWO_PI, TWO_PI)
            if arc.full or t_off <= arc.length:
                parity += (inside & (off > t_off)).astype(int)
    return np.asarray((k + parity) % 2)
