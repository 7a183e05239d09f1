"""Dimensions of an RRRS linkage (Fig. 2, Eq. 8) and the constants of its closure check.

>>> p = RRRSParams(0.3, 1.0, 0.0, 1.2, 0.5, 1.1, 0.7, 1.0, 1.0, 0.5, 0.8)
>>> p.shifted(2.0).scale == p.scale, round(p.h, 12)
(True, 0.5)
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "AMBIGUOUS",
    "ANGLE_KEYS",
    "CERT_POINTS",
    "DEFAULT_TOL",
    "GN_STEPS",
    "IDENTITY_FACTOR",
    "JIGGLE",
    "JIGGLES",
    "LENGTH_KEYS",
    "LOCK_FACTOR",
    "LOCK_FLOOR",
    "MERGE_FACTOR",
    "NUMERIC_KEYS",
    "POINT_KEYS",
    "RESIDUAL_FACTOR",
    "SUSPECT",
    "SYMBOLS",
    "TWO_PI",
    "VERDICTS",
    "BoolArray",
    "FloatArray",
    "RRRSParams",
    "U",
    "Vec",
]

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]
Vec = tuple[FloatArray, FloatArray, FloatArray]


U: float = float(np.finfo(np.float64).eps) / 2.0  #: unit round-off of float64
DEFAULT_TOL: float = 1e-12  #: default certification tolerance, relative to the link scale
IDENTITY_FACTOR: float = 64.0  #: a coefficient is zero when |c| <= IDENTITY_FACTOR * err(c)
RESIDUAL_FACTOR: float = 64.0  #: rounding floor of the residual: RESIDUAL_FACTOR * u * M
LOCK_FLOOR: float = 1e-10  #: a hinge whose angle ranges over <= LOCK_FLOOR rad (6e-9 deg) is locked
LOCK_FACTOR: float = 10.0  #: ... and so is one whose range is <= LOCK_FACTOR times its data noise
SUSPECT: float = 1e-2  #: ranges below this (rad) get their data noise estimated
JIGGLE: float = 64.0  #: relative size (in units of u) of the data perturbations of that estimate
JIGGLES: int = 3  #: number of perturbed copies
CERT_POINTS: int = 62  #: fixed certification points inside every interval of motion
GN_STEPS: int = 2  #: Gauss-Newton steps per sample
MERGE_FACTOR: float = 4.0  #: assemblies closer than the rounding band of this width are one
AMBIGUOUS: float = 1e-8  #: error of C57 or S57 above which both signs of the other are tried
VERDICTS: tuple[str, ...] = ("mobile", "idle", "rigid", "unassemblable")
TWO_PI = 2.0 * math.pi


# ------------------------------------------------------------------------------ parameters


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
        Constant twists, radians.
    xc, yc, zc : float
        Centre of the spherical joint in the ground frame.
    name : str
        Free label.

    Raises
    ------
    ValueError
        If a value is not a finite number.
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

    def __post_init__(self) -> None:
        for key in NUMERIC_KEYS:
            v = getattr(self, key)
            if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer)):
                raise ValueError(f"{key}: must be a number, got {v!r}")
            if not math.isfinite(float(v)):
                raise ValueError(f"{key}: must be finite, got {v}")
            object.__setattr__(self, key, float(v))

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
            Shift added to ``a13`` and ``zc``.

        Returns
        -------
        RRRSParams
            The shifted copy (``h`` unchanged).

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

    def turned(self, angle: float) -> RRRSParams:
        """The same linkage with the S centre turned by ``angle`` (rad) about hinge 1.

        Parameters
        ----------
        angle : float
            Turn about hinge 1, radians.

        Returns
        -------
        RRRSParams
            The copy with ``(xc, yc)`` turned (``R`` unchanged).

        Raises
        ------
        ValueError
            If ``angle`` is not finite.

        Examples
        --------
        >>> q = RRRSParams(0, 1, 0, 0, 0, 0, 0, 0, 1.0, 0.5, 0).turned(math.pi / 2)
        >>> round(q.xc, 12), round(q.yc, 12)
        (-0.5, 1.0)
        """
        c, s = math.cos(angle), math.sin(angle)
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

    def to_mapping(self, angles: str = "deg") -> dict[str, float | str]:
        """Plain mapping (for YAML/JSON); twists in degrees unless ``angles == "rad"``.

        Parameters
        ----------
        angles : str
            ``deg`` or ``rad``: the unit of the twists, recorded under ``angles``.

        Returns
        -------
        dict
            ``name`` (when set), the numeric keys and ``angles``.

        Examples
        --------
        >>> RRRSParams(0, 1, 0, 0, 0, 0, math.pi / 2, 0, 1, 0, 0).to_mapping()["alpha24"]
        90.0
        """
        conv: Callable[[float], float] = math.degrees if angles == "deg" else float
        out: dict[str, float | str] = {"name": self.name} if self.name else {}
        out.update({k: float(getattr(self, k)) for k in LENGTH_KEYS})
        out.update({k: conv(getattr(self, k)) for k in ANGLE_KEYS})
        out.update({k: float(getattr(self, k)) for k in POINT_KEYS})
        out["angles"] = angles
        return out


LENGTH_KEYS: tuple[str, ...] = ("a13", "a24", "a35", "a46", "a57", "a68")
ANGLE_KEYS: tuple[str, ...] = ("alpha24", "alpha46")
POINT_KEYS: tuple[str, ...] = ("xc", "yc", "zc")
NUMERIC_KEYS: tuple[str, ...] = LENGTH_KEYS + ANGLE_KEYS + POINT_KEYS
SYMBOLS: tuple[str, ...] = (
    *LENGTH_KEYS,
    "zc",
    "h",
    "R",
    "S24",
    "C24",
    "S46",
    "C46",
)  # names of family formulas
