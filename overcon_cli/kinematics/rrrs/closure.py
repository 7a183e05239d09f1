"""RRRS loop closure of Section 3 (Fig. 2, Eqs. 7-26): mobile, idle, rigid or unassemblable.

Geometry
--------
Hinge 1 is the ground axis ``e2 = z`` (``e1 = x``); the unit vectors follow the recurrent equation
(Eq. 7) ``e_k = (e_j x e_i) sin(alpha_ik) + e_i cos(alpha_ik)`` and the loop closes when (Eq. 8)

    a13 e2 + a24 e3 + a35 e4 + a46 e5 + a57 e6 + a68 e7 = (xc, yc, zc).

Every ``e_k`` (k >= 3) is ``Rz(alpha13)`` applied to its value at ``alpha13 = 0``, and the distal
chain ``e5, e6, e7`` is turned by ``alpha35`` about the hinge-2 axis ``u = (0, -S24, C24)`` of
that frame. With ``h = zc - a13``, ``alpha = xc S13 - yc C13`` and ``beta = xc C13 + yc S13``
the closure in the frame of link 1 reads ``Rot_u(alpha35) W(alpha57) = T(alpha13)`` with

    W = (a46 + a68 C57, a57 fy + a68 fz S57, a57 fz - a68 fy S57),
    T = (beta - a24, -alpha + a35 S24, h - a35 C24),
    fy = -sin(alpha24 + alpha46), fz = cos(alpha24 + alpha46).

A rotation about ``u`` keeps ``u . W`` and ``|W|``, so the closure is equivalent to (Eqs. 21, 22)

    2 a46 a68 C57 = P := r3 - 2 a35 S24 alpha - 2 a24 beta,
    a68 S46 S57   = Q := S24 alpha + r4,
    r3 = R^2 + h^2 + a24^2 + a35^2 - a46^2 - a57^2 - a68^2 - 2 a35 h C24,
    r4 = C24 h - a57 C46 - a35,

plus alpha35 = the angle about ``u`` from the projection of ``W`` to that of ``T`` (Eq. 19).
Eliminating alpha57 (C57^2 + S57^2 = 1) gives the overconstraint (Eq. 23, with the square on S46
that the OCR copy lost) ``F = S46^2 P^2 + 4 a46^2 (Q^2 - a68^2 S46^2) = 0``, i.e. Eq. (24)
``A alpha^2 + B alpha + C beta + D alpha beta + E = 0`` with (signs of B and C as re-derived)

    A = 4 a46^2 S24^2 + 4 a35^2 S24^2 S46^2 - 4 a24^2 S46^2
    B = 8 a46^2 r4 S24 - 4 a35 r3 S24 S46^2
    C = -4 a24 r3 S46^2
    D = 8 a24 a35 S24 S46^2
    E = 4 a46^2 r4^2 + S46^2 r3^2 - 4 a46^2 a68^2 S46^2 + 4 a24^2 R^2 S46^2.

With ``psi = alpha13 - phi`` (``phi`` the azimuth of the S centre) F is a trigonometric polynomial
of degree 2 in psi. Where ``a46 S46 a68 != 0`` each alpha13 has at most one closure, so the
linkage closes on an interval exactly when F vanishes identically (and then at every alpha13),
and a rigid linkage closes at the (at most 4) roots of F. Where ``a46 = 0`` (or ``S46 = 0``) the
resultant degenerates to ``P = 0`` (``Q = 0``), a trigonometric polynomial of degree 1, and
alpha57 has two branches ``C57 = +-sqrt(1 - S57^2)`` (``S57 = +-sqrt(1 - C57^2)``), defined where
``|Q| <= a68 |S46|`` (``|P| <= 2 a46 a68``); the branches meet at the ends of those intervals.

Decision rule
-------------
1. *Algebra.* The identity "closes on an interval" is decided on the trigonometric coefficients
   of the relevant polynomial (F, P or Q, and P and Q where alpha57 is free): a coefficient counts
   as zero when ``|c| <= IDENTITY_FACTOR * err(c)``, ``err`` a first-order bound of the rounding
   of the data (half an ulp of every input, including ``a13`` and ``zc`` separately) and of the
   arithmetic. The bound is scale-free and covers a frame shift (margins.py: exact members use
   <= 0.6 % of the threshold; 1e-9 off a family exceeds it 7e3-6e4 times, still 70 times after
   a 1000 L frame shift).
2. *Certification by forward kinematics.* Every sample (and 62 fixed points inside every interval,
   so that the verdict does not depend on ``samples``) gets the closed-form root, refined by
   :data:`GN_STEPS` Gauss-Newton steps on Eq. (8) wherever its residual is above the rounding
   floor (where Eq. 21 or 22 is ill-conditioned, both signs of the other are tried and the one
   that closes, or continues the previous point, is kept); it counts as closed only if the
   residual of Eq. (8), from the unit vectors of Eq. (7)/(10), is
   ``<= max(tol, 64 u M / scale) * scale`` (``u`` the unit round-off, ``M`` the sum of the
   absolute inputs). Isolated assemblies of a rigid linkage are the roots of the polynomial
   (with its extrema that vanish within the rounding band: tangential assemblies), refined by
   Gauss-Newton on the full 3 x 3 system; roots a rounding band apart are one assembly.
   Two-branch closed forms swap labels at interior tangencies, so that every branch is an
   analytic curve, and the ends of the intervals are branch points where the motion passes from
   one branch to the other.
3. *Genuine motion.* A branch moves genuinely on an interval of alpha13 when alpha35 and alpha57
   both vary there. A hinge is locked when the unwrapped range of its angle over the interval is
   ``<= LOCK_FLOOR`` rad, or, for a range below ``SUSPECT``, ``<= LOCK_FACTOR`` times its *data
   noise*: the largest change of that angle along the interval when every input is perturbed by
   ``JIGGLE`` units of round-off (``JIGGLES`` deterministic copies). So an exactly idle linkage
   stays idle under scaling and frame shifts even where rounding makes its locked angle wander
   (small links near a degenerate placement), while a genuine motion whose hinge turns by far less
   than a degree still counts. A free hinge angle (S centre on the axis of hinge 3, coaxial
   hinges 2 and 3) counts as locked.

>>> p = RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5, name="bennett-spherical")
>>> c = solve(p, samples=720)
>>> c.verdict, len(c.branches), c.full_rotation
('mobile', 2, False)
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from overcon_cli.kinematics.rrrs.algebra import (
    Arc,
    ClosureSet,
    Structure,
    _arcs_within,
    _labels,
    structure,
)
from overcon_cli.kinematics.rrrs.chain import (
    _Geo,
    _geo,
    _perp_norm,
    _rot_u,
    _target,
    _w,
    branch_angles,
    closure_residual,
    solve_points,
    unit_vectors,
)
from overcon_cli.kinematics.rrrs.params import (
    DEFAULT_TOL,
    JIGGLE,
    JIGGLES,
    LOCK_FACTOR,
    LOCK_FLOOR,
    MERGE_FACTOR,
    NUMERIC_KEYS,
    RESIDUAL_FACTOR,
    SUSPECT,
    TWO_PI,
    BoolArray,
    FloatArray,
    RRRSParams,
    U,
)
from overcon_cli.kinematics.se3 import wrap_angle, wrap_pi

if TYPE_CHECKING:
    from numpy.typing import NDArray

__all__ = ["HINGE", "Branch", "Closure", "circular_hull", "closure_set", "sample_grid", "solve"]

# ------------------------------------------------------------------------------ results


@dataclass(frozen=True, eq=False)
class Branch:
    """One closed-form assembly branch over the samples of alpha13.

    Attributes
    ----------
    label : str
        Which root of Eq. (21)/(22) the branch takes.
    alpha35, alpha57 : ndarray
        Refined hinge angles at the samples, radians.
    residual : ndarray
        Residual of Eq. (8) at the samples, relative to ``scale``.
    closed : ndarray of bool
        Sample certified closed: inside the algebraic closure set and residual <= tolerance.
    motion : tuple of (float, float)
        Intervals of alpha13 (degrees, within [-180, 180]) on which the branch closes.
    joint_ranges_deg : dict
        ``{"alpha13": [min, max], "alpha35": ..., "alpha57": ...}`` over the motion, degrees;
        on each interval a hinge angle is unwrapped and shifted by whole turns so that its
        minimum is in (-180, 180] (a hinge that turns through 180 deg ends above 180); over
        several intervals it is the shortest arc of the circle holding them all
        (:func:`circular_hull`). ``alpha13`` spans the motion intervals.
    interval_ranges_deg : tuple of dict
        The same per interval of the algebraic closure set (an interval crossing 180 deg is one).
    locked : tuple of str
        Hinge angles that do not vary over the motion (empty when genuine).
    genuine : bool
        Closes on an interval on which every hinge angle varies.
    max_residual : float
        Largest residual on the motion (over all samples when there is no motion).
    min_residual : float
        Smallest residual over the samples.
    full_rotation : bool
        Closes at every alpha13.
    """

    label: str
    alpha35: FloatArray
    alpha57: FloatArray
    residual: FloatArray
    closed: BoolArray
    motion: tuple[tuple[float, float], ...]
    joint_ranges_deg: dict[str, list[float]]
    interval_ranges_deg: tuple[dict[str, list[float]], ...]
    locked: tuple[str, ...]
    genuine: bool
    max_residual: float
    min_residual: float
    full_rotation: bool


@dataclass(frozen=True, eq=False)
class Closure:
    """Result of :func:`solve`.

    Attributes
    ----------
    params : RRRSParams
        The linkage solved.
    alpha13 : ndarray
        The sample inputs, radians (:func:`sample_grid`).
    verdict : str
        ``mobile``, ``idle``, ``rigid`` or ``unassemblable``.
    reason : str
        One line: for idle which hinge is locked and why, for rigid the isolated inputs.
    assembly_deg : tuple of float
        Isolated alpha13 (degrees) where a rigid (or idly spinning) linkage closes.
    assemblies : tuple of (float, float, float)
        (alpha13, alpha35, alpha57) in degrees at those inputs, each certified.
    branches : tuple of Branch
    branch_points_deg : tuple of float
        alpha13 where two branches meet and the motion passes from one to the other.
    full_rotation : bool
        Some branch closes at every alpha13.
    tol : float
        Tolerance asked for (relative to scale).
    tol_used : float
        Tolerance applied: ``max(tol, rounding floor)``, relative to scale.
    case : str
        Closed form used (see :class:`Structure`).
    identity : bool
        Whether the overconstraint vanishes identically (within its error bound).
    notes : tuple of str
        Remarks on the certification (samples of the algebraic closure set that did not close).
    """

    params: RRRSParams
    alpha13: FloatArray
    verdict: str
    reason: str
    assembly_deg: tuple[float, ...]
    assemblies: tuple[tuple[float, float, float], ...]
    branches: tuple[Branch, ...]
    branch_points_deg: tuple[float, ...]
    full_rotation: bool
    tol: float
    tol_used: float
    case: str
    identity: bool
    notes: tuple[str, ...] = field(default=())

    @property
    def mobile(self) -> bool:
        """True only for the verdict ``mobile``."""
        return self.verdict == "mobile"

    @property
    def motion(self) -> tuple[tuple[float, float], ...]:
        """Union (as listed) of the branches' intervals of motion, degrees."""
        if self.full_rotation:
            return ((-180.0, 180.0),)
        seen: list[tuple[float, float]] = []
        for b in self.branches:
            for iv in b.motion:
                if not any(abs(iv[0] - s[0]) < 1e-9 and abs(iv[1] - s[1]) < 1e-9 for s in seen):
                    seen.append(iv)
        return tuple(sorted(seen))

    @property
    def max_residual(self) -> float:
        """Largest residual on the motion of the moving branches (over all samples if none)."""
        moving = [b.max_residual for b in self.branches if b.motion]
        return max(moving) if moving else max(b.max_residual for b in self.branches)

    @property
    def min_residual(self) -> float:
        """Smallest residual over all branches and samples."""
        return min(b.min_residual for b in self.branches)

    def to_dict(self) -> dict[str, object]:
        """JSON-ready summary (no per-sample arrays).

        Returns
        -------
        dict
            The verdict, reason, case, tolerances, motion, assemblies, branch points, per-branch
            summaries and notes, in plain lists and numbers.
        """
        return {
            "name": self.params.name,
            "verdict": self.verdict,
            "mobile": self.mobile,
            "reason": self.reason,
            "case": self.case,
            "tol": self.tol,
            "tol_used": self.tol_used,
            "full_rotation": self.full_rotation,
            "motion": [list(m) for m in self.motion],
            "assembly_deg": list(self.assembly_deg),
            "assemblies": [list(a) for a in self.assemblies],
            "branch_points_deg": list(self.branch_points_deg),
            "branches": [
                {
                    "label": b.label,
                    "motion": [list(m) for m in b.motion],
                    "joint_ranges_deg": b.joint_ranges_deg,
                    "interval_ranges_deg": list(b.interval_ranges_deg),
                    "locked": list(b.locked),
                    "genuine": b.genuine,
                    "full_rotation": b.full_rotation,
                    "max_residual": b.max_residual,
                    "min_residual": b.min_residual,
                }
                for b in self.branches
            ],
            "notes": list(self.notes),
        }


