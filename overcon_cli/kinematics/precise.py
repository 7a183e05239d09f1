"""Numbers carried to 60 significant digits with a first-order bound of the rounding of the *data*.

:class:`Precise` is the high-precision twin of :class:`~overcon_cli.kinematics.numeric.Bounded`:
its value is a :class:`~decimal.Decimal` computed with :data:`PREC` digits (the arithmetic adds
about ``10**-60`` relative, nothing next to the data), and its bound ``e`` carries only the
uncertainty of the inputs through ``+``, ``-``, ``*`` and integer powers (first order, by the
triangle inequality). So "this quantity is zero" is decided against the rounding of
the numbers given, never against the rounding of the arithmetic that combined them.

>>> a = datum(Decimal("0.3"))
>>> b = a * 3 - Decimal("0.9")
>>> b.v, b.zero()
(Decimal('0.0'), True)
>>> s, c = sin_cos(math.pi)
>>> s.zero(), float(c.v)
(True, -1.0)
"""

from __future__ import annotations

import decimal
import math
from decimal import Decimal
from fractions import Fraction
from functools import cache, lru_cache

from overcon_cli.kinematics.numeric import IDENTITY_FACTOR, Bounded, U

__all__ = [
    "PREC",
    "Precise",
    "PreciseNum",
    "datum",
    "decimal_of",
    "exact",
    "pi",
    "precise",
    "sin_cos",
    "sqrt",
]

PREC = 60  #: significant digits of every value
_V = decimal.Context(
    prec=PREC, rounding=decimal.ROUND_HALF_EVEN, Emax=decimal.MAX_EMAX, Emin=decimal.MIN_EMIN
)


def decimal_of(x: Fraction | float | int | Decimal) -> Decimal:
    """``x`` as a Decimal of :data:`PREC` digits (exact for floats, ints and short decimals).

    Examples
    --------
    >>> decimal_of(Fraction(1, 3))
    Decimal('0.333333333333333333333333333333333333333333333333333333333333')
    """
    if isinstance(x, Fraction):
        return _V.divide(Decimal(x.numerator), Decimal(x.denominator))
    return _V.plus(Decimal(x))


class Precise:
    """A value ``v`` (60 digits) with a first-order bound ``e`` of the rounding of the data.

    Parameters
    ----------
    v : Decimal
        The value.
    e : float
        Bound of its absolute uncertainty due to the inputs (not the arithmetic), propagated with
        the float shadow ``f`` of the value (``float(v)`` to about 1e-16, which is all a bound needs).
    f : float, optional
        The float shadow (computed from ``v`` when omitted).
    """

    __slots__ = ("e", "f", "v")

    def __init__(self, v: Decimal, e: float, f: float | None = None) -> None:
        self.v, self.e = v, e
        self.f = float(v) if f is None else f

    def __repr__(self) -> str:
        return f"Precise(v={self.v!r}, e={self.e!r})"

    def __add__(self, o: PreciseNum) -> Precise:
        b = precise(o)
        return Precise(_V.add(self.v, b.v), self.e + b.e, self.f + b.f)

    __radd__ = __add__

    def __sub__(self, o: PreciseNum) -> Precise:
        b = precise(o)
        return Precise(_V.subtract(self.v, b.v), self.e + b.e, self.f - b.f)

    def __rsub__(self, o: PreciseNum) -> Precise:
        return precise(o) - self

    def __neg__(self) -> Precise:
        return Precise(-self.v, self.e, -self.f)

    def __mul__(self, o: PreciseNum) -> Precise:
        b = precise(o)
        e = abs(self.f) * b.e + abs(b.f) * self.e + self.e * b.e
        return Precise(_V.multiply(self.v, b.v), e * (1.0 + 4.0 * U), self.f * b.f)

    __rmul__ = __mul__

    def __pow__(self, k: int) -> Precise:
        if not isinstance(k, int) or k < 0:
            return NotImplemented
        out = Precise(Decimal(1), 0.0, 1.0)
        for _ in range(k):
            out = out * self
        return out

    def zero(self, factor: float = IDENTITY_FACTOR) -> bool:
        """True when ``|v| <= factor * e``: the value cannot be told from 0 given the data.

        Examples
        --------
        >>> Precise(Decimal("1e-17"), 1e-18).zero(), datum(Decimal(1)).zero()
        (True, False)
        """
        return abs(self.v) <= Decimal(factor * self.e)

    def margin(self) -> float:
        """``|v| / e``: how many data bounds away from 0 the value is (inf when ``e == 0 != v``).

        Examples
        --------
        >>> Precise(Decimal(2), 1.0).margin()
        2.0
        """
        if self.e == 0.0:
            return 0.0 if self.v == 0 else math.inf
        return abs(self.f) / self.e

    def bounded(self) -> Bounded:
        """This value as a float :class:`~overcon_cli.kinematics.numeric.Bounded` (its rounding to a
        float added to the bound).

        Examples
        --------
        >>> datum(Decimal("0.1")).bounded().v
        0.1
        """
        return Bounded(self.f, self.e + U * abs(self.f))


