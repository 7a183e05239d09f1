"""What ``overcon export``, ``draw`` and ``animate`` show, resolved from an id or a params file.

* An id of a bonding, a structural group (``sg-N``) or a Table 9 example (``ex-9.N``) gives a
  :class:`LoopSubject`: its tagged loop graph with the graph attributes (id, mobility, ee link,
  conditions in the DH and the paper's convention, notation, relation, certified), its certified
  witness geometry (:func:`~overcon_cli.design.certification.certify_loop` with the seed) and closed
  configurations along its motion, followed by continuation from the witness.
* A ``params.yaml`` file gives an :class:`RRRSSubject`: the linkage of Fig. 2 with its hinge axes
  and ball centre at a closed configuration and closed configurations along its motion. The
  configuration is the first closed sample of the first moving branch when it turns fully, else
  the middle of its closed run (so that the input can move both ways); a linkage that closes only
  at isolated inputs (rigid) gives its first assembly; an unassemblable one is refused with a
  :class:`~overcon_cli.model.errors.DomainError`.

Geometry of an RRRS linkage (Fig. 2): hinge 1 is the z axis (``e2``) of the ground frame, hinge 2
passes through ``a13 e2 + a24 e3`` with direction ``e4``, hinge 3 through
``a13 e2 + a24 e3 + a35 e4 + a46 e5`` with direction ``e6``, and the ball centre is
``(xc, yc, zc) = a13 e2 + ... + a68 e7`` (Eq. 8). The loop is hinge 1, 2, 3, ball; link 4 (ball
to hinge 1) is the ground.

>>> from overcon_cli.data.catalog import load_catalog
>>> s = resolve(load_catalog(), "sg2-M4-P4S5-e1")
>>> s.n, s.ee_link, s.default_ground(), s.graph().graph["certified"]
(9, 1, 6, True)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from overcon_cli.design.actuation import motor_ranges
from overcon_cli.design.certification import Certification, GroundChoice, certify_bonding, certify_loop
from overcon_cli.design.lookup import find
from overcon_cli.design.verification import select_jobs
from overcon_cli.kinematics.certify import from_witness
from overcon_cli.kinematics.motion import REACH_RAD, axes_at, there_and_back
from overcon_cli.kinematics.rrrs import solve
from overcon_cli.kinematics.rrrs.chain import closure_residual, hinge_axes
from overcon_cli.kinematics.rrrs.walk import walk
from overcon_cli.kinematics.se3 import Array
from overcon_cli.kinematics.se3 import legs as loop_legs
from overcon_cli.kinematics.strokes import Stroke, stroke
from overcon_cli.model.chain import loop_graph, rrrs_graph
from overcon_cli.model.conditions import loop_conditions
from overcon_cli.model.errors import DomainError, NotConstructible, ParameterError, one_line
from overcon_cli.model.notation import loop_notation

if TYPE_CHECKING:
    from collections.abc import Sequence

    import networkx as nx

    from overcon_cli.data.catalog import Catalog
    from overcon_cli.design.actuation import Actuation, ActuationAnalysis
    from overcon_cli.kinematics.rrrs import Closure, RRRSParams
    from overcon_cli.model.loop import Loop

__all__ = [
    "DEFAULT_FRAMES",
    "PARAMS_SUFFIXES",
    "RRRS_SAMPLES",
    "LoopSubject",
    "RRRSSubject",
    "Subject",
    "is_params_file",
    "resolve",
]

DEFAULT_FRAMES = 40
"""Frames of an animation unless asked otherwise."""
PARAMS_SUFFIXES = (".yaml", ".yml")
RRRS_SAMPLES = 720
"""alpha13 samples (0.5 degree) of the RRRS closure the frames are taken from."""


def is_params_file(target: str) -> bool:
    """Whether ``target`` names an RRRS params file rather than an id (by suffix or existence)."""
    return target.lower().endswith(PARAMS_SUFFIXES) or Path(target).is_file()


# ----------------------------------------------------------------------------- loops


@dataclass(frozen=True)
class LoopSubject:
    """A bonding, structural group or example with its certification and witness geometry."""

    id: str
    kind: str  # bonding | group | example
    cls: str
    loop: Loop
    mobility: int
    certification: Certification
    notation: str
    notation_ascii: str
    conditions: tuple[str, ...]
    conditions_paper: tuple[str, ...]
    relation: str | None
    seed: int

    @property
    def n(self) -> int:
        """Number of joints (and links)."""
        return self.loop.n

    @property
    def ee_link(self) -> int | None:
        """The end-effector link (None for a structural group or an example)."""
        return self.loop.ee_link

    @property
    def certified(self) -> bool:
        """Whether the witness geometry is certified to have the loop's mobility."""
        return self.certification.certified

    def graph_attrs(self) -> dict[str, Any]:
        """Graph attributes of the exported graph."""
        c = self.certification
        ee = self.ee_link
        return {
            "id": self.id,
            "kind": self.kind,
            "class": self.cls,
            "mobility": self.mobility,
            "ee_link": ee if ee is not None else "",
            "ee_joints": [ee, ee % self.n + 1] if ee is not None else [],
            "notation": self.notation,
            "notation_ascii": self.notation_ascii,
            "conditions": list(self.conditions),
            "conditions_paper": list(self.conditions_paper),
            "relation": self.relation or "",
            "certified": c.certified,
            "certification": c.reason or f"mobility {self.mobility} certified (seed {self.seed})",
            "ee_dof": c.ee_dof if c.ee_dof is not None else "",
        }

    def graph(self, ground: int | None = None) -> nx.Graph:
        """The tagged loop graph (links = nodes, joints = edges) with :meth:`graph_attrs`."""
        attrs = self.graph_attrs()
        if ground is not None:
            attrs["ground_link"] = self.check_ground(ground)
        return loop_graph(self.loop.with_ground(ground), attrs)

    def ground_choice(self, ground: int) -> GroundChoice | None:
        """The certified ground choice of that link (up to the loop's symmetries), if any."""
        by = {g.ground: g for g in self.certification.ground_choices}
        if ground in by:
            return by[ground]
        for s in self.loop.symmetries():
            if self.ee_link is not None and s[self.ee_link] == self.ee_link and s[ground] in by:
                return by[s[ground]]
        return None

    def default_ground(self) -> int | None:
        """The certified ground choice with the largest ee DoF (the lowest link on ties)."""
        grounds = self.certification.ground_choices
        if not grounds:
            return None
        best = max(g.ee_dof for g in grounds)
        return min(g.ground for g in grounds if g.ee_dof == best)

    def check_ground(self, ground: int) -> int:
        """``ground`` if it is a link of the loop other than the ee link, else a DomainError."""
        n, ee = self.n, self.ee_link
        if not 1 <= ground <= n:
            raise ParameterError("ground", ground, f"{self.id} has links 1..{n}")
        if ground == ee:
            raise ParameterError(
                "ground", ground, f"link {ee} is the end effector of {self.id}; choose another link of 1..{n}"
            )
        return ground

    def pick_ground(self, ground: int | None) -> int | None:
        """``ground`` checked (:meth:`check_ground`), or the default ground choice when None."""
        return self.check_ground(ground) if ground is not None else self.default_ground()

    def legs(self, ground: int) -> tuple[tuple[int, ...], tuple[int, ...]] | None:
        """The joints of the two legs from the ee link to the ground link (None without ee)."""
        return None if self.ee_link is None else loop_legs(self.n, self.ee_link, ground)

    def actuation(self, ground: int, motors: Sequence[int] | None = None) -> Actuation:
        """The motors driving the loop grounded at ``ground`` and what the certified motion says
        about them: the recommended set (:mod:`overcon_cli.design.actuation`), or ``motors``
        (in their order, ``motor1`` first) when they are an admissible set.

        Raises
        ------
        NotConstructible
            For a loop without certified geometry.
        DomainError
            For ``motors`` that are not M distinct joints of the loop, or not admissible.
        """
        self.geometry()  # certified geometry, else NotConstructible
        listed = next((g for g in self.certification.ground_choices if g.ground == ground), None)
        if motors is None and listed is not None and listed.actuation is not None:
            return listed.actuation  # as certified (and cached)
        an = self.actuation_analysis
        if motors is None:
            return an.recommend(ground)
        self.check_motors(motors)
        if an.find(motors) is None:
            raise ParameterError(
                "motors",
                ",".join(map(str, motors)),
                f"not an admissible actuation set of {self.id}: "
                f"holding them leaves the passive screw matrix of rank {an.passive_rank(motors)} "
                f"< {self.n - self.mobility} at the witness, so the loop still moves "
                f"({len(an.sets)} sets of {self.mobility} joints are admissible)",
            )
        return an.actuation(motors, ground)

    @cached_property
    def actuation_analysis(self) -> ActuationAnalysis:
        """Every admissible actuation set along the certified paths: the certification's own, or
        (for a certification read from the cache, which keeps only its records) the same
        certification run again -- it is seeded, so it gives the same witness and paths."""
        if self.certification.actuation is not None:
            return self.certification.actuation
        again = certify_loop(
            self.id,
            self.loop,
            self.mobility,
            self.seed,
            self.certification.trials,
            structure=self.kind == "group",
        )
        if again.actuation is None or again.witness != self.certification.witness:
            raise NotConstructible(f"{self.id}: the certification does not reproduce its witness")
        return again.actuation

    def check_motors(self, motors: Sequence[int]) -> None:
        """A DomainError unless ``motors`` are M distinct joints of the loop."""
        text = ",".join(map(str, motors))
        if len(set(motors)) != len(motors) or any(not 1 <= j <= self.n for j in motors):
            raise ParameterError("motors", text, f"must be distinct joints of 1..{self.n}")
        if len(motors) != self.mobility:
            raise ParameterError(
                "motors",
                text,
                f"{self.id} has mobility {self.mobility}, "
                f"so it takes {self.mobility} motors, not {len(motors)}",
            )

    def motors(self, ground: int, motors: Sequence[int] | None = None) -> tuple[int, ...]:
        """The motor joints for ``ground`` (:meth:`actuation`), ``motor1`` first."""
        return self.actuation(ground, motors).motors

    def strokes(self, motors: Sequence[int], reach: float = REACH_RAD) -> tuple[tuple[Stroke, Stroke], ...]:
        """Per motor, how far it turns each way from the witness (up to ``reach``) with the
        other motors held (:func:`~overcon_cli.kinematics.strokes.stroke`)."""
        pts, dirs = self.geometry()
        rank = self.n - self.mobility
        return tuple(
            (
                stroke(pts, dirs, m, [j for j in motors if j != m], -reach, rank),
                stroke(pts, dirs, m, [j for j in motors if j != m], reach, rank),
            )
            for m in motors
        )

    def geometry(self) -> tuple[Array, Array]:
        """Points and unit directions of the certified witness axes.

        Raises
        ------
        NotConstructible
            When the loop is not certified (no relation builds it, or it does not move so).
        """
        c = self.certification
        if self.mobility < 1:
            raise NotConstructible(
                f"{self.id}: a structural group has mobility 0 and does not move; "
                "export its graph (--to graphml|gml|json|dot) or one of its bondings"
            )
        if not c.certified or not c.witness:
            raise NotConstructible(f"{self.id}: no certified geometry ({one_line(c.reason, 200)})")
        return from_witness(c.witness)

    def motor_ranges(self, motors: Sequence[int]) -> tuple[tuple[float, float], ...]:
        """Per motor, the range (rad) it is driven through from the witness with the others held
        (:func:`~overcon_cli.design.actuation.motor_ranges` of :meth:`strokes`)."""
        return motor_ranges(self.strokes(motors))

    def drive_ground(self, ground: int | None) -> int:
        """The ground a model of the loop uses: ``ground``, else the default, else link n."""
        return ground if ground is not None else self.default_ground() or self.n

    def configurations(
        self, frames: int, ground: int | None = None, motors: Sequence[int] | None = None
    ) -> list[Array]:
        """Closed joint angles (from the witness) for ``frames`` frames: ``motor1`` turned out to
        the end of its range, back through the witness to the other end and back, the other
        motors held (:meth:`strokes`).

        Raises
        ------
        DomainError
            When ``motor1`` cannot move the loop from the witness.
        """
        chosen = self.motors(self.drive_ground(ground), motors)
        pts, dirs = self.geometry()
        rank = self.n - self.mobility
        out = list(stroke(pts, dirs, chosen[0], chosen[1:], REACH_RAD, rank).path)
        back = list(stroke(pts, dirs, chosen[0], chosen[1:], -REACH_RAD, rank).path)
        path = out + out[-2::-1] + back[1:] + back[-2::-1]
        if len(out) + len(back) < 3:
            raise DomainError(f"{self.id}: motor {chosen[0]} cannot move the loop from the witness")
        k = max(2, frames)
        return [np.asarray(path[round(i * (len(path) - 1) / k)], dtype=float) for i in range(k)]

    def frames(
        self, frames: int, ground: int | None = None, motors: Sequence[int] | None = None
    ) -> list[tuple[Array, Array]]:
        """The axes (points, directions) at :meth:`configurations`, in the ground link's frame."""
        pts, dirs = self.geometry()
        g = self.drive_ground(ground)
        return [axes_at(pts, dirs, th, g) for th in self.configurations(frames, g, motors)]