# ------------------------------------------------------------------------------ solve


def sample_grid(samples: int) -> FloatArray:
    """``samples`` equally spaced alpha13 in (-pi, pi], radians (the last one is pi).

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
    return np.asarray(math.pi * (2.0 * (np.arange(samples) + 1.0) / samples - 1.0))


def _tolerance(p: RRRSParams, tol: float) -> float:
    return max(tol, RESIDUAL_FACTOR * U * p.magnitude / p.scale)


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
    >>> cs = closure_set(structure(RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)))
    >>> len(cs.arcs), len(cs.folds)
    (2, 4)
    """
    if not st.identity:
        return ClosureSet(())
    if st.inequality is None:
        return ClosureSet((Arc(-math.pi, TWO_PI),))
    X, xmax = st.inequality
    return _arcs_within(X, xmax, st.phi)


def _unwrapped_range(x: FloatArray) -> tuple[float, float]:
    """``[lo, hi]`` of the unwrapped angle, shifted by whole turns so that ``lo`` is in (-pi, pi]."""
    y = np.unwrap(x)
    lo, hi = float(y.min()), float(y.max())
    shift = lo - wrap_angle(lo)
    return lo - shift, hi - shift


@dataclass(frozen=True)
class _ArcTrace:
    arc: Arc
    certified: bool
    ranges: dict[str, tuple[float, float]]
    noise: dict[str, float]


