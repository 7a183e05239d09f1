"""A second independent check of the RRRS closure: the smallest residual of Eq. (8) by brute force.

Shares no code with the package (only the parameter record is read): the unit vectors are
Eq. (10) of the paper transcribed literally (``paper_eq10.eq10``); the frame-free quantities are
formed with ``fractions.Fraction`` from the decimal text of each number (``h = zc - a13`` exactly,
``R**2 = xc**2 + yc**2``) and the chain is evaluated in the linkage's own frame (``a13 = 0``, the S
centre at ``(R, 0, h)``), so a frame shift cannot reach it. At each input alpha13 of a grid the
smallest residual over (alpha35, alpha57) is searched on a 24 x 24 grid and polished from the
three best points with Levenberg-Marquardt (scipy), relative to the link scale.

* ``residual_curve``: that smallest residual at the inputs;
* ``gap``: its largest value over the whole turn, with the input (refined by a bounded search);
* ``verdict``: ``mobile`` when it closes (residual <= ``CLOSE``) on at least three consecutive
  inputs of a 180-point grid (it does not tell idle motions from genuine ones: use it on cases
  that are not idle), ``rigid`` when it closes at isolated inputs only (local minima of the curve
  refined by a bounded Brent search), ``unassemblable`` otherwise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING

import numpy as np
from scipy.optimize import least_squares, minimize_scalar

from tests.support.paper_eq10 import eq10

if TYPE_CHECKING:
    from overcon_cli.kinematics.rrrs import RRRSParams

CLOSE = 1e-12  #: closure threshold relative to the link scale
GRID = 24


@dataclass(frozen=True)
class Frame:
    """The linkage in its own frame: lengths over the scale, S centre at (R, 0, h)."""

    a24: float
    a35: float
    a46: float
    a57: float
    a68: float
    h: float
    R: float
    alpha24: float
    alpha46: float
    phi: float


def _exact(p: RRRSParams, key: str) -> Fraction:
    value = float(getattr(p, key))
    text = getattr(p, "source", {}).get(key)
    if text is not None:
        try:
            q = Fraction(text)
            if float(q) == value:
                return q
        except (ValueError, ZeroDivisionError):
            pass
    return Fraction(value)


def frame(p: RRRSParams) -> Frame:
    """The frame-free dimensions of ``p`` over its link scale."""
    links = [_exact(p, k) for k in ("a24", "a35", "a46", "a57", "a68")]
    h = _exact(p, "zc") - _exact(p, "a13")
    xc, yc = _exact(p, "xc"), _exact(p, "yc")
    R2 = xc * xc + yc * yc
    L2 = max([v * v for v in links] + [h * h, R2]) or Fraction(1)
    L = math.sqrt(L2)  # float: enough for the scale of a residual
    a24, a35, a46, a57, a68 = (float(v) / L for v in links)
    R = math.sqrt(float(R2 / L2))
    return Frame(
        a24, a35, a46, a57, a68, float(h) / L, R, p.alpha24, p.alpha46, math.atan2(float(yc), float(xc))
    )


def _reach_error(f: Frame, psi: float, a35: np.ndarray, a57: np.ndarray) -> np.ndarray:
    """Eq. (8) minus the S centre, components along the first axis."""
    e3, e4, e5, e6, e7 = eq10(psi, f.alpha24, a35, f.alpha46, a57)
    reach = f.a24 * e3 + f.a35 * e4 + f.a46 * e5 + f.a57 * e6 + f.a68 * e7
    centre = np.array([f.R, 0.0, f.h]).reshape((3,) + (1,) * np.ndim(a35))
    return np.asarray(reach - centre)


def smallest(f: Frame, alpha13: float) -> float:
    """The smallest residual over alpha35 and alpha57 at the input alpha13 (radians)."""
    psi = alpha13 - f.phi
    t = np.linspace(-math.pi, math.pi, GRID, endpoint=False)
    a35, a57 = (x.ravel() for x in np.meshgrid(t, t, indexing="ij"))
    vals = np.linalg.norm(_reach_error(f, psi, a35, a57), axis=0)
    best = float(vals.min())
    for i in np.argsort(vals)[:3]:
        sol = least_squares(
            lambda v: _reach_error(f, psi, np.array(v[0]), np.array(v[1])).ravel(),
            np.array([a35[i], a57[i]]),
            method="lm",
            xtol=1e-15,
            ftol=1e-15,
            gtol=1e-15,
        )
        best = min(best, float(np.linalg.norm(sol.fun)))
    return best


def residual_curve(p: RRRSParams, alpha13: np.ndarray) -> np.ndarray:
    """The smallest residual at each input (radians), relative to the link scale."""
    f = frame(p)
    return np.array([smallest(f, float(t)) for t in alpha13])


def gap(p: RRRSParams, points: int = 90) -> tuple[float, float]:
    """The largest over a whole turn of the smallest residual, and the input (radians)."""
    f = frame(p)
    th = np.linspace(-math.pi, math.pi, points, endpoint=False)
    r = np.array([smallest(f, float(t)) for t in th])
    i = int(np.argmax(r))
    step = th[1] - th[0]
    m = minimize_scalar(
        lambda t: -smallest(f, t),
        bounds=(th[i] - step, th[i] + step),
        method="bounded",
        options={"xatol": 1e-7},
    )
    return max(float(r[i]), -float(m.fun)), float(m.x if -m.fun >= r[i] else th[i])


@dataclass(frozen=True)
class Verdict:
    verdict: str
    assembly_deg: tuple[float, ...]


def verdict(p: RRRSParams, points: int = 180) -> Verdict:
    """Mobile, rigid or unassemblable (see the module docstring)."""
    f = frame(p)
    th = np.linspace(-math.pi, math.pi, points, endpoint=False)
    r = np.array([smallest(f, float(t)) for t in th])
    closed = r <= CLOSE
    run = closed & np.roll(closed, 1) & np.roll(closed, -1)
    if run.any():
        return Verdict("mobile", ())
    step = th[1] - th[0]
    found = []
    for i in range(points):
        if r[i] <= r[i - 1] and r[i] <= r[(i + 1) % points] and r[i] < 1e-3:
            m = minimize_scalar(
                lambda t: smallest(f, t),
                bounds=(th[i] - step, th[i] + step),
                method="bounded",
                options={"xatol": 1e-12},
            )
            if m.fun <= CLOSE:
                found.append(round(math.degrees((float(m.x) + math.pi) % (2 * math.pi) - math.pi), 4))
    return Verdict("rigid", tuple(sorted(set(found)))) if found else Verdict("unassemblable", ())
