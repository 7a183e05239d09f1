"""Following the finite motion of a closed loop: predictor along the kernel, Newton corrector.

The loop is given by its joint twists at a closed reference configuration (joint angles measured
from it, so ``theta = 0`` closes). From a closed point the path steps a length ``h`` along the
unit tangent (a kernel vector of the screw Jacobian), then a minimum-norm Newton corrector with a
truncated pseudo-inverse (no step along the kernel, so it cannot jump to another assembly) brings
it back onto the closure. A step is accepted only when

* the corrector converged (closure residual below :data:`CLOSE_TOL`),
* the corrected point lies within ``drift * h`` of the predicted one (a corrector that pulls the
  point back means there is no motion that way: the shaky loops),
* the rank at the new point equals the rank at the start (checked at every step), and
* the tangent carried onto the new kernel keeps at least ``turn_ratio`` of its length.

Steps grow when the corrector converges fast and are halved when a step fails; a path stops (and
says why) when the step falls below ``h_min``, and succeeds once some joint has turned
``target_rad``, or the motion has come back to its start, or the path has run ``arc_target``
(joint-space length) through closed points of constant rank while no joint got ``target_rad``
from the start: a bounded motion (a loop whose workspace is small on that geometry), reported
with ``bounded`` set and its largest turn in ``turn``.

>>> import numpy as np
>>> from overcon_cli.kinematics.screws import twists
>>> pts = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])   # planar 4R parallelogram
>>> dirs = np.tile([0.0, 0, 1], (4, 1))
>>> xis = twists(pts, dirs)
>>> from overcon_cli.kinematics.screws import closure_and_jacobian, rank_and_kernel
>>> r, K = rank_and_kernel(closure_and_jacobian(xis, np.zeros(4))[1])
>>> p = follow_path(xis, np.zeros(4), K[:, 0], r)
>>> p.ok, p.turn >= 1.0
(True, True)
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from overcon_cli.kinematics.screws import RANK_TOL, closure_and_jacobian, rank_and_kernel
from overcon_cli.kinematics.se3 import Array, angle_gap, unit

__all__ = ["CLOSE_TOL", "PathReport", "StepControl", "correct", "follow_path"]

CLOSE_TOL = 1e-11
"""Closure residual (norm of the error twist, loop units) the corrector must reach."""


@dataclass(frozen=True)
class StepControl:
    """Step-size control of the continuation (``h`` is a joint-space Euclidean step, radians).

    Attributes
    ----------
    h0, h_min, h_max : float
        First, smallest and largest predictor step.
    grow : float
        Factor applied after a step whose corrector needed at most ``fast_iters`` iterations.
    fast_iters : int
        Corrector iterations up to which a step counts as fast.
    max_newton : int
        Corrector iterations before a step counts as failed.
    drift : float
        Largest accepted ``|corrected - predicted| / h``.
    turn_ratio : float
        Smallest accepted length of the old tangent projected on the new kernel.
    target_rad : float
        A path succeeds once some joint has turned this far.
    arc_target : float
        A path also succeeds once it has run this joint-space length (rad) through closed points
        of constant rank: its motion is bounded, with no joint reaching ``target_rad``.
    max_steps : int
        Step budget (accepted + rejected) of one path.
    """

    h0: float = 0.15
    h_min: float = 1e-4
    h_max: float = 0.3
    grow: float = 1.6
    fast_iters: int = 3
    max_newton: int = 8
    drift: float = 0.5
    turn_ratio: float = 0.8
    target_rad: float = 1.0
    arc_target: float = 10.0
    max_steps: int = 600


@dataclass(frozen=True)
class PathReport:
    """One followed path.

    Attributes
    ----------
    turn : float
        Largest joint turn ``max_j |theta_j|`` reached (rad).
    closed : bool
        The motion came back to its start before the target turn.
    accepted, rejected : int
        Accepted and rejected (halved) steps.
    max_residual : float
        Largest closure residual at an accepted point.
    moved : tuple of float
        Per joint, the largest ``|theta_j|`` seen.
    stop : str
        Empty when the target was reached (or the path closed), else why it stopped.
    samples : tuple of tuple of float
        Closed configurations on the path: at half the target turn, and at the end.
    bounded : bool
        The path ran ``arc_target`` of closed, constant-rank motion without any joint reaching
        the target turn (a bounded motion).
    trace : tuple of tuple of float
        Every accepted (closed) configuration in order, from the first step on (the start is
        not repeated).
    """

    turn: float
    closed: bool
    accepted: int
    rejected: int
    max_residual: float
    moved: tuple[float, ...]
    stop: str
    samples: tuple[tuple[float, ...], ...] = field(default=(), repr=False)
    bounded: bool = False
    trace: tuple[tuple[float, ...], ...] = field(default=(), repr=False)

    @property
    def ok(self) -> bool:
        """Target reached (or the motion closed, or ran bounded) with the rank constant."""
        return self.stop == ""


def correct(xis: Array, th: Array, max_newton: int) -> tuple[Array, bool, int, float, Array]:
    """Newton corrector onto the closure with a truncated pseudo-inverse.

    Parameters
    ----------
    xis : (n, 6) array
        Reference joint twists.
    th : (n,) array
        Start point (joint angles relative to the reference configuration).
    max_newton : int
        Iteration budget.

    Returns
    -------
    theta, converged, iterations, residual, jacobian
        ``jacobian`` is evaluated at the returned ``theta``.

    Examples
    --------
    >>> from overcon_cli.kinematics.screws import twists
    >>> pts = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> xis = twists(pts, np.tile([0.0, 0, 1], (4, 1)))
    >>> th, ok, iters, res, _ = correct(xis, np.array([0.1, 0.0, 0.0, 0.0]), 8)
    >>> ok, iters, th.round(12).tolist()
    (True, 1, [0.025, -0.025, 0.025, -0.025])
    """
    res = float("inf")
    for it in range(max_newton + 1):
        e, J = closure_and_jacobian(xis, th)
        res = float(np.linalg.norm(e))
        if not np.isfinite(res):
            return th, False, it, res, J
        if res < CLOSE_TOL:
            return th, True, it, res, J
        if it == max_newton:
            return th, False, it, res, J
        u, s, vt = np.linalg.svd(J, full_matrices=False)
        keep = s > RANK_TOL * max(1.0, float(s[0]))
        th = th - vt[keep].T @ ((u[:, keep].T @ e) / s[keep])
    return th, False, max_newton, res, J  # pragma: no cover - the loop always returns


def follow_path(
    xis: Array, th0: Array, tangent: Array, rank0: int, control: StepControl | None = None
) -> PathReport:
    """Follow the motion from the closed configuration ``th0`` along ``tangent``.

    Parameters
    ----------
    xis : (n, 6) array
        Reference joint twists.
    th0 : (n,) array
        Closed start configuration.
    tangent : (n,) array
        Start direction, a kernel vector of the Jacobian at ``th0``.
    rank0 : int
        Rank at the start; every accepted point must have it.
    control : StepControl, optional
        Step-size control.

    Returns
    -------
    PathReport
    """
    c = control or StepControl()
    n = len(th0)
    th, t, h = th0.copy(), unit(tangent), c.h0
    moved, arc, max_res, accepted, rejected = np.zeros(n), 0.0, 0.0, 0, 0
    samples: list[tuple[float, ...]] = []
    trace: list[tuple[float, ...]] = []

    def report(closed: bool, stop: str, bounded: bool = False) -> PathReport:
        return PathReport(
            float(moved.max()),
            closed,
            accepted,
            rejected,
            max_res,
            tuple(float(x) for x in moved),
            stop,
            (*samples, tuple(float(x) for x in th)),
            bounded,
            tuple(trace),
        )

    while float(moved.max()) < c.target_rad:
        if accepted + rejected >= c.max_steps:
            return report(False, "step budget exhausted")
        pred = th + h * t
        new, ok, iters, res, J = correct(xis, pred, c.max_newton)
        why = "corrector did not converge"
        t_new = t
        if ok:
            r, K = rank_and_kernel(J)
            t_new = K @ (K.T @ t)
            if np.linalg.norm(new - pred) > c.drift * h:
                ok, why = False, "no motion that way (the corrector pulls back)"
            elif r != rank0:
                ok, why = False, f"rank {rank0} -> {r}"
            elif np.linalg.norm(t_new) < c.turn_ratio or float((new - th) @ t) <= 0:
                ok, why = False, "the kernel turned too sharply"
        if not ok:
            rejected += 1
            h *= 0.5
            if h < c.h_min:
                return report(False, f"{why} (step < {c.h_min:g})")
            continue
        accepted += 1
        arc += float(np.linalg.norm(new - th))
        th, t = new, unit(t_new)
        trace.append(tuple(float(x) for x in th))
        max_res = max(max_res, res)
        moved = np.maximum(moved, np.abs(th - th0))
        if not samples and moved.max() >= 0.5 * c.target_rad:
            samples.append(tuple(float(x) for x in th))
        if iters <= c.fast_iters:
            h = min(h * c.grow, c.h_max)
        if arc > 2.0 and float(np.linalg.norm(angle_gap(th - th0))) < max(h, 1e-3):
            return report(True, "")
        if arc >= c.arc_target and float(moved.max()) < c.target_rad:
            return report(False, "", bounded=True)
    return report(False, "")