def _jiggled(p: RRRSParams, i: int) -> RRRSParams:
    """``p`` with every input scaled by ``1 +- JIGGLE u`` (a fixed sign pattern per ``i``)."""
    vals = {}
    for j, key in enumerate(NUMERIC_KEYS):
        sign = 1.0 if ((((i + 1) * 2654435761) >> (j + 3)) & 1) else -1.0
        vals[key] = getattr(p, key) * (1.0 + sign * JIGGLE * U)
    return RRRSParams(**vals, name=p.name)


def _data_noise(
    p: RRRSParams,
    st: Structure,
    pts: FloatArray,
    labels: NDArray[np.int_],
    a35: FloatArray,
    a57: FloatArray,
    keys: Sequence[str],
) -> dict[str, float]:
    """Largest change of the hinge angles ``keys`` at ``pts`` over the perturbed copies of ``p``."""
    noise = dict.fromkeys(keys, 0.0)
    used = 0
    for i in range(JIGGLES):
        q = _jiggled(p, i)
        sq = structure(q)
        if sq.case != st.case:
            continue
        used += 1
        b35, b57 = branch_angles(q, pts, labels, sq)
        for k, a, b in (("alpha35", a35, b35), ("alpha57", a57, b57)):
            if k in noise:
                noise[k] = max(noise[k], float(np.max(np.abs(wrap_pi(b - a)))))
    return noise if used else dict.fromkeys(keys, math.inf)


