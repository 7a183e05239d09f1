"""The frame-free dimensions of an RRRS linkage, formed exactly from the numbers as written.

A linkage file holds decimals; moving the frame origin along hinge 1 (adding the same amount to
``a13`` and ``zc``), turning the S centre about hinge 1 or scaling every length describes the same
linkage. What the closure depends on is frame-free: the lengths ``a24 .. a68``, the height
``h = zc - a13`` of the S centre, its distance ``R = sqrt(xc^2 + yc^2)`` from hinge 1 and the
twists. :func:`intrinsic` forms them as exact rationals from the decimal text of each number
(:attr:`~overcon_cli.model.rrrs.RRRSParams.source`, kept by the file reader) before anything is
rounded, so that ``h`` of a file shifted by 9e5 is ``h`` digit for digit; everything after
(:func:`Intrinsic.kinematic`, the 60-digit terms of the algebra) depends on these alone, divided
by the exact link scale. An exact shift or scaling therefore changes nothing at all, and a turn
about hinge 1 only the azimuth ``phi`` that the inputs alpha13 are reported in.

>>> from overcon_cli.model.rrrs import RRRSParams
>>> text = {"a13": "1000000.3", "zc": "1000000.77"}
>>> p = RRRSParams(1000000.3, 1, 0, 1.41, 0.6, 1.16, 0.7, 1.1, 1.42, 0.82, 1000000.77, source=text)
>>> intrinsic(p).h, float(Fraction(p.zc) - Fraction(p.a13))   # exact; the binary floats' difference
(Fraction(47, 100), 0.4699999999720603)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from decimal import Decimal
from fractions import Fraction
from functools import cached_property, lru_cache
from typing import TYPE_CHECKING

from overcon_cli.kinematics import precise as pr
from overcon_cli.model.rrrs import RRRSParams

if TYPE_CHECKING:
    from overcon_cli.kinematics.precise import Precise

__all__ = ["LINK_KEYS", "Intrinsic", "intrinsic"]

LINK_KEYS: tuple[str, ...] = ("a24", "a35", "a46", "a57", "a68")  #: the frame-free lengths


@dataclass(frozen=True, eq=False)
class Intrinsic:
    """The frame-free dimensions of a linkage, exact, and their values divided by the link scale.

    Parameters
    ----------
    links : dict of str to Fraction
        ``a24, a35, a46, a57, a68``.
    h : Fraction
        ``zc - a13``.
    R2 : Fraction
        ``xc**2 + yc**2``.
    a13, zc : Fraction
        The frame's own offsets (only the printed Table 2 rows refer to them).
    alpha24, alpha46 : float
        The twists, radians.
    L2 : Fraction
        The square of the link scale ``max(|a24|, .., |a68|, |h|, R)`` (1 when all vanish).
    phi : float
        Azimuth of the S centre about hinge 1, radians (0 when ``R = 0``).
    """

    links: dict[str, Fraction]
    h: Fraction
    R2: Fraction
    a13: Fraction
    zc: Fraction
    alpha24: float
    alpha46: float
    L2: Fraction
    phi: float

    @property
    def scale(self) -> float:
        """The link scale (a float)."""
        return float(pr.sqrt(self.L2))

    def unit(self, x: Fraction) -> Decimal:
        """``x / L`` (a length over the link scale), 60 digits; the same for every exact scaling."""
        r = pr.sqrt(x * x / self.L2)
        return -r if x < 0 else r

    def unit_R(self) -> Decimal:
        """``R / L``, 60 digits."""
        return pr.sqrt(self.R2 / self.L2)

    @cached_property
    def _values(self) -> dict[str, Decimal]:
        out = {k: self.unit(v) for k, v in self.links.items()}
        out.update(h=self.unit(self.h), R=self.unit_R(), a13=self.unit(self.a13), zc=self.unit(self.zc))
        return out

    def values(self) -> dict[str, Decimal]:
        """``a24 .. a68, h, R, a13, zc`` over the link scale, 60 digits."""
        return dict(self._values)

    def data(self, *, normalize_signs: bool = False) -> dict[str, Precise]:
        """The dimensions over the link scale as data uncertain by half an ulp each, with the twists'
        sines and cosines (names ``S24 C24 S46 C46``).

        Parameters
        ----------
        normalize_signs : bool, keyword-only
            Describe the linkage with ``a24, a46, a68 >= 0`` (reversing a link turns
            ``(a24, alpha24)`` into ``(-a24, -alpha24)``), as the family conditions expect.

        Returns
        -------
        dict of str to Precise
            ``a13 a24 a35 a46 a57 a68 zc h R S24 C24 S46 C46`` (a new dict; the values are shared
            between the calls: never change them).
        """
        return dict(self._signed_data if normalize_signs else self._data)

    @cached_property
    def _data(self) -> dict[str, Precise]:
        return self._make_data(normalize_signs=False)

    @cached_property
    def _signed_data(self) -> dict[str, Precise]:
        return self._make_data(normalize_signs=True)

    def _make_data(self, *, normalize_signs: bool) -> dict[str, Precise]:
        vals = self.values()
        al24, al46 = self.alpha24, self.alpha46
        if normalize_signs:
            if vals["a24"] < 0:
                vals["a24"], al24 = -vals["a24"], -al24
            if vals["a46"] < 0:
                vals["a46"], al46 = -vals["a46"], -al46
            vals["a68"] = abs(vals["a68"])
        out = {k: pr.datum(v) for k, v in vals.items()}
        out["S24"], out["C24"] = pr.sin_cos(al24)
        out["S46"], out["C46"] = pr.sin_cos(al46)
        return out

    def magnitude(self) -> float:
        """Sum of the frame-free dimensions over the link scale (``R`` twice: ``xc`` and ``yc``),
        the size the rounding floor of a residual refers to."""
        v = self.values()
        return float(sum(abs(v[k]) for k in LINK_KEYS) + abs(v["h"]) + 2 * v["R"])

    def kinematic(self, name: str = "", *, turned: bool = True) -> RRRSParams:
        """The linkage in the frame of its own: link scale 1, ``a13 = 0``, the S centre at azimuth
        :attr:`phi` (floats rounded once from the exact values), or at azimuth 0.

        Parameters
        ----------
        name : str
            Its name.
        turned : bool, keyword-only
            Put the S centre at its own azimuth (inputs are alpha13) or at azimuth 0 (inputs are
            ``psi = alpha13 - phi``, the same for every turn of the S centre).

        Returns
        -------
        RRRSParams
            ``(0, a24/L, .., a68/L, alpha24, alpha46, R/L cos phi, R/L sin phi, h/L)``.
        """
        v = {k: float(x) for k, x in self.values().items()}
        Rn = v["R"]
        phi = self.phi if turned else 0.0
        return RRRSParams(
            a13=0.0,
            a24=v["a24"],
            a35=v["a35"],
            a46=v["a46"],
            a57=v["a57"],
            a68=v["a68"],
            alpha24=self.alpha24,
            alpha46=self.alpha46,
            xc=Rn * math.cos(phi) if turned else Rn,
            yc=Rn * math.sin(phi) if turned else 0.0,
            zc=v["h"],
            name=name,
        )


def _azimuth(x: Fraction, y: Fraction) -> float:
    m = max(abs(x), abs(y))
    if m == 0:
        return 0.0
    return math.atan2(float(y / m), float(x / m))


def intrinsic(p: RRRSParams) -> Intrinsic:
    """The exact frame-free dimensions of ``p`` (from the decimal text of its numbers when known).

    The last few are kept (the same linkage is asked for by the closure, its families and its
    record); two linkages with the same floats but other decimal texts are told apart.

    Parameters
    ----------
    p : RRRSParams
        The linkage.

    Returns
    -------
    Intrinsic
        Its lengths, ``h``, ``R**2``, twists, link scale and azimuth.

    Examples
    --------
    >>> ip = intrinsic(RRRSParams(0, 3, 0, 0, 0, 0, 0, 0, 3, 4, 2))
    >>> ip.R2, ip.scale, round(ip.phi, 6)
    (Fraction(25, 1), 5.0, 0.927295)
    """
    return _intrinsic(p, tuple(sorted(p.source.items())))


@lru_cache(maxsize=16)
def _intrinsic(p: RRRSParams, source: tuple[tuple[str, str], ...]) -> Intrinsic:
    links = {k: p.exact(k) for k in LINK_KEYS}
    a13, zc, xc, yc = p.exact("a13"), p.exact("zc"), p.exact("xc"), p.exact("yc")
    h, R2 = zc - a13, xc * xc + yc * yc
    L2 = max([v * v for v in links.values()] + [h * h, R2])
    return Intrinsic(
        links=links,
        h=h,
        R2=R2,
        a13=a13,
        zc=zc,
        alpha24=p.alpha24,
        alpha46=p.alpha46,
        L2=L2 if L2 > 0 else Fraction(1),
        phi=_azimuth(xc, yc),
    )
