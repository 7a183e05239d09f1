"""Which M joints to drive: admissible actuation sets, their singularities, a recommended set.

A loop of ``n`` revolute joints with mobility ``M = n - 5`` is a manipulator once ``M`` of its
joints are driven and nothing else can move while they are held. Holding the joints of a set
``A`` leaves the ``n - M = 5`` passive joints, whose screws form the 6 x 5 *passive screw
matrix* ``J_P`` (the columns of the loop's spatial Jacobian not in ``A``). The joint velocities
satisfy ``J_A qdot_A + J_P qdot_P = 0``; with ``rank J = 5`` along the motion the passive
velocities follow from the driven ones exactly when ``rank J_P = 5``. A set is *admissible*
when that holds at the witness; an *actuation singularity* is a closed configuration where
``J_P`` loses rank (there the held motors no longer hold the loop, and a driven one stalls).

Which link is the ground does not change any of this (holding joints fixes relative motion),
so the analysis runs once per geometry (:func:`analyse`):

* the smallest singular value ``sigma`` of ``J_P`` is measured scale-free -- lengths in units of
  the witness size (:func:`~overcon_cli.kinematics.se3.model_size`), twists taken about the
  point nearest to all the axes (:func:`~overcon_cli.kinematics.screws.axes_centre`, which
  moves with the loop, so ``sigma`` is the same whichever link is the ground) -- at the witness
  and at every closed point of the certified motion paths (every accepted step of every path of
  the mobility certificate);
* a singularity between two path points shows as a change of sign of ``det [J_P | W]``, ``W``
  the reciprocal (constraint) wrench of the loop carried continuously along the path: it
  vanishes exactly where ``J_P`` loses rank. It is placed by linear interpolation and corrected
  onto the loop.

Per ground choice the **recommended set** (:meth:`ActuationAnalysis.recommend`) is:
base-mounted motors first (as many of the two joints of the ground link as an admissible set
holds), then the set whose smallest ``sigma`` along the certified motion is largest, ties by
the lowest joint numbers. The end effector's singularities along the same paths
(:meth:`ActuationAnalysis.ee_drops`) are the path points where its DoF falls below its value at
the witness.

>>> pts = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
>>> dirs = np.tile([0.0, 0, 1], (4, 1))                    # a planar 4R parallelogram
>>> a = analyse(pts, dirs, [], mobility=1, rank=3)        # planar: screw rank 3
>>> r = a.recommend(4)
>>> r.motors, r.base_mounted, r.admissible
((1,), 1, 4)

References
----------
The mobility ``M = n - 5`` of a bonding is Eq. (33) of the paper; which joints to drive is not
in the paper.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from overcon_cli.kinematics.continuation import correct
from overcon_cli.kinematics.passive import (
    IArray,
    all_sets,
    full_rank,
    measure_path,
    singularity_dets,
    smallest_sigmas,
    wrenches,
)
from overcon_cli.kinematics.screws import RANK_TOL, centred, closure_and_jacobian, scaled_twists
from overcon_cli.kinematics.se3 import Array, legs
from overcon_cli.model.loop import link_joints

if TYPE_CHECKING:
    from overcon_cli.kinematics.strokes import Stroke

__all__ = [
    "EE_TOL",
    "RANGE_MARGIN",
    "Actuation",
    "ActuationAnalysis",
    "PathPoint",
    "SetSigma",
    "admissible",
    "analyse",
    "drive_order",
    "motor_ranges",
]

EE_TOL = 1e-6
"""The end effector's DoF counts the singular values above this (relative to the largest, at
least 1) of the map from the loop's motion to the end effector's twist."""
WELL_CONDITIONED = 0.5
"""A set whose smallest sigma along the certified motion is below this fraction of the best
set's is passed over for a well-conditioned one, base-mounted or not."""
RANGE_MARGIN = 0.1
"""A motor range that stops at an actuation singularity is kept this fraction short of it."""
_ROUND = 9  # sigmas equal to this many digits are ties
REFINE_STEPS = 10  # regula falsi steps placing a singularity inside a path step
REFINE_TOL = 1e-3  # ... until the point moves less than this fraction of the step


