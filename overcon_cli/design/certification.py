"""Certification of one loop: built under its relation, certified, given its end-effector DoF.

A candidate's loop is built under its relation (:mod:`overcon_cli.kinematics.relations`)
on seeded random geometry and certified (:func:`overcon_cli.kinematics.certify.certify`): the
mobility must be n - 5 along at least 1 rad of motion with no locked joint and no idle pair. A
candidate no relation covers is built from its printed block conditions and measured, so its
reason says what it does instead. Every certified bonding keeps its witness geometry, and for each
ground link (up to the loop's symmetries) the two legs, whether a leg has a self-motion, and the
end effector's DoF.

>>> from overcon_cli.data.catalog import load_catalog
>>> from overcon_cli.design.enumeration import enumerate_bondings
>>> b = enumerate_bondings(load_catalog(), [2], ["angular"]).bondings[0]
>>> c = certify_bonding(b)
>>> c.certified, c.ee_dof
(True, 2)
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from overcon_cli.design.actuation import Actuation, ActuationAnalysis, PathPoint, analyse
from overcon_cli.design.enumeration import NO_RELATION, Bonding
from overcon_cli.kinematics.certify import (
    Certificate,
    certify,
    ee_dof_per_ground,
    kernel_samples,
    to_witness,
)
from overcon_cli.kinematics.relations import build
from overcon_cli.kinematics.screws import screw_rank
from overcon_cli.kinematics.se3 import Array, legs

if TYPE_CHECKING:
    from overcon_cli.model.loop import Loop

__all__ = [
    "Certification",
    "GroundChoice",
    "Shape",
    "certify_bonding",
    "certify_loop",
    "stable_hash",
    "uncovered_reason",
]


def stable_hash(text: str) -> int:
    """A hash of a string that does not change between runs (seeds per-shape random streams).

    Parameters
    ----------
    text : str
        The string (hashed as UTF-8).

    Returns
    -------
    int
        A value in ``[0, 2**31)``.

    Examples
    --------
    >>> stable_hash("sg-1") == stable_hash("sg-1")
    True
    """
    h = 0
    for ch in text.encode():
        h = (h * 131 + ch) % 2**31
    return h


@dataclass(frozen=True)
class GroundChoice:
    """A ground link, its two legs, whether each leg has a self-motion, and the ee DoF.

    Parameters
    ----------
    ground : int
        The ground link.
    legs : tuple of tuple of int
        Joints of the two legs from the end-effector link to the ground link.
    redundant : tuple of bool
        Whether each leg's screws are dependent (the leg has a self-motion).
    ee_dof : int
        Degrees of freedom of the end effector relative to the ground link.
    actuation : Actuation or None
        The recommended motors (:mod:`overcon_cli.design.actuation`).
    ee_singular_at : tuple of PathPoint
        Points of the certified paths where the ee DoF is below its value at the witness.
    """

    ground: int
    legs: tuple[tuple[int, ...], tuple[int, ...]]
    redundant: tuple[bool, bool]
    ee_dof: int
    actuation: Actuation | None = None
    ee_singular_at: tuple[PathPoint, ...] = ()

    def to_record(self) -> dict[str, Any]:
        """Plain-data form.

        Returns
        -------
        dict
            ``ground_link``, ``legs``, ``leg_redundant``, ``ee_dof``, ``actuation`` and
            ``ee_singular_at``.
        """
        return {
            "ground_link": self.ground,
            "legs": [list(leg) for leg in self.legs],
            "leg_redundant": list(self.redundant),
            "ee_dof": self.ee_dof,
            "actuation": self.actuation.to_record() if self.actuation is not None else None,
            "ee_singular_at": [p.to_record() for p in self.ee_singular_at],
        }

    @classmethod
    def from_record(cls, d: Mapping[str, Any]) -> GroundChoice:
        """Inverse of :meth:`to_record`.

        Parameters
        ----------
        d : mapping
            A record of :meth:`to_record`.

        Returns
        -------
        GroundChoice
            The choice the record describes.

        Examples
        --------
        >>> g = GroundChoice(3, ((2, 3), (4, 5, 6, 7, 1)), (False, True), 2)
        >>> GroundChoice.from_record(g.to_record()) == g
        True
        """
        lg = d["legs"]
        act = d.get("actuation")
        return cls(
            int(d["ground_link"]),
            (tuple(lg[0]), tuple(lg[1])),
            (bool(d["leg_redundant"][0]), bool(d["leg_redundant"][1])),
            int(d["ee_dof"]),
            Actuation.from_record(act) if act is not None else None,
            tuple(PathPoint.from_record(p) for p in d.get("ee_singular_at", ())),
        )

    def describe(self) -> str:
        """One line: ``legs [1 2] free | [3 4 5] redundant; ee DoF 2``.

        Returns
        -------
        str
            The legs, whether each is redundant, and the end-effector DoF.

        Examples
        --------
        >>> GroundChoice(3, ((2, 3), (4, 5, 6, 7, 1)), (False, True), 2).describe()
        'legs [2 3] free | [4 5 6 7 1] redundant; ee DoF 2'
        """
        parts = [
            f"[{' '.join(map(str, leg))}] {'redundant' if red else 'free'}"
            for leg, red in zip(self.legs, self.redundant, strict=True)
        ]
        return "legs " + " | ".join(parts) + f"; ee DoF {self.ee_dof}"


@dataclass(frozen=True)
class Certification:
    """What the numerics say about one bonding, with the geometry that shows it.

    Parameters
    ----------
    bonding : str
        Id of the bonding (or group, or example).
    relation : str or None
        The relation the loop was built under (None for a candidate no relation covers).
    certified : bool
        Whether the mobility is certified.
    reason : str
        Why not, when not.
    certificate : mapping
        :meth:`~overcon_cli.kinematics.certify.Certificate.to_record` of the geometry.
    witness : mapping
        The witness axes (:func:`~overcon_cli.kinematics.certify.to_witness`).
    ee_dof : int or None
        The largest end-effector DoF over the ground choices.
    ground_choices : tuple of GroundChoice
        One per ground link up to the loop's symmetries (empty when not certified).
    seed, trials : int
        Seed and number of the random geometries.
    actuation : ActuationAnalysis or None
        Every admissible actuation set along the certified paths, for any ground link; only on
        a certification computed in this process (not in the record, not cached).
    """

    bonding: str
    relation: str | None
    certified: bool
    reason: str
    certificate: Mapping[str, Any] = field(hash=False, repr=False)
    witness: Mapping[str, Any] = field(hash=False, repr=False)
    ee_dof: int | None
    ground_choices: tuple[GroundChoice, ...] = field(repr=False)
    seed: int
    trials: int
    actuation: ActuationAnalysis | None = field(default=None, repr=False, compare=False, hash=False)

    def to_record(self) -> dict[str, Any]:
        """Plain-data form (the ``verify`` schema; ``enumerate`` uses a subset).

        Returns
        -------
        dict
            ``id``, ``relation``, ``certified``, ``reason``, the certificate's fields, ``ee_dof``,
            ``ground_choices``, ``witness``, ``seed`` and ``trials``.
        """
        return {
            "id": self.bonding,
            "relation": self.relation,
            "certified": self.certified,
            "reason": self.reason or None,
            **{k: v for k, v in self.certificate.items() if k not in ("certified", "reason")},
            "ee_dof": self.ee_dof,
            "ground_choices": [g.to_record() for g in self.ground_choices],
            "witness": dict(self.witness),
            "seed": self.seed,
            "trials": self.trials,
        }

    @classmethod
    def from_record(cls, d: Mapping[str, Any]) -> Certification:
        """Inverse of :meth:`to_record` (for the cache).

        Parameters
        ----------
        d : mapping
            A record of :meth:`to_record`.

        Returns
        -------
        Certification
            The certification the record describes.
        """
        skip = {
            "id",
            "relation",
            "certified",
            "reason",
            "ee_dof",
            "ground_choices",
            "witness",
            "seed",
            "trials",
        }
        cert = {k: v for k, v in d.items() if k not in skip}
        cert.update(certified=d["certified"], reason=d["reason"] or "")
        grounds = tuple(GroundChoice.from_record(g) for g in d["ground_choices"])
        return cls(
            d["id"],
            d["relation"],
            bool(d["certified"]),
            d["reason"] or "",
            cert,
            d["witness"],
            d["ee_dof"],
            grounds,
            int(d["seed"]),
            int(d["trials"]),
        )


@dataclass
class Shape:
    """The geometry and certificate shared by every bonding of one loop shape and relation
    (bondings that differ only in the end-effector link share it; see ``shapes`` of
    :func:`certify_loop`)."""

    points: Array
    dirs: Array
    certificate: Certificate
    configs: list[Sequence[float]]
    actuation: ActuationAnalysis | None = None

    def actuation_analysis(self, mobility: int) -> ActuationAnalysis:
        """The actuation sets along the certificate's paths (computed once per shape)."""
        if self.actuation is None:
            paths = [p.trace for p in self.certificate.paths]
            n = len(self.points)
            self.actuation = analyse(self.points, self.dirs, paths, mobility, n - mobility)
        return self.actuation


