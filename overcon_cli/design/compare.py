"""Comparison of computed counts with the published ones kept in the catalog (Table 7).

>>> from overcon_cli.data.catalog import load_catalog
>>> from overcon_cli.design.enumeration import enumerate_bondings
>>> cat = load_catalog()
>>> res = enumerate_bondings(cat, classes=["angular"])
>>> comps = compare_with_paper(cat, res.bondings, res.mobilities)
>>> all(c.agrees for c in comps), len(comps)
(True, 9)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog
    from overcon_cli.design.enumeration import Bonding

__all__ = ["Comparison", "compare_with_paper", "published_classes"]


@dataclass(frozen=True)
class Comparison:
    """One computed figure beside its published reference.

    Parameters
    ----------
    table : int
        The paper's table of the reference (7: angular, 8: linear-angular).
    what : str
        Which figure: ``M = <m>``, ``total`` or ``column <c>``.
    computed : int
        The count of the enumeration.
    published : int
        The count the paper prints.
    """

    table: int
    what: str
    computed: int
    published: int

    @property
    def agrees(self) -> bool:
        """Whether the two figures are equal."""
        return self.computed == self.published

    def to_record(self) -> dict[str, Any]:
        """Plain-data form.

        Returns
        -------
        dict
            ``table``, ``what``, ``computed``, ``published`` and ``agrees``.

        Examples
        --------
        >>> Comparison(7, "M = 2", 3, 4).to_record()["agrees"]  # made-up figures
        False
        """
        return {
            "table": self.table,
            "what": self.what,
            "computed": self.computed,
            "published": self.published,
            "agrees": self.agrees,
        }


def published_classes(catalog: Catalog) -> set[str]:
    """The classes of conditions for which the catalog keeps a published count.

    Parameters
    ----------
    catalog : Catalog
        The loaded catalog.

    Returns
    -------
    set of str
        Classes such as ``angular`` (Table 7).

    Examples
    --------
    >>> from overcon_cli.data.catalog import load_catalog
    >>> sorted(published_classes(load_catalog()))
    ['angular']
    """
    return {ref.cls for ref in catalog.published_counts}


def compare_with_paper(
    catalog: Catalog, bondings: Sequence[Bonding], mobilities: Sequence[int]
) -> list[Comparison]:
    """Compare the counts of ``bondings`` (the listed ones) with every published reference.

    A reference is compared only when its class is listed and, for a total, every mobility the
    catalog allows is.

    Parameters
    ----------
    catalog : Catalog
        Holds the published counts.
    bondings : sequence of Bonding
        The listed bondings.
    mobilities : sequence of int
        The mobilities that were listed.

    Returns
    -------
    list of Comparison
        One per comparable figure, in the catalog's order.

    Examples
    --------
    >>> from overcon_cli.data.catalog import load_catalog
    >>> from overcon_cli.design.enumeration import enumerate_bondings
    >>> cat = load_catalog()
    >>> res = enumerate_bondings(cat, [2], ["angular"])
    >>> compare_with_paper(cat, res.bondings, res.mobilities)
    [Comparison(table=7, what='M = 2', computed=12, published=12)]
    """
    ms = set(mobilities)
    out = []
    for ref in catalog.published_counts:
        mine = [b for b in bondings if b.group.cls == ref.cls and b.table == ref.table]
        if not any(b.group.cls == ref.cls for b in bondings):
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
