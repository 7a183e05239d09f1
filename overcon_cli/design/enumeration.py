"""Enumeration of structural bondings (Section 8, Tables 7-8) by the project's rule.

The rule (README "Enumeration rule"; its numbers come from the catalog's ``bonding_rule``):

1. A bonding of mobility M bonds an end-effector chain with M joints (Table 6; M = Me - lambda,
   Eq. 33) into a structural group (Table 5). Each chain joint takes the axis condition of one of
   the group's two blocks; the loop of n = M + 5 joints keeps exactly two contiguous blocks.
2. Every block holds ``min_block`` to ``max_block`` joints (3 to 6: a block of 2 is locked, one
   of more than 6 has a self-motion).
3. The end-effector link joins two joints of the block grown from the group's 3-joint block.
4. Bondings whose loops have the same canonical form (rotation, reflection, exchange of blocks of
   the same kind) are the same.

>>> from overcon_cli.data.catalog import load_catalog
>>> res = enumerate_bondings(load_catalog(), mobilities=[2], classes=["angular"])
>>> len(res.bondings), res.counts[2]["a"]
(12, 3)
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from overcon_cli.model import mobility
from overcon_cli.model.errors import DomainError
from overcon_cli.model.loop import Block, Loop

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog, EndEffectorChain, StructuralGroup
    from overcon_cli.model.notation import Style

__all__ = ["Bonding", "Enumeration", "column_key", "enumerate_bondings", "select"]

REJECT_SIZE = "block size outside the rule's range"
REJECT_DUPLICATE = "duplicate (same canonical loop)"


@dataclass(frozen=True)
class Bonding:
    """One manipulator architecture: a structural group with an end-effector chain bonded in.

    The loop is the identity; everything else is derived from it, the group and the chain.
    """

    group: StructuralGroup
    chain: EndEffectorChain
    loop: Loop
    mobility: int
    table: int
    styles: dict[str, Style] = field(repr=False, compare=False, hash=False)

    @property
    def id(self) -> str:
        """``sg<group>-M<m>-<kind><size><kind><size>-e<ee link>``."""
        blocks = "".join(f"{b.kind}{b.size}" for b in self.loop.blocks)
        return f"sg{self.group.number}-M{self.mobility}-{blocks}-e{self.loop.ee_link}"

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

    def notation(self, style: str = "unicode") -> str:
        """The paper-style notation of the loop."""
        return self.loop.notation(self.styles[style])

    def conditions(self, style: str = "unicode", convention: str = "paper") -> tuple[str, ...]:
        """Joint-numbered axis conditions."""
        return self.loop.conditions(self.styles[style], convention)

    def to_record(self) -> dict[str, Any]:
        """Plain-data form (the JSON schema of ``enumerate``)."""
        return {
            "id": self.id,
            "table": self.table,
            "column": self.group.column,
            "class": self.group.cls,
            "group": self.group.id,
            "group_number": self.group.number,
            "group_name": self.group.name,
            "ee_chain": self.chain.id,
            "mobility": self.mobility,
            "joints": self.n,
            "blocks": [{"kind": b.kind, "joints": list(b.joints)} for b in self.blocks],
            "ee_link": list(self.ee_link),
            "notation": self.notation("ascii"),
            "notation_unicode": self.notation("unicode"),
            "conditions": list(self.conditions("unicode")),
            "conditions_ascii": list(self.conditions("ascii")),
        }


@dataclass(frozen=True)
class Enumeration:
    """Result of :func:`enumerate_bondings`: bondings, counts per M and column, rule statistics."""

    bondings: tuple[Bonding, ...]
    counts: dict[int, dict[str, int]]
    candidates: int
    rejected: dict[str, int]

    @property
    def total(self) -> int:
        """Number of distinct bondings."""
        return len(self.bondings)

    def to_record(self) -> dict[str, Any]:
        """Plain-data form (the JSON schema of ``enumerate``)."""
        return {
            "bondings": [b.to_record() for b in self.bondings],
            "counts": {str(m): row for m, row in self.counts.items()},
            "total": self.total,
            "rule": {"candidates": self.candidates, "rejected": self.rejected},
        }


def _splits(group: StructuralGroup, m: int, lo: int, hi: int) -> Iterator[tuple[int, int, bool]]:
    """Sizes (a, b) of the grown 3-block and 2-block for each split of m chain joints, and
    whether the block-size rule admits them."""
    a0, b0 = group.three_block.size, group.two_block.size
    for x in range(m + 1):  # x chain joints join the 3-block, m - x the 2-block
        a, b = a0 + x, b0 + m - x
        yield a, b, lo <= a <= hi and lo <= b <= hi


def _bonding(
    catalog: Catalog, group: StructuralGroup, m: int, chain: EndEffectorChain, a: int, b: int, k: int
) -> Bonding:
    lam = catalog.rule.lam
    n = a + b
    if mobility.mobility(mobility.general_constraint(lam), catalog.rule.loops, [1] * n) != m:
        raise DomainError(f"Eq. 28 and Eq. 33 disagree for {group.id}, M = {m}")
    A, B = group.three_block.kind, group.two_block.kind
    junction = f"group:{group.id}" if group.junction == "group" else group.junction
    loop = Loop.of((A, a), (B, b), ee_link=k, junction=junction)
    table = catalog.rule.tables[group.cls]
    return Bonding(group, chain, loop, m, table, dict(catalog.styles))


def enumerate_bondings(
    catalog: Catalog, mobilities: Sequence[int] | None = None, classes: Sequence[str] | None = None
) -> Enumeration:
    """Bond every end-effector chain into every structural group by the rule above.

    Parameters
    ----------
    catalog : Catalog
        Source of the structural groups (Table 5), end-effector chains (Table 6) and the rule.
    mobilities : sequence of int, optional
        Mobilities M to list (default: every M the chains give, M >= the rule's minimum).
    classes : sequence of str, optional
        ``angular`` and/or ``linear-angular`` (default both).

    Returns
    -------
    Enumeration
        The distinct bondings, sorted by M, table, column, group and id.

    Raises
    ------
    DomainError
        For a mobility no chain gives.
    """
    allowed = catalog.mobilities()
    ms = sorted(set(mobilities if mobilities is not None else allowed))
    for m in ms:
        if m not in allowed:
            raise DomainError(f"no parallel manipulator of mobility M = {m} (M must be in {allowed})")
    classes = tuple(classes) if classes is not None else tuple(catalog.rule.tables)
    lo, hi = catalog.rule.min_block, catalog.rule.max_block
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
                    cand = _bonding(catalog, group, m, chain, a, b, k)
                    key = (str(cand.table), *cand.loop.canonical_form())
                    if key in kept:
                        rejected[REJECT_DUPLICATE] += 1
                        continue
                    kept[key] = cand
    bondings = sorted(
        kept.values(), key=lambda x: (x.mobility, x.table, x.group.column, x.group.number, x.id)
    )
    return Enumeration(tuple(bondings), _counts(bondings, ms), candidates, dict(rejected))


def _counts(bondings: Sequence[Bonding], ms: Sequence[int]) -> dict[int, dict[str, int]]:
    mixed = len({b.table for b in bondings}) > 1
    counts: dict[int, dict[str, int]] = {}
    for m in ms:
        row = Counter(column_key(b, mixed) for b in bondings if b.mobility == m)
        counts[m] = dict(sorted(row.items())) | {"total": sum(row.values())}
    return counts


def select(
    res: Enumeration, group: int | None = None, column: str | None = None, pattern: str | None = None
) -> Enumeration:
    """The bondings of ``res`` of one group number, one column, and/or ids matching a glob.

    >>> from overcon_cli.data.catalog import load_catalog
    >>> res = enumerate_bondings(load_catalog(), classes=["angular"])
    >>> select(res, group=4, pattern="*-M2-*").total
    3
    """
    from fnmatch import fnmatchcase

    keep = tuple(
        b
        for b in res.bondings
        if (group is None or b.group.number == group)
        and (column is None or b.group.column == column)
        and (pattern is None or fnmatchcase(b.id, pattern))
    )
    return Enumeration(keep, _counts(keep, list(res.counts)), res.candidates, res.rejected)


def column_key(b: Bonding, mixed: bool) -> str:
    """Column label of counts: the letter, prefixed by the table number when both are listed."""
    return f"{b.table}{b.group.column}" if mixed else b.group.column
