"""RRRS linkage: parameters, closed-form loop closure and the overconstraint polynomial (Section 3).

Given the input angle alpha13 the closure Eq. (8) is solved for alpha57 and alpha35 in closed form
(Eqs. 11-22, re-derived): in the frame turned back by alpha13, the S centre relative to hinge 2 is
``T' = (beta - a24, -alpha + a35 S24, h - a35 C24)`` with ``alpha = xc S13 - yc C13``,
``beta = xc C13 + yc S13`` and ``h = zc - a13``. Then

* ``2 a46 a68 C57 = |T'|^2 - a46^2 - a57^2 - a68^2``  (Eq. 21), and
* ``a68 S46 S57 = S24 alpha + r4`` with ``r4 = C24 h - a57 C46 - a35``  (Eq. 22),

and alpha35 turns the distal chain about hinge 2 onto T' (Eq. 19). Where one of Eqs. (21)-(22)
degenerates (a46 = 0, or S46 = 0) the other with C57^2 + S57^2 = 1 gives two assembly branches.
The residual of Eq. (8), evaluated by forward kinematics of Eq. (10), decides closure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import NDArray

__all__ = [
    "ANGLE_KEYS",
    "LENGTH_KEYS",
    "NONNEG_KEYS",
    "POINT_KEYS",
    "REQUIRED",
    "SYMBOLS",
    "Branch",
    "Closure",
    "RRRSParams",
    "coefficients",
    "solve",
    "unit_vectors",
]

LENGTH_KEYS = ("a13", "a24", "a35", "a46", "a57", "a68")
NONNEG_KEYS = ("a24", "a46", "a68")
ANGLE_KEYS = ("alpha24", "alpha46")
POINT_KEYS = ("xc", "yc", "zc")
REQUIRED = LENGTH_KEYS + ANGLE_KEYS + POINT_KEYS
SYMBOLS = (*LENGTH_KEYS, "zc", "h", "R", "S24", "C24", "S46", "C46")  # names family formulas use
MIN_RUN = 3  # samples in a row that make an interval of motion, not an isolated point


@dataclass(frozen=True)
class RRRSParams:
    """Dimensions of an RRRS linkage (Fig. 2, Eq. 8); twists in radians."""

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

    @property
    def lengths(self) -> tuple[float, float, float, float, float, float]:
        return (self.a13, self.a24, self.a35, self.a46, self.a57, self.a68)

    @property
    def scale(self) -> float:
        """Link scale: the largest length or centre coordinate (1 if all vanish)."""
        return max([abs(x) for x in (*self.lengths, self.xc, self.yc, self.zc)] + [0.0]) or 1.0

    def symbols(self) -> dict[str, float]:
        """Values of the names family conditions use (:data:`SYMBOLS`)."""
        out = {k: float(getattr(self, k)) for k in LENGTH_KEYS}
        out.update(zc=self.zc, h=self.zc - self.a13, R=math.hypot(self.xc, self.yc))
        out.update(S24=math.sin(self.alpha24), C24=math.cos(self.alpha24))
        out.update(S46=math.sin(self.alpha46), C46=math.cos(self.alpha46))
        return out

    def to_mapping(self, angles: str = "deg") -> dict[str, Any]:
        """The parameters as a ``params.yaml`` mapping (angles in ``deg`` or ``rad``)."""
        conv = math.degrees if angles == "deg" else float
        out: dict[str, Any] = {"name": self.name} if self.name else {}
        out.update({k: float(getattr(self, k)) for k in LENGTH_KEYS})
        out.update({k: float(conv(getattr(self, k))) for k in ANGLE_KEYS})
        out.update({k: float(getattr(self, k)) for k in POINT_KEYS})
        out["angles"] = angles
        return out


# ------------------------------------------------------------------------------ closure


@dataclass(frozen=True)
class Branch:
    """One assembly branch over the samples of alpha13."""

    alpha35: NDArray[np.float64]
    alpha57: NDArray[np.float64]
    residual: NDArray[np.float64]  # |Eq. 8 misfit| / scale
    closed: NDArray[np.bool_]
    motion: list[tuple[float, float]]
    full_rotation: bool


@dataclass(frozen=True)
class Closure:
    """Result of :func:`solve`."""

    params: RRRSParams
    alpha13: NDArray[np.float64]
    branches: tuple[Branch, ...]
    tol: float
    notes: tuple[str, ...] = field(default=())

    @property
    def mobile(self) -> bool:
        return any(b.motion for b in self.branches)

    @property
    def full_rotation(self) -> bool:
        return any(b.full_rotation for b in self.branches)

    @property
    def motion(self) -> list[tuple[float, float]]:
        """Union of the branches' intervals of motion, degrees."""
        if self.full_rotation:
            return [(0.0, 360.0)]
        mask = np.zeros_like(self.alpha13, dtype=bool)
        for b in self.branches:
            mask |= _runs_mask(b.closed)
        return _intervals(mask, self.alpha13)

    @property
    def max_residual(self) -> float:
        """Largest residual inside the motion (mobile), else the largest over all samples."""
        if self.mobile:
            vals = [b.residual[_runs_mask(b.closed)] for b in self.branches if b.motion]
            return float(max(v.max() for v in vals))
        best = np.min(np.stack([b.residual for b in self.branches]), axis=0)
        return float(best.max())


