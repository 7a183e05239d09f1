"""Loops built from printed DH conditions alone: an oracle for the tests (numpy + the package's
safe formula parser; independent of the relation builders).

The printed ASCII conditions (``a12 = a23 = 0``, ``a12/S(alpha12) = a23/S(alpha23)``,
``d3*cos(alpha34) + d4 + d1*cos(alpha71) = 0``, ``a34 = sqrt(a12^2 + d3^2*tan(alpha12)^2)``, ...)
become equations in the DH parameters ``a_i, alpha_i, d_i`` (link ``i`` from joint ``i`` to
``i + 1``); every parameter starts random and a minimum-norm Gauss-Newton moves the set onto the
equations (so the parameters the conditions do not fix stay random). The joint angles are then
solved for closure (Levenberg-Marquardt from random starts) and the axes returned.

Convention: ``F_{i+1} = F_i Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``; the loop closes when the
product over the n joints is the identity.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Iterable

import numpy as np

from overcon_cli.data.formula import Formula


def _name(kind: str, label: str, n: int) -> str:
    """Parameter name of a DH term (``a71`` / ``a17`` / ``a9,10`` -> ``a_6`` etc., 0-based)."""
    if kind == "d":
        return f"d_{int(label) - 1}"
    if "," in label:
        i, j = (int(x) for x in label.split(","))
    else:
        i, j = int(label[0]), int(label[1:])
    if (i % n) + 1 == j:
        k = i
    elif (j % n) + 1 == i:
        k = j
    else:
        raise ValueError(f"link {label} does not join consecutive joints of a {n}-loop")
    return f"{'alpha' if kind == 'alpha' else 'a'}_{k - 1}"


_TERM = re.compile(r"\b(alpha|a|d)(\d+(?:,\d+)?)\b")


def equations(conditions: Iterable[str], n: int) -> list[Formula]:
    """The conditions as ``lhs = rhs`` formulas over ``a_k, alpha_k, d_k``."""
    names = {f"{k}_{i}" for k in ("a", "alpha", "d") for i in range(n)}
    out = []
    for cond in conditions:
        text = cond.replace("^", "**").replace("S(", "sin(")
        text = re.sub(r"\bpi\b", "3.141592653589793", text)
        text = _TERM.sub(lambda m: _name(m.group(1), m.group(2), n), text)
        sides = [s.strip() for s in text.split("=")]
        for a, b in itertools.pairwise(sides):
            out.append(Formula.parse(f"{a} = {b}", names))
    return out


def draw_parameters(conditions: Iterable[str], n: int, rng: np.random.Generator) -> dict[str, float] | None:
    """A random DH parameter set satisfying the conditions (None if Gauss-Newton fails)."""
    eqs = equations(conditions, n)
    names = [f"{k}_{i}" for k in ("a", "alpha", "d") for i in range(n)]
    x = np.concatenate([rng.uniform(0.3, 1.5, n), rng.uniform(0.3, np.pi - 0.3, n), rng.uniform(-1, 1, n)])

    def resid(v: np.ndarray) -> np.ndarray:
        env = dict(zip(names, v, strict=False))
        return np.array([e.residual(env) for e in eqs])

    for _ in range(60):
        r = resid(x)
        if not np.all(np.isfinite(r)):
            return None
        if np.linalg.norm(r) < 1e-13:
            return dict(zip(names, x, strict=False))
        J = np.empty((len(eqs), len(x)))
        for k in range(len(x)):
            e = np.zeros(len(x))
            e[k] = 1e-7
            J[:, k] = (resid(x + e) - resid(x - e)) / 2e-7
        x = x - np.linalg.pinv(J, rcond=1e-10) @ r
    return None


def _frames(p: dict[str, float], n: int, theta: np.ndarray) -> list[np.ndarray]:
    f, out = np.eye(4), [np.eye(4)]
    for i in range(n):
        c, s = np.cos(theta[i]), np.sin(theta[i])
        rz = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, p[f"d_{i}"]], [0, 0, 0, 1.0]])
        ca, sa = np.cos(p[f"alpha_{i}"]), np.sin(p[f"alpha_{i}"])
        rx = np.array([[1, 0, 0, p[f"a_{i}"]], [0, ca, -sa, 0], [0, sa, ca, 0], [0, 0, 0, 1.0]])
        f = f @ rz @ rx
        out.append(f)
    return out


def _closure_error(p: dict[str, float], n: int, theta: np.ndarray) -> np.ndarray:
    F = _frames(p, n, theta)[-1]
    return np.concatenate([(F[:3, :3] - np.eye(3)).ravel(), F[:3, 3]])


def closures(
    p: dict[str, float], n: int, rng: np.random.Generator, want: int = 1, tries: int = 40
) -> list[np.ndarray]:
    """Up to ``want`` distinct joint-angle sets that close the loop (LM from random starts)."""
    found: list[np.ndarray] = []
    for _ in range(tries):
        th, lam = rng.uniform(-np.pi, np.pi, n), 1e-3
        e = _closure_error(p, n, th)
        for _ in range(200):
            if np.linalg.norm(e) < 1e-12:
                break
            J = np.empty((12, n))
            for k in range(n):
                d = np.zeros(n)
                d[k] = 1e-7
                J[:, k] = (_closure_error(p, n, th + d) - _closure_error(p, n, th - d)) / 2e-7
            step = np.linalg.solve(J.T @ J + lam * np.eye(n), J.T @ e)
            e2 = _closure_error(p, n, th - step)
            if np.linalg.norm(e2) < np.linalg.norm(e):
                th, e, lam = th - step, e2, max(lam / 5, 1e-12)
            else:
                lam *= 10
                if lam > 1e8:
                    break
        if np.linalg.norm(e) < 1e-11:
            th = np.angle(np.exp(1j * th))
            if all(np.linalg.norm(np.angle(np.exp(1j * (th - f)))) > 1e-6 for f in found):
                found.append(th)
                if len(found) >= want:
                    break
    return found


def axes(p: dict[str, float], n: int, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Joint axes (frame origins and z) of the closed loop."""
    fr = _frames(p, n, theta)[:n]
    return np.array([f[:3, 3] for f in fr]), np.array([f[:3, 2] for f in fr])


