"""Independent re-check of witness loops (shares no code with overcon_cli.kinematics).

Input: witness dicts ``{"axes": [[px, py, pz, ux, uy, uz], ...], "ee_link": [i, i + 1]}`` only.

Methods, chosen to differ from ``certify.py``:

* kinematics: each joint is a 4 x 4 homogeneous rotation about its line (Rodrigues in matrix
  form); the loop map is ``F(theta) = T_1(theta_1) ... T_n(theta_n)``, closed when ``F = I``;
* rank: the joint lines are moved by the partial products and written in Pluecker coordinates
  ``(u, p x u)``; rank by column-pivoted QR (scipy), cross-checked on the 12 x n finite-difference
  Jacobian of ``F`` (central differences);
* motion: ``scipy.integrate.solve_ivp`` (RK45) on the kernel ODE
  ``theta' = P(theta) c / |P(theta) c|`` with ``P = I - A^+ A`` the projector onto the kernel of the
  Pluecker matrix ``A`` and ``c`` a fixed start direction, in segments; after each segment a
  Gauss-Newton projection with the finite-difference Jacobian puts the point back on ``F = I``;
* end-effector DoF: central finite differences of the pose of the ee link relative to the ground
  link along a kernel basis, rank by pivoted QR.

The claim checked is the one of Table 7: ``M = n - 5`` along ``>= 1`` rad with no locked joint.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.integrate import solve_ivp
from scipy.linalg import null_space, qr

Array = NDArray[np.float64]

QR_TOL = 1e-9
FD_TOL = 1e-5
FD_H = 1e-6
SEGMENT = 0.3
TARGET = 1.0


# ---------------------------------------------------------------------------- kinematics


@dataclass(frozen=True)
class Loop:
    """Joint lines at the reference (closed) configuration."""

    p: Array
    u: Array

    @property
    def n(self) -> int:
        return len(self.p)


def loop_of(witness: Mapping[str, Any]) -> Loop:
    """Rebuild a loop from a witness dict."""
    a = np.array(witness["axes"], dtype=float)
    u = a[:, 3:] / np.linalg.norm(a[:, 3:], axis=1)[:, None]
    return Loop(a[:, :3], u)


def joint_transform(p: Array, u: Array, t: float) -> Array:
    """Homogeneous rotation by ``t`` about the line through ``p`` with direction ``u``."""
    K = np.array([[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]])
    R = np.cos(t) * np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * np.outer(u, u)
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p - R @ p
    return T


def partial_products(loop: Loop, th: Array) -> list[Array]:
    """``[I, T_1, T_1 T_2, ..., T_1 ... T_n]`` at joint angles ``th``."""
    out = [np.eye(4)]
    for i in range(loop.n):
        out.append(out[-1] @ joint_transform(loop.p[i], loop.u[i], th[i]))
    return out


def loop_residual(loop: Loop, th: Array) -> Array:
    """``F(theta) - I`` flattened to 12 numbers (rotation block and translation)."""
    F = partial_products(loop, th)[-1]
    return np.concatenate([(F[:3, :3] - np.eye(3)).ravel(), F[:3, 3]])


def plucker(loop: Loop, th: Array) -> Array:
    """6 x n matrix of the moved joint lines ``(u, p x u)``."""
    Ts = partial_products(loop, th)
    cols = []
    for i in range(loop.n):
        T = Ts[i]
        u = T[:3, :3] @ loop.u[i]
        p = T[:3, :3] @ loop.p[i] + T[:3, 3]
        cols.append(np.concatenate([u, np.cross(p, u)]))
    return np.array(cols).T


def fd_jacobian(loop: Loop, th: Array, h: float = FD_H) -> Array:
    """12 x n central-difference Jacobian of :func:`loop_residual`."""
    cols = []
    for i in range(loop.n):
        e = np.zeros(loop.n)
        e[i] = h
        cols.append((loop_residual(loop, th + e) - loop_residual(loop, th - e)) / (2 * h))
    return np.array(cols).T


def qr_rank(A: Array, tol: float = QR_TOL) -> int:
    """Rank by column-pivoted QR: diagonal entries above ``tol`` times the largest."""
    if A.size == 0:
        return 0
    R = qr(A, mode="r", pivoting=True)[0]
    diag = np.abs(np.diag(R))
    return int((diag > tol * max(diag[0], 1e-300)).sum()) if diag.size else 0


# ---------------------------------------------------------------------------- motion


def project(loop: Loop, th: Array, iters: int = 20) -> tuple[Array, float]:
    """Gauss-Newton (minimum norm, FD Jacobian) onto ``F = I``; returns angles and residual."""
    for _ in range(iters):
        r = loop_residual(loop, th)
        if np.linalg.norm(r) < 1e-12:
            break
        th = th - np.linalg.pinv(fd_jacobian(loop, th), rcond=1e-9) @ r
    return th, float(np.linalg.norm(loop_residual(loop, th)))


def kernel_field(loop: Loop, c: Array, dim: int):  # type: ignore[no-untyped-def]
    """The unit vector field ``P(theta) c / |P(theta) c|``, ``P`` the projector onto the ``dim``
    right singular vectors of the Pluecker matrix with the smallest singular values (the kernel
    on the closure, where the rank is ``n - dim``)."""

    def f(_s: float, th: Array) -> Array:
        V = np.linalg.svd(plucker(loop, th))[2][loop.n - dim :].T
        v = V @ (V.T @ c)
        nv = np.linalg.norm(v)
        return v / nv if nv > 1e-12 else np.zeros_like(v)

    return f


@dataclass(frozen=True)
class PathCheck:
    turn: float
    moved: Array
    ranks: tuple[int, ...]
    max_drift: float
    max_residual: float
    configs: tuple[Array, ...]
    stop: str


def follow(loop: Loop, c: Array, dim: int, max_segments: int = 40) -> PathCheck:
    """Integrate the kernel ODE from 0 in segments, projecting back after each, to 1 rad.

    A segment that the projection moves back by more than half its length, or that cannot be
    projected onto the closure, ends the path (``stop`` says why).
    """
    th0 = np.zeros(loop.n)
    th, moved = th0.copy(), np.zeros(loop.n)
    ranks, drift, resid, configs, stop = [], 0.0, 0.0, [th0], "segment budget"
    for _ in range(max_segments):
        sol = solve_ivp(
            kernel_field(loop, c, dim), (0.0, SEGMENT), th, rtol=1e-7, atol=1e-9, max_step=SEGMENT / 3
        )
        end = sol.y[:, -1]
        drift = max(drift, float(np.linalg.norm(loop_residual(loop, end))))
        new, res = project(loop, end)
        if not sol.success or res > 1e-9 or np.linalg.norm(new - th) < 0.5 * SEGMENT:
            stop = "no motion: the projection undid the segment" if res <= 1e-9 else "projection failed"
            break
        th = new
        resid = max(resid, res)
        ranks.append(qr_rank(plucker(loop, th)))
        moved = np.maximum(moved, np.abs(th - th0))
        c = kernel_field(loop, c, dim)(0.0, th)
        configs.append(th.copy())
        if moved.max() >= TARGET:
            stop = ""
            break
    return PathCheck(float(moved.max()), moved, tuple(ranks), drift, resid, tuple(configs), stop)


# ---------------------------------------------------------------------------- end effector


def legs(n: int, ee: int, ground: int) -> list[int]:
    """Joints from link ``ee`` forward to link ``ground`` (link k joins joints k and k + 1)."""
    out, j = [], ee
    while j != ground:
        j = j % n + 1
        out.append(j)
    return out


def _log(T: Array) -> Array:
    R, t = T[:3, :3], T[:3, 3]
    ang = np.arccos(np.clip((np.trace(R) - 1) / 2, -1.0, 1.0))
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    w = w * (ang / np.sin(ang)) if ang > 1e-12 else w
    return np.concatenate([w, t])


def relative_pose(loop: Loop, th: Array, ee: int, ground: int) -> Array:
    """Pose of link ``ee`` relative to link ``ground`` (world placements ``T_1 ... T_k``)."""
    Ts = partial_products(loop, th)
    return np.linalg.inv(Ts[ground]) @ Ts[ee]


def ee_rank_fd(loop: Loop, th: Array, ee: int, ground: int) -> int:
    """Rank of the ee-vs-ground twist over the loop's kernel, by central differences."""
    N = null_space(plucker(loop, th), rcond=1e-9)
    cols = []
    for k in range(N.shape[1]):
        Tp = relative_pose(loop, th + FD_H * N[:, k], ee, ground)
        Tm = relative_pose(loop, th - FD_H * N[:, k], ee, ground)
        cols.append(_log(Tp @ np.linalg.inv(Tm)) / (2 * FD_H))
    return qr_rank(np.array(cols).T, FD_TOL) if cols else 0