def _trace_arc(
    p: RRRSParams,
    st: Structure,
    cs: ClosureSet,
    k: int,
    arc: Arc,
    theta: FloatArray,
    tol: float,
    at_samples: tuple[FloatArray, FloatArray, FloatArray],
) -> _ArcTrace:
    """Certify an arc at its samples and 62 fixed interior points; ranges and data noise there."""
    inside = arc.contains(theta)
    extra = arc.interior()
    if not arc.full:
        extra = np.concatenate([[arc.start], extra, [arc.start + arc.length]])
    e35, e57, eres = solve_points(p, extra, _labels(cs, k, extra), st)
    lo13 = arc.start if not arc.full else -math.pi
    if arc.full:  # samples and extra points are each in order from -pi: merge them in O(n)
        where = np.searchsorted(theta, extra)
        pts = np.insert(theta, where, extra)
        a35 = np.insert(at_samples[0], where, e35)
        a57 = np.insert(at_samples[1], where, e57)
        cert_ok = bool(np.all(at_samples[2] <= tol) and np.all(eres <= tol))
        ranges = {
            "alpha13": (lo13, lo13 + arc.length),
            "alpha35": _unwrapped_range(a35),
            "alpha57": _unwrapped_range(a57),
        }
    else:
        pts = np.concatenate([theta[inside], extra])
        a35 = np.concatenate([at_samples[0][inside], e35])
        a57 = np.concatenate([at_samples[1][inside], e57])
        res = np.concatenate([at_samples[2][inside], eres])
        cert = np.ones(pts.size, dtype=bool)
        off = np.mod(pts - arc.start, TWO_PI)
        n_in = int(inside.sum())  # the ends are branch points: first and last, not certified
        off[n_in] = 0.0
        off[-1] = arc.length
        cert[[n_in, pts.size - 1]] = False
        order = np.argsort(off, kind="stable")
        pts, a35, a57, res, cert = pts[order], a35[order], a57[order], res[order], cert[order]
        cert_ok = bool(np.all(res[cert] <= tol))
        ranges = {
            "alpha13": (lo13, lo13 + arc.length),
            "alpha35": _unwrapped_range(a35),
            "alpha57": _unwrapped_range(a57),
        }
    small = [key for key in ("alpha35", "alpha57") if LOCK_FLOOR < ranges[key][1] - ranges[key][0] < SUSPECT]
    noise = _data_noise(p, st, pts, _labels(cs, k, pts), a35, a57, small) if small else {}
    return _ArcTrace(arc, cert_ok, ranges, noise)


