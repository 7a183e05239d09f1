"""The verdict of an RRRS closure and its one-line reason (mobile, idle, rigid or unassemblable).

Mobile: some branch moves genuinely (every hinge varies on an arc of motion); the reason says how
deep inside the rounding band of its dimensions the overconstraint vanishes, since a miss that
changes it by less than ``IDENTITY_FACTOR`` times that rounding cannot be told from a member.
Idle: it closes on an arc, but on every branch a hinge is locked or spins freely, or it closes only
at isolated inputs where a hinge spins idly. Rigid: certified isolated assemblies. Unassemblable: none.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from overcon_cli.kinematics.rrrs.chain import geo, perp_norm, target, unit_vectors, w_vector
from overcon_cli.kinematics.rrrs.params import IDENTITY_FACTOR, FloatArray, RRRSParams, U

if TYPE_CHECKING:
    from overcon_cli.kinematics.rrrs.algebra import Structure
    from overcon_cli.kinematics.rrrs.result import Branch, Hinge
    from overcon_cli.model.types import Verdict

__all__ = ["HINGE", "decide"]


HINGE: dict[Hinge, str] = {"alpha13": "hinge 1", "alpha35": "hinge 2", "alpha57": "hinge 3"}


def _free_at(p: RRRSParams, st: Structure, th: float, a57: float) -> Hinge | None:
    """The hinge angle that spins freely at an isolated assembly, if any."""
    if st.case in ("a68=0", "coaxial-23"):
        return "alpha57"
    g = geo(p)
    T, _, _ = target(p, g, np.array([th]))
    W, _ = w_vector(p, g, np.cos(np.array([a57])), np.sin(np.array([a57])))
    eps = 1e3 * U * p.magnitude
    if float(perp_norm(g, W)[0]) <= eps and float(perp_norm(g, T)[0]) <= eps:
        return "alpha35"
    return None


def _coaxial_13(p: RRRSParams, th: float, a35: float, a57: float) -> bool:
    """Hinge 3 lies on the axis of hinge 1 at this configuration."""
    e3, e4, e5, e6, _ = unit_vectors(p, np.array([th]), np.array([a35]), np.array([a57]))
    if math.hypot(float(e6[0][0]), float(e6[1][0])) > 1e-6:
        return False
    o3 = [p.a24 * float(e3[i][0]) + p.a35 * float(e4[i][0]) + p.a46 * float(e5[i][0]) for i in range(3)]
    return math.hypot(o3[0], o3[1]) <= 1e-6 * p.scale


def _idle_reason(p: RRRSParams, st: Structure, branches: Sequence[Branch], theta: FloatArray) -> str:
    why: list[str] = []
    fl = set(st.flags)
    if "R=0" in fl:
        why.append("the S centre lies on the axis of hinge 1 (R = 0): the loop only turns about that axis")
    if "coaxial-12" in fl:
        why.append("hinges 1 and 2 are coaxial (a24 = 0, sin alpha24 = 0): they counter-rotate")
    if st.case == "a68=0":
        why.append("the S centre lies on the axis of hinge 3 (a68 = 0): hinge 3 spins idly")
    if st.case == "coaxial-23":
        why.append("hinges 2 and 3 are coaxial (a46 = 0, sin alpha46 = 0): they counter-rotate")
    for b in branches:
        if not b.motion or b.genuine:
            continue
        locked = ", ".join(
            f"{HINGE[x]} ({x} = {b.joint_ranges_deg[x][0]:.6g} deg)"
            for x in b.locked
            if x in b.joint_ranges_deg
        )
        i = int(np.argmax(b.closed)) if b.closed.any() else 0
        if "alpha35" in b.locked and _coaxial_13(
            p, float(theta[i]), float(b.alpha35[i]), float(b.alpha57[i])
        ):
            why.append(
                f"branch '{b.label}': {locked} locked: hinge 3 lies on the axis of hinge 1, the links "
                "between them counter-rotate while hinge 2 and the S joint stay still"
            )
        elif locked:
            why.append(f"branch '{b.label}': {locked} locked over the motion")
    return "; ".join(dict.fromkeys(why)) or "closes on an interval with a hinge locked"


def _within_rounding(st: Structure) -> str:
    """What "closes identically" meant for this linkage: how deep in the rounding band it is."""
    return (
        f"the overconstraint vanishes to {st.margin:.2g} x the rounding of the dimensions (a miss below "
        f"{IDENTITY_FACTOR:g} x cannot be told from an exact member)"
    )


def decide(
    p: RRRSParams,
    st: Structure,
    branches: Sequence[Branch],
    theta: FloatArray,
    assemblies: Sequence[tuple[float, float, float]],
    th_deg: Sequence[float],
) -> tuple[Verdict, str]:
    """The verdict and its one-line reason.

    Parameters
    ----------
    p : RRRSParams
        The linkage.
    st : Structure
        Its closed form.
    branches : sequence of Branch
        The traced branches.
    theta : ndarray
        The sample inputs, radians.
    assemblies : sequence of (float, float, float)
        Certified isolated assemblies, radians.
    th_deg : sequence of float
        Their distinct inputs alpha13, degrees.

    Returns
    -------
    verdict : Verdict
        ``mobile``, ``idle``, ``rigid`` or ``unassemblable``.
    reason : str
        Why, in one line.
    """
    listed = ", ".join(f"{x:.6g}" for x in th_deg)
    if any(b.genuine for b in branches):
        moving = ", ".join(f"'{b.label}'" for b in branches if b.genuine)
        return "mobile", f"every hinge moves on branch {moving}; {_within_rounding(st)}"
    if any(b.motion for b in branches):
        return "idle", _idle_reason(p, st, branches, theta)
    free = next((f for a in assemblies if (f := _free_at(p, st, a[0], a[2])) is not None), None)
    if free is not None:
        where = (
            "the S centre lies on its axis"
            if free == "alpha57"
            else "the S centre lies on the axis of hinge 2"
        )
        return "idle", f"closes only at alpha13 = {listed} deg, where {HINGE[free]} spins idly ({where})"
    if assemblies:
        return "rigid", f"closes only at isolated inputs alpha13 = {listed} deg"
    smallest = min(b.min_residual for b in branches)
    return (
        "unassemblable",
        f"Eq. (8) has no solution at any alpha13 (smallest residual {smallest:.3g} of the link scale)",
    )
