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
