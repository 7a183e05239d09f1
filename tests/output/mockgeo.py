"""Mock witness geometry for the prototypes and an independent closure check (product of exponentials).

Loops: ``ss_loop`` (k axes through one point, m through another; mobility k + m - 5), ``ps_loop``
(k parallel axes at random positions, m axes through one point; mobility k + m - 5), and RRRS
mocks: ``bennett_spherical_rrrs`` (three hinges through one point O and a ball at C: mobile, 1 DoF)
and ``rigid_rrrs`` (generic hinges: rigid).

``follow`` traces a loop by Newton continuation with some joints held at zero and one driven, which
both proves that a mock really moves and gives reference joint angles; a ball joint is modelled as
three concurrent orthogonal hinges.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

FArray = NDArray[np.float64]


def _unit(v: FArray) -> FArray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def ss_loop(k: int, m: int, seed: int) -> tuple[FArray, FArray]:
    """k axes through c1 then m axes through c2, random directions."""
    rng = np.random.default_rng(seed)
    c1, c2 = rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3)
    while np.linalg.norm(c1 - c2) < 0.8:
        c2 = rng.uniform(-1, 1, 3)
    pts = np.vstack([np.tile(c1, (k, 1)), np.tile(c2, (m, 1))])
    return pts, _unit(rng.normal(size=(k + m, 3)))


def ps_loop(k: int, m: int, seed: int) -> tuple[FArray, FArray]:
    """k parallel axes at random positions then m axes through one random point."""
    rng = np.random.default_rng(seed)
    u = _unit(rng.normal(size=3))
    c = rng.uniform(-1, 1, 3)
    # parallel-axis points spread in the plane normal to u (so the picture reads well)
    e1 = _unit(np.cross(u, [1.0, 0.0, 0.0] if abs(u[0]) < 0.9 else [0.0, 1.0, 0.0]))
    e2 = np.cross(u, e1)
    ang = np.sort(rng.uniform(0, 2 * np.pi, k))
    rad = rng.uniform(0.6, 1.0, k)
    base = c + 1.6 * _unit(rng.normal(size=3))
    ppts = base + (rad * np.cos(ang))[:, None] * e1 + (rad * np.sin(ang))[:, None] * e2
    pts = np.vstack([ppts, np.tile(c, (m, 1))])
    dirs = np.vstack([np.tile(u, (k, 1)), _unit(rng.normal(size=(m, 3)))])
    return pts, dirs


def bennett_spherical_rrrs(seed: int) -> tuple[FArray, FArray, FArray]:
    """Three non-coplanar hinge axes through O and a ball at C: a 1-DoF RRRS."""
    rng = np.random.default_rng(seed)
    o = rng.uniform(-0.5, 0.5, 3)
    dirs = _unit(rng.normal(size=(3, 3)))
    c = o + _unit(rng.normal(size=3)) * rng.uniform(0.8, 1.2)
    return np.tile(o, (3, 1)), dirs, c


def rigid_rrrs(seed: int) -> tuple[FArray, FArray, FArray]:
    """Generic hinge axes and ball centre: a rigid RRRS."""
    rng = np.random.default_rng(seed)
    return rng.uniform(-1, 1, (3, 3)), _unit(rng.normal(size=(3, 3))), rng.uniform(-1, 1, 3)


def rrrs_as_loop(hp: FArray, hd: FArray, c: FArray) -> tuple[FArray, FArray]:
    """The RRRS as a 6R loop: hinges 1-3, then the ball as hinges x, y, z through C."""
    return np.vstack([hp, np.tile(c, (3, 1))]), np.vstack([_unit(hd), np.eye(3)])


# --------------------------------------------------------------------------- product of exponentials


def _cross(a: FArray, b: FArray) -> FArray:
    """a x b of two 3-vectors (explicit components: np.cross is slow on single vectors)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _exp(w: FArray, p: FArray, th: float) -> FArray:
    """Rigid motion of angle th about the line through p with unit direction w."""
    W = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    R = np.eye(3) + np.sin(th) * W + (1 - np.cos(th)) * (W @ W)
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p - R @ p
    return T


def closure(pts: FArray, dirs: FArray, th: FArray) -> tuple[FArray, FArray]:
    """Closure error (rotation part, translation part) and the 6 x n spatial Jacobian."""
    n = len(th)
    T = np.eye(4)
    J = np.empty((6, n))
    for i in range(n):
        w = T[:3, :3] @ dirs[i]
        q = T[:3, :3] @ pts[i] + T[:3, 3]
        J[:3, i], J[3:, i] = w, _cross(q, w)
        T = T @ _exp(dirs[i], pts[i], th[i])
    R = T[:3, :3]
    err = np.concatenate(
        [0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]), T[:3, 3]]
    )
    return err, J


def screw_mobility(pts: FArray, dirs: FArray) -> int:
    """n - rank of the joint screws at the given configuration."""
    _, J = closure(pts, dirs, np.zeros(len(pts)))
    s = np.linalg.svd(J, compute_uv=False)
    return len(pts) - int((s > 1e-9 * s[0]).sum())


