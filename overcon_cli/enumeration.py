"""Enumeration of structural bondings of subspace lambda = 5 (Section 8, Tables 7-8).

The rule (documented in README, "Enumeration rule"):

1. A bonding of mobility M bonds an end-effector chain with M joints (Table 6; M = Me - lambda,
   Eq. 33) into a structural group (Table 5). Each chain joint takes the axis condition of one of
   the group's two blocks; the loop of n = M + 5 joints keeps exactly two contiguous blocks.
2. Every block holds 3 to 6 joints (a block of 2 is locked, more than 2 lambda_block = 6 joints
   make redundant motion).
3. The end-effector link joins two joints of the block grown from the group's 3-joint block.
4. Bondings whose tagged loop graphs are isomorphic (rotation, reflection, exchange of blocks of
   the same kind) are the same; networkx decides.

>>> from overcon_cli.catalog import load_catalog
>>> res = enumerate_bondings(load_catalog(), mobilities=[2], classes=["angular"])
>>> len(res.bondings), res.counts[2]["a"]
(12, 3)
"""

from __future__ import annotations

from collections import Counter, defaultdict
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import networkx as nx

from overcon_cli import chain as chainmod
from overcon_cli import mobility
from overcon_cli.catalog import LAMBDA, Block, Catalog, StructuralGroup
from overcon_cli.errors import DomainError
from overcon_cli.notation import loop_conditions, notation

MIN_BLOCK = 3
MAX_BLOCK = 2 * 3  # 2 lambda_block with lambda_block = 3 (a planar or spherical block)
CLASSES = ("angular", "linear-angular")
MIN_MOBILITY = 2  # two legs, one motor each (Section 1)


@dataclass(frozen=True)
class Bonding:
    """One manipulator architecture: a structural group with an end-effector chain bonded in."""

    id: str
    table: int
    column: str
    cls: str
    group: str
    group_number: int
    ee_chain: str
    mobility: int
    blocks: tuple[Block, Block]
    ee_link: tuple[int, int]
    notation: str
    notation_unicode: str
    conditions: tuple[str, ...]
    conditions_ascii: tuple[str, ...]
    junction: str
    graph: nx.Graph = field(repr=False, compare=False, hash=False)

    @property
    def n(self) -> int:
        return self.mobility + 5

    def as_dict(self) -> dict[str, object]:
        return {
            "id": self.id,
            "table": self.table,
            "column": self.column,
            "class": self.cls,
            "group": self.group,
            "group_number": self.group_number,
            "ee_chain": self.ee_chain,
            "mobility": self.mobility,
            "joints": self.n,
            "blocks": [{"kind": b.kind, "joints": list(b.joints)} for b in self.blocks],
            "ee_link": list(self.ee_link),
            "notation": self.notation,
            "notation_unicode": self.notation_unicode,
            "conditions": list(self.conditions),
            "conditions_ascii": list(self.conditions_ascii),
        }


@dataclass(frozen=True)
class Enumeration:
    """Result of :func:`enumerate_bondings`: bondings, counts per M and column, rule statistics."""

    bondings: tuple[Bonding, ...]
    counts: dict[int, dict[str, int]]
    candidates: int
    rejected: dict[str, int]
    duplicates: int

    @property
    def total(self) -> int:
        return len(self.bondings)


def mobilities_of(catalog: Catalog) -> list[int]:
    """Manipulator mobilities the catalog's chains give (Eq. 33 with Me from Eq. 34).

    A parallel manipulator has at least two legs with a motor in each (Section 1), so M >= 2.
    """
    ms = (mobility.manipulator_mobility(c.me, LAMBDA) for c in catalog.end_effector_chains)
    return sorted(m for m in ms if m >= MIN_MOBILITY)


def _candidates(group: StructuralGroup, m: int, rejected: Counter[str]) -> Iterable[tuple[int, int, int]]:
    """Yield (a, b, k): sizes of the grown 3-block and 2-block, ee link after joint k of block a."""
    a0, b0 = len(group.three_block.joints), len(group.two_block.joints)
    for x in range(m + 1):  # x chain joints join the 3-block, m - x the 2-block
        a, b = a0 + x, b0 + m - x
        if not (MIN_BLOCK <= a <= MAX_BLOCK and MIN_BLOCK <= b <= MAX_BLOCK):
            rejected["block size outside 3..6"] += a - 1
            continue
        for k in range(1, a):
            yield a, b, k


