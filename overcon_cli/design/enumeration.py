"""Enumeration of the candidate bondings (Section 8, Tables 7-8) by the project's rule.

The rule (README "Enumeration rule"; its numbers come from the catalog's ``bonding_rule``):

1. A bonding of mobility M bonds an end-effector chain with M joints (Table 6; M = Me - lambda,
   Eq. 33) into a structural group (Table 5). Each chain joint takes the axis condition of one of
   the group's two blocks; the loop of n = M + 5 joints keeps exactly two contiguous blocks.
2. Every block holds ``min_block`` to ``max_block`` joints (3 to 6: a block of 2 is locked, one
   of more than 6 has a self-motion).
3. The end-effector link joins two joints of the block grown from the group's 3-joint block.
4. The two blocks are joined by one of the group's between-block relations
   (``relations.yaml``); a candidate no relation can build keeps ``relation = None``.
5. Candidates whose loops (kinds, ee link, relation) have the same canonical form are the same
   bonding, whichever groups they came from.

Which candidates really move is decided by :mod:`overcon_cli.design.certified`.

>>> from overcon_cli.data.catalog import load_catalog
>>> res = enumerate_bondings(load_catalog(), mobilities=[2], classes=["angular"])
>>> len(res.bondings)
12
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

from overcon_cli.design.supported import check_relations
from overcon_cli.kinematics.relations import applies
from overcon_cli.model import mobility
from overcon_cli.model.conditions import loop_conditions
from overcon_cli.model.errors import DomainError
from overcon_cli.model.loop import Block, Loop
from overcon_cli.model.notation import loop_notation

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog, EndEffectorChain, Relation, StructuralGroup
    from overcon_cli.model.notation import Style
    from overcon_cli.model.types import ConditionClass, Convention, StyleName

__all__ = ["NO_RELATION", "Bonding", "Enumeration", "enumerate_bondings"]

REJECT_SIZE = "block size outside the rule's range"
REJECT_DUPLICATE = "duplicate (same canonical loop)"
NO_RELATION = "printed"  # the junction tag of a candidate no relation covers


@dataclass(frozen=True)
class Bonding:
    """One candidate architecture: a structural group with an end-effector chain bonded in.

    The loop (with its relation as junction) is the identity; ``groups`` lists every group whose
    rule gives it, the first being the one its id names.

    Parameters
    ----------
    groups : tuple of StructuralGroup
        The structural groups (Table 5) that give the loop.
    chain : EndEffectorChain
        The end-effector chain bonded in (Table 6).
    loop : Loop
        The loop of n = M + 5 joints, its relation as junction.
    mobility : int
        The mobility M.
    table : int
        The paper's table of its class (7: angular, 8: linear-angular).
    relation : Relation or None
        The between-block relation (None when none builds the loop).
    styles : dict of str to Style
        Notation styles by name (``ascii``, ``unicode``).
    """

    groups: tuple[StructuralGroup, ...]
    chain: EndEffectorChain
    loop: Loop
    mobility: int
    table: int
    relation: Relation | None
    styles: Mapping[StyleName, Style] = field(repr=False, compare=False, hash=False)

    def __repr__(self) -> str:
        rel = self.relation.id if self.relation is not None else None
        return f"Bonding({self.id!r}, mobility={self.mobility}, table={self.table}, relation={rel!r})"

    @property
    def group(self) -> StructuralGroup:
        """The group the id names (the lowest-numbered one)."""
        return self.groups[0]

    @property
    def id(self) -> str:
        """``sg<group>-M<m>-<kind><size><kind><size>-e<ee link>[-<relation tag>]``."""
        blocks = "".join(f"{b.kind}{b.size}" for b in self.loop.blocks)
        tag = f"-{self.relation.tag}" if self.relation is not None and self.relation.tag else ""
        return f"sg{self.group.number}-M{self.mobility}-{blocks}-e{self.loop.ee_link}{tag}"

    @property
    def n(self) -> int:
        """Number of joints of the loop."""
        return self.loop.n

    @property
    def blocks(self) -> tuple[Block, ...]:
        """The loop's blocks."""
        return self.loop.blocks

    @property
    def ee_link(self) -> tuple[int, int]:
        """The two joints the end-effector link joins."""
        k = self.loop.ee_link or 0
        return (k, k % self.n + 1)

    def notation(self, style: StyleName = "unicode") -> str:
        """The paper-style notation of the loop.

        Parameters
        ----------
        style : str
            Name of a catalog style (``ascii`` or ``unicode``).

        Returns
        -------
        str
            The structural-bonding notation, the end-effector link marked.

        Examples
        --------
        >>> from overcon_cli.data.catalog import load_catalog
        >>> enumerate_bondings(load_catalog(), [2], ["angular"]).bondings[0].notation("ascii")
        '[$*$$]-[$$$$]'
        """
        return loop_notation(self.loop, self.styles[style])

    def conditions(self, style: StyleName = "unicode", convention: Convention = "dh") -> tuple[str, ...]:
        """Joint-numbered axis conditions (``dh``: sufficient DH; ``paper``: the paper's form).

        Parameters
        ----------
        style : str
            Name of a catalog style (``ascii`` or ``unicode``).
        convention : str
            ``dh`` or ``paper``.

        Returns
        -------
        tuple of str
            The conditions (see :func:`~overcon_cli.model.conditions.loop_conditions`).

        Raises
        ------
        DomainError
            For an unknown ``convention``.

        Examples
        --------
        >>> from overcon_cli.data.catalog import load_catalog
        >>> enumerate_bondings(load_catalog(), [2], ["angular"]).bondings[0].conditions("ascii")[-1]
        'alpha71 = alpha34'
        """
        return tuple(loop_conditions(self.loop, convention, self.styles[style]))

    def to_record(self) -> dict[str, Any]:
        """Plain-data form (the JSON schema of ``enumerate``).

        Returns
        -------
        dict
            Id, table, column, class, groups, chain, mobility, blocks, ee link, relation, the
            notation in both styles and the conditions (DH in both styles, and the paper's form).
        """
        rel = self.relation
        return {
            "id": self.id,
            "table": self.table,
            "column": self.group.column,
            "class": self.group.cls,
            "group": self.group.id,
            "group_number": self.group.number,
            "group_name": self.group.name,
            "groups": [g.id for g in self.groups],
            "ee_chain": self.chain.id,
            "mobility": self.mobility,
            "joints": self.n,
            "blocks": [{"kind": b.kind, "joints": list(b.joints)} for b in self.blocks],
            "ee_link": list(self.ee_link),
            "relation": rel.id if rel is not None else None,
            "relation_text": rel.sentence if rel is not None else None,
            "notation": self.notation("ascii"),
            "notation_unicode": self.notation("unicode"),
            "conditions": list(self.conditions("unicode", "dh")),
            "conditions_ascii": list(self.conditions("ascii", "dh")),
            "conditions_paper": list(self.conditions("ascii", "paper")),
        }


