"""Column widths for text tables that never split a token.

Cells of ``wrap="never"`` columns (ids, file names, numbers) stay whole; ``items`` cells (lists of
conditions joined by ``"; "``) break only between items; ``words`` cells break between words. When
even the narrowest layout is wider than the screen, the table is wider than the screen: a long
line is better than a broken id.

>>> from overcon_cli.output.report import Column
>>> cols = [Column("id"), Column("conditions", wrap="items")]
>>> widths = fit_widths(cols, [["sg1-M2", "a12 = 0; d2 = 0; alpha34 = 0"]], width=30)
>>> widths
[6, 17]
>>> wrap_cell("a12 = 0; d2 = 0; alpha34 = 0", "items", 17)
'a12 = 0; d2 = 0;\\nalpha34 = 0'
"""

from __future__ import annotations

import unicodedata
from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from overcon_cli.output.report import Column

__all__ = ["display_width", "fit_widths", "wrap_cell"]

BORDER_PER_COLUMN = 3  # "│ " before and " " after each cell
BORDER_END = 1


def display_width(text: str) -> int:
    """Terminal cells a line takes (combining marks take none, wide characters two).

    >>> display_width("$\\u0305$\\u0305")
    2
    """
    w = 0
    for ch in text:
        if unicodedata.combining(ch):
            continue
        w += 2 if unicodedata.east_asian_width(ch) in ("W", "F") else 1
    return w


def _pieces(text: str, wrap: str) -> list[str]:
    if wrap == "items":
        parts = text.split("; ")
        return [p + ";" for p in parts[:-1]] + parts[-1:]
    if wrap == "words":
        return text.split(" ")
    return [text]


def _min_width(text: str, wrap: str) -> int:
    return max((display_width(p) for line in text.split("\n") for p in _pieces(line, wrap)), default=0)


def _natural(text: str) -> int:
    return max((display_width(line) for line in text.split("\n")), default=0)


def fit_widths(columns: Sequence[Column], rows: Sequence[Sequence[str]], width: int | None) -> list[int]:
    """Width of each column so that the table fits ``width`` cells if it can.

    Wrappable columns give up width, the widest first, down to their longest unbreakable piece.
    """
    nat = [display_width(c.header) for c in columns]
    low = list(nat)
    for row in rows:
        for i, (cell, col) in enumerate(zip(row, columns, strict=True)):
            nat[i] = max(nat[i], _natural(cell))
            low[i] = max(low[i], _natural(cell) if col.wrap == "never" else _min_width(cell, col.wrap))
    widths = list(nat)
    if width is None:
        return widths
    budget = width - BORDER_PER_COLUMN * len(columns) - BORDER_END
    while sum(widths) > budget:
        flexible = [i for i, c in enumerate(columns) if c.wrap != "never" and widths[i] > low[i]]
        if not flexible:
            break
        i = max(flexible, key=lambda k: widths[k] - low[k])
        widths[i] = max(low[i], widths[i] - max(1, (sum(widths) - budget) // len(flexible)))
    return widths


def wrap_cell(text: str, wrap: str, width: int) -> str:
    """Break a cell into lines of at most ``width`` cells, only between its pieces."""
    if wrap == "never":
        return text
    sep = " "
    out: list[str] = []
    for line in text.split("\n"):
        cur = ""
        for piece in _pieces(line, wrap):
            cand = piece if not cur else cur + sep + piece
            if cur and display_width(cand) > width:
                out.append(cur)
                cur = piece
            else:
                cur = cand
        out.append(cur)
    return "\n".join(out)