@dataclass(frozen=True)
class PathPoint:
    """A closed configuration on a certified path: path number, largest joint turn, the angles.

    Examples
    --------
    >>> PathPoint.from_record(PathPoint(2, 0.5, (0.5, -0.25)).to_record())
    PathPoint(path=2, turn=0.5)
    """

    path: int
    turn: float
    theta: tuple[float, ...] = field(repr=False, default=())

    def to_record(self) -> dict[str, Any]:
        """``path`` (from 1), ``turn`` (rad) and ``theta`` (joint angles from the witness, rad)."""
        return {"path": self.path, "turn": round(self.turn, 6), "theta": [round(x, 9) for x in self.theta]}

    @classmethod
    def from_record(cls, d: Mapping[str, Any]) -> PathPoint:
        """Inverse of :meth:`to_record`."""
        return cls(int(d["path"]), float(d["turn"]), tuple(float(x) for x in d["theta"]))

    def describe(self) -> str:
        """``path 2 at 0.43 rad``."""
        return f"path {self.path} at {self.turn:.2f} rad"


@dataclass(frozen=True)
class SetSigma:
    """One admissible actuation set and its smallest singular value along the certified motion.

    ``crossings`` brackets each sign change of the singularity determinant: (path, index of the
    path point after it, fraction of that step); ``near`` lists the path points (path, index)
    where ``sigma`` is below :data:`~overcon_cli.kinematics.passive.SIGMA_TOL`. ``min_sigma``
    is 0 when a crossing was found.
    """

    motors: tuple[int, ...]
    witness_sigma: float
    min_sigma: float
    crossings: tuple[tuple[int, int, float], ...] = ()
    near: tuple[tuple[int, int], ...] = ()

    @property
    def singular(self) -> bool:
        """Whether the set meets an actuation singularity on the certified paths."""
        return bool(self.crossings or self.near)


@dataclass(frozen=True)
class Actuation:
    """The motors of one ground choice and what the certified motion says about them.

    Parameters
    ----------
    motors : tuple of int
        The M driven joints, ``motor1`` first (:func:`drive_order` for a recommended set).
    min_sigma : float
        Smallest scale-free singular value of their passive screw matrix along the certified
        motion (the witness and every path point).
    singular_at : tuple of PathPoint
        Where on the certified paths that matrix loses rank (empty: nowhere).
    admissible : int
        How many sets of M joints are admissible at the witness.
    base_mounted : int
        How many of the motors are joints of the ground link.

    Examples
    --------
    >>> a = Actuation((1, 2, 7), 0.31, (), 30, 2)
    >>> Actuation.from_record(a.to_record()) == a
    True
    >>> a.describe()
    'motors 1 2 7 (2 on the ground link), min sigma 0.31; 30 admissible sets'
    """

    motors: tuple[int, ...]
    min_sigma: float
    singular_at: tuple[PathPoint, ...]
    admissible: int
    base_mounted: int

    def to_record(self) -> dict[str, Any]:
        """``motors``, ``min_sigma``, ``singular_at``, ``admissible_sets`` and ``base_mounted``."""
        return {
            "motors": list(self.motors),
            "min_sigma": float(f"{self.min_sigma:.6g}"),
            "singular_at": [p.to_record() for p in self.singular_at],
            "admissible_sets": self.admissible,
            "base_mounted": self.base_mounted,
        }

    @classmethod
    def from_record(cls, d: Mapping[str, Any]) -> Actuation:
        """Inverse of :meth:`to_record`."""
        return cls(
            tuple(int(j) for j in d["motors"]),
            float(d["min_sigma"]),
            tuple(PathPoint.from_record(p) for p in d["singular_at"]),
            int(d["admissible_sets"]),
            int(d["base_mounted"]),
        )

    def describe(self) -> str:
        """One line: the motors, how many on the ground link, the smallest sigma, singularities."""
        where = (
            "; singular at " + ", ".join(p.describe() for p in self.singular_at) if self.singular_at else ""
        )
        return (
            f"motors {' '.join(map(str, self.motors))} ({self.base_mounted} on the ground link), "
            f"min sigma {self.min_sigma:.3g}{where}; {self.admissible} admissible sets"
        )


