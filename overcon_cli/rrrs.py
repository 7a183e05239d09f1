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

import difflib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np
from numpy.typing import NDArray

from overcon_cli.errors import InputError

LENGTH_KEYS = ("a13", "a24", "a35", "a46", "a57", "a68")
NONNEG_KEYS = ("a24", "a46", "a68")
ANGLE_KEYS = ("alpha24", "alpha46")
POINT_KEYS = ("xc", "yc", "zc")
REQUIRED = LENGTH_KEYS + ANGLE_KEYS + POINT_KEYS
OPTIONAL = ("name", "angles")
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
        return max([abs(x) for x in self.lengths + (self.xc, self.yc, self.zc)] + [0.0]) or 1.0

    def symbols(self) -> dict[str, float]:
        """Values of the names used by the family conditions."""
        return {
            **{k: getattr(self, k) for k in LENGTH_KEYS}, "zc": self.zc, "h": self.zc - self.a13,
            "R": math.hypot(self.xc, self.yc), "S24": math.sin(self.alpha24), "C24": math.cos(self.alpha24),
            "S46": math.sin(self.alpha46), "C46": math.cos(self.alpha46),
        }

    def to_mapping(self, angles: str = "deg") -> dict[str, Any]:
        conv = math.degrees if angles == "deg" else float
        out: dict[str, Any] = {"name": self.name} if self.name else {}
        out.update({k: float(getattr(self, k)) for k in LENGTH_KEYS})
        out.update({k: float(conv(getattr(self, k))) for k in ANGLE_KEYS})
        out.update({k: float(getattr(self, k)) for k in POINT_KEYS})
        out["angles"] = angles
        return out


def params_from_mapping(data: Any, file: str = "<params>") -> RRRSParams:
    """Validate a mapping of parameters; raise :class:`InputError` naming file, key and reason.

    >>> params_from_mapping({"a13": 0}, "p.yaml")
    Traceback (most recent call last):
    ...
    overcon_cli.errors.InputError: p.yaml: a24: missing required key
    """
    if data is None:
        raise InputError(file, None, "file is empty")
    if not isinstance(data, Mapping):
        raise InputError(file, None, f"expected a mapping of parameters, got {type(data).__name__}")
    for key in data:
        if not isinstance(key, str) or key not in REQUIRED + OPTIONAL:
            near = difflib.get_close_matches(str(key), REQUIRED + OPTIONAL, n=1)
            hint = f" (did you mean '{near[0]}'?)" if near else ""
            raise InputError(file, str(key), f"unknown key{hint}")
    for key in REQUIRED:
        if key not in data:
            raise InputError(file, key, "missing required key")
    unit = data.get("angles", "deg")
    if unit not in ("deg", "rad"):
        raise InputError(file, "angles", f"unknown unit {unit!r} (use 'deg' or 'rad')")
    values: dict[str, float] = {}
    for key in REQUIRED:
        v = data[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise InputError(file, key, f"must be a number, got {v!r}")
        if not math.isfinite(v):
            raise InputError(file, key, f"must be finite, got {v}")
        if key in NONNEG_KEYS and v < 0:
            raise InputError(file, key, f"link length must be >= 0, got {v}")
        values[key] = float(v)
    for key in ANGLE_KEYS:
        if unit == "deg":
            values[key] = math.radians(values[key])
    name = data.get("name", "")
    if not isinstance(name, (str, int, float)) or isinstance(name, bool):
        raise InputError(file, "name", "must be a string")
    return RRRSParams(**values, name=str(name))


def load_params(path: str | Path) -> RRRSParams:
    """Read a ``params.yaml`` file (see :func:`params_from_mapping`)."""
    import yaml

    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(str(path), None, "file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(str(path), None, f"cannot read: {exc.__class__.__name__}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise InputError(str(path), None, f"YAML syntax error{where}: {getattr(exc, 'problem', None) or exc}") from None
    return params_from_mapping(data, str(path))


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
        return closed.copy()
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
    out, cur = [], None
    for k in range(1, n + 1):
        i = (start + k) % n
        if mask[i] and cur is None:
            cur = [deg[i], deg[i]]
        elif mask[i]:
            cur[1] = cur[0] + (deg[i] - cur[0]) % 360.0
        elif cur is not None:
            out.append((round(float(cur[0]), 6), round(float(cur[1]), 6)))
            cur = None
    if cur is not None:
        out.append((round(float(cur[0]), 6), round(float(cur[1]), 6)))
    return sorted(out)


def _fk_residual(p: RRRSParams, th: NDArray[np.float64], a35: NDArray[np.float64], a57: NDArray[np.float64]) -> NDArray[np.float64]:
    """|Eq. (8) left side - rho_c| / scale, by the recurrent unit vectors (explicit components)."""
    s24, c24, s46, c46 = math.sin(p.alpha24), math.cos(p.alpha24), math.sin(p.alpha46), math.cos(p.alpha46)
    c13, s13, c35, s35, c57, s57 = np.cos(th), np.sin(th), np.cos(a35), np.sin(a35), np.cos(a57), np.sin(a57)
    # Eq. (10): e3, e4, e5 = e4 x e3 S35 + e3 C35, e6 = e5 x e4 S46 + e4 C46, e7 = e6 x e5 S57 + e5 C57
    e3 = (c13, s13, 0.0 * th)
    e4 = (s13 * s24, -c13 * s24, np.full_like(th, c24))
    e5 = tuple(e3[i] * c35 + _cross(e4, e3)[i] * s35 for i in range(3))
    x45 = _cross(e5, e4)
    e6 = tuple(e4[i] * c46 + x45[i] * s46 for i in range(3))
    x56 = _cross(e6, e5)
    e7 = tuple(e5[i] * c57 + x56[i] * s57 for i in range(3))
    rho = (p.xc, p.yc, p.zc - p.a13)
    sq = 0.0
    for i in range(3):
        d = p.a24 * e3[i] + p.a35 * e4[i] + p.a46 * e5[i] + p.a57 * e6[i] + p.a68 * e7[i] - rho[i]
        sq = sq + d * d
    return np.sqrt(sq) / p.scale


def _cross(a: tuple[Any, Any, Any], b: tuple[Any, Any, Any]) -> tuple[Any, Any, Any]:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def solve_angles(p: RRRSParams, th: NDArray[np.float64]) -> tuple[list[tuple[NDArray[np.float64], NDArray[np.float64]]], list[str]]:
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
        a35 = np.arctan2(cr[1] * e4[1] + cr[2] * e4[2], qp[0] * tp[0] + qp[1] * tp[1] + qp[2] * tp[2])  # Eq. (19)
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
        "E": 4 * p.a46**2 * r4**2 + s46**2 * r3**2 - 4 * p.a46**2 * p.a68**2 * s46**2 + 4 * p.a24**2 * R2 * s46**2,
    }