def ee_dof_all(loop: Loop, ee: int, configs: Sequence[Array]) -> dict[int, int]:
    """Largest FD ee rank over ``configs`` for every ground link."""
    return {g: max(ee_rank_fd(loop, th, ee, g) for th in configs) for g in range(1, loop.n + 1) if g != ee}


# ---------------------------------------------------------------------------- verdict


@dataclass(frozen=True)
class Check:
    n: int
    mobility: int
    rank_plucker: int
    rank_fd: int
    path_rad: float
    rank_along: tuple[int, ...]
    locked: tuple[int, ...]
    max_drift: float
    max_residual: float
    ee_dof: dict[int, int]
    ok: bool

    def as_dict(self) -> dict[str, object]:
        return {
            "n": self.n,
            "mobility": self.mobility,
            "rank_plucker": self.rank_plucker,
            "rank_fd": self.rank_fd,
            "path_rad": self.path_rad,
            "rank_along": sorted(set(self.rank_along)),
            "locked": list(self.locked),
            "max_drift": self.max_drift,
            "max_residual": self.max_residual,
            "ee_dof": {str(k): v for k, v in self.ee_dof.items()},
            "ee_dof_best": max(self.ee_dof.values()),
            "ok": self.ok,
        }


def check(witness: Mapping[str, Any], seed: int = 12345) -> Check:
    """Re-check one witness: ranks, ``M = n - 5`` along ``>= 1`` rad per direction, locks, ee DoF."""
    loop = loop_of(witness)
    n, th0 = loop.n, np.zeros(loop.n)
    m = n - 5
    A0 = plucker(loop, th0)
    rp, rf = qr_rank(A0), qr_rank(fd_jacobian(loop, th0), FD_TOL)
    N = null_space(A0, rcond=1e-9)
    rng = np.random.default_rng(seed)
    dirs = N @ np.linalg.qr(rng.normal(size=(N.shape[1], N.shape[1])))[0] if N.shape[1] else N
    paths = [follow(loop, dirs[:, k], N.shape[1]) for k in range(dirs.shape[1])]
    moved = np.max([p.moved for p in paths], axis=0) if paths else np.zeros(n)
    locked = tuple(int(i + 1) for i in np.flatnonzero(moved < 1e-6))
    along = tuple(r for p in paths for r in p.ranks)
    path_rad = min((p.turn for p in paths), default=0.0)
    configs = list(paths[0].configs[:: max(1, len(paths[0].configs) // 2)]) if paths else [th0]
    ee = int(witness["ee_link"][0])
    eed = ee_dof_all(loop, ee, configs)
    ok = (
        n - rp == m
        and n - rf == m
        and all(r == n - m for r in along)
        and path_rad >= TARGET
        and not locked
        and all(p.stop == "" for p in paths)
    )
    return Check(
        n,
        m,
        rp,
        rf,
        path_rad,
        along,
        locked,
        max((p.max_drift for p in paths), default=0.0),
        max((p.max_residual for p in paths), default=0.0),
        eed,
        ok,
    )
