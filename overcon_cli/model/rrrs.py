"""Dimensions of an RRRS linkage (Fig. 2, Eq. 8): a pure value object, and the names of its keys.

Hinge 1 is the ground axis z; ``a13, a35, a57`` are offsets along hinges 1, 2, 3, ``a24, a46,
a68`` the common normals, ``alpha24, alpha46`` the twists and ``(xc, yc, zc)`` the centre of the
spherical joint. The kinematics (:mod:`overcon_cli.kinematics.rrrs`) consumes it; the file reader
(:mod:`overcon_cli.data.params`) builds it.

>>> p = RRRSParams(0.3, 1.0, 0.0, 1.2, 0.5, 1.1, 40, 65, 1.0, 0.5, 0.8, unit="deg")
>>> p.shifted(2.0).scale == p.scale, round(p.h, 12), round(math.degrees(p.alpha24), 9)
(True, 0.5, 40.0)
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Mapping
from dataclasses import KW_ONLY, InitVar, dataclass, field, replace
from fractions import Fraction
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from overcon_cli.model.types import AngleUnit

__all__ = [
    "ANGLE_KEYS",
    "LENGTH_KEYS",
    "NONNEG_KEYS",
    "NUMERIC_KEYS",
    "POINT_KEYS",
    "SYMBOLS",
    "RRRSParams",
    "to_radians",
]

LENGTH_KEYS: tuple[str, ...] = ("a13", "a24", "a35", "a46", "a57", "a68")
ANGLE_KEYS: tuple[str, ...] = ("alpha24", "alpha46")
POINT_KEYS: tuple[str, ...] = ("xc", "yc", "zc")
NUMERIC_KEYS: tuple[str, ...] = LENGTH_KEYS + ANGLE_KEYS + POINT_KEYS
NONNEG_KEYS: tuple[str, ...] = ("a24", "a46", "a68")  #: link lengths (the offsets are signed)
#: names the family formulas of the catalog may use
SYMBOLS: tuple[str, ...] = (*LENGTH_KEYS, "zc", "h", "R", "S24", "C24", "S46", "C46")


def _rational(text: str) -> Fraction | None:
    """The number a YAML numeral stands for, exactly (``None`` if it is not one)."""
    try:
        return Fraction(text.strip())
    except (ValueError, ZeroDivisionError):
        pass
    try:
        return Fraction(int(text.strip(), 0))
    except ValueError:
        return None


def to_radians(x: float, unit: str, name: str = "unit") -> float:
    """``x`` (an angle in ``unit``) in radians.

    Parameters
    ----------
    x : float
        The angle.
    unit : {"deg", "rad"}
        Its unit.
    name : str
        The parameter named in the error.

    Returns
    -------
    float
        Radians.

    Raises
    ------
    ValueError
        If ``unit`` is neither ``deg`` nor ``rad``.

    Examples
    --------
    >>> to_radians(180, "deg") == math.pi, to_radians(1.0, "rad")
    (True, 1.0)
    """
    if unit == "deg":
        return math.radians(x)
    if unit == "rad":
        return float(x)
    raise ValueError(f"{name} must be 'deg' or 'rad', got {unit!r}")


@dataclass(frozen=True)
class RRRSParams:
    """Dimensions of an RRRS linkage (Fig. 2, Eq. 8).

    Parameters
    ----------
    a13, a35, a57 : float
        Offsets along hinges 1, 2, 3 (signed).
    a24, a46, a68 : float
        Link lengths (common normals hinge 1-2, hinge 2-3, hinge 3 to the S centre).
    alpha24, alpha46 : float
        Constant twists, in ``unit``; stored in radians.
    xc, yc, zc : float
        Centre of the spherical joint in the ground frame.
    name : str
        Free label.
    unit : {"rad", "deg"}, keyword-only
        Unit of ``alpha24`` and ``alpha46`` as given (default ``"rad"``, the stored unit, so that
        :func:`dataclasses.replace` keeps the twists).
    source : mapping of str to str, keyword-only
        The decimal text each length or coordinate was written with (the file reader keeps it):
        :meth:`exact` reads the number from it, so ``zc - a13`` is exact digit for digit. A text
        that does not round to the stored float (a value replaced since) is ignored, and a number
        without one is the decimal its ``repr`` writes.

    Raises
    ------
    ValueError
        If a value is not a finite number, or ``unit`` is unknown.
    """

    a13: float
    a24: float
    a35: float
    a46: float
    a57: float
    a68: float
    alpha24: float
    alpha46: float
    xc: float
    yc: float
    zc: float
    name: str = ""
    _: KW_ONLY
    unit: InitVar[AngleUnit] = "rad"
    source: Mapping[str, str] = field(default_factory=dict, repr=False, compare=False, hash=False)

    def __post_init__(self, unit: AngleUnit) -> None:
        for key in NUMERIC_KEYS:
            v = getattr(self, key)
            if isinstance(v, bool) or not isinstance(v, numbers.Real):
                raise ValueError(f"{key}: must be a number, got {v!r}")
            x = float(v)
            if not math.isfinite(x):
                raise ValueError(f"{key}: must be finite, got {x}")
            object.__setattr__(self, key, to_radians(x, unit) if key in ANGLE_KEYS else x)

    def exact(self, key: str) -> Fraction:
        """The exact value of a length or coordinate: its decimal text if known, else the shortest
        decimal of the float (its ``repr``: what a file written from it holds).

        Parameters
        ----------
        key : str
            One of :data:`LENGTH_KEYS` or :data:`POINT_KEYS`.

        Returns
        -------
        Fraction
            The number the text says when the text rounds to the stored float, else the number
            ``repr`` of the float says.

        Examples
        --------
        >>> p = RRRSParams(0.1, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0.7, source={"a13": "0.1000000000000000000001"})
        >>> p.exact("a13"), p.exact("zc")
        (Fraction(1000000000000000000001, 10000000000000000000000), Fraction(7, 10))
        """
        value = float(getattr(self, key))
        text = self.source.get(key)
        if text is not None:
            q = _rational(text)
            if q is not None and float(q) == value:
                return q
        return Fraction(repr(value))

    @property
    def h(self) -> float:
        """Height of the S centre above the foot of link a24 on hinge 1: ``zc - a13``."""
        return self.zc - self.a13

    @property
    def R(self) -> float:
        """Distance of the S centre from the axis of hinge 1: ``hypot(xc, yc)``."""
        return math.hypot(self.xc, self.yc)

    @property
    def phi(self) -> float:
        """Azimuth of the S centre about hinge 1, radians."""
        return math.atan2(self.yc, self.xc)

    @property
    def scale(self) -> float:
        """Intrinsic link scale ``max(|a24|, |a35|, |a46|, |a57|, |a68|, R, |h|)`` (1 if all vanish).

        It is unchanged when ``a13`` and ``zc`` are shifted together and when the S centre is
        turned about hinge 1, and it scales with the linkage.
        """
        vals = (self.a24, self.a35, self.a46, self.a57, self.a68, self.R, self.h)
        s = max(abs(v) for v in vals)
        return s if s > 0.0 else 1.0

    @property
    def magnitude(self) -> float:
        """Sum of the absolute inputs (lengths and centre), the size the rounding floor refers to."""
        return float(sum(abs(getattr(self, k)) for k in LENGTH_KEYS + POINT_KEYS))

    def scaled(self, k: float) -> RRRSParams:
        """The same linkage with every length and centre coordinate multiplied by ``k``.

        Parameters
        ----------
        k : float
            Scale factor.

        Returns
        -------
        RRRSParams
            The scaled copy (twists and name unchanged).

        Raises
        ------
        ValueError
            If a scaled value is not finite.

        Examples
        --------
        >>> RRRSParams(0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0).scaled(2.0).a24
        2.0
        """
        return replace(self, **{key: getattr(self, key) * k for key in LENGTH_KEYS + POINT_KEYS})

    def shifted(self, s: float) -> RRRSParams:
        """The same linkage with the frame origin moved by ``-s`` along hinge 1 (a13, zc + s).

        Parameters
        ----------
        s : float
            Shift added to ``a13`` and ``zc``. The sums are rounded to floats, so ``zc - a13`` may
            change in its last digits (another linkage, for an exact check); shifting the decimal
            text of a file keeps it digit for digit.

        Returns
        -------
        RRRSParams
            The shifted copy.

        Raises
        ------
        ValueError
            If a shifted value is not finite.

        Examples
        --------
        >>> q = RRRSParams(0.3, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0.8).shifted(1.0)
        >>> q.a13, q.zc
        (1.3, 1.8)
        """
        return replace(self, a13=self.a13 + s, zc=self.zc + s)

    def turned(self, angle: float, *, unit: AngleUnit = "rad") -> RRRSParams:
        """The same linkage with the S centre turned by ``angle`` about hinge 1.

        Parameters
        ----------
        angle : float
            Turn about hinge 1.
        unit : {"rad", "deg"}, keyword-only
            Unit of ``angle``.

        Returns
        -------
        RRRSParams
            The copy with ``(xc, yc)`` turned (``R`` unchanged up to rounding).

        Raises
        ------
        ValueError
            If ``angle`` is not finite or ``unit`` is unknown.

        Examples
        --------
        >>> q = RRRSParams(0, 1, 0, 0, 0, 0, 0, 0, 1.0, 0.5, 0).turned(90, unit="deg")
        >>> round(q.xc, 12), round(q.yc, 12)
        (-0.5, 1.0)
        """
        t = to_radians(angle, unit)
        c, s = math.cos(t), math.sin(t)
        return replace(self, xc=c * self.xc - s * self.yc, yc=s * self.xc + c * self.yc)

    def symbols(self) -> dict[str, float]:
        """Values of the names used by family conditions (a13..a68, zc, h, R, S24 C24 S46 C46).

        Returns
        -------
        dict of str to float
            One value per name of :data:`SYMBOLS`.

        Examples
        --------
        >>> RRRSParams(0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0.5).symbols()["h"]
        0.5
        """
        out = {k: float(getattr(self, k)) for k in LENGTH_KEYS}
        out.update(
            zc=self.zc,
            h=self.h,
            R=self.R,
            S24=math.sin(self.alpha24),
            C24=math.cos(self.alpha24),
            S46=math.sin(self.alpha46),
            C46=math.cos(self.alpha46),
        )
        return out

    def to_mapping(self, unit: AngleUnit = "deg") -> dict[str, float | str]:
        """Plain mapping (for YAML/JSON); twists in ``unit``, recorded under ``angles``.

        Parameters
        ----------
        unit : {"deg", "rad"}
            The unit of the twists in the mapping.

        Returns
        -------
        dict
            ``name`` (when set), the numeric keys and ``angles``.

        Raises
        ------
        ValueError
            If ``unit`` is unknown.

        Examples
        --------
        >>> RRRSParams(0, 1, 0, 0, 0, 0, math.pi / 2, 0, 1, 0, 0).to_mapping()["alpha24"]
        90.0
        """
        to_radians(0.0, unit)  # checks the unit
        conv: Callable[[float], float] = math.degrees if unit == "deg" else float
        out: dict[str, float | str] = {"name": self.name} if self.name else {}
        out.update({k: float(getattr(self, k)) for k in LENGTH_KEYS})
        out.update({k: conv(getattr(self, k)) for k in ANGLE_KEYS})
        out.update({k: float(getattr(self, k)) for k in POINT_KEYS})
        out["angles"] = unit
        return out