def _locked(
    st: Structure, ranges: Mapping[str, tuple[float, float]], noise: Mapping[str, float] | None = None
) -> tuple[str, ...]:
    """Hinge angles that do not vary on an interval (see the module docstring, rule 3)."""
    noise = noise or {}
    out = [
        k
        for k in ("alpha13", "alpha35", "alpha57")
        if ranges[k][1] - ranges[k][0] <= max(LOCK_FLOOR, LOCK_FACTOR * noise.get(k, 0.0))
    ]
    if st.case in ("a68=0", "coaxial-23") and "alpha57" not in out:
        out.append("alpha57")
    return tuple(out)


def _runs(mask: BoolArray, theta: FloatArray) -> list[Arc]:
    """Arcs spanned by runs of >= 2 consecutive True samples (cyclic): the fallback motion."""
    n = mask.size
    if mask.all():
        return [Arc(-math.pi, TWO_PI)]
    if not mask.any():
        return []
    step = TWO_PI / n
    start = int(np.argmin(mask))
    arcs: list[Arc] = []
    run: list[int] = []
    for j in range(1, n + 2):
        i = (start + j) % n
        if mask[i] and j <= n:
            run.append(i)
            continue
        if len(run) >= 2:
            arcs.append(Arc(float(theta[run[0]]), step * (len(run) - 1)))
        run = []
    return arcs


def _branch_label(st: Structure, k: int, cs: ClosureSet) -> str:
    swap = " (swaps at tangencies)" if cs.tangencies else ""
    if st.case == "a46=0":
        return ("C57 >= 0" if k == 0 else "C57 <= 0") + swap
    if st.case == "S46=0":
        return ("S57 >= 0" if k == 0 else "S57 <= 0") + swap
    if st.case in ("a68=0", "coaxial-23"):
        return "alpha57 free (set to 0)"
    return "unique (Eqs. 21-22)"


def _merge_ranges(traces: Sequence[_ArcTrace]) -> dict[str, list[float]]:
    """Per angle, the shortest arc of the circle that holds every interval's range (degrees)."""
    keys = dict.fromkeys(k for tr in traces for k in tr.ranges)
    return {
        key: circular_hull(
            [(math.degrees(lo), math.degrees(hi)) for tr in traces for lo, hi in [tr.ranges[key]]]
        )
        for key in keys
    }


def circular_hull(ranges: Sequence[tuple[float, float]]) -> list[float]:
    """The shortest ``[lo, hi]`` (degrees, ``lo`` in (-180, 180]) that holds every range modulo 360.

    Ranges that are the same angles a turn apart count once: ``[-180, 0]`` and ``[180, 360]``
    give ``[180, 360]``, not 540 degrees of travel. Ranges that cover the circle give a full
    turn (more when one range alone turns further).

    Examples
    --------
    >>> circular_hull([(-180.0, -0.0), (180.0, 360.0)])
    [180.0, 360.0]
    >>> circular_hull([(10.0, 20.0), (170.0, 190.0)])
    [10.0, 190.0]
    >>> circular_hull([(170.0, 190.0), (-175.0, -150.0)])
    [170.0, 210.0]
    """
    if len(ranges) == 1:
        return [float(ranges[0][0]), float(ranges[0][1])]
    spans = [hi - lo for lo, hi in ranges]
    widest = max(spans)
    starts = [lo % 360.0 for lo, _ in ranges]
    best: tuple[float, float] | None = None
    for c in starts:
        length = max((s - c) % 360.0 + w for s, w in zip(starts, spans, strict=True))
        if best is None or length < best[1] - 1e-9:
            best = (c, length)
    assert best is not None
    c, length = best
    if length >= 360.0:
        length = max(360.0, widest)
    lo = c - 360.0 if c > 180.0 else c
    return [lo, lo + length]


