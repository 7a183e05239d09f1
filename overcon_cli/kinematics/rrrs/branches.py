"""Tracing the assembly branches of an RRRS linkage over the inputs alpha13.

Every sample, and :data:`~overcon_cli.kinematics.rrrs.params.CERT_POINTS` fixed points inside
every arc of the closure set (so that the verdict does not depend on the number of samples), gets
the closed-form root refined on Eq. (8) and is certified by the forward-kinematics residual.

A branch moves *genuinely* on an arc when alpha35 and alpha57 both vary there. A hinge is locked
when the range of its angle over the arc is ``<= LOCK_FLOOR`` rad, or, for a range below
``SUSPECT``, ``<= LOCK_FACTOR`` times its *data noise*: the largest change of that angle along the
arc when every input is perturbed by ``JIGGLE`` units of round-off (``JIGGLES`` deterministic
copies). So an exactly idle linkage stays idle under scaling and frame shifts even where rounding
makes its locked angle wander, while a genuine motion whose hinge turns by far less than a degree
still counts. A free hinge angle (S centre on the axis of hinge 3, coaxial hinges 2 and 3) counts
as locked.

Joint ranges are the extent of the motion traced: the shortest arc of the circle holding every
angle a hinge takes on the branch (samples and fixed points in order along the arc,
:func:`shortest_arc`), ``lo`` in (-180, 180] (an arc crossing 180 deg ends above 180); over
several arcs the shortest arc holding them all (:func:`circular_hull`). Branches that trade places
at the end of a turn are not unwrapped across the exchange (that made 360 degrees of a 196 degree
arc).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from overcon_cli.kinematics.rrrs.arcs import Arc, ClosureSet, branch_labels, sample_grid
from overcon_cli.kinematics.rrrs.chain import Trig, branch_angles, solve_points
from overcon_cli.kinematics.rrrs.params import (
    JIGGLE,
    JIGGLES,
    LOCK_FACTOR,
    LOCK_FLOOR,
    NUMERIC_KEYS,
    SUSPECT,
    TWO_PI,
    BoolArray,
    FloatArray,
    RRRSParams,
    U,
)
from overcon_cli.kinematics.rrrs.result import HINGES, Branch, Hinge
from overcon_cli.kinematics.se3 import wrap_angle, wrap_pi

if TYPE_CHECKING:
    from numpy.typing import NDArray

    from overcon_cli.kinematics.rrrs.algebra import Structure

__all__ = ["circular_hull", "locked_hinges", "shortest_arc", "trace_branch"]


CLOSING = math.pi / 2  #: a whole-turn trace whose last and first angles are closer than this is periodic


def shortest_arc(x: FloatArray, closed: bool = False) -> tuple[float, float]:
    """``[lo, hi]`` (radians, ``lo`` in (-pi, pi]) of the shortest arc of the circle holding every
    angle ``x`` a hinge takes along a branch, in the order traced.

    A branch is one analytic curve, so its trace holds exactly the angles between the smallest and
    the largest of it unwrapped; a full turn when those are a turn apart. With ``closed`` (the
    trace runs over a whole turn of the input) the step from the last angle back to the first
    counts when it is below :data:`CLOSING` (a periodic motion); where two branches trade places
    at the end of the turn it does not (unwrapping across that exchange is what made 360 degrees
    of an arc of 196).

    Parameters
    ----------
    x : ndarray
        The angles, radians, in the order traced.
    closed : bool
        The trace goes round a whole turn of the input.

    Returns
    -------
    (float, float)
        The arc.

    Examples
    --------
    >>> [round(float(np.degrees(v)), 6) for v in shortest_arc(np.radians([170.0, 180.0, -170.0]))]
    [170.0, 190.0]
    >>> [round(float(np.degrees(v)), 6) for v in shortest_arc(np.radians(np.arange(0.0, 360.0, 10.0)), True)]
    [0.0, 360.0]
    >>> [round(float(np.degrees(v)), 6) for v in shortest_arc(np.radians(np.arange(0.0, 360.0, 10.0)))]
    [0.0, 350.0]
    """
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return 0.0, 0.0
    if closed and x.size > 1 and abs(wrap_angle(float(x[0] - x[-1]))) < CLOSING:
        x = np.append(x, x[0])
    y = _unwrap(x)
    lo, hi = float(y.min()), float(y.max())
    width = hi - lo
    start = wrap_angle(lo)
    return start, start + (TWO_PI if width >= TWO_PI - 1e-12 else width)


def _unwrap(x: FloatArray) -> FloatArray:
    """``np.unwrap(x)`` of a 1-D array, value for value, computed only at the steps it changes.

    ``np.unwrap`` corrects the steps of at least pi (and NaN steps) and adds the running sum of
    the corrections; every other correction is +0.0, which leaves a running sum as it is (no
    correction is -0.0: it is the difference of two different numbers), so the sum is a running
    sum of the few corrections held between them.
    """
    dd = np.diff(x)
    big = np.flatnonzero(~(np.abs(dd) < math.pi))  # NaN steps too, as np.unwrap
    up = np.array(x, copy=True, dtype=float)
    if not big.size:
        up[1:] = x[1:] + 0.0
        return up
    db = dd[big]
    ddmod = np.mod(db - -math.pi, TWO_PI) + -math.pi
    np.copyto(ddmod, math.pi, where=(ddmod == -math.pi) & (db > 0))
    sums = np.concatenate([[0.0], (ddmod - db).cumsum()])
    counts = np.diff(np.concatenate([[0], big, [dd.size]]))
    up[1:] = x[1:] + np.repeat(sums, counts)
    return up


@dataclass(frozen=True)
class _ArcTrace:
    arc: Arc
    certified: bool
    ranges: dict[str, tuple[float, float]]
    noise: dict[str, float]


def _ranges(arc: Arc, angles: Mapping[str, FloatArray]) -> dict[str, tuple[float, float]]:
    lo13 = arc.start if not arc.full else -math.pi
    out = {"alpha13": (lo13, lo13 + arc.length)}
    out.update({k: shortest_arc(v, arc.full) for k, v in angles.items()})
    return out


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
    for i in range(JIGGLES):  # the closed form of p serves its copies (the case cannot change)
        b35, b57 = branch_angles(_jiggled(p, i), pts, labels, st)
        for k, a, b in (("alpha35", a35, b35), ("alpha57", a57, b57)):
            if k in noise:
                noise[k] = max(noise[k], float(np.max(np.abs(wrap_pi(b - a)))))
    return noise


Layout = tuple["NDArray[np.intp]", "NDArray[np.intp]", "NDArray[np.intp]"]


def _layout(arc: Arc, theta: FloatArray, extra: FloatArray) -> Layout:
    """Where the samples in ``arc`` and the fixed points ``extra`` go along it: ``(idx, where,
    take)``, the samples' indices in order along the arc, the insertion points of ``extra``
    among them (as for ``np.insert``) and the gather that merges ``(values at theta, values at
    extra)`` in that order. A whole turn over the shared sample grid is the same for every
    linkage: it is worked out once."""
    if arc.full and theta is sample_grid(theta.size):
        return _grid_layout(theta.size, arc.start, arc.length)
    inside = arc.contains(theta)
    idx = np.flatnonzero(inside)
    off_s = np.mod(theta[idx] - arc.start, TWO_PI)  # in order along the arc (alpha13 = pi is -pi)
    roll = int(np.argmin(off_s)) if idx.size else 0  # the samples are in order up to one wrap
    idx, off_s = np.roll(idx, -roll), np.roll(off_s, -roll)
    off_e = np.mod(extra - arc.start, TWO_PI)
    if not arc.full:
        off_e[0], off_e[-1] = 0.0, arc.length
    where = np.searchsorted(off_s, off_e, side="right")
    # np.insert's placement: the i-th new value goes to where[i] + (its rank among the new ones)
    at = where.copy()
    at[np.argsort(where, kind="mergesort")] += np.arange(where.size)
    take = np.empty(idx.size + where.size, dtype=np.intp)
    old = np.ones(take.size, dtype=bool)
    old[at] = False
    take[at] = theta.size + np.arange(where.size)
    take[old] = idx
    return idx, where, take


@lru_cache(maxsize=8)
def _grid_layout(samples: int, start: float, length: float) -> Layout:
    arc = Arc(start, length)
    out = _layout(arc, sample_grid(samples).copy(), arc.interior())
    for a in out:
        a.setflags(write=False)
    return out


def _trace_arc(
    p: RRRSParams,
    st: Structure,
    cs: ClosureSet,
    k: int,
    arc: Arc,
    theta: FloatArray,
    cert_tol: float,
    at_samples: tuple[FloatArray, FloatArray, FloatArray],
) -> _ArcTrace:
    """Certify an arc at its fixed interior points; the hinge angles traced (samples and fixed
    points, in order along the arc), their ranges and data noise."""
    extra = arc.interior()
    if not arc.full:
        extra = np.concatenate([[arc.start], extra, [arc.start + arc.length]])
    e35, e57, eres = solve_points(p, extra, branch_labels(cs, k, extra), st)
    # the ends of a partial arc are branch points: not certified
    cert_ok = bool(np.all((eres if arc.full else eres[1:-1]) <= cert_tol))
    idx, where, take = _layout(arc, theta, extra)
    a35 = np.concatenate([at_samples[0], e35])[take]  # = np.insert(at_samples[0][idx], where, e35)
    a57 = np.concatenate([at_samples[1], e57])[take]
    angles = {"alpha35": a35, "alpha57": a57}
    ranges = _ranges(arc, angles)
    small = [key for key in ("alpha35", "alpha57") if LOCK_FLOOR < ranges[key][1] - ranges[key][0] < SUSPECT]
    noise: dict[str, float] = {}
    if small:
        pts = np.insert(theta[idx], where, extra)
        noise = _data_noise(p, st, pts, branch_labels(cs, k, pts), a35, a57, small)
    return _ArcTrace(arc, cert_ok, ranges, noise)


def locked_hinges(
    st: Structure, ranges: Mapping[str, tuple[float, float]], noise: Mapping[str, float] | None = None
) -> tuple[Hinge, ...]:
    """Hinge angles that do not vary on an arc (the rule of the module docstring).

    Parameters
    ----------
    st : Structure
        The closed form of the linkage (a free alpha57 counts as locked).
    ranges : mapping
        ``[lo, hi]`` of each hinge angle over the arc, radians.
    noise : mapping, optional
        Data noise of the hinge angles whose range is suspect.

    Returns
    -------
    tuple of str
        The locked hinge angles, in the order alpha13, alpha35, alpha57.
    """
    noise = noise or {}
    out: list[Hinge] = [
        k for k in HINGES if ranges[k][1] - ranges[k][0] <= max(LOCK_FLOOR, LOCK_FACTOR * noise.get(k, 0.0))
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
    """The joint ranges of a branch, degrees: per hinge the shortest arc of the circle holding the
    arcs it traces on every interval of motion (the intervals themselves for alpha13)."""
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


def _arc_traces(
    p: RRRSParams,
    st: Structure,
    cs: ClosureSet,
    k: int,
    theta: FloatArray,
    cert_tol: float,
    at: tuple[FloatArray, FloatArray, FloatArray],
    notes: list[str],
) -> list[_ArcTrace]:
    """The certified arcs of motion of branch ``k``: those of the closure set, or else the runs of
    certified samples in it (with a note)."""
    traces = [
        _trace_arc(p, st, cs, k, arc, theta, cert_tol, at) for arc in cs.arcs if arc.length > LOCK_FLOOR
    ]
    if all(tr.certified for tr in traces):
        return traces
    notes.append(
        f"branch {k}: the algebraic closure set does not close at its fixed certification points; "
        "motion taken from runs of certified samples"
    )
    in_set = np.zeros(theta.size, dtype=bool)
    for arc in cs.arcs:
        in_set |= arc.contains(theta)
    runs = _runs(in_set & (at[2] <= cert_tol), theta)
    traces = [tr for a in runs if (tr := _trace_arc(p, st, cs, k, a, theta, cert_tol, at)).certified]
    return [tr for tr in traces if tr.arc.length > LOCK_FLOOR]


def trace_branch(
    p: RRRSParams,
    st: Structure,
    cs: ClosureSet,
    k: int,
    theta: FloatArray,
    tol: float,
    cert_tol: float,
    trig: Trig | None = None,
) -> tuple[Branch, list[str]]:
    """Follow branch ``k`` over the samples ``theta`` and certify its arcs of motion.

    Parameters
    ----------
    p : RRRSParams
        The linkage.
    st : Structure
        Its closed form.
    cs : ClosureSet
        Its algebraic closure set.
    k : int
        The branch (0 or 1: the closed-form root, swapped at tangencies).
    theta : ndarray
        Sample inputs alpha13, radians, increasing.
    tol : float
        Tolerance of the residual at the samples (which are reported ``closed``), relative to
        the link scale.
    cert_tol : float
        Tolerance that certifies an arc of motion at its fixed points (it decides the verdict, so
        it never depends on ``tol``).
    trig : (ndarray, ndarray), optional
        ``(sin(theta), cos(theta))`` when already known.

    Returns
    -------
    Branch
        The branch over the samples.
    list of str
        Notes on samples of the closure set that did not certify.
    """
    a35, a57, res = solve_points(p, theta, branch_labels(cs, k, theta), st, trig)
    notes: list[str] = []
    traces = _arc_traces(p, st, cs, k, theta, cert_tol, (a35, a57, res), notes)
    moving = (
        np.any([tr.arc.contains(theta) for tr in traces], axis=0) if traces else np.zeros(theta.size, bool)
    )
    closed = moving & (res <= tol)
    if np.any(moving & ~closed):
        notes.append(f"branch {k}: {int(np.sum(moving & ~closed))} samples of the motion above the tolerance")
    per_arc = [locked_hinges(st, tr.ranges, tr.noise) for tr in traces]
    genuine = any(not lk for lk in per_arc)
    locked = () if genuine else tuple(dict.fromkeys(x for lk in per_arc for x in lk))
    motion = tuple(sorted(iv for tr in traces for iv in tr.arc.degrees()))
    max_res = float(res[closed].max()) if closed.any() else float(res.max())
    interval_ranges = tuple(
        {key: [math.degrees(v[0]), math.degrees(v[1])] for key, v in tr.ranges.items()} for tr in traces
    )
    branch = Branch(
        label=_branch_label(st, k, cs),
        alpha35=a35,
        alpha57=a57,
        residual=res,
        closed=closed,
        motion=motion,
        joint_ranges_deg=_merge_ranges(traces),
        interval_ranges_deg=interval_ranges,
        locked=locked,
        genuine=genuine,
        max_residual=max_res,
        min_residual=float(res.min()),
        full_rotation=any(tr.arc.full for tr in traces),
    )
    return branch, notes
