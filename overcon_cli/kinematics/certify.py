"""Numeric certification of a loop's mobility, its end-effector DoF, and its witness geometry.

A loop of ``n`` revolute joints is given by its axes at a closed configuration (the *witness*:
a point and a unit direction per joint, in loop order; link ``k`` joins joints ``k`` and
``k + 1``). With joint angles measured from it the closure is the product of exponentials
``exp(xi_1 theta_1) ... exp(xi_n theta_n) = I``, which holds at ``theta = 0``.

* instantaneous mobility: ``n - rank`` of the 6 x n screw matrix at the witness;
* finite mobility: the motion is followed along ``M`` independent kernel directions (one path
  each, :func:`~overcon_cli.kinematics.continuation.follow_path`) until some joint has turned
  1 rad, the rank checked at every step; a direction that stops short is tried backwards;
* a loop is *certified* when instantaneous == finite == expected mobility, every path reached
  the target turn (or closed on itself), no joint is locked and no two axes stay on one line
  (an idle pair of coaxial hinges).

The end-effector DoF relative to a ground link is the rank of the map from the loop's joint
velocities (its kernel) to the twist of the end-effector link relative to the ground link: the
sum of the twists of one leg's joints. It is taken as the largest over the witness and two closed
points along a path.

>>> from overcon_cli.kinematics.geometry import random_axes
>>> from overcon_cli.model.loop import Loop
>>> rng = np.random.default_rng(0)
>>> pts, dirs = random_axes(Loop.of(("P", 3), ("S", 4)), rng)
>>> c = certify(pts, dirs, 2, rng)
>>> c.certified, c.instantaneous_mobility, c.finite_mobility, c.path_rad >= 1.0
(True, 2, 2, True)
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from overcon_cli.kinematics.continuation import PathReport, StepControl, follow_path
from overcon_cli.kinematics.screws import closure_and_jacobian, rank_and_kernel, twists
from overcon_cli.kinematics.se3 import Array, cross, legs, unit
from overcon_cli.model.errors import DomainError

__all__ = [
    "COAXIAL_TOL",
    "LOCK_TOL",
    "Certificate",
    "certify",
    "coaxial_pairs",
    "ee_dof_per_ground",
    "finite_mobility",
    "from_witness",
    "kernel_samples",
    "moved_axes",
    "to_witness",
]

LOCK_TOL = 1e-6
"""A joint whose kernel row and whose turn on every path stay below this (rad) is locked."""
COAXIAL_TOL = 1e-7
"""Two axes closer than this (relative to the loop size) in direction and position are one line."""
FINITE_RAD = 0.05
"""A path must turn at least this far with the start rank for the rank to count as finite."""


@dataclass(frozen=True)
class Certificate:
    """Mobility certificate of one loop geometry.

    Attributes
    ----------
    n, expected_mobility, instantaneous_mobility, finite_mobility : int
        Joints; the claimed mobility; ``n - rank`` at the witness; the mobility held over a
        stretch of motion (the start mobility when some path turned :data:`FINITE_RAD` with
        the start rank, else 0).
    path_rad : float
        Smallest over the paths of the largest joint turn reached (rad).
    locked_joints : tuple of int
        Joints that never move.
    idle_pairs : tuple of tuple of int
        Pairs of joints whose axes stay on one line along the motion.
    max_residual : float
        Largest closure residual at an accepted point.
    certified : bool
        Whether every condition above holds.
    reason : str
        Why not, when not.
    paths : tuple of PathReport
        The followed paths.
    """

    n: int
    expected_mobility: int
    instantaneous_mobility: int
    finite_mobility: int
    path_rad: float
    locked_joints: tuple[int, ...]
    idle_pairs: tuple[tuple[int, int], ...]
    max_residual: float
    certified: bool
    reason: str
    paths: tuple[PathReport, ...] = field(default=(), repr=False)

    def to_record(self) -> dict[str, Any]:
        """Plain-data summary.

        Returns
        -------
        dict
            The mobilities, ``path_rad`` (rounded to 1e-6), ``bounded_paths`` (the paths, numbered
            from 1, that ran their arc length in a bounded motion, short of the target turn),
            locked joints, idle pairs, largest residual, ``certified`` and ``reason`` (not ``n``
            or the paths).
        """
        return {
            "expected_mobility": self.expected_mobility,
            "instantaneous_mobility": self.instantaneous_mobility,
            "finite_mobility": self.finite_mobility,
            "path_rad": round(self.path_rad, 6),
            "bounded_paths": [k for k, p in enumerate(self.paths, 1) if p.bounded],
            "locked_joints": list(self.locked_joints),
            "idle_pairs": [list(p) for p in self.idle_pairs],
            "max_residual": self.max_residual,
            "certified": self.certified,
            "reason": self.reason,
        }


def moved_axes(points: Array, dirs: Array, th: Array) -> tuple[Array, Array]:
    """Axes of the loop moved to the closed configuration ``th`` (points nearest the origin).

    Parameters
    ----------
    points, dirs : (n, 3) arrays
        The axes at the witness (``th = 0``), directions of unit length.
    th : (n,) array
        Joint angles relative to the witness.

    Returns
    -------
    points, dirs : (n, 3) arrays
        The point of each moved axis nearest the origin, and its direction.

    Examples
    --------
    >>> pts, dirs = np.array([[1.0, 0, 0], [0, 1, 0]]), np.array([[0.0, 0, 1], [0, 0, 1]])
    >>> p, w = moved_axes(pts, dirs, np.array([np.pi / 2, 0.0]))
    >>> (p.round(12) + 0.0).tolist()   # axis 2 turned by 90 deg about axis 1
    [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]
    """
    _, J = closure_and_jacobian(twists(points, dirs), np.asarray(th, dtype=float))
    w, m = J[:3].T, J[3:].T
    return cross(w, m), w


def coaxial_pairs(points: Array, dirs: Array) -> set[tuple[int, int]]:
    """Pairs of joints (numbered from 1) whose axes lie on one line.

    Parameters
    ----------
    points, dirs : (n, 3) arrays
        A point and a unit direction of each axis.

    Returns
    -------
    set of tuple of int
        Pairs ``(i, j)``, ``i < j``, within :data:`COAXIAL_TOL` (positions relative to the loop size).

    Examples
    --------
    >>> coaxial_pairs(np.array([[0.0, 0, 0], [0, 0, 2], [1, 0, 0]]), np.tile([0.0, 0, 1], (3, 1)))
    {(1, 2)}
    """
    n = len(points)
    size = max(1.0, float(np.ptp(points, axis=0).max()) if n else 1.0)
    if n < 2:
        return set()
    parallel = np.linalg.norm(cross(dirs[:, None, :], dirs[None, :, :]), axis=-1) <= COAXIAL_TOL
    offset = cross(points[None, :, :] - points[:, None, :], dirs[:, None, :])  # [i, j]: p_j - p_i
    on_line = np.linalg.norm(offset, axis=-1) < COAXIAL_TOL * size
    ii, jj = np.nonzero(np.triu(parallel & on_line, k=1))
    return {(int(i) + 1, int(j) + 1) for i, j in zip(ii, jj, strict=True)}


TIE = 1e-9
"""Kernel rows whose norms agree to this (relative) are taken as equal: the lowest joint wins."""


def canonical_kernel(K: Array) -> Array:
    """The orthonormal basis of the column space of ``K`` that does not depend on which basis
    ``K`` is (an SVD's kernel basis of a space of dimension > 1 is any rotation of another, and
    which one depends on the BLAS kernel the machine runs).

    Pivot joints are picked greedily, each the one whose kernel row is longest once the rows
    picked are projected out (a length no rotation of the basis changes; near ties, to
    :data:`TIE`, go to the lowest joint); the basis that is the identity on the pivot rows is
    then orthonormalized in order (QR with a positive diagonal, which is unique).

    >>> K = np.linalg.qr(np.random.default_rng(0).normal(size=(5, 2)))[0]
    >>> R = np.array([[0.6, -0.8], [0.8, 0.6]])
    >>> bool(np.allclose(canonical_kernel(K), canonical_kernel(K @ R)))
    True
    """
    rest, rows = K.copy(), []
    for _ in range(K.shape[1]):
        norms = np.einsum("ij,ij->i", rest, rest)
        i = int(np.flatnonzero(norms >= norms.max() * (1.0 - TIE))[0])
        rows.append(i)
        v = rest[i] / np.sqrt(norms[i])
        rest = rest - np.outer(rest @ v, v)
    q, r = np.linalg.qr(K @ np.linalg.inv(K[rows]))
    out: Array = q * np.sign(np.diag(r))
    return out


def _start_directions(K: Array, rng: np.random.Generator) -> Array:
    q, _ = np.linalg.qr(rng.normal(size=(K.shape[1], K.shape[1])))
    out: Array = canonical_kernel(K) @ q
    return out


def certify(
    points: Array,
    dirs: Array,
    expected_mobility: int,
    rng: np.random.Generator,
    control: StepControl | None = None,
) -> Certificate:
    """Certify the mobility of a loop given by its axes at a closed configuration.

    Parameters
    ----------
    points, dirs : (n, 3) arrays
        A point and a direction of each joint axis, in loop order.
    expected_mobility : int
        The claimed mobility (for a bonding, ``n - 5``).
    rng : numpy.random.Generator
        Chooses the start directions.
    control : StepControl, optional
        Step-size control of the continuation.

    Returns
    -------
    Certificate
    """
    xis = twists(points, unit(dirs))
    n = len(xis)
    th0 = np.zeros(n)
    r0, K = rank_and_kernel(closure_and_jacobian(xis, th0)[1])
    inst = n - r0
    if inst == 0:
        ok = expected_mobility == 0
        why = "" if ok else f"rigid: instantaneous mobility 0, expected {expected_mobility}"
        return Certificate(n, expected_mobility, 0, 0, 0.0, tuple(range(1, n + 1)), (), 0.0, ok, why)
    paths = []
    for d in _start_directions(K, rng).T:
        p = follow_path(xis, th0, d, r0, control)
        if not p.ok:
            back = follow_path(xis, th0, -d, r0, control)
            p = back if back.ok or back.turn > p.turn else p
        paths.append(p)
    finite = finite_mobility(inst, paths)
    moved = np.max([p.moved for p in paths], axis=0)
    row = np.linalg.norm(K, axis=1)
    locked = tuple(int(i + 1) for i in np.flatnonzero((row < LOCK_TOL) & (moved < LOCK_TOL)))
    start_pairs = coaxial_pairs(points, unit(dirs))
    idle = start_pairs.copy()
    for p in paths:
        idle &= coaxial_pairs(*moved_axes(points, dirs, np.array(p.samples[-1])))
    path_rad = min(p.turn for p in paths)
    reasons = []
    if not inst == finite == expected_mobility:
        reasons.append(f"instantaneous mobility {inst}, finite {finite}, expected {expected_mobility}")
    for k, p in enumerate(paths, 1):
        if not p.ok:
            reasons.append(f"path {k} stopped at {p.turn:.3g} rad: {p.stop}")
    if locked:
        reasons.append(f"locked joints {list(locked)}")
    if idle:
        reasons.append(f"idle coaxial pairs {sorted(idle)}")
    why = "; ".join(reasons)
    max_res = max(p.max_residual for p in paths)
    return Certificate(
        n,
        expected_mobility,
        inst,
        finite,
        path_rad,
        locked,
        tuple(sorted(idle)),
        max_res,
        not why,
        why,
        tuple(paths),
    )


def finite_mobility(inst: int, paths: Sequence[PathReport]) -> int:
    """The start mobility when some path kept the start rank over :data:`FINITE_RAD`, else 0.

    Parameters
    ----------
    inst : int
        Instantaneous mobility at the witness.
    paths : sequence of PathReport
        The followed paths.

    Returns
    -------
    int
        ``inst`` or 0.

    Examples
    --------
    >>> from overcon_cli.kinematics.continuation import PathReport
    >>> finite_mobility(2, [PathReport(1.0, False, 5, 0, 0.0, (1.0,), "")])
    2
    """
    return inst if any(p.turn >= FINITE_RAD for p in paths) else 0


def kernel_samples(
    points: Array, dirs: Array, configs: Sequence[Sequence[float]]
) -> list[tuple[Array, Array]]:
    """Jacobian and kernel basis at each closed configuration (for :func:`ee_dof_per_ground`).

    Parameters
    ----------
    points, dirs : (n, 3) arrays
        The axes at the witness.
    configs : sequence of sequence of float
        Closed configurations (joint angles relative to the witness).

    Returns
    -------
    list of (array, array)
        Per configuration, the (6, n) spatial Jacobian and an orthonormal basis of its kernel.

    Examples
    --------
    >>> pts = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])   # planar 4R parallelogram
    >>> [(J.shape, K.shape) for J, K in kernel_samples(pts, np.tile([0.0, 0, 1], (4, 1)), [[0.0] * 4])]
    [((6, 4), (4, 1))]
    """
    xis = twists(points, unit(dirs))
    out = []
    for th in configs:
        _, J = closure_and_jacobian(xis, np.asarray(th, dtype=float))
        out.append((J, rank_and_kernel(J)[1]))
    return out


def ee_dof_per_ground(samples: Sequence[tuple[Array, Array]], ee_link: int) -> dict[int, int]:
    """End-effector DoF relative to every ground link, from :func:`kernel_samples`.

    Parameters
    ----------
    samples : sequence of (array, array)
        Jacobians and kernel bases from :func:`kernel_samples` (at least one).
    ee_link : int
        The end-effector link.

    Returns
    -------
    dict of int to int
        For every other link, the largest rank over the samples of the map from the loop's motion
        to the end-effector twist relative to it.

    Examples
    --------
    >>> pts = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])   # planar 4R parallelogram
    >>> ee_dof_per_ground(kernel_samples(pts, np.tile([0.0, 0, 1], (4, 1)), [[0.0] * 4]), 1)
    {2: 1, 3: 1, 4: 1}
    """
    n = samples[0][0].shape[1]
    out = {}
    for g in range(1, n + 1):
        if g == ee_link:
            continue
        leg = np.array(legs(n, ee_link, g)[0]) - 1
        best = 0
        for J, K in samples:
            if K.shape[1]:
                best = max(best, rank_and_kernel(J[:, leg] @ K[leg, :])[0])
        out[g] = best
    return out


def to_witness(points: Array, dirs: Array, ee_link: int | None) -> dict[str, Any]:
    """The witness: axes ``[px, py, pz, ux, uy, uz]`` in loop order and the ee link's joints.

    Parameters
    ----------
    points, dirs : (n, 3) arrays
        A point and a direction of each axis (normalised here).
    ee_link : int or None
        The end-effector link.

    Returns
    -------
    dict
        ``{"axes": [[px, py, pz, ux, uy, uz], ...], "ee_link": [k, k + 1] or None}``.

    Examples
    --------
    >>> to_witness(np.zeros((2, 3)), np.array([[0.0, 0, 2], [1, 0, 0]]), 2)
    {'axes': [[0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0, 0.0, 0.0]], 'ee_link': [2, 1]}
    """
    n = len(points)
    u = unit(np.asarray(dirs, dtype=float))
    axes = [
        [float(x) for x in np.concatenate([p, d])] for p, d in zip(np.asarray(points, float), u, strict=True)
    ]
    out: dict[str, Any] = {"axes": axes}
    out["ee_link"] = [ee_link, ee_link % n + 1] if ee_link is not None else None
    return out


def from_witness(d: Mapping[str, Any]) -> tuple[Array, Array]:
    """Points and unit directions of a witness's axes.

    Parameters
    ----------
    d : mapping
        A witness as :func:`to_witness` writes it (only ``axes`` is read).

    Returns
    -------
    points, dirs : (n, 3) arrays
        A point and a unit direction of each axis.

    Raises
    ------
    DomainError
        If the axes are not rows of six numbers.

    Examples
    --------
    >>> pts, dirs = from_witness({"axes": [[1, 2, 3, 0, 0, 2]]})
    >>> pts.tolist(), dirs.tolist()
    ([[1.0, 2.0, 3.0]], [[0.0, 0.0, 1.0]])
    """
    a = np.asarray(d["axes"], dtype=float)
    if a.ndim != 2 or a.shape[1] != 6:
        raise DomainError("witness axes must be rows [px, py, pz, ux, uy, uz]")
    return a[:, :3].copy(), unit(a[:, 3:])
