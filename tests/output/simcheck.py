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
    amplitude: float = 1.0, ramp: float = 2.0, hold: float = 0.5, low: float | None = None
) -> tuple[FArray, FArray, list[float]]:
    """Breakpoints of the target 0 -> +a -> low -> 0 (cosine ramps, holds between; low = -a
    unless given)."""
    low = -amplitude if low is None else low
    knots_t = [
        0.0,
        ramp,
        ramp + hold,
        3 * ramp + hold,
        3 * ramp + 2 * hold,
        4 * ramp + 2 * hold,
        4 * ramp + 3 * hold,
    ]
    knots_q = [0.0, amplitude, amplitude, low, low, 0.0, 0.0]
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


def profile(kt: FArray, kq: FArray, times: FArray) -> FArray:
    """:func:`target` at many times at once."""
    i = np.clip(np.searchsorted(kt, times, side="right") - 1, 0, len(kt) - 2)
    s = np.clip((times - kt[i]) / (kt[i + 1] - kt[i]), 0.0, 1.0)
    s = 0.5 - 0.5 * np.cos(np.pi * s)
    out: FArray = kq[i] + (kq[i + 1] - kq[i]) * s
    return out


def drive(
    xml: str,
    amplitude: float = 1.0,
    ramp: float = 2.0,
    hold: float = 0.5,
    check_every: int = 1,
    motor: int = 0,
    low: float | None = None,
) -> DriveResult:
    """Load ``xml``, ramp actuator ``motor`` (0-based) through 0 -> +a -> low -> 0 (low = -a
    unless given; the other motors held at 0), measure.

    The whole run is one ``mujoco.rollout`` (no Python per step); the driven joint is read at
    every step, the closure (site pairs and equality rows) every ``check_every`` steps and at
    the ends of the holds.
    """
    import mujoco
    from mujoco import rollout

    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    size = float(m.stat.extent)
    jid = m.actuator_trnid[motor, 0]
    qadr = m.jnt_qposadr[jid]
    kt, kq, holds = smooth_profile(amplitude, ramp, hold, low)
    dt = float(m.opt.timestep)
    steps = round(kt[-1] / dt)
    ctrl = np.zeros((1, steps, m.nu))
    times = dt * np.arange(1, steps + 1)
    ctrl[0, :, motor] = profile(kt, kq, times)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    start = np.empty((1, mujoco.mj_stateSize(m, spec)))
    mujoco.mj_getState(m, d, start[0], spec)
    tic = time.perf_counter()
    states, _ = rollout.rollout(m, d, start, ctrl)
    sec = time.perf_counter() - tic
    states = states[0]
    qpos = states[:, 1 : 1 + m.nq]  # the full-physics state: time, then qpos, qvel, ...
    q = qpos[:, qadr]
    finite = bool(np.all(np.isfinite(qpos)))
    hold_idx = [round(h / dt) - 1 for h in holds]
    checked = sorted(set(range(check_every - 1, steps, check_every)) | set(hold_idx))
    viol, efc = closure_violation(m, d), 0.0
    for k in checked if finite else []:
        mujoco.mj_setState(m, d, states[k], spec)
        mujoco.mj_fwdPosition(m, d)
        viol = max(viol, closure_violation(m, d))
        if d.ne:  # equality rows come first in the efc arrays
            efc = max(efc, float(np.abs(d.efc_pos[: d.ne]).max()))
    hinge_ids = {
        int(m.joint(j).name[1:]): j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE
    }
    c = ctrl[0, :, motor]
    return DriveResult(
        size,
        viol / size if finite else float("inf"),
        efc / size,
        float(np.abs(q - c).max()),
        float(np.abs(q[hold_idx] - c[hold_idx]).max()),
        (float(q.min()), float(q.max())),
        steps,
        sec,
        q[hold_idx].copy(),
        {num: qpos[hold_idx, m.jnt_qposadr[j]].copy() for num, j in hinge_ids.items()},
    )