# ----------------------------------------------------------------------------- screws


def motor_ranges(strokes: Sequence[tuple[Stroke, Stroke]]) -> tuple[tuple[float, float], ...]:
    """Each motor's control range from its two strokes (down, up) with the others held: a side
    that reached its target is kept, a side that stopped at an actuation singularity is kept
    :data:`RANGE_MARGIN` of its length short of it.

    Examples
    --------
    >>> from overcon_cli.kinematics.strokes import Stroke
    >>> motor_ranges([(Stroke(3, -1.0, -1.0, True, ""), Stroke(3, 1.0, 0.5, False, "turns back"))])
    ((-1.0, 0.45),)
    """
    return tuple(
        (
            down.limit if down.reached else (1 - RANGE_MARGIN) * down.limit,
            up.limit if up.reached else (1 - RANGE_MARGIN) * up.limit,
        )
        for down, up in strokes
    )


def drive_order(motors: Sequence[int], ground: int, n: int) -> tuple[int, ...]:
    """The motors numbered as a model drives them: the ground link's joints first (its second
    joint, the first joint of leg 1, then its first), then the others in increasing order.

    Examples
    --------
    >>> drive_order((2, 4, 6, 7), 6, 9)
    (7, 6, 2, 4)
    """
    base = [j for j in link_joints(ground, n)[::-1] if j in motors]
    return (*base, *sorted(j for j in motors if j not in base))


def admissible(points: Array, dirs: Array, motors: Sequence[int], rank: int = 5) -> bool:
    """Whether holding ``motors`` leaves the loop rigid at the witness: its passive screw matrix
    has rank ``n - len(motors) = rank``.

    Examples
    --------
    >>> pts = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> dirs = np.tile([0.0, 0, 1], (4, 1))
    >>> admissible(pts, dirs, [2], rank=3), admissible(pts, dirs, [1, 2], rank=3)
    (True, False)
    """
    n = len(points)
    passive = np.array([[j for j in range(n) if j + 1 not in set(motors)]])
    if passive.shape[1] != rank:
        return False
    J = closure_and_jacobian(scaled_twists(points, dirs), np.zeros(n))[1]
    return bool(full_rank(J, passive)[0])


# ----------------------------------------------------------------------------- the analysis