# ----------------------------------------------------------------------------- RRRS


@dataclass(frozen=True)
class RRRSSubject:
    """An RRRS linkage of a params file with its closure and a walk along its motion."""

    id: str
    file: str
    params: RRRSParams
    closure: Closure
    walk: Array = field(repr=False)  # (k, 3): alpha13, alpha35, alpha57 (rad) along the motion
    start: int  # index into walk of the configuration exported
    periodic: bool  # the walk is a full turn of alpha13
    families: tuple[str, ...] = ()

    @property
    def moving(self) -> bool:
        """Whether the linkage closes on an interval of alpha13."""
        return len(self.walk) > 1

    @staticmethod
    def pick_ground(ground: int | None) -> None:
        """None (an RRRS linkage is always grounded at link 4), or a DomainError for another link."""
        if ground not in (None, 4):
            raise ParameterError("ground", ground, "an RRRS linkage is grounded at link 4 (ball to hinge 1)")

    def configuration(self) -> tuple[float, float, float]:
        """The closed configuration exported (alpha13, alpha35, alpha57 in rad)."""
        a = self.walk[self.start]
        return float(a[0]), float(a[1]), float(a[2])

    def geometry(self) -> tuple[Array, Array, Array]:
        """Hinge points, hinge directions and ball centre at :meth:`configuration`."""
        return hinge_axes(self.params, *self.configuration())

    def residual(self) -> float:
        """Closure residual of Eq. (8) at :meth:`configuration`, relative to the link scale."""
        a = self.configuration()
        return float(closure_residual(self.params, *(np.array([x]) for x in a))[0])

    def frames(self, frames: int) -> list[tuple[Array, Array, Array]]:
        """``frames`` configurations along the motion (a full turn, or there and back).

        Raises
        ------
        DomainError
            For a linkage that closes only at isolated inputs (nothing moves).
        """
        if not self.moving:
            raise DomainError(
                f"{self.file}: {self.closure.verdict}: {one_line(self.closure.reason, 160)}; nothing moves"
            )
        k = len(self.walk)
        frames = max(2, frames)
        if self.periodic:
            idx = [(self.start + round(i * k / frames)) % k for i in range(frames)]
        else:
            idx = there_and_back(frames, k)
        return [hinge_axes(self.params, *map(float, self.walk[i])) for i in idx]

    def graph(self) -> nx.Graph:
        """The tagged graph of the linkage with its parameters and verdict as graph attributes."""
        c = self.closure
        attrs: dict[str, Any] = {
            "kind": "RRRS",
            "file": self.file,
            "verdict": c.verdict,
            "mobility": 1 if c.verdict == "mobile" else 0,
            "reason": c.reason,
            "families": list(self.families),
            "motion_deg": [f"{lo:g}..{hi:g}" for lo, hi in c.motion],
        }
        attrs.update({k: v for k, v in self.params.to_mapping("deg").items() if k not in ("name", "angles")})
        return rrrs_graph(self.id, attrs)