def dh_from_axes(points: np.ndarray, dirs: np.ndarray, eps: float = 1e-9) -> dict[str, float]:
    """DH parameters ``a_k, alpha_k, d_k`` (0-based) recomputed from a loop's axes (as directed).

    Link k joins axis k to axis k + 1: ``a`` the common-normal length (>= 0), ``x`` the normal from
    axis k to axis k + 1 (``u_k x u_k+1`` when the axes meet), ``alpha`` the twist about it. For
    parallel or coincident axes the normal is not unique: it is taken through the foot of the
    previous normal (so ``d_k = 0`` there and the offset of a run of parallel axes collects on the
    run's last axis, the usual DH choice). ``d_k`` is the offset along axis k between the feet of
    normals k - 1 and k. The run may not start the loop: the first link with a unique normal is
    found first.
    """
    n = len(points)
    u = dirs / np.linalg.norm(dirs, axis=1, keepdims=True)
    foot_out: list[np.ndarray | None] = [None] * n  # foot of normal k on axis k
    foot_in: list[np.ndarray | None] = [None] * n  # foot of normal k on axis k + 1
    a, alpha, x_axis = np.zeros(n), np.zeros(n), [np.zeros(3)] * n

    def unique(k: int) -> bool:
        return bool(np.linalg.norm(np.cross(u[k], u[(k + 1) % n])) > eps)

    start = next(k for k in range(n) if unique(k))
    for step in range(n):
        k = (start + step) % n
        j = (k + 1) % n
        w = np.cross(u[k], u[j])
        if unique(k):
            # closest points of the two lines
            r = points[j] - points[k]
            m = np.array([[u[k] @ u[k], -(u[k] @ u[j])], [u[k] @ u[j], -(u[j] @ u[j])]])
            s, t = np.linalg.solve(m, [r @ u[k], r @ u[j]])
            p, q = points[k] + s * u[k], points[j] + t * u[j]
        else:
            prev = foot_in[k]
            p = prev if prev is not None else points[k]
            q = points[j] + ((p - points[j]) @ u[j]) * u[j]
        foot_out[k], foot_in[j] = p, q
        a[k] = float(np.linalg.norm(q - p))
        if a[k] > eps:
            x = (q - p) / a[k]
        elif np.linalg.norm(w) > eps:
            x = w / np.linalg.norm(w)
        else:
            x = x_axis[(k - 1) % n] - (x_axis[(k - 1) % n] @ u[k]) * u[k]
            x = x / np.linalg.norm(x)
        x_axis[k] = x
        alpha[k] = float(np.arctan2(np.cross(u[k], u[j]) @ x, u[k] @ u[j]))
    d = np.array([float((foot_out[k] - foot_in[k]) @ u[k]) for k in range(n)])  # type: ignore[operator]
    return {
        **{f"a_{k}": float(a[k]) for k in range(n)},
        **{f"alpha_{k}": float(alpha[k]) for k in range(n)},
        **{f"d_{k}": float(d[k]) for k in range(n)},
    }


def printed_as_formula(cond: str) -> str:
    """The paper's notation made explicit: ``tan^2(x)`` -> ``tan(x)^2``, ``(X)^0.5`` ->
    ``sqrt(X)``, a space between factors -> ``*`` (for :func:`equations`)."""
    text = re.sub(r"tan\^2\(([^()]*)\)", r"tan(\1)^2", cond)
    text = re.sub(r"(?<=[\w)])\s+(?=[a-zA-Z(])", "*", text)
    return re.sub(r"\(([^()]*(?:\([^()]*\)[^()]*)*)\)\^0\.5", r"sqrt(\1)", text)


def screw_mobility(points: np.ndarray, dirs: np.ndarray) -> tuple[int, list[tuple[int, int]], list[int]]:
    """n - rank of the screw matrix, the coaxial pairs and the joints with a zero kernel row."""
    u = dirs / np.linalg.norm(dirs, axis=1, keepdims=True)
    screws = np.hstack([u, np.cross(points, u)])
    _, s, vt = np.linalg.svd(screws.T)
    rank = int((s > 1e-8 * s[0]).sum())
    kernel = vt[rank:].T
    n = len(points)
    pairs = [
        (i + 1, j + 1)
        for i in range(n)
        for j in range(i + 1, n)
        if np.linalg.norm(np.cross(u[i], u[j])) < 1e-7
        and np.linalg.norm(np.cross(points[j] - points[i], u[i])) < 1e-7
    ]
    locked = [k + 1 for k in range(n) if kernel.shape[1] and np.linalg.norm(kernel[k]) < 1e-6]
    return n - rank, pairs, locked