@dataclass(frozen=True, eq=False)
class ActuationAnalysis:
    """Every admissible actuation set of one loop geometry, measured along its certified paths.

    Parameters
    ----------
    n, mobility, rank : int
        Joints, mobility and screw rank of the loop.
    sets : tuple of SetSigma
        The admissible sets, in increasing joint order.
    paths : tuple
        The closed path points measured (per path, in order; joint angles from the witness).
    xis : (n, 6) array
        The scale-free joint twists at the witness.
    jacobians : (k, 6, n) array
        The centred Jacobians at the witness, then at every path point in order.
    """

    n: int
    mobility: int
    rank: int
    sets: tuple[SetSigma, ...]
    paths: tuple[tuple[tuple[float, ...], ...], ...] = field(repr=False)
    xis: Array = field(repr=False)
    jacobians: Array = field(repr=False)
    _memo: dict[Any, Any] = field(default_factory=dict, repr=False)

    def find(self, motors: Sequence[int]) -> SetSigma | None:
        """The admissible set of these joints (any order), or None when it is not admissible."""
        key = tuple(sorted(motors))
        return next((s for s in self.sets if s.motors == key), None)

    def ranked(self, ground: int) -> list[SetSigma]:
        """The admissible sets, best first for ``ground``: the well-conditioned ones (smallest
        sigma at least :data:`WELL_CONDITIONED` of the best set's) before the others; among
        them the most base-mounted, then the largest smallest sigma, then the lowest joints."""
        base = set(link_joints(ground, self.n))
        best = max((s.min_sigma for s in self.sets), default=0.0)
        return sorted(
            self.sets,
            key=lambda s: (
                s.min_sigma < WELL_CONDITIONED * best,
                -len(base & set(s.motors)),
                -round(s.min_sigma, _ROUND),
                s.motors,
            ),
        )

    def recommend(self, ground: int) -> Actuation:
        """The recommended set for ``ground``.

        Raises
        ------
        ValueError
            When no set of M joints is admissible (the screw rank is not ``n - M``).
        """
        if ("recommend", ground) not in self._memo:
            ranked = self.ranked(ground)
            if not ranked:
                raise ValueError(f"no set of {self.mobility} joints is admissible at the witness")
            best = drive_order(ranked[0].motors, ground, self.n)
            self._memo["recommend", ground] = self.actuation(best, ground)
        out: Actuation = self._memo["recommend", ground]
        return out

    def passive_rank(self, motors: Sequence[int]) -> int:
        """The rank at the witness of the passive screw matrix left by holding ``motors``."""
        passive = [j for j in range(self.n) if j + 1 not in set(motors)]
        s = np.linalg.svd(self.jacobians[0][:, passive], compute_uv=False)
        return int((s > RANK_TOL * max(1.0, float(s[0]))).sum()) if s.size else 0

    def actuation(self, motors: Sequence[int], ground: int) -> Actuation:
        """The :class:`Actuation` of an admissible set (motors in the order given), its singular
        points corrected onto the loop.

        Raises
        ------
        ValueError
            When the set is not admissible.
        """
        s = self.find(motors)
        if s is None:
            raise ValueError(f"joints {sorted(motors)} are not an admissible actuation set")
        passive = np.array([j for j in range(self.n) if j + 1 not in s.motors])
        points = tuple(self._refine(c, passive) for c in s.crossings)
        points += tuple(self._point(k, i) for k, i in s.near if not any(c[:2] == (k, i) for c in s.crossings))
        mats = [self.jacobians, *(centred(self._jacobian(np.array(p.theta)))[None] for p in points)]
        sigma = float(np.linalg.svd(np.concatenate(mats)[:, :, passive], compute_uv=False)[:, -1].min())
        base = len(set(link_joints(ground, self.n)) & set(s.motors))
        return Actuation(tuple(int(j) for j in motors), sigma, points, len(self.sets), base)

    def ee_drops(self, ee_link: int, ground: int) -> tuple[PathPoint, ...]:
        """Path points where the end effector's DoF relative to ``ground`` is below its value at
        the witness: the rank of the map from the loop's motion (the kernel of its Jacobian) to
        the twist of the end-effector link relative to the ground (one leg's joint twists)."""
        leg = np.array(legs(self.n, ee_link, ground)[0]) - 1
        K = self._kernels()
        maps = self.jacobians[:, :, leg] @ K[:, leg, :]
        sv = np.linalg.svd(maps, compute_uv=False)
        ranks = (sv > EE_TOL * np.maximum(1.0, sv[:, :1])).sum(axis=1)
        index = [(k, i) for k, path in enumerate(self.paths, 1) for i in range(len(path))]
        return tuple(self._point(k, i) for (k, i), r in zip(index, ranks[1:], strict=True) if r < ranks[0])

    def _kernels(self) -> Array:
        """An orthonormal kernel basis (n x M) of the Jacobian at every measured point."""
        if "kernels" not in self._memo:
            vt = np.linalg.svd(self.jacobians)[2]
            self._memo["kernels"] = np.transpose(vt[:, self.rank :, :], (0, 2, 1))
        out: Array = self._memo["kernels"]
        return out

    def _jacobian(self, th: Array) -> Array:
        return closure_and_jacobian(self.xis, th)[1]

    def _theta(self, k: int, i: int) -> Array:
        return np.zeros(self.n) if i < 0 else np.asarray(self.paths[k - 1][i], dtype=float)

    def _point(self, k: int, i: int) -> PathPoint:
        th = self._theta(k, i)
        return PathPoint(k, float(np.abs(th).max()), tuple(float(x) for x in th))

    def _refine(self, crossing: tuple[int, int, float], passive: IArray) -> PathPoint:
        """The closed point of a sign change of the singularity determinant inside a step:
        regula falsi (Illinois) on the step, each trial point corrected onto the loop."""
        k, i, f = crossing
        a, b = self._theta(k, i - 1), self._theta(k, i)
        ja = self._jacobian(a)
        wa = wrenches(ja, self.rank, None)
        lo, hi = (0.0, float(singularity_dets(ja, passive[None], wa)[0])), (1.0, 0.0)
        jb = self._jacobian(b)
        hi = (1.0, float(singularity_dets(jb, passive[None], wrenches(jb, self.rank, wa))[0]))
        th, t = a + f * (b - a), f
        for _ in range(REFINE_STEPS):
            th, ok, *_ = correct(self.xis, a + t * (b - a), 8)
            if not ok:
                th = a + t * (b - a)
                break
            J = self._jacobian(th)
            d = float(singularity_dets(J, passive[None], wrenches(J, self.rank, wa))[0])
            if (d > 0) == (lo[1] > 0):
                lo, hi = (t, d), (hi[0], 0.5 * hi[1])
            else:
                hi, lo = (t, d), (lo[0], 0.5 * lo[1])
            t_new = lo[0] + lo[1] / (lo[1] - hi[1]) * (hi[0] - lo[0])
            if d == 0.0 or abs(t_new - t) < REFINE_TOL:
                break
            t = t_new
        return PathPoint(k, float(np.abs(th).max()), tuple(float(x) for x in th))


