"""Drive an exported MJCF model in MuJoCo and measure loop closure and tracking (needs mujoco).

Used by the MuJoCo tests; imports mujoco only when a model is driven.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    import mujoco

FArray = NDArray[np.float64]


@dataclass(frozen=True)
class DriveResult:
    """What happened while ``motor1`` was driven through +-amplitude."""

    size: float  # model size (statistic.extent)
    max_violation: float  # largest closure mismatch from the site poses, / size
    max_efc_eq: float  # largest |efc_pos| over equality rows, / size
    max_track: float  # largest |q - ctrl| during the motion, rad
    hold_track: float  # largest |q - ctrl| at the end of the holds (+amp, -amp, 0), rad
    q_range: tuple[float, float]  # min and max of the driven joint, rad
    steps: int
    seconds: float  # wall time
    q_at_holds: FArray  # driven joint at the end of each hold
    hinges_at_holds: dict[int, FArray]  # loop joint number -> hinge angle at each hold


def smooth_profile(
    amplitude: float = 1.0, ramp: float = 2.0, hold: float = 0.5
) -> tuple[FArray, FArray, list[float]]:
    """Breakpoints of the target 0 -> +a -> -a -> 0 (cosine ramps, holds between)."""
    knots_t = [
        0.0,
        ramp,
        ramp + hold,
        3 * ramp + hold,
        3 * ramp + 2 * hold,
        4 * ramp + 2 * hold,
        4 * ramp + 3 * hold,
    ]
    knots_q = [0.0, amplitude, amplitude, -amplitude, -amplitude, 0.0, 0.0]
    holds = [ramp + hold, 3 * ramp + 2 * hold, 4 * ramp + 3 * hold]
    return np.array(knots_t), np.array(knots_q), holds


def target(t: float, kt: FArray, kq: FArray) -> float:
    """Cosine-blended piecewise target."""
    if t >= kt[-1]:
        return float(kq[-1])
    i = int(np.searchsorted(kt, t, side="right")) - 1
    s = (t - kt[i]) / (kt[i + 1] - kt[i])
    s = 0.5 - 0.5 * np.cos(np.pi * s)
    return float(kq[i] + (kq[i + 1] - kq[i]) * s)


def closure_violation(m: mujoco.MjModel, d: mujoco.MjData) -> float:
    """Largest mismatch of the loop-closing site pairs (length units; weld: also angle * size)."""
    import mujoco

    if np.any(m.eq_objtype != mujoco.mjtObj.mjOBJ_SITE):
        raise ValueError("expected site-based equality constraints")
    s1, s2 = m.eq_obj1id, m.eq_obj2id
    worst = float(np.linalg.norm(d.site_xpos[s1] - d.site_xpos[s2], axis=1).max(initial=0.0))
    weld = np.flatnonzero(m.eq_type == mujoco.mjtEq.mjEQ_WELD)
    if weld.size:
        R1 = d.site_xmat[s1[weld]].reshape(-1, 3, 3)
        R2 = d.site_xmat[s2[weld]].reshape(-1, 3, 3)
        tr = np.einsum("kij,kij->k", R1, R2)  # trace(R1^T R2)
        ang = np.arccos(np.clip((tr - 1) / 2, -1, 1))
        worst = max(worst, float(ang.max()) * float(m.stat.extent))
    return worst


def drive(
    xml: str, amplitude: float = 1.0, ramp: float = 2.0, hold: float = 0.5, check_every: int = 1
) -> DriveResult:
    """Load ``xml``, ramp ``motor1`` through 0 -> +a -> -a -> 0 (other motors at 0), measure.

    The driven joint is read at every step; the closure (site pairs and equality rows) every
    ``check_every`` steps and at the holds.
    """
    import mujoco

    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    size = float(m.stat.extent)
    a0 = 0
    jid = m.actuator_trnid[a0, 0]
    qadr = m.jnt_qposadr[jid]
    kt, kq, holds = smooth_profile(amplitude, ramp, hold)
    t_end = kt[-1]
    steps = round(t_end / m.opt.timestep)
    viol = closure_violation(m, d)
    efc = 0.0
    track = 0.0
    qmin = qmax = float(d.qpos[qadr])
    hold_idx = {round(h / m.opt.timestep) for h in holds}
    q_holds = []
    hinge_ids = {
        int(m.joint(j).name[1:]): j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE
    }
    hinge_holds: dict[int, list[float]] = {num: [] for num in hinge_ids}
    hold_err = 0.0
    tic = time.perf_counter()
    for k in range(1, steps + 1):
        c = target(k * m.opt.timestep, kt, kq)
        d.ctrl[a0] = c
        mujoco.mj_step(m, d)
        q = float(d.qpos[qadr])
        qmin, qmax = min(qmin, q), max(qmax, q)
        track = max(track, abs(q - c))
        if k % check_every == 0 or k in hold_idx:
            viol = max(viol, closure_violation(m, d))
            ne = int(d.ne)  # equality rows come first in the efc arrays
            if ne:
                efc = max(efc, float(np.abs(d.efc_pos[:ne]).max()))
        if k in hold_idx:
            q_holds.append(q)
            for num, j in hinge_ids.items():
                hinge_holds[num].append(float(d.qpos[m.jnt_qposadr[j]]))
            hold_err = max(hold_err, abs(q - c))
        if not np.all(np.isfinite(d.qpos)):
            viol = float("inf")
            break
    sec = time.perf_counter() - tic
    return DriveResult(
        size,
        viol / size,
        efc / size,
        track,
        hold_err,
        (qmin, qmax),
        steps,
        sec,
        np.array(q_holds),
        {k: np.array(v) for k, v in hinge_holds.items()},
    )
