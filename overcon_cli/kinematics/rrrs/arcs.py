"""Arcs of the input angle alpha13: the algebraic closure set and where its branches meet.

Where alpha57 has two closed-form branches (Eqs. 21-22 with ``a46 = 0`` or ``S46 = 0``) the
linkage closes on the arcs where the square root is real; the ends of the arcs are folds (the
motion turns back on the other branch) and interior tangencies swap the closed-form labels.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from overcon_cli.kinematics.numeric import IDENTITY_FACTOR, Bounded, TrigPoly
from overcon_cli.kinematics.rrrs.params import CERT_POINTS, TWO_PI, BoolArray, FloatArray
from overcon_cli.kinematics.se3 import wrap_angle, wrap_pi

if TYPE_CHECKING:
    from numpy.typing import NDArray

    from overcon_cli.kinematics.rrrs.algebra import Structure

__all__ = [
    "Arc",
    "ClosureSet",
    "arcs_within",
    "branch_labels",
    "closure_set",
    "sample_grid",
    "sample_grid_trig",
]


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


def arcs_within(X: TrigPoly, xmax: Bounded, phi: float) -> ClosureSet:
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


def branch_labels(cs: ClosureSet, k: int, th: FloatArray) -> NDArray[np.int_]:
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


def closure_set(st: Structure) -> ClosureSet:
    """The algebraic closure set of alpha13 (empty unless the overconstraint is an identity).

    Parameters
    ----------
    st : Structure
        :func:`~overcon_cli.kinematics.rrrs.algebra.structure` of the linkage.

    Returns
    -------
    ClosureSet
        The whole circle for one branch; for two, the arcs where the square root of Eq. (21) or
        (22) is real, with their folds and tangencies.

    Examples
    --------
    >>> from overcon_cli.kinematics.rrrs.algebra import structure
    >>> from overcon_cli.kinematics.rrrs.params import RRRSParams
    >>> cs = closure_set(structure(RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)))
    >>> len(cs.arcs), len(cs.folds)
    (2, 4)
    """
    if not st.identity:
        return ClosureSet(())
    if st.inequality is None:
        return ClosureSet((Arc(-math.pi, TWO_PI),))
    X, xmax = st.inequality
    return arcs_within(X, xmax, st.phi)


def sample_grid(samples: int) -> FloatArray:
    """``samples`` equally spaced alpha13 in (-pi, pi], radians (the last one is pi; read-only:
    the same array serves every linkage).

    Parameters
    ----------
    samples : int
        Number of points.

    Returns
    -------
    ndarray
        The inputs, increasing.

    Examples
    --------
    >>> np.degrees(sample_grid(4)).tolist()
    [-90.0, 0.0, 90.0, 180.0]
    """
    return sample_grid_trig(samples)[0]


@lru_cache(maxsize=8)
def sample_grid_trig(samples: int) -> tuple[FloatArray, tuple[FloatArray, FloatArray]]:
    """:func:`sample_grid` and its sines and cosines, computed once per number of samples (the
    same read-only arrays for every linkage)."""
    theta = np.asarray(math.pi * (2.0 * (np.arange(samples) + 1.0) / samples - 1.0))
    out = theta, np.sin(theta), np.cos(theta)
    for a in out:
        a.setflags(write=False)
    return out[0], (out[1], out[2])