def _shape_key(loop: Loop) -> str:
    return loop.junction + ":" + "".join(f"{b.kind}{b.size}" for b in loop.blocks)


def _measure_shape(loop: Loop, expected: int, seed: int, trials: int) -> Shape:
    relation = loop.junction
    first: Shape | None = None
    for t in range(trials):
        rng = np.random.default_rng([seed, stable_hash(_shape_key(loop)), t])
        pts, dirs = build(loop, relation, rng)
        cert = certify(pts, dirs, expected, rng)
        configs: list[Sequence[float]] = [np.zeros(loop.n).tolist()]
        if cert.paths:
            configs += [list(s) for s in cert.paths[0].samples]
        shape = Shape(pts, dirs, cert, configs)
        if first is None:
            first = shape
        if not cert.certified:
            return shape
    assert first is not None
    return first


def uncovered_reason(loop: Loop, expected: int, measured: int | None) -> str:
    """Why a candidate no relation covers is not certified (with its ``measured`` mobility).

    Examples
    --------
    >>> from overcon_cli.model.loop import Loop
    >>> uncovered_reason(Loop.of(("L", 3), ("P", 4)), 2, None)
    'L block of 3 joints: no relation of the catalog builds it'
    >>> uncovered_reason(Loop.of(("L", 3), ("P", 4)), 2, 1).split("; ")[1]
    'built from its printed conditions it measures mobility 1 = n - 6 (expected 2 = n - 5)'
    """
    la = [bl for bl in loop.blocks if bl.kind not in ("P", "S")]
    what = ", ".join(f"{bl.kind} block of {bl.size} joints" for bl in la) or "these blocks"
    out = f"{what}: no relation of the catalog builds it"
    if measured is None:
        return out
    m, n = measured, loop.n
    return out + (
        f"; built from its printed conditions it measures mobility {m} = n - {n - m}"
        f" (expected {expected} = n - {n - expected})"
    )


