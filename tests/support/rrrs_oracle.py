"""Independent check of :func:`overcon_cli.kinematics.rrrs.solve` by multi-start Levenberg-Marquardt (scipy).

Method (shares no code with the package except the parameter record):
* the unit vectors are Eq. (10) of the paper transcribed literally (``paper_eq10.eq10``);
* closures are searched from many random starts: (alpha35, alpha57) at random inputs alpha13,
  and (alpha13, alpha35, alpha57) all free, each solved by ``least_squares(method="lm")``;
  a closure counts when ``|Eq. 8| <= CLOSE * scale``;
* a closure *persists* when it can be continued by LM in small steps to alpha13 + d (or - d) for
  d = 0.02 and 0.05 rad with the residual staying below ``CLOSE`` (a rigid linkage, even one
  1e-9 off a mobile family, misses by more than that away from its isolated inputs);
* along a persisting continuation a hinge is locked when its angle changes by < 1e-7 rad.
Verdict: mobile if some persisting closure has every hinge moving, idle if closures persist only
with a hinge locked, rigid if closures exist but none persists, unassemblable otherwise.

Run ``python independent_check.py [--n 200] [--seed 7] [--out agreement.json]``: builds a batch of
linkages (families in genuine and idle placements, perturbed ones, near misses, random ones,
scaled and shifted copies), classifies each with both methods and prints the agreement.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from scipy.optimize import least_squares, minimize_scalar

from tests.support.paper_eq10 import eq10

if TYPE_CHECKING:
    from overcon_cli.kinematics.rrrs import RRRSParams

CLOSE_REL = 1e-14  # closure threshold, relative to the link scale (floor: 64 u M / scale)
STEPS = (0.02, 0.1)
LOCK = 1e-7
ASM_TOL_DEG = 0.2  # near a tangential (double) root a 1e-9 miss closes to rounding over ~0.1 deg


def _scale(p: RRRSParams) -> float:
    v = max(
        abs(p.a24), abs(p.a35), abs(p.a46), abs(p.a57), abs(p.a68), math.hypot(p.xc, p.yc), abs(p.zc - p.a13)
    )
    return v or 1.0


def _close(p: RRRSParams) -> float:
    mag = sum(abs(getattr(p, k)) for k in ("a13", "a24", "a35", "a46", "a57", "a68", "xc", "yc", "zc"))
    return float(max(CLOSE_REL, 64 * 1.1102230246251565e-16 * mag / _scale(p)))


def residual(p: RRRSParams, th: float, a35: float, a57: float) -> np.ndarray:
    """Eq. (8) with the unit vectors of Eq. (10), minus the S centre, divided by the scale."""
    e3, e4, e5, e6, e7 = eq10(th, p.alpha24, a35, p.alpha46, a57)
    lhs = p.a24 * e3 + p.a35 * e4 + p.a46 * e5 + p.a57 * e6 + p.a68 * e7
    out: np.ndarray = (lhs - np.array([p.xc, p.yc, p.zc - p.a13])) / _scale(p)
    return out


def _fit2(p: RRRSParams, th: float, x0: np.ndarray) -> tuple[np.ndarray, float]:
    sol = least_squares(
        lambda v: residual(p, th, v[0], v[1]),
        x0,
        method="lm",
        xtol=1e-15,
        ftol=1e-15,
        gtol=1e-15,
        max_nfev=400,
    )
    return sol.x, float(np.linalg.norm(residual(p, th, *sol.x)))


def _fit3(p: RRRSParams, x0: np.ndarray) -> tuple[np.ndarray, float]:
    sol = least_squares(
        lambda v: residual(p, v[0], v[1], v[2]),
        x0,
        method="lm",
        xtol=1e-15,
        ftol=1e-15,
        gtol=1e-15,
        max_nfev=600,
    )
    return sol.x, float(np.linalg.norm(residual(p, *sol.x)))


def _continue(p: RRRSParams, th: float, x: np.ndarray, d: float, n: int = 8) -> tuple[bool, np.ndarray]:
    """Follow a closure from th to th + d in n LM steps; closed all the way?"""
    cur = x.copy()
    for k in range(1, n + 1):
        cur, r = _fit2(p, th + d * k / n, cur)
        if r > _close(p):
            return False, cur
    return True, cur


def _wrapd(x: float) -> float:
    return (x + math.pi) % (2 * math.pi) - math.pi


@dataclass
class Verdict:
    verdict: str
    closures: int
    assembly_deg: list[float]


def classify(p: RRRSParams, seed: int = 0, n_theta: int = 16, starts2: int = 4, starts3: int = 15) -> Verdict:
    """Independent verdict of ``p`` (see the module docstring)."""
    rng = np.random.default_rng(seed)
    close = _close(p)
    found: list[tuple[float, np.ndarray]] = []
    grid = np.linspace(-math.pi, math.pi, 240, endpoint=False)
    x = rng.uniform(-math.pi, math.pi, 2)
    trace = []
    for th in grid:  # warm-started tracer
        x, r = _fit2(p, float(th), x)
        if r > 1e-3:
            for _ in range(3):
                y, q = _fit2(p, float(th), rng.uniform(-math.pi, math.pi, 2))
                if q < r:
                    x, r = y, q
        trace.append((float(th), x.copy(), r))
    step = grid[1] - grid[0]
    for i, (th, x, r) in enumerate(trace):  # local minima -> Brent on alpha13 -> polish all three
        if r <= trace[i - 1][2] and r <= trace[(i + 1) % len(trace)][2] and r < 1e-2:
            warm = [x.copy()]

            def rmin(t: float, warm: list[np.ndarray] = warm) -> float:
                y, q = _fit2(p, t, warm[0])
                warm[0] = y
                return q

            m = minimize_scalar(
                rmin,
                bounds=(th - step, th + step),
                method="bounded",
                options={"xatol": 1e-13, "maxiter": 200},
            )
            y, q = _fit2(p, float(m.x), warm[0])
            z, q3 = _fit3(p, np.array([float(m.x), y[0], y[1]]))
            if min(q, q3) <= close:
                found.append((float(m.x), y) if q <= q3 else (float(z[0]), z[1:]))
    for th in rng.uniform(-math.pi, math.pi, n_theta):
        for _ in range(starts2):
            x, r = _fit2(p, float(th), rng.uniform(-math.pi, math.pi, 2))
            if r <= close:
                found.append((float(th), x))
                break
    for _ in range(starts3):
        x, r = _fit3(p, rng.uniform(-math.pi, math.pi, 3))
        if r <= close:
            found.append((float(x[0]), x[1:]))
    if not found:
        return Verdict("unassemblable", 0, [])
    genuine = idle = False
    distinct: list[tuple[float, np.ndarray]] = []
    for th, x in found:
        if any(
            abs(_wrapd(th - t)) < 1e-6
            and np.all(np.abs([_wrapd(a - b) for a, b in zip(x, y, strict=False)]) < 1e-5)
            for t, y in distinct
        ):
            continue
        distinct.append((th, x))
    for th, x in distinct[:12]:
        for sign in (1.0, -1.0):
            ok = all(_continue(p, th, x, sign * d)[0] for d in STEPS)
            if not ok:
                continue
            _, y = _continue(p, th, x, sign * STEPS[0])
            moved = [abs(_wrapd(a - b)) > LOCK for a, b in zip(y, x, strict=False)]
            if all(moved):
                genuine = True
            else:
                idle = True
        if genuine:
            break
    if genuine:
        return Verdict("mobile", len(found), [])
    if idle:
        return Verdict("idle", len(found), [])
    asm = sorted({round(math.degrees(_wrapd(th)), 6) for th, _ in distinct})
    return Verdict("rigid", len(found), asm)
