"""Comparison of computed counts with the published ones kept in the catalog (Table 7).

>>> from overcon_cli.data.catalog import load_catalog
>>> from overcon_cli.design.enumeration import enumerate_bondings
>>> cat = load_catalog()
>>> comps = compare_with_paper(cat, enumerate_bondings(cat, classes=["angular"]))
>>> all(c.agrees for c in comps), len(comps) > 0
(True, True)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog
    from overcon_cli.design.enumeration import Enumeration

__all__ = ["Comparison", "compare_with_paper", "published_classes"]


@dataclass(frozen=True)
class Comparison:
    """One computed figure beside its published reference."""

    table: int
    what: str
    computed: int
    published: int

    @property
    def agrees(self) -> bool:
        """Whether the two figures are equal."""
        return self.computed == self.published

    def to_record(self) -> dict[str, Any]:
        """Plain-data form."""
        return {
            "table": self.table,
            "what": self.what,
            "computed": self.computed,
            "published": self.published,
            "agrees": self.agrees,
        }


def published_classes(catalog: Catalog) -> set[str]:
    """The classes of conditions for which the catalog keeps a published count."""
    return {ref.cls for ref in catalog.published_counts}


def compare_with_paper(catalog: Catalog, result: Enumeration) -> list[Comparison]:
    """Compare the counts of ``result`` with every published reference of the catalog.

    A reference is compared only when the enumeration covers it (its class and, for a total, every
    mobility the catalog allows).
    """
    ms = set(result.counts)
    out = []
    for ref in catalog.published_counts:
        mine = [b for b in result.bondings if b.group.cls == ref.cls and b.table == ref.table]
        listed = any(b.group.cls == ref.cls for b in result.bondings)
        if not listed:
            continue
        if ref.mobility is not None and ref.mobility in ms:
            got = sum(1 for b in mine if b.mobility == ref.mobility)
            out.append(Comparison(ref.table, f"M = {ref.mobility}", got, ref.count))
        elif ref.mobility is None and ms >= set(catalog.mobilities()):
            out.append(Comparison(ref.table, "total", len(mine), ref.count))
            for col, cnt in (ref.per_column or {}).items():
                got = sum(1 for b in mine if b.group.column == col)
                out.append(Comparison(ref.table, f"column {col}", got, cnt))
    return out