PreciseNum = Precise | Decimal | float | int


def precise(x: PreciseNum) -> Precise:
    """``x`` itself if :class:`Precise`, else an exact constant."""
    if isinstance(x, Precise):
        return x
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        return Precise(Decimal(x), 0.0, float(x))
    return Precise(decimal_of(x), 0.0)


def datum(x: PreciseNum) -> Precise:
    """An input value, uncertain by half an ulp of its float: ``Precise(x, u |x|)``."""
    v = x.v if isinstance(x, Precise) else decimal_of(x)
    f = float(v)
    return Precise(v, U * abs(f), f)


def exact(x: Fraction) -> Precise:
    """An exact rational as a value with no uncertainty (but its 60-digit rounding)."""
    return Precise(decimal_of(x), 0.0)


def sqrt(x: Fraction) -> Decimal:
    """The square root of a rational ``x >= 0``, 60 digits.

    Examples
    --------
    >>> sqrt(Fraction(9, 4))
    Decimal('1.5')
    """
    return _V.sqrt(decimal_of(x))


@cache
def pi() -> Decimal:
    """pi to :data:`PREC` + 20 digits (the recipe of the :mod:`decimal` documentation)."""
    ctx = decimal.Context(prec=PREC + 20)
    three = Decimal(3)
    lasts, t, s, n, na, d, da = Decimal(0), three, three, 1, 0, 0, 24
    while s != lasts:
        lasts = s
        n, na = n + na, na + 8
        d, da = d + da, da + 32
        t = ctx.divide(ctx.multiply(t, n), d)
        s = ctx.add(s, t)
    return s


def _sin_cos(x: Decimal) -> tuple[Decimal, Decimal]:
    ctx = decimal.Context(prec=PREC + 10)
    two_pi = ctx.multiply(2, pi())
    x = ctx.subtract(x, ctx.multiply(two_pi, ctx.to_integral_value(ctx.divide(x, two_pi))))
    x2 = ctx.multiply(x, x)
    s, c, term_s, term_c, i = x, Decimal(1), x, Decimal(1), 1
    while True:
        term_c = ctx.divide(ctx.multiply(-term_c, x2), (2 * i - 1) * (2 * i))
        term_s = ctx.divide(ctx.multiply(-term_s, x2), (2 * i) * (2 * i + 1))
        s2, c2 = ctx.add(s, term_s), ctx.add(c, term_c)
        if s2 == s and c2 == c:
            return _V.plus(s), _V.plus(c)
        s, c, i = s2, c2, i + 1


@lru_cache(maxsize=256)
def sin_cos(a: float) -> tuple[Precise, Precise]:
    """Sine and cosine of the angle ``a`` (radians, a datum uncertain by half an ulp), 60 digits.

    Parameters
    ----------
    a : float
        The angle, radians.

    Returns
    -------
    sin, cos : Precise
        Values of the float ``a`` exactly, bounds ``|cos a| u |a|`` and ``|sin a| u |a|`` (the
        same objects for the same ``a``: never change them).
    """
    s, c = _sin_cos(Decimal(a))
    sv, cv = Precise(s, 0.0), Precise(c, 0.0)
    da = U * abs(a)
    return Precise(s, abs(cv.f) * da, sv.f), Precise(c, abs(sv.f) * da, cv.f)
