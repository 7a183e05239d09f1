"""A loop's axes carried along its motion, and how a motion is shown.

The certified motion of a loop starts at its witness (``theta = 0``) and is followed until some
joint has turned :data:`REACH_RAD`; a motor is driven that far each way
(:mod:`overcon_cli.kinematics.strokes`). :func:`axes_at` carries the witness axes to any closed
configuration, seen from a chosen ground link, by the product of exponentials;
:func:`there_and_back` picks the frames of an animation.

>>> pts = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])   # planar 4R parallelogram
>>> dirs = np.tile([0.0, 0, 1], (4, 1))
>>> q, u = axes_at(pts, dirs, np.array([0.5, -0.5, 0.5, -0.5]), ground=4)
>>> bool(np.allclose(q[[3, 0]], pts[[3, 0]]))   # the ground link's joints stay
True
"""

from __future__ import annotations

import numpy as np

from overcon_cli.kinematics.screws import twists
from overcon_cli.kinematics.se3 import Array, link_poses, unit

__all__ = ["REACH_RAD", "axes_at", "there_and_back"]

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
