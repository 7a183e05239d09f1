"""Numbers with a rounding-error bound, and trigonometric polynomials of degree 2 built on them.

:class:`Bounded` carries a first-order bound of the absolute error of a float through ``+``,
``-``, ``*`` and integer powers (running error analysis: every input uncertain by half an ulp,
every operation adding its own rounding), so that "this quantity is zero" can be decided against
the rounding of the data and of the arithmetic. :class:`TrigPoly` is
``c0 + c1 cos psi + s1 sin psi + c2 cos 2psi + s2 sin 2psi`` with such coefficients, and its
real roots. Nothing here knows about linkages.

>>> f = TrigPoly(Bounded(0.5, 0.0), Bounded(1.0, 0.0), Bounded(0.0, 0.0))   # 0.5 + cos psi
>>> [round(float(x), 6) for x in f.roots()]
[-2.094395, 2.094395]
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from overcon_cli.kinematics.se3 import wrap_pi

__all__ = [
    "IDENTITY_FACTOR",
    "Bounded",
    "FloatArray",
    "Num",
    "TrigPoly",
    "U",
    "bounded",
    "datum",
    "sin_cos",
]

FloatArray = NDArray[np.float64]
U: float = float(np.finfo(np.float64).eps) / 2.0  #: unit round-off of float64
IDENTITY_FACTOR: float = 64.0  #: a value is zero when ``|v| <= IDENTITY_FACTOR * e``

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
        b = bounded(o)
        s = self.v + b.v
        return Bounded(s, self.e + b.e + U * abs(s))

    __radd__ = __add__

    def __sub__(self, o: Num) -> Bounded:
        return self + (-bounded(o))

    def __rsub__(self, o: Num) -> Bounded:
        return bounded(o) + (-self)

    def __neg__(self) -> Bounded:
        return Bounded(-self.v, self.e)

    def __mul__(self, o: Num) -> Bounded:
        b = bounded(o)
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


def bounded(x: Num) -> Bounded:
    """``x`` itself if it is :class:`Bounded`, else ``Bounded(float(x), 0.0)`` (an exact constant)."""
    return x if isinstance(x, Bounded) else Bounded(float(x), 0.0)


def datum(x: float) -> Bounded:
    """An input value, uncertain by half an ulp.

    Examples
    --------
    >>> datum(2.0).e == 2.0 * U
    True
    """
    return Bounded(x, U * abs(x))


def sin_cos(a: float) -> tuple[Bounded, Bounded]:
    """Sine and cosine of the input angle ``a`` (radians, uncertain by half an ulp), with bounds.

    Examples
    --------
    >>> s, c = sin_cos(0.0)
    >>> s.v, c.v
    (0.0, 1.0)
    """
    s, c = math.sin(a), math.cos(a)
    da = U * abs(a)
    return Bounded(s, abs(c) * da + U * abs(s)), Bounded(c, abs(s) * da + U * abs(c))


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
