"""How far one motor can turn with the others held: the 1-DoF motions of an actuated loop.

With ``M`` motors of a loop of mobility ``M`` held, nothing moves (the set is admissible); with
all but one held, the loop has one degree of freedom left, and turning the free motor drives it.
:func:`stroke` follows that motion by pseudo-arclength continuation (predictor along the
one-dimensional kernel of the closure Jacobian restricted to the joints that move, a minimum-norm
Newton corrector with the held joints fixed) from the witness toward ``+reach`` or ``-reach``.
It stops where the driven joint reaches the target, or short of an actuation singularity of the
motor set: where the motor stops advancing (its rate along the motion changes sign, a turning
point: the other joints still move while the motor cannot go further, and a position-controlled
motor stalls), where the passive screw matrix (the joints that are neither held nor driven)
comes close to losing rank -- its smallest scale-free singular value below ``floor`` times its
value at the witness: there the held motors barely hold the loop and a simulated one slips to
another assembly -- or where the motion cannot be followed (a rank change).

>>> import numpy as np
>>> pts = np.array([[0.0, 0, 0], [2, 0, 0], [2.5, 1, 0], [0, 1, 0]])   # a planar 4R crank-rocker
>>> s = stroke(pts, np.tile([0.0, 0, 1], (4, 1)), motor=2, held=(), reach=3.0, rank=3)
>>> s.reached, round(s.limit, 2) < 3.0
(False, True)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from overcon_cli.kinematics.screws import RANK_TOL, centred, closure_and_jacobian, scaled_twists

if TYPE_CHECKING:
    from overcon_cli.kinematics.se3 import Array

__all__ = ["DRIVE_FLOOR", "STROKE_STEP", "Stroke", "stroke"]

STROKE_STEP = 0.05
"""Largest predictor step (rad, Euclidean over the joints that move)."""
CLOSE_TOL = 1e-11
"""Closure residual (scale-free) the corrector must reach."""
MAX_STEPS = 2000
DRIVE_FLOOR = 0.25
"""A stroke ends where the passive screw matrix's smallest singular value falls below this
fraction of its value at the witness."""


@dataclass(frozen=True)
class Stroke:
    """The motion of one motor toward one side, the other motors held.

    Attributes
    ----------
    motor : int
        The driven joint.
    target : float
        ``+reach`` or ``-reach`` (rad).
    limit : float
        How far the motor got (rad, signed): the target when reached.
    reached : bool
        Whether it got to the target.
    stop : str
        Why it stopped short (empty when reached).
    path : tuple of tuple of float
        Closed configurations (all joint angles from the witness) from the witness to the limit.
    """

    motor: int
    target: float
    limit: float
    reached: bool
    stop: str
    path: tuple[tuple[float, ...], ...] = field(repr=False, default=())


def _kernel(J: Array, rank: int) -> Array | None:
    """The kernel direction of ``J`` when it is one-dimensional (None otherwise)."""
    _, s, vt = np.linalg.svd(J)
    r = int((s > RANK_TOL * max(1.0, float(s[0]))).sum())
    return vt[-1] if r == rank and J.shape[1] - r == 1 else None


def _sigma(J: Array, passive: Array) -> float:
    """Smallest singular value of the passive columns, twists about the axes' centre."""
    return float(np.linalg.svd(centred(J)[:, passive], compute_uv=False)[-1])


def _correct(xis: Array, th: Array, free: Array) -> tuple[Array, bool]:
    """Minimum-norm Newton onto the closure, moving only the ``free`` joints."""
    for _ in range(12):
        e, J = closure_and_jacobian(xis, th)
        if float(np.linalg.norm(e)) < CLOSE_TOL:
            return th, True
        th = th.copy()
        th[free] -= np.linalg.lstsq(J[:, free], e, rcond=None)[0]
    e, _ = closure_and_jacobian(xis, th)
    return th, float(np.linalg.norm(e)) < CLOSE_TOL