def _rrrs_subject(catalog: Catalog, target: str) -> RRRSSubject:
    from overcon_cli.data.params import load_params
    from overcon_cli.design.rrrs_check import member_of

    p = load_params(target)
    c = solve(p, samples=RRRS_SAMPLES)
    try:
        path, start, periodic = walk(c)
    except DomainError as exc:
        raise DomainError(f"{one_line(target, 160)}: {exc}") from None
    fams = member_of(catalog, p) if c.verdict == "mobile" else ()
    return RRRSSubject(p.name or Path(target).stem, target, p, c, path, start, periodic, tuple(fams))


# ----------------------------------------------------------------------------- resolve

Subject = LoopSubject | RRRSSubject


def resolve(catalog: Catalog, target: str, seed: int = 0) -> Subject:
    """What ``target`` names: an RRRS params file, or the id of a bonding, group or example.

    Raises
    ------
    InputError
        For an unreadable or malformed params file.
    DomainError
        For an id that names nothing exportable (with the closest ids), or an RRRS linkage that
        cannot be assembled.
    """
    if is_params_file(target):
        return _rrrs_subject(catalog, target)
    try:
        job = select_jobs(catalog, [target])[0]
    except DomainError:
        found = find(catalog, target)  # raises with the closest ids when nothing matches
        raise DomainError(
            f"{one_line(target, 60)!r} is a {found.kind.replace('_', ' ')} entry, not a bonding, "
            "structural group (sg-N) or example (ex-9.N)"
        ) from None
    style_u, style_a = catalog.style("unicode"), catalog.style("ascii")
    if job.bonding is not None:
        b = job.bonding
        cert = certify_bonding(b, seed)
        relation = b.relation.id if b.relation is not None else None
    else:
        cert = job.run(seed, 1)
        relation = job.loop.junction if cert.relation else None
    return LoopSubject(
        job.id,
        job.kind,
        job.cls,
        job.loop,
        job.expected,
        cert,
        loop_notation(job.loop, style_u),
        loop_notation(job.loop, style_a),
        tuple(loop_conditions(job.loop, "dh", style_u)),
        tuple(loop_conditions(job.loop, "paper", style_a)),
        relation,
        seed,
    )
