"""One candidate bonding with its certification, and a selection of them (what the API hands out).

A :class:`CertifiedBonding` joins the bonding of the enumeration (its loop, groups, notation and
conditions) with what the numerics say about it (certified or why not, the end-effector DoF,
the witness geometry); a :class:`Selection` is an ordered tuple of them with a table view.

>>> import overcon_cli as oc
>>> b = oc.catalogue()["sg4-M2-P3P4-e1"]
>>> b
CertifiedBonding('sg4-M2-P3P4-e1', certified=True, mobility=2, ee_dof=2)
>>> b.conditions[-1], b.graph().number_of_edges() == b.n
('α71 = α34', True)
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, TypeVar, overload

from overcon_cli.model.errors import one_line
from overcon_cli.model.html import html_table

if TYPE_CHECKING:
    import networkx as nx

    from overcon_cli.design.certification import Certification, GroundChoice
    from overcon_cli.design.enumeration import Bonding
    from overcon_cli.design.subjects import LoopSubject
    from overcon_cli.model.types import ConditionClass, Convention, StyleName

__all__ = ["CertifiedBonding", "Selection", "lookup"]

T = TypeVar("T")


@dataclass(frozen=True)
class CertifiedBonding:
    """A candidate bonding and its certification.

    Parameters
    ----------
    bonding : Bonding
        The candidate of the enumeration (Section 8).
    certification : Certification
        What the numerics say about it.

    Notes
    -----
    ``mobility`` is M = n - 5 of Eq. (33) (the loop of n joints has general constraint one);
    ``certified`` means the witness geometry moves with M degrees of freedom along at least
    1 rad with no locked joint; ``ee_dof`` is the largest DoF of the end effector over the
    ground links (Eq. 34 bounds it by M).
    """

    bonding: Bonding = field(repr=False)
    certification: Certification = field(repr=False)

    def __repr__(self) -> str:
        return (
            f"CertifiedBonding({self.id!r}, certified={self.certified}, mobility={self.mobility},"
            f" ee_dof={self.ee_dof})"
        )

    @property
    def id(self) -> str:
        """The bonding's id (``sg<group>-M<m>-<blocks>-e<ee link>[-<tag>]``)."""
        return self.bonding.id

    @property
    def mobility(self) -> int:
        """The mobility M (Eq. 33)."""
        return self.bonding.mobility

    @property
    def n(self) -> int:
        """Number of joints of the loop."""
        return self.bonding.n

    @property
    def cls(self) -> ConditionClass:
        """``angular`` or ``linear-angular`` (the class of its group's conditions)."""
        return self.bonding.group.cls

    @property
    def certified(self) -> bool:
        """Whether the numerics certify mobility M."""
        return self.certification.certified

    @property
    def reason(self) -> str:
        """Why it is not certified (empty when it is)."""
        return self.certification.reason

    @property
    def ee_dof(self) -> int | None:
        """The largest end-effector DoF over the ground links (None when not certified)."""
        return self.certification.ee_dof

    @property
    def ground_choices(self) -> tuple[GroundChoice, ...]:
        """One per ground link up to the loop's symmetries: legs, self-motions, ee DoF."""
        return self.certification.ground_choices

    @property
    def witness(self) -> Mapping[str, Any]:
        """The witness geometry (joint axes) the certificate was computed on."""
        return self.certification.witness

    @property
    def relation(self) -> str | None:
        """Id of the between-block relation the loop was built under (None: none builds it)."""
        return self.bonding.relation.id if self.bonding.relation is not None else None

    @property
    def notation(self) -> str:
        """The paper-style notation (Unicode)."""
        return self.bonding.notation("unicode")

    @property
    def conditions(self) -> tuple[str, ...]:
        """The joint-numbered DH conditions (Unicode); see :meth:`conditions_in`."""
        return self.bonding.conditions("unicode", "dh")

    def conditions_in(self, style: StyleName = "ascii", convention: Convention = "paper") -> tuple[str, ...]:
        """The conditions in another style or convention (``paper``: the form of Table 5)."""
        return self.bonding.conditions(style, convention)

    def subject(self) -> LoopSubject:
        """What ``export``, ``draw`` and ``animate`` take (no certification is redone)."""
        from overcon_cli.design.subjects import LoopSubject

        b, c = self.bonding, self.certification
        return LoopSubject(
            self.id,
            "bonding",
            self.cls,
            b.loop,
            self.mobility,
            c,
            b.notation("unicode"),
            b.notation("ascii"),
            b.conditions("unicode", "dh"),
            b.conditions("ascii", "paper"),
            self.relation,
            c.seed,
        )

    def graph(self, ground: int | None = None) -> nx.Graph:
        """The tagged loop graph (links are nodes, joints edges), with the bonding's attributes.

        Parameters
        ----------
        ground : int, optional
            A ground link to tag (its node gets ``role="ground"``).

        Returns
        -------
        networkx.Graph
            The graph ``export`` writes (:func:`overcon_cli.export` with a graph format).
        """
        return self.subject().graph(ground)

    def to_record(self) -> dict[str, Any]:
        """Plain-data form: the ``enumerate`` item with its ground choices and witness.

        Returns
        -------
        dict
            :meth:`~overcon_cli.design.enumeration.Bonding.to_record` plus ``certified``,
            ``reason``, ``ee_dof``, ``path_rad``, ``ground_choices`` and ``witness``.
        """
        c = self.certification
        return {
            **self.bonding.to_record(),
            "certified": c.certified,
            "reason": c.reason or None,
            "ee_dof": c.ee_dof,
            "path_rad": c.certificate.get("path_rad"),
            "ground_choices": [g.to_record() for g in c.ground_choices],
            "witness": dict(c.witness),
        }

    def _repr_html_(self) -> str:
        rows: list[list[object]] = [
            ["id", self.id],
            ["notation", self.notation],
            ["class", self.cls],
            ["mobility M", self.mobility],
            ["certified", "yes" if self.certified else f"no: {self.reason}"],
            ["ee DoF", self.ee_dof],
            ["relation", self.relation],
            ["conditions (DH)", "; ".join(self.conditions)],
        ]
        rows += [[f"ground {g.ground}", g.describe()] for g in self.ground_choices]
        return html_table(rows)


