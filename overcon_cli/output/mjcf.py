"""MJCF (MuJoCo XML) export of closed single-loop linkages.

A single loop of ``n`` joints is given by its axes at one closed configuration: joint ``i`` lies on
the line through ``points[i-1]`` with direction ``dirs[i-1]``; link ``i`` is the rigid body between
joints ``i`` and ``i + 1`` (link ``n`` closes the loop to joint 1).  MuJoCo simulates trees, so the
loop is opened into two branches that grow from the (world-fixed) ground link and closed again by
equality constraints:

* ``closure="connect"`` (default): the loop is **cut at one joint** ``c``.  Joint ``c`` is not a
  MuJoCo joint; two ``<connect>`` constraints hold two points of its axis (one each side of the
  joint site, ``±h`` along the axis) on both neighbouring links, so only the rotation about the
  axis stays free -- a hinge made of constraints.  Six constraint rows, five independent (the
  distance between the two points is rigid in both bodies); MuJoCo's soft, regularised
  constraints handle the redundant row without trouble.
* ``closure="weld"``: every joint stays a real MuJoCo joint (all ``n`` angles in ``qpos``) and one
  **link is split** into two bodies, one at the end of each branch, held together by one
  ``<weld>`` (six independent rows).

Every body's frame sits on its inboard joint (origin at the joint site, z along the joint axis),
so each joint is written as ``pos="0 0 0" axis="0 0 1"`` in its own body; the body poses are
chosen so that ``qpos0`` (all hinge angles zero, ball quaternions identity) *is* the given
configuration.  Angles follow the loop convention whichever branch a joint is in: a positive
``j{i}`` turns link ``i`` relative to link ``i - 1`` about ``+dirs[i-1]`` (in the backward branch
the child body is link ``i - 1``, so its hinge axis is written ``0 0 -1``).  Each leg (ground
link to end effector, the two ways round the loop) gets one position actuator on its first joint
from the ground.  Contacts and gravity are off; geometry is
one capsule per link between its two joint sites plus a short pin along every joint axis, scaled
to the model size.  Total mass is 1 kg and actuator gains scale with the model size squared, so
the dynamics do not depend on the units of the witness.

Only :mod:`xml.etree.ElementTree` and :mod:`numpy` are used; nothing here imports mujoco.

>>> import numpy as np
>>> pts, dirs = ss_loop_example()
>>> xml = loop_to_mjcf(pts, dirs, ground_link=7, ee_link=3, name="ss34")
>>> xml.startswith("<mujoco model=\\"ss34\\"")
True
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from overcon_cli.kinematics.se3 import frame_on_axis, legs_from_ground, quat_from_matrix, unit

if TYPE_CHECKING:
    from overcon_cli.design.subjects import Subject

__all__ = [
    "Export",
    "SolverSettings",
    "joint_sites",
    "loop_to_mjcf",
    "model_size",
    "rrrs_to_mjcf",
    "ss_loop_example",
    "subject_mjcf",
]

Closure = Literal["connect", "weld"]
FArray = NDArray[np.float64]

# colours (rgba) shared with draw.py / animate.py in spirit
RGBA_GROUND = "0.25 0.25 0.25 1"
RGBA_LEG = ("0.22 0.45 0.80 1", "0.20 0.62 0.35 1")
RGBA_EE = "0.92 0.45 0.10 1"
RGBA_PIN = "0.55 0.55 0.60 1"
RGBA_MOTOR = "0.80 0.15 0.15 1"


@dataclass(frozen=True)
class SolverSettings:
    """Simulation options written into the model.

    Parameters
    ----------
    timestep : float
        Integration step in seconds.
    iterations : int
        Maximum constraint-solver iterations per step.
    tolerance : float
        Solver tolerance.
    eq_solref : tuple of float
        ``(timeconst, dampratio)`` of the loop-closing equality constraints; MuJoCo clamps the
        time constant to at least two time steps.
    eq_solimp : tuple of float
        ``(dmin, dmax, width, midpoint, power)`` impedance of the equality constraints; ``width``
        is given relative to the model size and is scaled by it on export.
    kp : float
        Position-actuator stiffness for a model of size 1 and mass 1 (N m / rad); scaled by
        ``size**2``.
    dampratio : float
        Actuator damping ratio (MuJoCo computes kv from the joint's effective inertia).
    joint_damping : float
        Viscous damping of every joint for size 1 (N m s / rad); scaled by ``size**2``.
    armature : float
        Rotor inertia added to every joint for size 1 (kg m^2); scaled by ``size**2``.
    """

    timestep: float = 1e-3
    iterations: int = 100
    tolerance: float = 1e-10
    eq_solref: tuple[float, float] = (0.002, 1.0)
    eq_solimp: tuple[float, float, float, float, float] = (0.99, 0.9999, 1e-3, 0.5, 2.0)
    kp: float = 2000.0
    dampratio: float = 1.0
    joint_damping: float = 0.5
    armature: float = 0.01


# ----------------------------------------------------------------------------- geometry helpers


def _check_loop(points: ArrayLike, dirs: ArrayLike) -> tuple[FArray, FArray]:
    p = np.asarray(points, dtype=float)
    d = np.asarray(dirs, dtype=float)
    if p.ndim != 2 or p.shape[1] != 3 or d.shape != p.shape:
        raise ValueError(f"points and dirs must both be (n, 3), got {p.shape} and {d.shape}")
    if len(p) < 4:
        raise ValueError(f"a loop needs at least 4 joints, got {len(p)}")
    if not (np.all(np.isfinite(p)) and np.all(np.isfinite(d))):
        raise ValueError("points and dirs must be finite")
    return p, unit(d, check=True)


def model_size(points: ArrayLike) -> float:
    """Characteristic size of a mechanism: the largest distance between two of its points.

    Falls back to 1 when all points coincide (a purely spherical loop).
    """
    p = np.asarray(points, dtype=float).reshape(-1, 3)
    diff = p[:, None, :] - p[None, :, :]
    size = float(np.sqrt((diff**2).sum(-1)).max()) if len(p) > 1 else 0.0
    return size if size > 1e-9 else 1.0


def joint_sites(points: ArrayLike, dirs: ArrayLike, offset: float = 0.3) -> FArray:
    """Where each joint is drawn on its axis.

    The given point is used, except where several joints share one point (axes through one
    point, an S block or a hinge triad): those are moved ``offset * size`` along their own axis,
    on the side facing the centroid of the mechanism, so that the links of a spherical chain
    become visible chords instead of collapsing to a point.

    Parameters
    ----------
    points, dirs : array_like, shape (n, 3)
        Axis points and directions.
    offset : float
        Offset of shared points along the axis, relative to :func:`model_size`.

    Returns
    -------
    ndarray, shape (n, 3)
        One point on each axis.
    """
    p = np.asarray(points, dtype=float)
    d = unit(dirs, check=True)
    size = model_size(p)
    tol = 1e-6 * size
    centre = p.mean(axis=0)
    sites = p.copy()
    for i in range(len(p)):
        shared = np.linalg.norm(p - p[i], axis=1) < tol
        if shared.sum() < 2:
            continue
        s = 1.0 if float(np.dot(centre - p[i], d[i])) >= -1e-12 * size else -1.0
        sites[i] = p[i] + s * offset * size * d[i]
    out: FArray = sites
    return out


def _check_links(n: int, ground_link: int, ee_link: int | None) -> None:
    if not 1 <= ground_link <= n:
        raise ValueError(f"ground_link must be in 1..{n}, got {ground_link}")
    if ee_link is not None:
        if not 1 <= ee_link <= n:
            raise ValueError(f"ee_link must be in 1..{n}, got {ee_link}")
        if ee_link == ground_link:
            raise ValueError("ee_link must differ from ground_link")


def _comment_safe(text: str) -> str:
    """Text that may stand inside an XML comment (no ``--``, no control characters)."""
    out = "".join(c if c.isprintable() else " " for c in text)
    while "--" in out:
        out = out.replace("--", "- -")
    return out


def _fmt(v: ArrayLike) -> str:
    out = []
    for x in np.atleast_1d(np.asarray(v, dtype=float)):
        s = f"{x:.15g}" if abs(x) > 1e-13 else "0"  # round-off noise of the frame algebra
        out.append("0" if s == "-0" else s)
    return " ".join(out)


def ss_loop_example(k: int = 3, m: int = 4, seed: int = 0) -> tuple[FArray, FArray]:
    """An S-S loop for examples: ``k`` axes through one point, then ``m`` through another.

    Closes at the given configuration; mobility ``k + m - 5``.
    """
    rng = np.random.default_rng(seed)
    c1, c2 = rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3)
    pts = np.vstack([np.tile(c1, (k, 1)), np.tile(c2, (m, 1))])
    dirs = unit(rng.normal(size=(k + m, 3)), check=True)
    return pts, dirs


# ----------------------------------------------------------------------------- the builder


@dataclass
class _Body:
    link: int
    name: str
    T: FArray  # world pose at qpos0
    joint: int | None  # loop joint carried by this body (None for the ground)
    forward: bool = True  # reached along the loop direction (else the hinge axis is flipped)
    children: list[_Body] = field(default_factory=list)
    geoms: list[ET.Element] = field(default_factory=list)
    sites: list[ET.Element] = field(default_factory=list)


def _capsule_volume(r: float, length: float) -> float:
    return math.pi * r * r * length + 4.0 / 3.0 * math.pi * r**3


def _build(
    sites: FArray,
    dirs: FArray,
    kinds: Sequence[str],
    ground: int,
    ee: int | None,
    actuated: Sequence[int],
    cut: int | None,
    closure: Closure,
    name: str,
    solver: SolverSettings,
    legs: tuple[list[int], list[int]] | None,
    note: str = "",
) -> str:
    n = len(sites)
    size = model_size(sites)
    rad = 0.02 * size
    pin_half = 0.06 * size
    for j in actuated:
        if kinds[j - 1] != "hinge":
            raise ValueError(f"actuated joint {j} must be a hinge")

    def nxt(j: int) -> int:
        return j % n + 1

    def prv(j: int) -> int:
        return (j - 2) % n + 1

    # choose the cut (connect: a joint; weld: a link), balancing the two branches
    if closure == "connect":
        cands = [
            j
            for j in range(1, n + 1)
            if j not in actuated and kinds[j - 1] == "hinge" and j not in (ground, nxt(ground))
        ]
        if cut is None:
            target = ground + 1 + (n - 1) // 2  # both branches about n/2 joints
            cut = min(cands, key=lambda j: (min((j - target) % n, (target - j) % n), j))
        elif cut not in cands:
            raise ValueError(
                f"cannot cut at joint {cut}: it must be a hinge, not actuated and not on the ground link"
            )
        fwd_joints = [(ground + k - 1) % n + 1 for k in range(1, (cut - ground - 1) % n + 1)]
        bwd_joints = [(ground - k - 1) % n + 1 for k in range((ground - cut) % n)]
    elif closure == "weld":
        cands = [lk for lk in range(1, n + 1) if lk != ground]
        if cut is None:
            target = (ground + n // 2 - 1) % n + 1
            cut = min(cands, key=lambda lk: (min((lk - target) % n, (target - lk) % n), lk))
        elif cut not in cands:
            raise ValueError(f"cannot split link {cut}: it must not be the ground link")
        fwd_joints = [(ground + k - 1) % n + 1 for k in range(1, (cut - ground) % n + 1)]
        bwd_joints = [(ground - k - 1) % n + 1 for k in range((ground - cut) % n)]
    else:
        raise ValueError(f"closure must be 'connect' or 'weld', got {closure!r}")

    if legs is None:
        leg_of: dict[int, int] = {}
    else:
        leg_of = dict.fromkeys(legs[0], 0) | dict.fromkeys(legs[1], 1)

    def link_rgba(link: int) -> str:
        if link == ground:
            return RGBA_GROUND
        if ee is not None and link == ee:
            return RGBA_EE
        return RGBA_LEG[leg_of.get(link, 0)]

    # bodies: ground at the world frame, every other body framed on its inboard joint
    root = _Body(ground, f"link{ground}", np.eye(4), None)
    bodies: dict[str, _Body] = {root.name: root}

    def grow(joint_seq: list[int], forward: bool, suffix: str) -> _Body:
        parent = root
        for idx, j in enumerate(joint_seq):
            link = j if forward else prv(j)
            other_site = sites[nxt(j) - 1] if forward else sites[prv(j) - 1]
            last = idx == len(joint_seq) - 1
            nm = f"link{link}{suffix if last else ''}"
            T = frame_on_axis(sites[j - 1], dirs[j - 1], other_site)
            b = _Body(link, nm, T, j, forward=forward)
            parent.children.append(b)
            bodies[nm] = b
            parent = b
        return parent

    end_f = grow(fwd_joints, True, "")
    end_b = grow(bwd_joints, False, "b" if closure == "weld" else "")

    # geometry: link capsules (world coordinates, converted to body frames later)
    segs: list[tuple[_Body, FArray, FArray, str, str]] = []

    def body_of(link: int, near_joint: int) -> _Body:
        if closure == "weld" and link == cut:
            return end_f if near_joint == cut else end_b
        return bodies[f"link{link}"]

    for link in range(1, n + 1):
        a, b = sites[link - 1], sites[nxt(link) - 1]
        rgba = link_rgba(link)
        if closure == "weld" and link == cut:
            mid = 0.5 * (a + b)
            segs.append((body_of(link, link), a, mid, rgba, f"link{link}_a"))
            segs.append((body_of(link, nxt(link)), mid, b, rgba, f"link{link}_b"))
        else:
            segs.append((body_of(link, link), a, b, rgba, f"link{link}"))
    # joint pins, on the link after the joint (the cut pin on the backward end body)
    pins: list[tuple[_Body, FArray, int]] = []
    for j in range(1, n + 1):
        pins.append((body_of(j, j), sites[j - 1], j))

    vol = 0.0
    for bd, a, b, _, _ in segs:
        vol += _capsule_volume(1.6 * rad if bd.link == ground else rad, float(np.linalg.norm(b - a)))
    for _, _, j in pins:
        vol += (
            4.0 / 3.0 * math.pi * (1.8 * rad) ** 3
            if kinds[j - 1] == "ball"
            else _capsule_volume(1.5 * rad, 2 * pin_half)
        )
    density = 1.0 / vol  # total mass 1 kg

    def local(bd: _Body, x: FArray) -> FArray:
        R, o = bd.T[:3, :3], bd.T[:3, 3]
        out: FArray = R.T @ (x - o)
        return out

    def local_dir(bd: _Body, v: FArray) -> FArray:
        out: FArray = bd.T[:3, :3].T @ v
        return out

    for bd, a, b, rgba, gname in segs:
        r_link = 1.6 * rad if bd.link == ground else rad
        if np.linalg.norm(b - a) < 1e-6 * size:
            g = ET.Element("geom", name=gname, type="sphere", size=_fmt(r_link), pos=_fmt(local(bd, a)))
        else:
            g = ET.Element(
                "geom",
                name=gname,
                type="capsule",
                size=_fmt(r_link),
                fromto=_fmt(np.concatenate([local(bd, a), local(bd, b)])),
            )
        g.set("rgba", rgba)
        g.set("density", _fmt(density))
        bd.geoms.append(g)
    for bd, s, j in pins:
        rgba = RGBA_MOTOR if j in actuated else RGBA_PIN
        if kinds[j - 1] == "ball":
            g = ET.Element(
                "geom", name=f"ball{j}", type="sphere", size=_fmt(1.8 * rad), pos=_fmt(local(bd, s))
            )
        else:
            u = dirs[j - 1] * pin_half
            g = ET.Element(
                "geom",
                name=f"pin{j}",
                type="capsule",
                size=_fmt(1.5 * rad),
                fromto=_fmt(np.concatenate([local(bd, s - u), local(bd, s + u)])),
            )
        g.set("rgba", rgba)
        g.set("density", _fmt(density))
        bd.geoms.append(g)

    # closure constraints through sites
    eq = ET.Element("equality")
    solimp = list(solver.eq_solimp)
    solimp[2] *= size
    eq_attrs = {"solref": _fmt(solver.eq_solref), "solimp": _fmt(solimp)}
    if closure == "connect":
        sc, dc = sites[cut - 1], dirs[cut - 1]
        h = 0.25 * size
        for tag, x in (("p", sc + h * dc), ("m", sc - h * dc)):
            for bd, side in ((end_f, "f"), (end_b, "b")):
                bd.sites.append(
                    ET.Element(
                        "site",
                        name=f"cut{cut}{tag}_{side}",
                        pos=_fmt(local(bd, x)),
                        size=_fmt(0.6 * rad),
                        rgba="1 1 0 1",
                        group="4",
                    )
                )
            ET.SubElement(
                eq,
                "connect",
                {
                    "name": f"close_j{cut}{tag}",
                    "site1": f"cut{cut}{tag}_f",
                    "site2": f"cut{cut}{tag}_b",
                    **eq_attrs,
                },
            )
    else:
        mid = 0.5 * (sites[cut - 1] + sites[nxt(cut) - 1])
        for bd, side in ((end_f, "f"), (end_b, "b")):
            T = np.asarray(np.linalg.inv(bd.T), dtype=np.float64)
            bd.sites.append(
                ET.Element(
                    "site",
                    name=f"split{cut}_{side}",
                    pos=_fmt(local(bd, mid)),
                    quat=_fmt(quat_from_matrix(T[:3, :3])),
                    size=_fmt(0.6 * rad),
                    rgba="1 1 0 1",
                    group="4",
                )
            )
        ET.SubElement(
            eq,
            "weld",
            {
                "name": f"close_l{cut}",
                "site1": f"split{cut}_f",
                "site2": f"split{cut}_b",
                "torquescale": _fmt(size),
                **eq_attrs,
            },
        )

    # assemble XML
    mj = ET.Element("mujoco", model=name)
    ET.SubElement(mj, "compiler", angle="radian", autolimits="true")
    opt = ET.SubElement(
        mj,
        "option",
        timestep=_fmt(solver.timestep),
        gravity="0 0 0",
        integrator="implicitfast",
        solver="Newton",
        iterations=str(solver.iterations),
        tolerance=_fmt(solver.tolerance),
    )
    ET.SubElement(opt, "flag", contact="disable", gravity="disable")
    centre = 0.5 * (sites.min(axis=0) + sites.max(axis=0))
    ET.SubElement(mj, "statistic", extent=_fmt(size), center=_fmt(centre))
    vis = ET.SubElement(mj, "visual")
    ET.SubElement(vis, "global", azimuth="120", elevation="-25")
    ET.SubElement(vis, "headlight", ambient="0.35 0.35 0.35", diffuse="0.6 0.6 0.6")
    asset = ET.SubElement(mj, "asset")
    ET.SubElement(
        asset,
        "texture",
        name="sky",
        type="skybox",
        builtin="gradient",
        rgb1="0.95 0.96 0.98",
        rgb2="0.70 0.76 0.84",
        width="256",
        height="256",
    )
    default = ET.SubElement(mj, "default")
    ET.SubElement(
        default,
        "joint",
        damping=_fmt(solver.joint_damping * size**2),
        armature=_fmt(solver.armature * size**2),
    )
    ET.SubElement(default, "geom", contype="0", conaffinity="0")
    world = ET.SubElement(mj, "worldbody")
    ET.SubElement(
        world,
        "light",
        name="key",
        pos=_fmt(centre + np.array([0, 0, 3 * size])),
        dir="0 0 -1",
        directional="true",
    )

    def emit(bd: _Body, parent_el: ET.Element, parent_T: FArray) -> None:
        rel = np.linalg.inv(parent_T) @ bd.T
        el = ET.SubElement(parent_el, "body", name=bd.name)
        if bd is not root:
            el.set("pos", _fmt(rel[:3, 3]))
            el.set("quat", _fmt(quat_from_matrix(rel[:3, :3])))
        if bd.joint is not None:
            j = bd.joint
            if kinds[j - 1] == "ball":
                ET.SubElement(el, "joint", name=f"j{j}", type="ball", pos="0 0 0")
            else:
                ET.SubElement(
                    el,
                    "joint",
                    name=f"j{j}",
                    type="hinge",
                    pos="0 0 0",
                    axis="0 0 1" if bd.forward else "0 0 -1",
                )
        for g in bd.geoms:
            el.append(g)
        for s in bd.sites:
            el.append(s)
        for c in bd.children:
            emit(c, el, bd.T)

    emit(root, world, np.eye(4))
    mj.append(eq)
    act = ET.SubElement(mj, "actuator")
    for i, j in enumerate(actuated):
        ET.SubElement(
            act,
            "position",
            name=f"motor{i + 1}",
            joint=f"j{j}",
            kp=_fmt(solver.kp * size**2),
            dampratio=_fmt(solver.dampratio),
            ctrlrange=_fmt([-math.pi, math.pi]),
        )
    sens = ET.SubElement(mj, "sensor")
    for i, j in enumerate(actuated):
        ET.SubElement(sens, "jointpos", name=f"q_motor{i + 1}", joint=f"j{j}")
    mj.insert(
        0,
        ET.Comment(
            f" {name}: {n}-joint loop, ground link {ground}"
            + (f", end effector link {ee}" if ee is not None else "")
            + (
                f"; cut at joint {cut} (two connects along its axis)"
                if closure == "connect"
                else f"; link {cut} split in two bodies held by a weld"
            )
            + f"; model size {size:.6g}; qpos0 is the witness configuration"
            + (f"; {_comment_safe(note)}" if note else "")
            + " "
        ),
    )
    ET.indent(mj, space="  ")
    return ET.tostring(mj, encoding="unicode") + "\n"


def loop_to_mjcf(
    points: ArrayLike,
    dirs: ArrayLike,
    ground_link: int,
    ee_link: int | None,
    name: str,
    actuated: tuple[int, int] | None = None,
    *,
    closure: Closure = "connect",
    cut: int | None = None,
    solver: SolverSettings | None = None,
    site_offset: float = 0.3,
    note: str = "",
) -> str:
    """MJCF model of a closed single loop of revolute joints driven as a parallel manipulator.

    Parameters
    ----------
    points, dirs : array_like, shape (n, 3)
        A point and a direction of every joint axis at a closed configuration, joints 1..n in loop
        order.  This configuration becomes ``qpos0``.
    ground_link : int
        Link (1..n) fixed to the world.
    ee_link : int or None
        End-effector link (1..n, not the ground), coloured orange; None when the loop has none
        (the links are then not split into legs).
    name : str
        Model name.
    actuated : tuple of int, optional
        The two motor joints; default the first joint of each leg from the ground, i.e. the two
        joints of the ground link ``(g + 1, g)``.  ``motor1`` drives the first.
    closure : {"connect", "weld"}
        Cut a joint and close it with two connects (default), or split a link and weld it.
    cut : int, optional
        Joint to cut (``connect``) or link to split (``weld``); default about half way round
        the loop from the ground, never an actuated joint.
    solver : SolverSettings, optional
        Solver, constraint and actuator settings.
    site_offset : float
        See :func:`joint_sites`.
    note : str
        Added to the comment at the top of the document (where the geometry comes from).

    Returns
    -------
    str
        The MJCF document.

    Raises
    ------
    ValueError
        On malformed geometry or link/joint numbers.
    """
    p, d = _check_loop(points, dirs)
    n = len(p)
    _check_links(n, ground_link, ee_link)
    if actuated is None:
        actuated = (ground_link % n + 1, ground_link)
    if len(actuated) != 2 or len(set(actuated)) != 2 or not all(1 <= j <= n for j in actuated):
        raise ValueError(f"actuated must be two distinct joints in 1..{n}, got {actuated}")
    sites = joint_sites(p, d, site_offset)
    legs: tuple[list[int], list[int]] | None = None
    if ee_link is not None:
        fwd, bwd = legs_from_ground(n, ground_link, ee_link)
        # links of each leg strictly between ground and ee: leg 1 links g+1..e-1, leg 2 e+1..g-1
        legs = (fwd[:-1], [(j - 2) % n + 1 for j in bwd[:-1]])
    return _build(
        sites,
        d,
        ["hinge"] * n,
        ground_link,
        ee_link,
        tuple(actuated),
        cut,
        closure,
        name,
        solver or SolverSettings(),
        legs,
        note,
    )


def rrrs_to_mjcf(
    hinge_points: ArrayLike,
    hinge_dirs: ArrayLike,
    ball_centre: ArrayLike,
    name: str,
    *,
    closure: Closure = "connect",
    solver: SolverSettings | None = None,
    site_offset: float = 0.3,
    note: str = "",
) -> str:
    """MJCF model of an RRRS linkage: three hinges and a spherical joint in one loop.

    Loop order: hinge 1 (``j1``), hinge 2 (``j2``), hinge 3 (``j3``), ball (``j4``, a MuJoCo
    ``ball`` joint at ``ball_centre``).  The ground is link 4 (ball to hinge 1); hinge 1 carries
    the one position actuator (the input angle).  With ``closure="connect"`` the loop is cut at
    hinge 3, so the tree is ground-j1-link1-j2-link2 and ground-ball-link3; with ``"weld"`` link 2
    is split.

    Parameters
    ----------
    hinge_points, hinge_dirs : array_like, shape (3, 3)
        Hinge axes at a closed configuration.
    ball_centre : array_like, shape (3,)
        Centre of the spherical joint.
    name : str
        Model name.
    closure, solver, site_offset, note
        As in :func:`loop_to_mjcf`.

    Returns
    -------
    str
        The MJCF document.
    """
    hp = np.asarray(hinge_points, dtype=float)
    hd = np.asarray(hinge_dirs, dtype=float)
    c = np.asarray(ball_centre, dtype=float).reshape(3)
    if hp.shape != (3, 3) or hd.shape != (3, 3):
        raise ValueError(f"hinge_points and hinge_dirs must be (3, 3), got {hp.shape}, {hd.shape}")
    # the ball's "axis" only orients its body frame: point it from the centre to hinge 1
    v = hp[0] - c
    v = v if np.linalg.norm(v) > 1e-9 else np.array([0.0, 0.0, 1.0])
    p, d = _check_loop(np.vstack([hp, c]), np.vstack([hd, unit(v, check=True)]))
    sites = joint_sites(p, d, site_offset)
    sites[3] = c  # the ball is drawn at its centre
    cut = 3 if closure == "connect" else 2
    return _build(
        sites,
        d,
        ["hinge", "hinge", "hinge", "ball"],
        4,
        None,
        (1,),
        cut,
        closure,
        name,
        solver or SolverSettings(),
        ([1, 2, 3], []),
        note,
    )


@dataclass(frozen=True)
class Export:
    """An MJCF document of an ``overcon`` subject and what went into it."""

    xml: str
    ground_link: int
    motors: tuple[int, ...]
    ee_link: int | None
    summary: str


def subject_mjcf(subject: Subject, ground: int | None = None, solver: SolverSettings | None = None) -> Export:
    """The MJCF model of a resolved subject (:func:`overcon_cli.design.subjects.resolve`).

    A loop is exported at its certified witness configuration, grounded at ``ground`` (default:
    the certified ground choice with the largest ee DoF; link ``n`` for a loop without an ee
    link), with motors on the two joints of the ground link. An RRRS linkage is exported at the
    closed configuration the subject chose, grounded at link 4, its input hinge 1 motored.

    Raises
    ------
    NotConstructible
        For a loop without certified geometry.
    DomainError
        For a ground link that is not a link of the loop or is the ee link.
    """
    from overcon_cli.design.subjects import LoopSubject

    if isinstance(subject, LoopSubject):
        pts, dirs = subject.geometry()
        n = subject.n
        g = subject.check_ground(ground) if ground is not None else subject.default_ground() or n
        motors = subject.motors(n, g)
        choice = subject.ground_choice(g)
        dof = f", ee DoF {choice.ee_dof}" if choice is not None else ""
        note = (
            f"overcon: {subject.id}, certified witness geometry (seed {subject.seed}), "
            f"mobility {subject.mobility}{dof}; motors on joints {motors[0]} and {motors[1]}"
        )
        xml = loop_to_mjcf(pts, dirs, g, subject.ee_link, subject.id, motors, solver=solver, note=note)
        return Export(xml, g, motors, subject.ee_link, note)
    hp, hd, c = subject.geometry()
    a13, a35, a57 = (math.degrees(x) for x in subject.configuration())
    note = (
        f"overcon: RRRS {subject.id} ({subject.closure.verdict}) closed at alpha13 = {a13:.6g}, "
        f"alpha35 = {a35:.6g}, alpha57 = {a57:.6g} deg (residual {subject.residual():.2g} of the scale); "
        "motor on hinge 1"
    )
    return Export(rrrs_to_mjcf(hp, hd, c, subject.id, solver=solver, note=note), 4, (1,), None, note)
