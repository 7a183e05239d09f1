"""Random loop geometry from joint-axis conditions and the mobility it really has.

A single loop of n revolute joints is assembled by any choice of its n axis lines (link i is the
rigid body between axes i and i+1). Its closure is the product of exponentials
``exp(xi_1 theta_1) ... exp(xi_n theta_n) = I`` with the joint twists xi_i = (w_i, p_i x w_i).

* instantaneous mobility: n - rank of the screw Jacobian at the assembled pose;
* finite mobility: the loop is followed along its motion (predictor along the kernel, Newton
  corrector back onto the closure); the rank and closure must stay put over a finite motion.

>>> from overcon_cli.catalog import Block
>>> rng = np.random.default_rng(1)
>>> pts, dirs = random_axes((Block("P", (1, 2, 3)), Block("S", (4, 5, 6, 7))), rng)
>>> m = measure(pts, dirs, rng)
>>> m.instantaneous, m.finite, m.locked
(2, 2, ())
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
from numpy.typing import NDArray

from overcon_cli.catalog import Block
from overcon_cli.errors import OverconError

CONSTRUCTIBLE = frozenset({"P", "S"})
RANK_TOL = 1e-8
CLOSE_TOL = 1e-10


class NotConstructible(OverconError):
    """A block kind whose geometry cannot be drawn from its conditions by this module."""


def _unit(v: NDArray[np.float64]) -> NDArray[np.float64]:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def random_axes(blocks: Sequence[Block], rng: np.random.Generator) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Axis points and directions satisfying the blocks: P parallel axes at random positions,
    S axes through one random point in random directions."""
    n = sum(len(b.joints) for b in blocks)
    pts, dirs = np.zeros((n, 3)), np.zeros((n, 3))
    for b in blocks:
        if b.kind not in CONSTRUCTIBLE:
            raise NotConstructible(f"block kind {b.kind} (linear-angular) is not constructible from its conditions here")
        idx = [j - 1 for j in b.joints]
        if b.kind == "P":
            dirs[idx] = _unit(rng.normal(size=3))
            pts[idx] = rng.uniform(-1, 1, size=(len(idx), 3))
        else:
            pts[idx] = rng.uniform(-1, 1, size=3)
            dirs[idx] = _unit(rng.normal(size=(len(idx), 3)))
    return pts, dirs


def twists(pts: NDArray[np.float64], dirs: NDArray[np.float64]) -> NDArray[np.float64]:
    """Joint twists (w, p x w), one row per joint."""
    return np.hstack([dirs, np.cross(pts, dirs)])


def screw_rank(pts: NDArray[np.float64], dirs: NDArray[np.float64]) -> int:
    """Rank of a set of joint screws (dependent screws give a rank below their number)."""
    s = np.linalg.svd(twists(pts, dirs), compute_uv=False)
    return int((s > RANK_TOL * max(1.0, s[0])).sum()) if s.size else 0


def _hat(w: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def _cross3(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def closure_and_jacobian(xis: NDArray[np.float64], th: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Closure error twist (rotation vector, translation) and the spatial Jacobian at ``th``.

    Column i of the Jacobian is Ad(g_1 ... g_{i-1}) xi_i; g_i = exp(xi_i theta_i) by Rodrigues.
    """
    n = len(th)
    w, v = xis[:, :3], xis[:, 3:]
    W = np.zeros((n, 3, 3))
    W[:, 0, 1], W[:, 0, 2], W[:, 1, 2] = -w[:, 2], w[:, 1], -w[:, 0]
    W[:, 1, 0], W[:, 2, 0], W[:, 2, 1] = w[:, 2], -w[:, 1], w[:, 0]
    Ri = np.eye(3) + np.sin(th)[:, None, None] * W + (1 - np.cos(th))[:, None, None] * (W @ W)
    c = np.cross(w, v)
    pi = c - np.einsum("nij,nj->ni", Ri, c) + w * np.einsum("ni,ni->n", w, v)[:, None] * th[:, None]
    R, p = np.eye(3), np.zeros(3)
    J = np.empty((6, n))
    for i in range(n):
        Rw = R @ w[i]
        J[:3, i] = Rw
        J[3:, i] = _cross3(p, Rw) + R @ v[i]
        p = R @ pi[i] + p
        R = R @ Ri[i]
    cth = min(1.0, max(-1.0, (R[0, 0] + R[1, 1] + R[2, 2] - 1) / 2))
    ang = np.arccos(cth)
    vee = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    rot = vee * (ang / np.sin(ang)) if ang > 1e-9 else vee
    return np.concatenate([rot, p]), J


def _rank_kernel(J: NDArray[np.float64]) -> tuple[int, NDArray[np.float64]]:
    _, s, vt = np.linalg.svd(J)
    r = int((s > RANK_TOL * max(1.0, s[0])).sum())
    return r, vt[r:].T


@dataclass(frozen=True)
class Measurement:
    """Mobility of one loop geometry."""

    n: int
    instantaneous: int
    finite: int
    max_residual: float
    locked: tuple[int, ...]  # joint numbers that never move
    moved: float  # joint-space distance travelled along the path


def measure(pts: NDArray[np.float64], dirs: NDArray[np.float64], rng: np.random.Generator,
            steps: int = 8, h: float = 0.05) -> Measurement:
    """Instantaneous and finite mobility of a loop with the given axes (see module docstring)."""
    xis = twists(pts, dirs)
    n = len(xis)
    th = np.zeros(n)
    _, J = closure_and_jacobian(xis, th)
    r0, K = _rank_kernel(J)
    inst = n - r0
    locked0 = np.linalg.norm(K, axis=1) < 1e-7 if inst else np.ones(n, dtype=bool)
    if inst == 0:
        return Measurement(n, 0, 0, 0.0, tuple(range(1, n + 1)), 0.0)
    t = K @ _unit(rng.normal(size=inst))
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
        r, K = _rank_kernel(J)
        max_rank = max(max_rank, r)
        travelled += np.abs(th - prev)
        if K.shape[1] == 0:
            break
        t2 = K @ (K.T @ t)
        t = _unit(t2) if np.linalg.norm(t2) > 1e-9 else K[:, 0]
    moved = float(np.linalg.norm(th - start))
    finite = n - max_rank if ok and moved > 0.5 * steps * h else 0
    locked = tuple(int(i + 1) for i in np.flatnonzero(locked0 & (travelled < 1e-9)))
    return Measurement(n, inst, finite, max_res, locked, moved)
