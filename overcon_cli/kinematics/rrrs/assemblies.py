"""Isolated assemblies of a rigid RRRS linkage: the inputs where it closes, certified.

>>> from overcon_cli.kinematics.rrrs.algebra import structure
>>> from overcon_cli.kinematics.rrrs.arcs import closure_set
>>> p = RRRSParams(0.3, 1.0, 0.0, 1.41, 0.6, 1.16, 0.6981317, 1.1344640, 1.42, 0.82, 0.77)
>>> st = structure(p)
>>> [round(float(np.degrees(a[0])), 2) for a in assemblies(p, st, closure_set(st), 1e-12)]
[-112.22, 58.44]
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from overcon_cli.kinematics.rrrs.chain import (
    Geo,
    branch_angles,
    closure_residual,
    geo,
    rot_u,
    target,
    w_vector,
)
from overcon_cli.kinematics.rrrs.params import LOCK_FLOOR, MERGE_FACTOR, FloatArray, RRRSParams
from overcon_cli.kinematics.se3 import wrap_angle

if TYPE_CHECKING:
    from overcon_cli.kinematics.rrrs.algebra import Structure
    from overcon_cli.kinematics.rrrs.arcs import ClosureSet

__all__ = ["assemblies", "distinct_inputs"]


def _refine_assembly(
    p: RRRSParams, g: Geo, th: float, a35: float, a57: float, iters: int = 60
) -> tuple[float, float, float, float]:
    """Gauss-Newton on the 3 x 3 system (alpha13, alpha35, alpha57) of Eq. (8); keeps the best iterate."""
    x = np.array([th, a35, a57], dtype=float)
    uy, uz = -g.s24, g.c24

    def fk(v: FloatArray) -> float:
        return float(closure_residual(p, v[0:1], v[1:2], v[2:3])[0])

    best, best_res = x.copy(), fk(x)
    seen = {x.tobytes()}
    for _ in range(iters):
        T, al, be = target(p, g, x[0:1])
        c35, s35, c57, s57 = np.cos(x[1:2]), np.sin(x[1:2]), np.cos(x[2:3]), np.sin(x[2:3])
        W, dW = w_vector(p, g, c57, s57)
        V = rot_u(g, W, c35, s35)
        r = np.array([float(V[i][0] - T[i][0]) for i in range(3)])
        J1 = [float(uy * V[2][0] - uz * V[1][0]), float(uz * V[0][0]), float(-uy * V[0][0])]
        J2 = [float(v[0]) for v in rot_u(g, dW, c35, s35)]
        J = np.array([[float(al[0]), J1[0], J2[0]], [float(be[0]), J1[1], J2[1]], [0.0, J1[2], J2[2]]])
        step = np.linalg.lstsq(J, -r, rcond=1e-13)[0]
        x = x + step
        res = fk(x)
        if res < best_res:
            best, best_res = x.copy(), res
        if float(np.max(np.abs(step))) < 1e-15 or best_res == 0.0:
            break
        # the iterate is a function of the previous one alone: once it repeats (rounding makes it
        # cycle near a root) the rest of the iterations repeat too and cannot improve the best
        if (key := x.tobytes()) in seen:
            break
        seen.add(key)
    return wrap_angle(float(best[0])), wrap_angle(float(best[1])), wrap_angle(float(best[2])), best_res


def _assembly_candidates(st: Structure, cs: ClosureSet) -> list[float]:
    """alpha13 candidates (radians) for isolated closures."""
    pts = [a.start for a in cs.arcs if a.length <= LOCK_FLOOR]
    if not st.identity:
        poly = next(c for c in st.conditions if not c.identically_zero())
        pts += [float(x) + st.phi for x in poly.roots()]
    return [wrap_angle(x) for x in pts]


def assemblies(p: RRRSParams, st: Structure, cs: ClosureSet, tol: float) -> list[tuple[float, float, float]]:
    """Certified isolated assemblies (alpha13, alpha35, alpha57), radians, sorted by alpha13.

    Candidates are the roots of the deciding polynomial (with its extrema that vanish within the
    rounding band: tangential assemblies) and the arcs of zero length of the closure set; each
    is refined by Gauss-Newton on the full 3 x 3 system of Eq. (8) and kept only if its residual
    is at most ``tol`` (relative to the link scale); roots a rounding band apart are one assembly.

    Parameters
    ----------
    p : RRRSParams
        The linkage.
    st : Structure
        Its closed form.
    cs : ClosureSet
        Its algebraic closure set.
    tol : float
        Certification tolerance, relative to the link scale.

    Returns
    -------
    list of (float, float, float)
        The assemblies.
    """
    g = geo(p)
    found: list[tuple[float, float, float]] = []
    for th in _assembly_candidates(st, cs):
        for k in range(st.n_branches):
            a35, a57 = branch_angles(p, np.array([th]), k, st)
            x = _refine_assembly(p, g, th, float(a35[0]), float(a57[0]))
            if x[3] > tol:
                continue
            if any(
                abs(wrap_angle(x[0] - f[0])) < 1e-7
                and abs(wrap_angle(x[1] - f[1])) < 1e-5
                and abs(wrap_angle(x[2] - f[2])) < 1e-5
                for f in found
            ):
                continue
            found.append(x[:3])
    return _merge_unresolved(st, sorted(found))


def _merge_unresolved(
    st: Structure, found: list[tuple[float, float, float]]
) -> list[tuple[float, float, float]]:
    """Merge assemblies that a (near-)multiple root splits into several within its rounding band.

    Two neighbours are one assembly when the deciding polynomial stays within
    ``MERGE_FACTOR`` times its rounding bound all the way between them and the hinge angles
    are close; the middle member of each group represents it.
    """
    if len(found) < 2 or st.identity:
        return found
    poly = next(c for c in st.conditions if not c.identically_zero())
    band = MERGE_FACTOR * poly.error

    def same(a: tuple[float, float, float], b: tuple[float, float, float]) -> bool:
        d = wrap_angle(b[0] - a[0])
        if abs(wrap_angle(b[1] - a[1])) > 1e-2 or abs(wrap_angle(b[2] - a[2])) > 1e-2 or abs(d) > 0.1:
            return False
        psi = a[0] - st.phi + d * np.linspace(0.0, 1.0, 17)
        return bool(np.all(np.abs(poly(psi)) <= band))

    groups: list[list[tuple[float, float, float]]] = []
    for x in found:
        for grp in groups:
            if same(grp[-1], x):
                grp.append(x)
                break
        else:
            groups.append([x])
    if len(groups) > 1 and same(groups[-1][-1], groups[0][0]):  # across +-180 deg
        groups[0] = groups.pop() + groups[0]
    return sorted(grp[len(grp) // 2] for grp in groups)


def distinct_inputs(xs: Sequence[float], sep: float = 1e-5) -> tuple[float, ...]:
    """The sorted inputs ``xs`` with those within ``sep`` of the previous one dropped.

    Examples
    --------
    >>> distinct_inputs([1.0, 1.0 + 1e-9, 2.0])
    (1.0, 2.0)
    """
    out: list[float] = []
    for x in xs:
        if not out or x - out[-1] > sep:
            out.append(x)
    return tuple(out)
