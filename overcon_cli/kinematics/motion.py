"""Closed configurations along a loop's motion, and its axes carried there.

The certified motion of a loop starts at its witness (``theta = 0``). :func:`loop_motion`
follows it by continuation (:func:`~overcon_cli.kinematics.continuation.follow_path`) in equal
pieces until some joint has turned :data:`REACH_RAD`; :func:`axes_at` carries the witness axes
to any closed configuration, seen from a chosen ground link, by the product of exponentials.

>>> pts = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])   # planar 4R parallelogram
>>> dirs = np.tile([0.0, 0, 1], (4, 1))
>>> path = loop_motion(pts, dirs, 10)
>>> len(path) > 2, float(np.abs(path[-1]).max()) >= REACH_RAD - 1e-9   # some joint turned 1 rad
(True, True)
"""

from __future__ import annotations

import numpy as np

from overcon_cli.kinematics.continuation import StepControl, follow_path
from overcon_cli.kinematics.screws import closure_and_jacobian, rank_and_kernel, twists
from overcon_cli.kinematics.se3 import Array, link_poses, unit

__all__ = ["REACH_RAD", "axes_at", "first_tangent", "loop_motion", "there_and_back"]

REACH_RAD = 1.0
"""How far (largest joint turn, rad) a loop's motion is followed from its witness: the certified path."""


def axes_at(points: Array, dirs: Array, th: Array, ground: int | None = None) -> tuple[Array, Array]:
    """The witness axes carried to the closed configuration ``th``, seen from the ground link.

    Joint ``i``'s point and direction move with ``exp(xi_1 th_1) ... exp(xi_{i-1} th_{i-1})`` (the
    pose of link ``i - 1``; link ``n`` is the base). With ``ground`` everything is re-expressed in
    that link's frame, so the ground link keeps its witness pose. Unlike
    :func:`~overcon_cli.kinematics.certify.moved_axes` the given points move with their links
    (they are not replaced by the points nearest the origin), so links keep their shape.
    """
    p = np.asarray(points, dtype=float)
    d = unit(np.asarray(dirs, dtype=float))
    n = len(p)
    xis = twists(p, d)
    poses = link_poses(xis, th)
    G = np.eye(4) if ground is None or ground % n == 0 else np.linalg.inv(poses[ground])
    out_p, out_d = np.empty_like(p), np.empty_like(d)
    for i in range(n):
        T = G @ poses[i]
        out_p[i] = T[:3, :3] @ p[i] + T[:3, 3]
        out_d[i] = T[:3, :3] @ d[i]
    return out_p, out_d


def first_tangent(K: Array, motors: tuple[int, int] | None) -> Array:
    """The kernel direction that turns the first motor most with the second one held."""
    if motors is not None:
        r1, r2 = K[motors[0] - 1], K[motors[1] - 1]
        c = r1 - (r1 @ r2) / (r2 @ r2) * r2 if float(r2 @ r2) > 1e-12 else r1
        if float(np.linalg.norm(c)) > 1e-6:
            out: Array = K @ (c / np.linalg.norm(c))
            return out
    out = K[:, 0]
    return out


def loop_motion(
    points: Array,
    dirs: Array,
    steps: int,
    motors: tuple[int, int] | None = None,
    reach: float = REACH_RAD,
) -> list[Array]:
    """Closed configurations from the witness (``th = 0``) along the motion, ``steps`` + 1 at most.

    The motion starts along the kernel direction that turns ``motors[0]`` with ``motors[1]`` held
    (else the first kernel direction) and is followed in ``steps`` equal pieces by
    :func:`~overcon_cli.kinematics.continuation.follow_path` until some joint has turned ``reach``;
    when it stops early the other way is tried and the longer run kept.
    """
    xis = twists(np.asarray(points, dtype=float), unit(np.asarray(dirs, dtype=float)))
    n = len(xis)
    th0 = np.zeros(n)
    rank0, K = rank_and_kernel(closure_and_jacobian(xis, th0)[1])
    if K.shape[1] == 0 or steps < 1:
        return [th0]
    t0 = first_tangent(K, motors)
    seg = reach / steps
    control = StepControl(h0=min(0.05, seg), h_max=max(seg, 1e-3), target_rad=seg)
    best: list[Array] = []
    for sign in (1.0, -1.0):
        run, th, t = [th0], th0, sign * t0
        for _ in range(4 * steps):
            p = follow_path(xis, th, t, rank0, control)
            if not p.ok:
                break
            new = np.asarray(p.samples[-1], dtype=float)
            _, Kn = rank_and_kernel(closure_and_jacobian(xis, new)[1])
            moved = Kn @ (Kn.T @ (new - th))
            if float(np.linalg.norm(moved)) < 1e-12:
                break
            th, t = new, unit(moved)
            run.append(th)
            if float(np.abs(th - th0).max()) >= reach - 1e-9:
                break
        if len(run) > len(best):
            best = run
        if float(np.abs(best[-1] - th0).max()) >= reach - 1e-9:
            break
    return best


def there_and_back(frames: int, length: int) -> list[int]:
    """``frames`` indices into a path of ``length`` points: out to its end and back, evenly.

    >>> there_and_back(6, 4)
    [0, 1, 2, 3, 2, 1]
    """
    out = []
    for i in range(frames):
        t = 2.0 * i / frames
        out.append(round((t if t <= 1.0 else 2.0 - t) * (length - 1)))
    return out