@dataclass(frozen=True)
class Enumeration:
    """The candidate bondings of the rule and its statistics.

    Parameters
    ----------
    bondings : tuple of Bonding
        The distinct candidates.
    mobilities : tuple of int
        The mobilities listed.
    candidates : int
        Candidates generated before any rejection.
    rejected : dict of str to int
        Rejected candidates by reason (block size, duplicate).
    catalog_digest : str
        :attr:`~overcon_cli.data.records.Catalog.digest` of the catalog enumerated.
    """

    bondings: tuple[Bonding, ...] = field(repr=False)
    mobilities: tuple[int, ...]
    candidates: int
    rejected: dict[str, int]
    catalog_digest: str = ""

    @property
    def total(self) -> int:
        """Number of distinct candidate bondings."""
        return len(self.bondings)

    def to_record(self) -> dict[str, Any]:
        """Plain-data form: the statistics and every candidate's record.

        Returns
        -------
        dict
            ``total``, ``mobilities``, ``candidates``, ``rejected``, ``catalog`` (its digest)
            and ``bondings`` (:meth:`Bonding.to_record` of each).
        """
        return {
            "total": self.total,
            "mobilities": list(self.mobilities),
            "candidates": self.candidates,
            "rejected": dict(self.rejected),
            "catalog": self.catalog_digest,
            "bondings": [b.to_record() for b in self.bondings],
        }

    def __repr__(self) -> str:
        return (
            f"Enumeration(total={self.total}, mobilities={self.mobilities}, candidates={self.candidates},"
            f" rejected={self.rejected})"
        )


