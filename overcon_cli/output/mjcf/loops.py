"""The MJCF models of a closed loop of revolute joints, an RRRS linkage and an ``overcon`` subject.

>>> pts, dirs = ss_loop_example()
>>> xml = loop_to_mjcf(pts, dirs, ground_link=7, ee_link=3, name="ss34")
>>> xml.startswith("<mujoco model=\\"ss34\\"")
True
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from overcon_cli.design.actuation import analyse, motor_ranges
from overcon_cli.kinematics.motion import REACH_RAD
from overcon_cli.kinematics.screws import screw_rank
from overcon_cli.kinematics.se3 import leg_links, unit
from overcon_cli.model.errors import ParameterError
from overcon_cli.output.mjcf.spec import Closure, JointKind, ModelSpec, SolverSettings
from overcon_cli.output.mjcf.xml import mjcf_document
from overcon_cli.output.sites import joint_sites

if TYPE_CHECKING:
    from overcon_cli.design.subjects import LoopSubject, Subject

__all__ = [
    "Export",
    "loop_to_mjcf",
    "motor_sentence",
    "rrrs_to_mjcf",
    "ss_loop_example",
    "subject_mjcf",
    "witness_motors",
]

FArray = NDArray[np.float64]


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


def _check_links(n: int, ground_link: int, ee_link: int | None) -> None:
    if not 1 <= ground_link <= n:
        raise ValueError(f"ground_link must be in 1..{n}, got {ground_link}")
    if ee_link is not None:
        if not 1 <= ee_link <= n:
            raise ValueError(f"ee_link must be in 1..{n}, got {ee_link}")
        if ee_link == ground_link:
            raise ValueError("ee_link must differ from ground_link")


def ss_loop_example(k: int = 3, m: int = 4, seed: int = 0) -> tuple[FArray, FArray]:
    """An S-S loop for examples: ``k`` axes through one point, then ``m`` through another.

    Closes at the given configuration; mobility ``k + m - 5``.
    """
    rng = np.random.default_rng(seed)
    c1, c2 = rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3)
    pts = np.vstack([np.tile(c1, (k, 1)), np.tile(c2, (m, 1))])
    dirs = unit(rng.normal(size=(k + m, 3)), check=True)
    return pts, dirs


def loop_to_mjcf(
    points: ArrayLike,
    dirs: ArrayLike,
    ground_link: int,
    ee_link: int | None,
    name: str,
    actuated: Sequence[int] | None = None,
    *,
    closure: Closure = "connect",
    cut: int | None = None,
    solver: SolverSettings | None = None,
    site_offset: float = 0.3,
    note: str = "",
    ranges: Sequence[tuple[float, float]] = (),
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
    actuated : sequence of int, optional
        The motor joints, ``motor1`` first; default :func:`witness_motors`, the recommended set
        of the loop's mobility measured at this configuration alone.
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
    ranges : sequence of (float, float)
        Control range of each motor (rad); default ``(-pi, pi)``.

    Returns
    -------
    str
        The MJCF document.

    Raises
    ------
    ValueError
        On malformed geometry, link/joint numbers or ranges.
    """
    p, d = _check_loop(points, dirs)
    n = len(p)
    _check_links(n, ground_link, ee_link)
    actuated = _check_motors(n, witness_motors(p, d, ground_link) if actuated is None else actuated, ranges)
    sites = joint_sites(p, d, site_offset)
    legs = leg_links(n, ground_link, ee_link) if ee_link is not None else ((), ())
    hinge: JointKind = "hinge"
    spec = ModelSpec(
        sites=sites,
        dirs=d,
        kinds=(hinge,) * n,
        ground=ground_link,
        ee=ee_link,
        actuated=actuated,
        cut=cut,
        closure=closure,
        name=name,
        solver=solver or SolverSettings(),
        legs=legs,
        note=note,
        ranges=tuple((float(lo), float(hi)) for lo, hi in ranges),
    )
    return mjcf_document(spec)


def _check_motors(n: int, actuated: Sequence[int], ranges: Sequence[tuple[float, float]]) -> tuple[int, ...]:
    if not actuated or len(set(actuated)) != len(actuated) or not all(1 <= j <= n for j in actuated):
        raise ValueError(f"actuated must be distinct joints in 1..{n}, got {actuated}")
    if ranges and len(ranges) != len(actuated):
        raise ValueError(f"ranges must give one (low, high) per motor, got {len(ranges)} for {len(actuated)}")
    return tuple(actuated)


def witness_motors(points: FArray, dirs: FArray, ground_link: int) -> tuple[int, ...]:
    """The recommended motors of a loop measured at this configuration alone: its mobility
    ``M = n - rank``, the admissible sets of M joints, base-mounted first, then the largest
    smallest singular value (:mod:`overcon_cli.design.actuation`).

    Raises
    ------
    ValueError
        For a rigid loop (nothing to drive).
    """
    n = len(points)
    rank = screw_rank(points, dirs)
    if rank >= n:
        raise ValueError("the loop is rigid at this configuration: there is nothing to drive")
    return analyse(points, dirs, [], n - rank, rank).recommend(ground_link).motors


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
    spec = ModelSpec(
        sites=sites,
        dirs=d,
        kinds=("hinge", "hinge", "hinge", "ball"),
        ground=4,
        ee=None,
        actuated=(1,),
        cut=cut,
        closure=closure,
        name=name,
        solver=solver or SolverSettings(),
        legs=((1, 2, 3), ()),
        note=note,
    )
    return mjcf_document(spec)


