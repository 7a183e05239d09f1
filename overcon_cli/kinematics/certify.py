"""Numeric certification of a loop's mobility: screw rank and path following.

For each loop, ``trials`` random geometries satisfying its joint-axis conditions are drawn
(seeded) and measured: the instantaneous mobility is n - rank of the screw Jacobian at the
assembled pose; the finite mobility is checked by following the motion (predictor along the
kernel, Newton corrector back onto the closure): rank and closure must stay put.

>>> from overcon_cli.model.loop import Loop
>>> v = verify_loop("sg-2", Loop.of(("S", 2), ("P", 3)), expected=0, seed=0, trials=2)
>>> v.certified, v.instantaneous_mobility
(True, 0)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from overcon_cli.kinematics.geometry import random_axes
from overcon_cli.kinematics.screws import Array, closure_and_jacobian, rank_and_kernel, twists, unit
from overcon_cli.model.errors import NotConstructible

if TYPE_CHECKING:
    from overcon_cli.model.loop import Loop

__all__ = ["CLOSE_TOL", "Measurement", "Verdict", "measure", "stable_hash", "verify_loop"]

CLOSE_TOL = 1e-10


@dataclass(frozen=True)
class Measurement:
    """Mobility of one loop geometry."""

    n: int
    instantaneous: int
    finite: int
    max_residual: float
    locked: tuple[int, ...]  # joint numbers that never move
    moved: float  # joint-space distance travelled along the path


def measure(
    pts: Array, dirs: Array, rng: np.random.Generator, steps: int = 8, h: float = 0.05
) -> Measurement:
    """Instantaneous and finite mobility of a loop with the given axes (see module docstring)."""
    xis = twists(pts, dirs)
    n = len(xis)
    th = np.zeros(n)
    _, J = closure_and_jacobian(xis, th)
    r0, K = rank_and_kernel(J)
    inst = n - r0
    if inst == 0:
        return Measurement(n, 0, 0, 0.0, tuple(range(1, n + 1)), 0.0)
    locked0 = np.linalg.norm(K, axis=1) < 1e-7
    t = K @ unit(rng.normal(size=inst))
    start, max_res, max_rank, travelled = th.copy(), 0.0, r0, np.zeros(n)
    ok = True
    for _ in range(steps):
        prev = th.copy()
        th = th + h * t
        for _ in range(30):
            e, J = closure_and_jacobian(xis, th)
            if np.linalg.norm(e) < 1e-13:
                break
            th = th - np.linalg.lstsq(J, e, rcond=None)[0]
        e, J = closure_and_jacobian(xis, th)
        res = float(np.linalg.norm(e))
        max_res = max(max_res, res)
        if not np.isfinite(res) or res > CLOSE_TOL:
            ok = False
            break
        r, K = rank_and_kernel(J)
        max_rank = max(max_rank, r)
        travelled += np.abs(th - prev)
        if K.shape[1] == 0:
            break
        t2 = K @ (K.T @ t)
        t = unit(t2) if np.linalg.norm(t2) > 1e-9 else K[:, 0]
    moved = float(np.linalg.norm(th - start))
    finite = n - max_rank if ok and moved > 0.5 * steps * h else 0
    locked = tuple(int(i + 1) for i in np.flatnonzero(locked0 & (travelled < 1e-9)))
    return Measurement(n, inst, finite, max_res, locked, moved)


@dataclass(frozen=True)
class Verdict:
    """Certification of one loop: measured mobilities against the expected one."""

    id: str
    expected_mobility: int
    instantaneous_mobility: int | None
    finite_mobility: int | None
    max_residual: float | None
    locked_joints: tuple[int, ...]
    certified: bool
    constructible: bool
    reason: str = ""

    def to_record(self) -> dict[str, Any]:
        """Plain-data form (the JSON schema of ``verify``)."""
        return {
            "id": self.id,
            "expected_mobility": self.expected_mobility,
            "instantaneous_mobility": self.instantaneous_mobility,
            "finite_mobility": self.finite_mobility,
            "max_residual": self.max_residual,
            "locked_joints": list(self.locked_joints),
            "certified": self.certified,
            "constructible": self.constructible,
            "reason": self.reason,
        }


def verify_loop(ident: str, loop: Loop, expected: int, seed: int = 0, trials: int = 3) -> Verdict:
    """Measure ``trials`` random geometries of a loop and compare with ``expected``."""
    rng = np.random.default_rng([seed, stable_hash(ident)])
    insts, fins, res, locked = [], [], 0.0, set()
    for _ in range(trials):
        try:
            pts, dirs = random_axes(loop, rng)
        except NotConstructible as exc:
            return Verdict(ident, expected, None, None, None, (), False, False, str(exc))
        m = measure(pts, dirs, rng)
        insts.append(m.instantaneous)
        fins.append(m.finite)
        res = max(res, m.max_residual)
        locked |= set(m.locked)
    certified = all(i == expected for i in insts) and all(f == expected for f in fins)
    reason = "" if certified else f"instantaneous {insts}, finite {fins}, expected {expected}"
    return Verdict(
        ident, expected, min(insts), min(fins), res, tuple(sorted(locked)), certified, True, reason
    )


def stable_hash(text: str) -> int:
    """A hash of a string that does not change between runs (seeds per-id random streams).

    >>> stable_hash("sg-1") == stable_hash("sg-1")
    True
    """
    h = 0
    for ch in text.encode():
        h = (h * 131 + ch) % 2**31
    return h