def _runs_mask(closed: NDArray[np.bool_]) -> NDArray[np.bool_]:
    """Keep only runs of at least MIN_RUN closed samples (cyclically)."""
    n = closed.size
    if closed.all():
        full: NDArray[np.bool_] = closed.copy()
        return full
    out = np.zeros(n, dtype=bool)
    start = int(np.argmin(closed))  # a False sample: start scanning after it
    run: list[int] = []
    for step in range(1, n + 1):
        i = (start + step) % n
        if closed[i]:
            run.append(i)
        else:
            if len(run) >= MIN_RUN:
                out[run] = True
            run = []
    if len(run) >= MIN_RUN:
        out[run] = True
    return out


def _intervals(mask: NDArray[np.bool_], theta: NDArray[np.float64]) -> list[tuple[float, float]]:
    n = mask.size
    if not mask.any():
        return []
    if mask.all():
        return [(0.0, 360.0)]
    deg = np.degrees(theta)
    start = int(np.argmin(mask))
    out: list[tuple[float, float]] = []
    cur: list[float] | None = None
    for k in range(1, n + 1):
        i = (start + k) % n
        if mask[i] and cur is None:
            cur = [float(deg[i]), float(deg[i])]
        elif mask[i] and cur is not None:
            cur[1] = cur[0] + (deg[i] - cur[0]) % 360.0
        elif cur is not None:
            out.append((round(float(cur[0]), 6), round(float(cur[1]), 6)))
            cur = None
    if cur is not None:
        out.append((round(float(cur[0]), 6), round(float(cur[1]), 6)))
    return sorted(out)


Vec = tuple[Any, Any, Any]


def _cross(a: Vec, b: Vec) -> Vec:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _recurrent(ei: Vec, ej: Vec, c: Any, s: Any) -> Vec:
    """Eq. (7): e_k = (e_j x e_i) sin(alpha_ik) + e_i cos(alpha_ik), componentwise."""
    x = _cross(ej, ei)
    return (x[0] * s + ei[0] * c, x[1] * s + ei[1] * c, x[2] * s + ei[2] * c)


def unit_vectors(alpha13: Any, alpha24: float, alpha35: Any, alpha46: float, alpha57: Any) -> dict[int, Vec]:
    """Unit vectors e1..e7 of the RRRS chain (Eq. 10) by the recurrent Eq. (7), componentwise.

    >>> e = unit_vectors(np.array([np.pi / 2]), 0.0, np.zeros(1), 0.0, np.zeros(1))
    >>> [float(np.round(x[0], 12)) for x in e[3]]   # e3 = (C13, S13, 0)
    [0.0, 1.0, 0.0]
    """
    th = np.asarray(alpha13, dtype=float)
    one, zero = np.ones_like(th), np.zeros_like(th)
    e: dict[int, Vec] = {1: (one, zero, zero), 2: (zero, zero, one)}
    for k, ang in zip(range(3, 8), (th, alpha24, alpha35, alpha46, alpha57), strict=False):
        e[k] = _recurrent(e[k - 2], e[k - 1], np.cos(ang), np.sin(ang))
    return e


def _fk_residual(
    p: RRRSParams, th: NDArray[np.float64], a35: NDArray[np.float64], a57: NDArray[np.float64]
) -> NDArray[np.float64]:
    """|Eq. (8) left side - rho_c| / scale, by forward kinematics of Eq. (10)."""
    e = unit_vectors(th, p.alpha24, a35, p.alpha46, a57)
    rho = (p.xc, p.yc, p.zc - p.a13)
    sq: Any = 0.0
    for i in range(3):
        d = p.a24 * e[3][i] + p.a35 * e[4][i] + p.a46 * e[5][i] + p.a57 * e[6][i] + p.a68 * e[7][i] - rho[i]
        sq = sq + d * d
    return np.asarray(np.sqrt(sq) / p.scale)