def _splits(group: StructuralGroup, m: int, lo: int, hi: int) -> Iterator[tuple[int, int, bool]]:
    """Sizes (a, b) of the grown 3-block and 2-block for each split of m chain joints, and
    whether the block-size rule admits them."""
    a0, b0 = group.three_block.size, group.two_block.size
    for x in range(m + 1):  # x chain joints join the 3-block, m - x the 2-block
        a, b = a0 + x, b0 + m - x
        yield a, b, lo <= a <= hi and lo <= b <= hi


def _candidates(group: StructuralGroup, loop: Loop) -> list[Loop]:
    """The loop under each of the group's relations that builds it, or the bare candidate."""
    out = [replace(loop, junction=r) for r in group.relations if applies(r, loop)]
    return out or [replace(loop, junction=NO_RELATION)]


def enumerate_bondings(
    catalog: Catalog, mobilities: Sequence[int] | None = None, classes: Sequence[ConditionClass] | None = None
) -> Enumeration:
    """Bond every end-effector chain into every structural group by the rule above.

    Parameters
    ----------
    catalog : Catalog
        Source of the groups (Table 5), chains (Table 6), relations and the rule.
    mobilities : sequence of int, optional
        Mobilities M to list (default: every M the chains give, M >= the rule's minimum).
    classes : sequence of str, optional
        ``angular`` and/or ``linear-angular`` (default both).

    Returns
    -------
    Enumeration
        The distinct candidates, sorted by M, table, column, group and id.

    Raises
    ------
    DomainError
        For a mobility no chain gives.
    CatalogError
        For a catalog the code cannot serve (:func:`~overcon_cli.design.supported.check_relations`).
    """
    check_relations(catalog)
    allowed = catalog.mobilities()
    ms = tuple(sorted(set(mobilities if mobilities is not None else allowed)))
    for m in ms:
        if m not in allowed:
            raise DomainError(f"no parallel manipulator of mobility M = {m} (M must be in {allowed})")
    classes = tuple(classes) if classes is not None else tuple(catalog.rule.tables)
    lo, hi = catalog.rule.min_block, catalog.rule.max_block
    d = mobility.general_constraint(catalog.rule.lam)
    kept: dict[tuple[str, ...], Bonding] = {}
    rejected: Counter[str] = Counter()
    candidates = 0
    for group in catalog.structural_groups:
        if group.cls not in classes:
            continue
        for m in ms:
            chain = catalog.chain_for(m)
            assert chain is not None  # m is in catalog.mobilities()
            for a, b, ok in _splits(group, m, lo, hi):
                for k in range(1, a):
                    candidates += 1
                    if not ok:
                        rejected[REJECT_SIZE] += 1
                        continue
                    if mobility.mobility(d, catalog.rule.loops, [1] * (a + b)) != m:  # Eq. 28 vs 33
                        raise DomainError(f"Eq. 28 and Eq. 33 disagree for {group.id}, M = {m}")
                    bare = Loop.of((group.three_block.kind, a), (group.two_block.kind, b), ee_link=k)
                    for loop in _candidates(group, bare):
                        key = loop.canonical_form()
                        if key in kept:
                            rejected[REJECT_DUPLICATE] += 1
                            old = kept[key]
                            if group not in old.groups:
                                kept[key] = replace(old, groups=(*old.groups, group))
                            continue
                        rel = catalog.relation(loop.junction) if loop.junction != NO_RELATION else None
                        table = catalog.rule.tables[group.cls]
                        kept[key] = Bonding((group,), chain, loop, m, table, rel, dict(catalog.styles))
    bondings = sorted(
        kept.values(), key=lambda x: (x.mobility, x.table, x.group.column, x.group.number, x.id)
    )
    return Enumeration(tuple(bondings), ms, candidates, dict(rejected), catalog.digest)