@dataclass(frozen=True, eq=False)
class _Motion:
    """The 1-DoF motion of one motor with the others held (scale-free twists)."""

    xis: Array
    rank: int
    free: Array  # the joints that move (0-based): the passive ones and the motor
    passive: Array
    k: int  # the motor's place in ``free``
    motor: int
    side: float
    least: float  # the smallest passive sigma allowed

    def sigma(self, th: Array) -> float:
        return _sigma(closure_and_jacobian(self.xis, th)[1], self.passive)

    def land(self, th: Array, t: Array, target: float) -> Array | None:
        """The closed point with the motor exactly at ``target`` from ``th`` along ``t``."""
        pred = th.copy()
        pred[self.free] += (abs(target - th[self.motor - 1]) / abs(t[self.k])) * t
        pred[self.motor - 1] = target
        end, ok = _correct(self.xis, pred, self.passive)
        return end if ok and self.sigma(end) >= self.least else None

    def advance(self, th: Array, t: Array, h: float) -> tuple[Array, Array] | None:
        """A predictor-corrector step of length ``h``: the new point and tangent, or None."""
        pred = th.copy()
        pred[self.free] += h * t
        new, ok = _correct(self.xis, pred, self.free)
        if not ok or float(np.linalg.norm(new - pred)) > 0.5 * h:
            return None
        tn = _kernel(closure_and_jacobian(self.xis, new)[1][:, self.free], self.rank)
        if tn is None:
            return None
        return new, (tn if float(tn @ t) > 0 else -tn)


def stroke(
    points: Array,
    dirs: Array,
    motor: int,
    held: Sequence[int],
    reach: float = 1.0,
    rank: int = 5,
    step: float = STROKE_STEP,
    floor: float = DRIVE_FLOOR,
) -> Stroke:
    """Turn ``motor`` from the witness toward ``reach`` (its sign the side) with ``held`` fixed.

    Parameters
    ----------
    points, dirs : (n, 3) arrays
        The witness axes.
    motor : int
        The driven joint (1-based).
    held : sequence of int
        The joints held at their witness angles.
    reach : float
        Target angle of the motor (rad); negative for the other side.
    rank : int
        The loop's screw rank (5 for a bonding).
    step : float
        Largest predictor step.
    floor : float
        The stroke ends before the passive screw matrix's smallest singular value falls below
        this fraction of its value at the witness.

    Returns
    -------
    Stroke
        How far it got, and why not further.
    """
    xis = scaled_twists(points, dirs)
    n = len(xis)
    free = np.array([j for j in range(n) if j + 1 not in set(held)])
    passive = free[free != motor - 1]
    J0 = closure_and_jacobian(xis, np.zeros(n))[1]
    side = 1.0 if reach >= 0 else -1.0
    mo = _Motion(
        xis, rank, free, passive, int(np.flatnonzero(free == motor - 1)[0]), motor, side,
        floor * _sigma(J0, passive),
    )  # fmt: skip
    t = _kernel(J0[:, free], rank)
    if t is None or abs(t[mo.k]) < 1e-9:
        return Stroke(
            motor, reach, 0.0, False, "the motor cannot move the loop from the witness", ((0.0,) * n,)
        )
    return _follow(mo, t * side / np.sign(t[mo.k]), reach, step)


def _follow(mo: _Motion, t: Array, reach: float, step: float) -> Stroke:
    """Step along the motion until the motor reaches ``reach`` or an actuation singularity."""
    th = np.zeros(len(mo.xis))
    path = [tuple(float(x) for x in th)]
    h, q = step, mo.motor - 1
    for _ in range(MAX_STEPS):
        if abs(reach) - mo.side * th[q] <= abs(t[mo.k]) * h:  # the target is within this step
            end = mo.land(th, t, reach)
            if end is not None:
                path.append(tuple(float(x) for x in end))
                return _end(mo, reach, reach, "", path)
        nxt = mo.advance(th, t, h)
        if nxt is None:
            if h > step / 64:
                h /= 2
                continue
            return _end(mo, reach, th[q], "the motion cannot be followed further (a rank change)", path)
        new, tn = nxt
        if mo.sigma(new) < mo.least:
            why = f"near an actuation singularity: the held motors barely hold the loop past {th[q]:+.3f} rad"
            return _end(mo, reach, th[q], why, path)
        if mo.side * tn[mo.k] <= 0:  # passed a turning point of the motor within this step
            far = mo.side * max(mo.side * th[q], mo.side * new[q])
            return _end(
                mo, reach, far, f"actuation singularity: the motor turns back at {far:+.3f} rad", path
            )
        th, t, h = new, tn, min(step, 1.5 * h)
        path.append(tuple(float(x) for x in th))
    return _end(mo, reach, th[q], "step budget exhausted", path)


def _end(mo: _Motion, reach: float, limit: float, why: str, path: list[tuple[float, ...]]) -> Stroke:
    return Stroke(mo.motor, reach, float(limit), not why, why, tuple(path))