@dataclass(frozen=True)
class Selection:
    """Certified bondings in enumeration order, as a tuple with a table view.

    Index by position or by id; ``len`` and iteration as for a tuple.
    """

    items: tuple[CertifiedBonding, ...] = field(repr=False)

    def __repr__(self) -> str:
        ids = ", ".join(b.id for b in self.items[:3])
        more = f", ... ({len(self.items)} in all)" if len(self.items) > 3 else ""
        return f"Selection([{ids}{more}])"

    def __len__(self) -> int:
        return len(self.items)

    def __iter__(self) -> Iterator[CertifiedBonding]:
        return iter(self.items)

    @overload
    def __getitem__(self, key: int) -> CertifiedBonding: ...
    @overload
    def __getitem__(self, key: str) -> CertifiedBonding: ...
    def __getitem__(self, key: int | str) -> CertifiedBonding:
        if isinstance(key, str):
            return lookup({b.id: b for b in self.items}, key)
        return self.items[key]

    @property
    def ids(self) -> tuple[str, ...]:
        """The ids, in order."""
        return tuple(b.id for b in self.items)

    def to_record(self) -> list[dict[str, Any]]:
        """Plain-data form: :meth:`CertifiedBonding.to_record` of each.

        Returns
        -------
        list of dict
            One record per bonding, in order.
        """
        return [b.to_record() for b in self.items]

    def _repr_html_(self) -> str:
        head = ["id", "notation", "M", "class", "certified", "ee DoF", "conditions (DH)"]
        rows = [
            [b.id, b.notation, b.mobility, b.cls, b.certified, b.ee_dof, "; ".join(b.conditions)]
            for b in self.items
        ]
        return html_table(rows, head, caption=f"{len(self.items)} bonding(s)")


def lookup(by_id: Mapping[str, T], key: str) -> T:
    """``by_id[key]``, or a ``KeyError`` naming up to three close ids.

    Parameters
    ----------
    by_id : mapping
        Bondings (or anything) by id.
    key : str
        The id asked for.

    Returns
    -------
    object
        ``by_id[key]``.

    Raises
    ------
    KeyError
        ``no bonding 'x' (did you mean ...?)``.
    """
    import difflib

    if key in by_id:
        return by_id[key]
    near = difflib.get_close_matches(key, list(by_id), n=3)
    hint = f" (did you mean {', '.join(near)}?)" if near else ""
    raise KeyError(f"no bonding {one_line(key, 60)!r}{hint}")