def follow(
    pts: FArray,
    dirs: FArray,
    driven: int,
    held: Sequence[int],
    targets: FArray,
    tol: float = 1e-10,
    step: float = 0.01,
) -> tuple[FArray, float]:
    """Joint angles along a motion with joint ``driven`` (0-based) set to each target in turn
    (continuation from 0) and the ``held`` joints fixed at 0.

    Returns (angles at each target, largest closure residual / size); residual inf on failure.
    """
    n = len(pts)
    size = max(1.0, float(np.ptp(pts, axis=0).max()))
    free = [i for i in range(n) if i != driven and i not in held]
    th = np.zeros(n)
    out = np.empty((len(targets), n))
    worst = 0.0
    cur = 0.0
    for ti, tgt in enumerate(targets):
        nsub = max(1, int(np.ceil(abs(tgt - cur) / step)))
        for t in np.linspace(cur, tgt, nsub + 1)[1:]:
            # predictor: tangent with the driven joint's rate 1
            _, J = closure(pts, dirs, th)
            dth = -np.linalg.pinv(J[:, free]) @ J[:, driven] * (t - th[driven])
            th[free] += dth
            th[driven] = t
            for _ in range(30):
                e, J = closure(pts, dirs, th)
                e[3:] /= size
                if np.abs(e).max() < tol:
                    break
                Js = J[:, free].copy()
                Js[3:] /= size
                th[free] -= np.linalg.lstsq(Js, e, rcond=None)[0]
            e, _ = closure(pts, dirs, th)
            r = float(max(np.abs(e[:3]).max(), np.abs(e[3:]).max() / size))
            worst = max(worst, r)
            if r > 1e-7:
                return out, float("inf")
        cur = tgt
        out[ti] = th
    return out, worst


def loop_frames(pts: FArray, dirs: FArray, thetas: FArray, ground_link: int) -> list[tuple[FArray, FArray]]:
    """Axes (points, dirs) at each row of joint angles, seen from the ground link.

    Joint i's line is carried by exp(xi_1 th_1) ... exp(xi_{i-1} th_{i-1}) (link n is the PoE
    base); everything is then re-expressed in the frame of ``ground_link``.
    """
    n = len(pts)
    out = []
    for th in np.atleast_2d(thetas):
        poses = [np.eye(4)]  # pose of link 0 == link n, then links 1..n
        for i in range(n):
            poses.append(poses[-1] @ _exp(dirs[i], pts[i], th[i]))
        G = np.linalg.inv(poses[ground_link % n])
        p = np.empty_like(pts)
        d = np.empty_like(dirs)
        for i in range(n):
            T = G @ poses[i]
            p[i] = T[:3, :3] @ pts[i] + T[:3, 3]
            d[i] = T[:3, :3] @ dirs[i]
        out.append((p, d))
    return out


def stroke(amplitude: float = 1.0, k: int = 24) -> FArray:
    """Targets 0 -> +a -> -a -> 0 for animations."""
    return np.concatenate(
        [
            np.linspace(0, amplitude, k + 1)[1:],
            np.linspace(amplitude, -amplitude, 2 * k + 1)[1:],
            np.linspace(-amplitude, 0, k + 1)[1:],
        ]
    )


def rrrs_trace(
    hp: FArray, hd: FArray, c: FArray, samples: int = 181, start: FArray | None = None
) -> tuple[FArray, FArray, FArray, FArray]:
    """Closure of an RRRS over hinge-1 angles in [0, 2 pi): (alpha13, hinge-2 angle, hinge-3 angle,
    residual / size), one branch, by tolerant continuation (Gauss-Newton on hinges 2, 3 and the
    ball as three concurrent hinges; where it cannot close, the least-squares misfit is kept
    and the next sample restarts from the last closed solution)."""
    lp, ld = rrrs_as_loop(hp, hd, c)
    size = max(1.0, float(np.ptp(lp, axis=0).max()))
    a13 = np.linspace(0, 2 * np.pi, samples, endpoint=False)
    best = np.full((samples, 3), np.inf)  # a35, a57, residual
    for order in (range(samples), range(samples - 1, -1, -1)):  # forward from 0, backward from 0
        good = np.zeros(6) if start is None else np.asarray(start, dtype=float).copy()
        for k in order:
            th = good.copy()
            th[0] = a13[k] if order.step == 1 else a13[k] - 2 * np.pi
            for _ in range(60):
                e, J = closure(lp, ld, th)
                e[3:] /= size
                Js = J[:, 1:].copy()
                Js[3:] /= size
                step = np.linalg.lstsq(Js, e, rcond=None)[0]
                th[1:] -= np.clip(step, -0.05, 0.05)
                if np.abs(step).max() < 1e-13:
                    break
            e, _ = closure(lp, ld, th)
            r = float(max(np.abs(e[:3]).max(), np.abs(e[3:]).max() / size))
            if r < best[k, 2]:
                best[k] = (th[1], th[2], r)
            if r < 1e-9:
                good = th
    return a13, best[:, 0], best[:, 1], best[:, 2]