def _trace_branch(
    p: RRRSParams, st: Structure, cs: ClosureSet, k: int, theta: FloatArray, tol: float
) -> tuple[Branch, list[str]]:
    a35, a57, res = solve_points(p, theta, _labels(cs, k, theta), st)
    at = (a35, a57, res)
    in_set = np.zeros(theta.size, dtype=bool)
    for arc in cs.arcs:
        in_set |= arc.contains(theta)
    closed = in_set & (res <= tol)
    notes: list[str] = []
    traces = [_trace_arc(p, st, cs, k, arc, theta, tol, at) for arc in cs.arcs if arc.length > LOCK_FLOOR]
    if not all(tr.certified for tr in traces) or bool(np.any(in_set & ~closed)):
        notes.append(
            f"branch {k}: closure not certified at {int(np.sum(in_set & ~closed))} samples of "
            "the algebraic closure set; motion taken from runs of certified samples"
        )
        traces = [_trace_arc(p, st, cs, k, a, theta, tol, at) for a in _runs(closed, theta)]
        traces = [tr for tr in traces if tr.certified and tr.arc.length > LOCK_FLOOR]
        closed &= np.any([tr.arc.contains(theta) for tr in traces], axis=0) if traces else False
    per_arc = [_locked(st, tr.ranges, tr.noise) for tr in traces]
    genuine = any(not lk for lk in per_arc)
    locked = () if genuine else tuple(dict.fromkeys(x for lk in per_arc for x in lk))
    motion = tuple(sorted(iv for tr in traces for iv in tr.arc.degrees()))
    max_res = float(res[closed].max()) if closed.any() else float(res.max())
    interval_ranges = tuple(
        {key: [math.degrees(v[0]), math.degrees(v[1])] for key, v in tr.ranges.items()} for tr in traces
    )
    branch = Branch(
        _branch_label(st, k, cs),
        a35,
        a57,
        res,
        closed,
        motion,
        _merge_ranges(traces),
        interval_ranges,
        locked,
        genuine,
        max_res,
        float(res.min()),
        any(tr.arc.full for tr in traces),
    )
    return branch, notes


def _refine_assembly(
    p: RRRSParams, g: _Geo, th: float, a35: float, a57: float, iters: int = 60
) -> tuple[float, float, float, float]:
    """Gauss-Newton on the 3 x 3 system (alpha13, alpha35, alpha57) of Eq. (8); keeps the best iterate."""
    x = np.array([th, a35, a57], dtype=float)
    uy, uz = -g.s24, g.c24

    def fk(v: FloatArray) -> float:
        return float(closure_residual(p, v[0:1], v[1:2], v[2:3])[0])

    best, best_res = x.copy(), fk(x)
    for _ in range(iters):
        T, al, be = _target(p, g, x[0:1])
        c35, s35, c57, s57 = np.cos(x[1:2]), np.sin(x[1:2]), np.cos(x[2:3]), np.sin(x[2:3])
        W, dW = _w(p, g, c57, s57)
        V = _rot_u(g, W, c35, s35)
        r = np.array([float(V[i][0] - T[i][0]) for i in range(3)])
        J1 = [float(uy * V[2][0] - uz * V[1][0]), float(uz * V[0][0]), float(-uy * V[0][0])]
        J2 = [float(v[0]) for v in _rot_u(g, dW, c35, s35)]
        J = np.array([[float(al[0]), J1[0], J2[0]], [float(be[0]), J1[1], J2[1]], [0.0, J1[2], J2[2]]])
        step = np.linalg.lstsq(J, -r, rcond=1e-13)[0]
        x = x + step
        res = fk(x)
        if res < best_res:
            best, best_res = x.copy(), res
        if float(np.max(np.abs(step))) < 1e-15 or best_res == 0.0:
            break
    return wrap_angle(float(best[0])), wrap_angle(float(best[1])), wrap_angle(float(best[2])), best_res


def _assembly_candidates(st: Structure, cs: ClosureSet) -> list[float]:
    """alpha13 candidates (radians) for isolated closures."""
    pts = [a.start for a in cs.arcs if a.length <= LOCK_FLOOR]
    if not st.identity:
        poly = next(c for c in st.conditions if not c.identically_zero())
        pts += [float(x) + st.phi for x in poly.roots()]
    return [wrap_angle(x) for x in pts]