def _bonding(group: StructuralGroup, m: int, chain_id: str, a: int, b: int, k: int) -> Bonding:
    n = a + b
    if mobility.mobility(mobility.general_constraint(LAMBDA), 1, [1] * n) != m:  # Eq. 28 vs Eq. 33
        raise DomainError(f"Eq. 28 and Eq. 33 disagree for {group.id}, M = {m}")
    A, B = group.three_block.kind, group.two_block.kind
    blocks = (Block(A, tuple(range(1, a + 1))), Block(B, tuple(range(a + 1, n + 1))))
    junction = chainmod.junction_tag(group)
    graph = chainmod.blocks_graph(blocks, ee_link=k, junction=junction)
    table = 7 if group.cls == "angular" else 8
    return Bonding(
        id=f"sg{group.number}-M{m}-{A}{a}{B}{b}-e{k}",
        table=table,
        column=group.column,
        cls=group.cls,
        group=group.id,
        group_number=group.number,
        ee_chain=chain_id,
        mobility=m,
        blocks=blocks,
        ee_link=(k, k + 1),
        notation=notation(blocks, k, unicode=False),
        notation_unicode=notation(blocks, k, unicode=True),
        conditions=tuple(loop_conditions(blocks, group.junction, unicode=True)),
        conditions_ascii=tuple(loop_conditions(blocks, group.junction, unicode=False)),
        junction=junction,
        graph=graph,
    )


def _invariant(b: Bonding) -> tuple[object, ...]:
    """Dihedral certificate of the tagged loop (its least rotation or reflection).

    Two loops with different certificates are not isomorphic; networkx decides the others.
    """
    g = b.graph
    n = g.graph["n"]
    seq = []
    for link in range(1, n + 1):
        node = g.nodes[link]
        seq.append((node["role"], node["junction"]))
        j = link % n + 1
        seq.append(g.edges[link, chainmod.joint_links(j, n)[1]]["kind"])
    rev = seq[::-1]
    rots = [tuple(s[i:] + s[:i]) for s in (seq, rev) for i in range(0, len(s))]
    return min(rots, key=repr)


def enumerate_bondings(
    catalog: Catalog,
    mobilities: Sequence[int] | None = None,
    classes: Sequence[str] = CLASSES,
) -> Enumeration:
    """Bond every end-effector chain into every structural group by the rule above.

    Parameters
    ----------
    catalog : Catalog
        Source of the structural groups (Table 5) and end-effector chains (Table 6).
    mobilities : sequence of int, optional
        Mobilities M to list (default: all the chains give, 1..5 less those with no bonding).
    classes : sequence of str
        ``angular`` and/or ``linear-angular``.
    """
    chains = {mobility.manipulator_mobility(c.me, LAMBDA): c for c in catalog.end_effector_chains}
    ms = sorted(set(mobilities if mobilities is not None else mobilities_of(catalog)))
    for m in ms:
        if m not in chains or m < MIN_MOBILITY:
            raise DomainError(f"no parallel manipulator of mobility M = {m} (M must be in {mobilities_of(catalog)})")
    kept: list[Bonding] = []
    seen: dict[tuple[object, ...], list[Bonding]] = defaultdict(list)
    rejected: Counter[str] = Counter()
    candidates = duplicates = 0
    for group in catalog.structural_groups:
        if group.cls not in classes:
            continue
        for m in ms:
            for a, b, k in _candidates(group, m, rejected):
                candidates += 1
                cand = _bonding(group, m, chains[m].id, a, b, k)
                bucket = seen[_invariant(cand)]
                if any(chainmod.is_isomorphic(cand.graph, other.graph) for other in bucket):
                    duplicates += 1
                    continue
                bucket.append(cand)
                kept.append(cand)
    kept.sort(key=lambda x: (x.mobility, x.table, x.column, x.group_number, x.id))
    counts: dict[int, dict[str, int]] = {}
    mixed = len({b.table for b in kept}) > 1
    for m in ms:
        row = Counter(column_key(b, mixed) for b in kept if b.mobility == m)
        counts[m] = dict(sorted(row.items())) | {"total": sum(row.values())}
    rejected["duplicate (isomorphic)"] = duplicates
    candidates += rejected["block size outside 3..6"]
    return Enumeration(tuple(kept), counts, candidates, dict(rejected), duplicates)


def column_key(b: Bonding, mixed: bool) -> str:
    """Column label of counts: the letter, prefixed by the table number when both tables are listed."""
    return f"{b.table}{b.column}" if mixed else b.column


@dataclass(frozen=True)
class Comparison:
    what: str
    computed: int
    published: int

    @property
    def agrees(self) -> bool:
        return self.computed == self.published


def compare_with_paper(catalog: Catalog, result: Enumeration) -> list[Comparison]:
    """Compare angular counts with the published Table 7 references of the catalog."""
    angular = [b for b in result.bondings if b.cls == "angular"]
    ms = set(result.counts)
    out = []
    for ref in catalog.published_counts:
        if ref.table != 7:
            continue
        if ref.mobility is not None and ref.mobility in ms:
            got = sum(1 for b in angular if b.mobility == ref.mobility)
            out.append(Comparison(f"M = {ref.mobility}", got, ref.count))
        elif ref.mobility is None and ms >= set(mobilities_of(catalog)):
            out.append(Comparison("total", len(angular), ref.count))
            for col, cnt in (ref.per_column or {}).items():
                out.append(Comparison(f"column {col}", sum(1 for b in angular if b.column == col), cnt))
    return out
