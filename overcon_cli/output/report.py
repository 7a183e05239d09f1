"""A report: what a command prints, independent of the format it is printed in.

A :class:`Report` holds the machine record (for JSON), tables (for text formats and CSV) and
notes. The command line picks the format; :mod:`overcon_cli.output.formats` writes it.

>>> t = Table("T", [Column("id"), Column("n", justify="right")], [["a", 1]])
>>> t.cells()
[['a', '1']]
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

__all__ = ["Column", "Report", "Table", "cell_text"]


def cell_text(value: Any) -> str:
    """The text of one table cell (``None`` is empty, floats keep their repr)."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "yes" if value else "no"
    return str(value)


@dataclass(frozen=True)
class Column:
    """A table column: header, alignment, and whether its cells may wrap.

    ``wrap="never"`` keeps ids, file names and numbers whole; ``wrap="items"`` lets a list of
    conditions (joined by ``"; "``) break between items only.
    """

    header: str
    justify: str = "left"
    wrap: str = "never"
    kind: str = "text"  # "notation": the paper's bonding notation (LaTeX draws its overlines)


@dataclass(frozen=True)
class Table:
    """A titled table of rows (one list of values per row)."""

    title: str
    columns: Sequence[Column]
    rows: Sequence[Sequence[Any]]
    caption: str = ""

    def cells(self) -> list[list[str]]:
        """Every row as text."""
        return [[cell_text(v) for v in row] for row in self.rows]


@dataclass(frozen=True)
class Report:
    """What a command prints: a record for machines, tables and notes for people."""

    record: Any
    tables: Sequence[Table] = ()
    notes: Sequence[str] = field(default=())
    items: Sequence[Any] | None = None  # one record per line for JSON Lines (default: the record)
    csv: Table | None = None  # the one rectangular table CSV writes (default: the first table)