def _assemblies(p: RRRSParams, st: Structure, cs: ClosureSet, tol: float) -> list[tuple[float, float, float]]:
    """Certified isolated assemblies (alpha13, alpha35, alpha57), radians, sorted by alpha13."""
    g = _geo(p)
    found: list[tuple[float, float, float]] = []
    for th in _assembly_candidates(st, cs):
        for k in range(st.n_branches):
            a35, a57 = branch_angles(p, np.array([th]), k, st)
            x = _refine_assembly(p, g, th, float(a35[0]), float(a57[0]))
            if x[3] > tol:
                continue
            if any(
                abs(wrap_angle(x[0] - f[0])) < 1e-7
                and abs(wrap_angle(x[1] - f[1])) < 1e-5
                and abs(wrap_angle(x[2] - f[2])) < 1e-5
                for f in found
            ):
                continue
            found.append(x[:3])
    return _merge_unresolved(st, sorted(found))


def _merge_unresolved(
    st: Structure, found: list[tuple[float, float, float]]
) -> list[tuple[float, float, float]]:
    """Merge assemblies that a (near-)multiple root splits into several within its rounding band.

    Two neighbours are one assembly when the deciding polynomial stays within
    ``MERGE_FACTOR`` times its rounding bound all the way between them and the hinge angles
    are close; the middle member of each group represents it.
    """
    if len(found) < 2 or st.identity:
        return found
    poly = next(c for c in st.conditions if not c.identically_zero())
    band = MERGE_FACTOR * poly.error

    def same(a: tuple[float, float, float], b: tuple[float, float, float]) -> bool:
        d = wrap_angle(b[0] - a[0])
        if abs(wrap_angle(b[1] - a[1])) > 1e-2 or abs(wrap_angle(b[2] - a[2])) > 1e-2 or abs(d) > 0.1:
            return False
        psi = a[0] - st.phi + d * np.linspace(0.0, 1.0, 17)
        return bool(np.all(np.abs(poly(psi)) <= band))

    groups: list[list[tuple[float, float, float]]] = []
    for x in found:
        for grp in groups:
            if same(grp[-1], x):
                grp.append(x)
                break
        else:
            groups.append([x])
    if len(groups) > 1 and same(groups[-1][-1], groups[0][0]):  # across +-180 deg
        groups[0] = groups.pop() + groups[0]
    return sorted(grp[len(grp) // 2] for grp in groups)


def _free_at(p: RRRSParams, st: Structure, th: float, a57: float) -> str:
    """Name of a hinge angle that spins freely at an isolated assembly, or ''."""
    if st.case in ("a68=0", "coaxial-23"):
        return "alpha57"
    g = _geo(p)
    T, _, _ = _target(p, g, np.array([th]))
    W, _ = _w(p, g, np.cos(np.array([a57])), np.sin(np.array([a57])))
    eps = 1e3 * U * p.magnitude
    if float(_perp_norm(g, W)[0]) <= eps and float(_perp_norm(g, T)[0]) <= eps:
        return "alpha35"
    return ""


HINGE = {"alpha13": "hinge 1", "alpha35": "hinge 2", "alpha57": "hinge 3"}


def _coaxial_13(p: RRRSParams, th: float, a35: float, a57: float) -> bool:
    """Hinge 3 lies on the axis of hinge 1 at this configuration."""
    e3, e4, e5, e6, _ = unit_vectors(p, np.array([th]), np.array([a35]), np.array([a57]))
    if math.hypot(float(e6[0][0]), float(e6[1][0])) > 1e-6:
        return False
    o3 = [p.a24 * float(e3[i][0]) + p.a35 * float(e4[i][0]) + p.a46 * float(e5[i][0]) for i in range(3)]
    return math.hypot(o3[0], o3[1]) <= 1e-6 * p.scale


def _idle_reason(p: RRRSParams, st: Structure, branches: Sequence[Branch], theta: FloatArray) -> str:
    why: list[str] = []
    fl = set(st.flags)
    if "R=0" in fl:
        why.append("the S centre lies on the axis of hinge 1 (R = 0): the loop only turns about that axis")
    if "coaxial-12" in fl:
        why.append("hinges 1 and 2 are coaxial (a24 = 0, sin alpha24 = 0): they counter-rotate")
    if st.case == "a68=0":
        why.append("the S centre lies on the axis of hinge 3 (a68 = 0): hinge 3 spins idly")
    if st.case == "coaxial-23":
        why.append("hinges 2 and 3 are coaxial (a46 = 0, sin alpha46 = 0): they counter-rotate")
    for b in branches:
        if not b.motion or b.genuine:
            continue
        locked = ", ".join(
            f"{HINGE[x]} ({x} = {b.joint_ranges_deg[x][0]:.6g} deg)"
            for x in b.locked
            if x in b.joint_ranges_deg
        )
        i = int(np.argmax(b.closed)) if b.closed.any() else 0
        if "alpha35" in b.locked and _coaxial_13(
            p, float(theta[i]), float(b.alpha35[i]), float(b.alpha57[i])
        ):
            why.append(
                f"branch '{b.label}': {locked} locked: hinge 3 lies on the axis of hinge 1, the links "
                "between them counter-rotate while hinge 2 and the S joint stay still"
            )
        elif locked:
            why.append(f"branch '{b.label}': {locked} locked over the motion")
    return "; ".join(dict.fromkeys(why)) or "closes on an interval with a hinge locked"


def _verdict(
    p: RRRSParams,
    st: Structure,
    branches: Sequence[Branch],
    theta: FloatArray,
    assemblies: Sequence[tuple[float, float, float]],
    th_deg: Sequence[float],
) -> tuple[str, str]:
    listed = ", ".join(f"{x:.6g}" for x in th_deg)
    if any(b.genuine for b in branches):
        return "mobile", "every hinge moves on branch " + ", ".join(
            f"'{b.label}'" for b in branches if b.genuine
        )
    if any(b.motion for b in branches):
        return "idle", _idle_reason(p, st, branches, theta)
    free = next((f for a in assemblies if (f := _free_at(p, st, a[0], a[2]))), "")
    if free:
        where = (
            "the S centre lies on its axis"
            if free == "alpha57"
            else "the S centre lies on the axis of hinge 2"
        )
        return "idle", f"closes only at alpha13 = {listed} deg, where {HINGE[free]} spins idly ({where})"
    if assemblies:
        return "rigid", f"closes only at isolated inputs alpha13 = {listed} deg"
    smallest = min(b.min_residual for b in branches)
    return (
        "unassemblable",
        f"Eq. (8) has no solution at any alpha13 (smallest residual {smallest:.3g} of the link scale)",
    )


def _distinct(xs: Sequence[float], sep: float = 1e-5) -> tuple[float, ...]:
    out: list[float] = []
    for x in xs:
        if not out or x - out[-1] > sep:
            out.append(x)
    return tuple(out)


def solve(p: RRRSParams, samples: int = 3600, tol: float = DEFAULT_TOL) -> Closure:
    """Classify the loop closure of an RRRS linkage and follow every assembly branch.

    Parameters
    ----------
    p : RRRSParams
        The linkage.
    samples : int
        Number of equally spaced alpha13 in (-180, 180] at which the branches are reported
        (the verdict does not depend on it).
    tol : float
        Certification tolerance of the residual of Eq. (8), relative to ``p.scale``; the
        rounding floor ``RESIDUAL_FACTOR * u * M / scale`` is applied when larger. Finite, > 0.

    Returns
    -------
    Closure
        The verdict with its reason, the branches over the samples and the isolated assemblies.

    Raises
    ------
    ValueError
        If ``samples < 3`` or ``tol`` is not finite and > 0.
    """
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 3:
        raise ValueError(f"samples must be an integer >= 3, got {samples!r}")
    if isinstance(tol, bool) or not isinstance(tol, (int, float)) or not math.isfinite(tol) or tol <= 0:
        raise ValueError(f"tol must be finite and > 0, got {tol!r}")
    st = structure(p)
    theta = sample_grid(int(samples))
    tol_used = _tolerance(p, float(tol))
    cs = closure_set(st)
    traced = [_trace_branch(p, st, cs, k, theta, tol_used) for k in range(st.n_branches)]
    branches = tuple(b for b, _ in traced)
    notes = tuple(n for _, ns in traced for n in ns)
    moving = any(b.motion for b in branches)
    assemblies = [] if moving else _assemblies(p, st, cs, tol_used)
    asm_deg = tuple((math.degrees(a[0]), math.degrees(a[1]), math.degrees(a[2])) for a in assemblies)
    th_deg = _distinct(sorted(a[0] for a in asm_deg))
    verdict, reason = _verdict(p, st, branches, theta, assemblies, th_deg)
    bp = tuple(math.degrees(x) for x in cs.branch_points) if moving and st.n_branches == 2 else ()
    return Closure(
        p,
        theta,
        verdict,
        reason,
        th_deg,
        asm_deg,
        branches,
        bp,
        any(b.full_rotation for b in branches),
        float(tol),
        tol_used,
        st.case,
        st.identity,
        notes,
    )