def _grounds(loop: Loop, shape: Shape, act: ActuationAnalysis | None) -> tuple[GroundChoice, ...]:
    if loop.ee_link is None:
        return ()
    ee = loop.ee_link
    per = ee_dof_per_ground(kernel_samples(shape.points, shape.dirs, shape.configs), ee)
    out = []
    for g in loop.distinct_grounds():
        lg = legs(loop.n, ee, g)
        red = tuple(
            screw_rank(shape.points[[j - 1 for j in leg]], shape.dirs[[j - 1 for j in leg]]) < len(leg)
            for leg in lg
        )
        rec = act.recommend(g) if act is not None and act.sets else None
        drops = act.ee_drops(ee, g) if act is not None else ()
        out.append(GroundChoice(g, lg, (red[0], red[1]), per[g], rec, drops))
    return tuple(out)


def certify_loop(
    ident: str,
    loop: Loop,
    expected: int,
    seed: int = 0,
    trials: int = 1,
    shapes: dict[str, Shape] | None = None,
    measure_uncovered: bool = True,
    structure: bool = False,
) -> Certification:
    """Build ``loop`` under its relation (``loop.junction``) and certify it has ``expected``.

    ``shapes`` shares geometry between loops that differ only in the end-effector link. A loop
    no relation covers is not certified; with ``measure_uncovered`` it is built from its printed
    block conditions and its measured mobility goes into the reason. A ``structure`` (a
    structural group at its smallest, n = 5, expected mobility 0) needs no between-block
    relation: built from its printed block conditions it is certified when it measures rank 5.

    Parameters
    ----------
    ident : str
        Id recorded in the result.
    loop : Loop
        The loop, its relation as junction.
    expected : int
        The mobility it must have (n - 5 for a bonding).
    seed : int
        Seed of the random geometry.
    trials : int
        Number of geometries tried; the first that fails certification is kept, else the first.
    shapes : dict, optional
        Cache of built and certified shapes, filled in place.
    measure_uncovered : bool
        Build and measure a loop no relation covers.
    structure : bool
        The loop is a structural group (expected mobility 0): its printed block conditions are
        enough.

    Returns
    -------
    Certification
        The verdict, its witness geometry and, when certified, the ground choices.

    Raises
    ------
    NotConstructible
        If ``loop.junction`` names no construction that builds the loop's blocks.
    """
    shapes = {} if shapes is None else shapes
    covered = loop.junction != NO_RELATION or (structure and expected == 0)
    relation = loop.junction if loop.junction != NO_RELATION else None
    if not covered and not measure_uncovered:
        reason = uncovered_reason(loop, expected, None)
        return Certification(ident, None, False, reason, {}, {}, None, (), seed, trials)
    key = f"{_shape_key(loop)}|{expected}|{seed}|{trials}"
    if key not in shapes:
        shapes[key] = _measure_shape(loop, expected, seed, trials)
    shape = shapes[key]
    cert = shape.certificate
    certified = covered and cert.certified
    reason = (
        ""
        if certified
        else cert.reason
        if covered
        else uncovered_reason(loop, expected, cert.finite_mobility)
    )
    act = shape.actuation_analysis(expected) if certified and expected >= 1 else None
    grounds = _grounds(loop, shape, act) if certified else ()
    best = max((g.ee_dof for g in grounds), default=None)
    witness = to_witness(shape.points, shape.dirs, loop.ee_link)
    return Certification(
        ident, relation, certified, reason, cert.to_record(), witness, best, grounds, seed, trials, act
    )


def certify_bonding(
    b: Bonding,
    seed: int = 0,
    trials: int = 1,
    shapes: dict[str, Shape] | None = None,
    measure_uncovered: bool = True,
) -> Certification:
    """Certify a bonding: its loop must have mobility M (see :func:`certify_loop`).

    Parameters
    ----------
    b : Bonding
        The bonding.
    seed, trials, shapes, measure_uncovered
        As for :func:`certify_loop`.

    Returns
    -------
    Certification
        The verdict for the bonding's id.
    """
    return certify_loop(b.id, b.loop, b.mobility, seed, trials, shapes, measure_uncovered)
