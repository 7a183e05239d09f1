"""A walk along the motion of an RRRS linkage: one curve of closed configurations.

From the closure (:func:`~overcon_cli.kinematics.rrrs.solve`) of a linkage, :func:`walk` takes
the first moving branch and, at every sample, the closed solution (of any branch) nearest the
previous one, so a motion that passes from one branch to the other stays one curve.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from overcon_cli.kinematics.se3 import Array, angle_gap
from overcon_cli.model.errors import DomainError, one_line

if TYPE_CHECKING:
    from overcon_cli.kinematics.rrrs.result import Closure

__all__ = ["walk"]


def walk(c: Closure) -> tuple[Array, int, bool]:
    """alpha13, alpha35, alpha57 along the first moving branch, continued across branches.

    At every sample the closed solution (of any branch) nearest the previous one is taken, so a
    motion that passes from one branch to the other stays one curve. Returns the walk, the index
    of the configuration to export and whether the walk is a full turn.
    """
    th = np.asarray(c.alpha13, dtype=float)
    k = len(th)
    moving = [b for b in c.branches if b.genuine] or [b for b in c.branches if b.motion]
    if not moving:
        if not c.assemblies:
            raise DomainError(f"{c.params.name or 'the linkage'}: {c.verdict}: {one_line(c.reason, 200)}")
        a = np.radians(np.asarray(c.assemblies[0], dtype=float))
        return a.reshape(1, 3), 0, False
    first = moving[0]
    closed = np.zeros(k, bool)
    for b in c.branches:
        closed |= np.asarray(b.closed, bool)
    ok = np.asarray(first.closed, bool)
    periodic = bool(closed.all())
    if periodic:
        i0 = int(np.flatnonzero(ok)[0])
        order = [(i0 + j) % k for j in range(k)]
    else:  # the closed run containing the first closed sample of the branch, whole
        i0 = int(np.flatnonzero(ok)[0])
        lo = i0
        while closed[(lo - 1) % k] and (lo - 1) % k != i0:
            lo -= 1
        order = []
        j = lo
        while closed[j % k] and len(order) < k:
            order.append(j % k)
            j += 1
    prev = np.array([first.alpha35[order[0]], first.alpha57[order[0]]])
    if not ok[order[0]]:
        prev = np.array([first.alpha35[i0], first.alpha57[i0]])
    rows = []
    for i in order:
        cands = [np.array([b.alpha35[i], b.alpha57[i]]) for b in c.branches if b.closed[i]]
        best = min(cands, key=lambda v: float(angle_gap(v - prev).sum()))
        rows.append((th[i], best[0], best[1]))
        prev = best
    walk = np.asarray(rows, dtype=float)
    if periodic:
        return walk, 0, True
    return walk, len(walk) // 2, False  # the middle of a limited run: room to move both ways