def solve_angles(
    p: RRRSParams, th: NDArray[np.float64]
) -> tuple[list[tuple[NDArray[np.float64], NDArray[np.float64]]], list[str]]:
    """Closed-form alpha35, alpha57 for each alpha13 sample, one list entry per assembly branch."""
    s24, c24, s46, c46 = math.sin(p.alpha24), math.cos(p.alpha24), math.sin(p.alpha46), math.cos(p.alpha46)
    L = p.scale
    alpha = p.xc * np.sin(th) - p.yc * np.cos(th)
    beta = p.xc * np.cos(th) + p.yc * np.sin(th)
    h = p.zc - p.a13
    t = (beta - p.a24, -alpha + p.a35 * s24, np.full_like(th, h - p.a35 * c24))
    e4 = (0.0, -s24, c24)
    b1 = t[0] ** 2 + t[1] ** 2 + t[2] ** 2 - p.a46**2 - p.a57**2 - p.a68**2  # Eq. (21) numerator
    b2 = s24 * alpha + (c24 * h - p.a57 * c46 - p.a35)  # Eq. (22) numerator: S24 alpha + r4
    A1, A2 = 2.0 * p.a46 * p.a68, p.a68 * s46
    eps = 1e-12
    notes: list[str] = []
    if abs(A1) > eps * L * L and abs(A2) > eps * L:
        pairs = [(b1 / A1, b2 / A2)]
    elif abs(A2) > eps * L:
        s = b2 / A2
        c = np.sqrt(np.clip(1.0 - s * s, 0.0, None))
        pairs = [(c, s), (-c, s)]
        notes.append("a46 a68 = 0: C57 from Eq. (21) is free; two branches from S57 (Eq. 22)")
    elif abs(A1) > eps * L * L:
        c = b1 / A1
        s = np.sqrt(np.clip(1.0 - c * c, 0.0, None))
        pairs = [(c, s), (c, -s)]
        notes.append("S46 = 0: S57 from Eq. (22) is free; two branches from C57 (Eq. 21)")
    else:
        pairs = [(np.ones_like(th), np.zeros_like(th))]
        notes.append("a68 = 0: hinge 3 is idle (the S centre lies on its axis); alpha57 set to 0")
    out = []
    e6y, e6z = -math.sin(p.alpha24 + p.alpha46), math.cos(p.alpha24 + p.alpha46)
    for c, s in pairs:
        a57 = np.arctan2(s, c)
        cc, ss = np.cos(a57), np.sin(a57)
        # distal chain at alpha35 = 0: Q0 = a46 e5' + a57 e6' + a68 e7', e5' = x
        q = (p.a46 + p.a68 * cc, p.a57 * e6y + p.a68 * ss * e6z, p.a57 * e6z - p.a68 * ss * e6y)
        qe = q[1] * e4[1] + q[2] * e4[2]
        te = t[1] * e4[1] + t[2] * e4[2]
        qp = (q[0], q[1] - qe * e4[1], q[2] - qe * e4[2])
        tp = (t[0], t[1] - te * e4[1], t[2] - te * e4[2])
        cr = _cross(qp, tp)
        a35 = np.arctan2(
            cr[1] * e4[1] + cr[2] * e4[2], qp[0] * tp[0] + qp[1] * tp[1] + qp[2] * tp[2]
        )  # Eq. (19)
        out.append((a35, a57))
    if math.hypot(p.xc, p.yc) <= 1e-12 * L:
        notes.append("S centre on the axis of hinge 1 (R = 0): any motion is a rotation about that axis")
    return out, notes


def solve(p: RRRSParams, samples: int = 3600, tol: float = 1e-9) -> Closure:
    """Trace the closure over ``samples`` values of alpha13 in [0, 2 pi).

    >>> p = RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)   # Bennett spherical hybrid
    >>> c = solve(p, samples=720)
    >>> c.mobile, len(c.branches), c.max_residual < 1e-12
    (True, 2, True)
    """
    th = np.linspace(0.0, 2.0 * np.pi, samples, endpoint=False)
    sols, notes = solve_angles(p, th)
    branches = []
    for a35, a57 in sols:
        res = _fk_residual(p, th, a35, a57)
        closed = res <= tol
        runs = _runs_mask(closed)
        branches.append(Branch(a35, a57, res, closed, _intervals(runs, th), bool(closed.all())))
    return Closure(p, th, tuple(branches), tol, tuple(notes))


def coefficients(p: RRRSParams) -> dict[str, float]:
    """Coefficients A-E of the overconstraint polynomial Eq. (24), re-derived (B and C signs differ
    from the OCR copy): A alpha^2 + B alpha + C beta + D alpha beta + E = 0 for every alpha13.

    >>> p = RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)
    >>> all(abs(v) < 1e-12 for v in coefficients(p).values())
    True
    """
    s24, c24, s46, c46 = math.sin(p.alpha24), math.cos(p.alpha24), math.sin(p.alpha46), math.cos(p.alpha46)
    h, R2 = p.zc - p.a13, p.xc**2 + p.yc**2
    r3 = R2 + h * h + p.a24**2 + p.a35**2 - p.a46**2 - p.a57**2 - p.a68**2 - 2 * p.a35 * h * c24
    r4 = c24 * h - p.a57 * c46 - p.a35
    return {
        "A": 4 * p.a46**2 * s24**2 + 4 * p.a35**2 * s24**2 * s46**2 - 4 * p.a24**2 * s46**2,
        "B": 8 * p.a46**2 * r4 * s24 - 4 * p.a35 * r3 * s24 * s46**2,
        "C": -4 * p.a24 * r3 * s46**2,
        "D": 8 * p.a24 * p.a35 * s24 * s46**2,
        "E": 4 * p.a46**2 * r4**2
        + s46**2 * r3**2
        - 4 * p.a46**2 * p.a68**2 * s46**2
        + 4 * p.a24**2 * R2 * s46**2,
    }
