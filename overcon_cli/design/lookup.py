"""Finding what an id names: a bonding of the enumeration, or any entry of the catalog.

>>> from overcon_cli.data.catalog import load_catalog
>>> cat = load_catalog()
>>> find(cat, "sg4-M2-P3P4-e1").kind, find(cat, "sg-4").kind
('bonding', 'structural_groups')
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from overcon_cli.design.enumeration import Bonding, enumerate_bondings
from overcon_cli.model.errors import DomainError, one_line

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog

__all__ = ["Found", "all_ids", "find"]


@dataclass(frozen=True)
class Found:
    """What an id names: ``kind`` is ``bonding`` or a catalog kind (``structural_groups``, ...).

    Parameters
    ----------
    id : str
        The id.
    kind : str
        ``bonding`` or the catalog kind of the entry.
    bonding : Bonding, optional
        The bonding, for ``kind == "bonding"``.
    entry : dict, optional
        The catalog entry, otherwise.
    """

    id: str
    kind: str
    bonding: Bonding | None = None
    entry: dict[str, Any] | None = field(default=None, repr=False)

    def to_record(self) -> dict[str, Any]:
        """Plain-data form.

        Returns
        -------
        dict
            ``id``, ``kind`` and the bonding's record or the catalog entry as ``entry``.

        Examples
        --------
        >>> Found("sg-4", "structural_groups", entry={"id": "sg-4"}).to_record()
        {'id': 'sg-4', 'kind': 'structural_groups', 'entry': {'id': 'sg-4'}}
        """
        entry = self.bonding.to_record() if self.bonding is not None else self.entry
        return {"id": self.id, "kind": self.kind, "entry": entry}


def _bondings(catalog: Catalog) -> dict[str, Bonding]:
    return {b.id: b for b in enumerate_bondings(catalog).bondings}


def all_ids(catalog: Catalog) -> list[str]:
    """Every id ``find`` resolves: bondings, then catalog entries.

    Parameters
    ----------
    catalog : Catalog
        The loaded catalog.

    Returns
    -------
    list of str
        Bonding ids in enumeration order, then catalog ids.
    """
    return [*_bondings(catalog), *catalog.by_id()]


def find(catalog: Catalog, ident: str) -> Found:
    """Resolve ``ident``; raise :class:`DomainError` with the closest ids when nothing matches.

    Parameters
    ----------
    catalog : Catalog
        The loaded catalog.
    ident : str
        A catalog id or a bonding id.

    Returns
    -------
    Found
        The entry (catalog ids first) or the bonding.

    Raises
    ------
    DomainError
        When nothing has that id (the message suggests up to three close ones).

    Examples
    --------
    >>> from overcon_cli.data.catalog import load_catalog
    >>> f = find(load_catalog(), "sg-4")
    >>> f.kind, f.bonding is None
    ('structural_groups', True)
    """
    entries = catalog.by_id()
    if ident in entries:
        kind, entry = entries[ident]
        return Found(ident, kind, entry=entry)
    bondings = _bondings(catalog)
    if ident in bondings:
        return Found(ident, "bonding", bonding=bondings[ident])
    near = difflib.get_close_matches(ident, [*bondings, *entries], n=3)
    hint = f" (did you mean {', '.join(near)}?)" if near else ""
    raise DomainError(f"no bonding or catalog entry {one_line(ident, 60)!r}{hint}")