@dataclass(frozen=True)
class Export:
    """An MJCF document of an ``overcon`` subject and what went into it.

    ``ranges`` is each motor's control range; ``stops`` says per motor why each side of it
    ends there (empty: it reached :data:`~overcon_cli.kinematics.motion.REACH_RAD`), and
    ``limited`` names the motors whose range stops short, as ``(motor joint, low, high)``.
    """

    xml: str
    ground_link: int
    motors: tuple[int, ...]
    ee_link: int | None
    summary: str
    ranges: tuple[tuple[float, float], ...] = ()
    limited: tuple[tuple[int, float, float], ...] = ()
    stops: tuple[tuple[str, str], ...] = ()


def subject_mjcf(
    subject: Subject,
    ground: int | None = None,
    solver: SolverSettings | None = None,
    motors: Sequence[int] | None = None,
) -> Export:
    """The MJCF model of a resolved subject (:func:`overcon_cli.design.subjects.resolve`).

    A loop is exported at its certified witness configuration, grounded at ``ground`` (default:
    the certified ground choice with the largest ee DoF; link ``n`` for a loop without an ee
    link), driven by its recommended motors (or ``motors``, when admissible): one position
    actuator and one ``jointpos`` sensor each, so that nothing moves while they hold. Each
    motor's control range is how far it turns from the witness with the others held, up to
    1 rad each way and short of any actuation singularity
    (:meth:`~overcon_cli.design.subjects.LoopSubject.motor_ranges`). An RRRS linkage is exported
    at the closed configuration the subject chose, grounded at link 4, its input hinge 1
    motored.

    Raises
    ------
    NotConstructible
        For a loop without certified geometry.
    DomainError
        For a ground link that is not a link of the loop or is the ee link, or motors that are
        not an admissible set.
    """
    from overcon_cli.design.subjects import LoopSubject

    if isinstance(subject, LoopSubject):
        return _loop_export(subject, ground, solver, motors)
    if motors is not None and tuple(motors) != (1,):
        raise ParameterError("motors", None, "an RRRS linkage has one motor, on hinge 1")
    hp, hd, c = subject.geometry()
    a13, a35, a57 = (math.degrees(x) for x in subject.configuration())
    note = (
        f"overcon: RRRS {subject.id} ({subject.closure.verdict}) closed at alpha13 = {a13:.6g}, "
        f"alpha35 = {a35:.6g}, alpha57 = {a57:.6g} deg (residual {subject.residual():.2g} of the scale); "
        "motor on hinge 1"
    )
    return Export(rrrs_to_mjcf(hp, hd, c, subject.id, solver=solver, note=note), 4, (1,), None, note)


def _loop_export(
    subject: LoopSubject, ground: int | None, solver: SolverSettings | None, motors: Sequence[int] | None
) -> Export:
    pts, dirs = subject.geometry()
    g = subject.drive_ground(subject.pick_ground(ground))
    act = subject.actuation(g, motors)
    strokes = subject.strokes(act.motors)
    ranges = motor_ranges(strokes)
    stops = tuple((down.stop, up.stop) for down, up in strokes)
    limited = tuple(
        (m, lo, hi) for m, (lo, hi) in zip(act.motors, ranges, strict=True) if min(-lo, hi) < REACH_RAD
    )
    choice = subject.ground_choice(g)
    dof = f", ee DoF {choice.ee_dof}" if choice is not None else ""
    note = (
        f"overcon: {subject.id}, certified witness geometry (seed {subject.seed}), "
        f"mobility {subject.mobility}{dof}; {motor_sentence(act.motors)}; {act.describe()}"
        + "".join(f"; joint {m} turns {lo:+.3g}..{hi:+.3g} rad only" for m, lo, hi in limited)
    )
    xml = loop_to_mjcf(
        pts, dirs, g, subject.ee_link, subject.id, act.motors, solver=solver, note=note, ranges=ranges
    )
    return Export(xml, g, act.motors, subject.ee_link, note, ranges, limited, stops)


def motor_sentence(motors: Sequence[int]) -> str:
    """``motors on joints 7, 6, 4 and 8`` (``motor on joint 1`` for one).

    Examples
    --------
    >>> motor_sentence((7, 6, 4, 8)), motor_sentence((1,))
    ('motors on joints 7, 6, 4 and 8', 'motor on joint 1')
    """
    if len(motors) == 1:
        return f"motor on joint {motors[0]}"
    return "motors on joints " + ", ".join(map(str, motors[:-1])) + f" and {motors[-1]}"