def analyse(
    points: Array, dirs: Array, paths: Sequence[Sequence[Sequence[float]]], mobility: int, rank: int = 5
) -> ActuationAnalysis:
    """Every admissible set of ``mobility`` joints of a loop, measured along its certified paths.

    Parameters
    ----------
    points, dirs : (n, 3) arrays
        The witness axes.
    paths : sequence of sequences of configurations
        Closed configurations (joint angles from the witness) along each certified path, in
        order; each path starts at the witness.
    mobility : int
        M, the number of motors.
    rank : int
        The loop's screw rank (5 for a bonding: ``n - M``).

    Returns
    -------
    ActuationAnalysis
        The admissible sets (none when ``n - M`` is not ``rank``).
    """
    xis = scaled_twists(points, dirs)
    n = len(xis)
    sets, passive = all_sets(n, mobility)
    J0 = closure_and_jacobian(xis, np.zeros(n))[1]
    keep = full_rank(J0, passive) & (passive.shape[1] == rank)
    sets, passive = sets[keep], passive[keep]
    measured = [centred(J0)[None]]
    low = smallest_sigmas(measured[0][0], passive)
    witness = low.copy()
    crossings: list[list[tuple[int, int, float]]] = [[] for _ in sets]
    near: list[list[tuple[int, int]]] = [[] for _ in sets]
    frozen = tuple(tuple(tuple(float(x) for x in th) for th in path) for path in paths)
    for k, path in enumerate(frozen, 1):
        if not path:
            continue
        walk = measure_path(xis, rank, np.array(path, dtype=float), passive)
        measured.append(walk.jacobians)
        np.minimum(low, walk.low, out=low)
        for i, idx, frac in walk.flips:
            for q, f in zip(idx, frac, strict=True):
                crossings[q].append((k, i, float(f)))
        for i, idx in walk.near:
            for q in idx:
                near[q].append((k, i))
    out = tuple(
        SetSigma(
            tuple(int(j) for j in s),
            float(witness[q]),
            0.0 if crossings[q] else float(low[q]),
            tuple(crossings[q]),
            tuple(near[q]),
        )
        for q, s in enumerate(sets)
    )
    return ActuationAnalysis(n, mobility, rank, out, frozen, xis, np.concatenate(measured))
