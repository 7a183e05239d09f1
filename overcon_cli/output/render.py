"""Rich rendering of reports on a terminal or a pipe; progress bars on stderr.

No user text is ever interpreted as markup: every cell is a :class:`rich.text.Text`.
Only this module and :mod:`overcon_cli.cli` import rich.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager
from typing import IO, TYPE_CHECKING, Any

if TYPE_CHECKING:
    from overcon_cli.output.report import Report

__all__ = ["progress", "write_table"]


_NBSP = "\u00a0"


def _console(out: IO[str]) -> Any:
    """A console that honours ``COLUMNS`` and a real terminal; a pipe gets the natural width."""
    import os

    from rich.console import Console

    width = None
    if not os.environ.get("COLUMNS") and not (hasattr(out, "isatty") and out.isatty()):
        width = 10_000  # piped: never wrap for a width nobody has
    con = Console(file=out, highlight=False, markup=False, emoji=False, width=width)
    return con


def _cell(text: str, wrap: str) -> Any:
    """A rich Text cell; ``items`` cells may break only between ``"; "``-joined items."""
    from rich.text import Text

    if wrap == "items":
        text = "; ".join(part.replace(" ", _NBSP) for part in text.split("; "))
    return Text(text)


def write_table(report: Report, out: IO[str]) -> None:
    """Every table of the report as a rich table, then its notes."""
    from rich.table import Table as RichTable
    from rich.text import Text

    con = _console(out)
    for t in report.tables:
        rt = RichTable(
            title=Text(t.title), caption=Text(t.caption) if t.caption else None, header_style="bold"
        )
        for c in t.columns:
            rt.add_column(
                Text(c.header),
                justify=c.justify,  # type: ignore[arg-type]
                no_wrap=c.wrap == "never",
                overflow="fold" if c.wrap != "never" else "ellipsis",
            )
        for row in t.cells():
            rt.add_row(*(_cell(x, c.wrap) for x, c in zip(row, t.columns, strict=False)))
        con.print(rt, crop=False)
    for line in report.notes:
        con.print(Text(line))


class _Bar:
    def __init__(self, prog: Any, task: Any) -> None:
        self.prog, self.task = prog, task

    def advance(self) -> None:
        self.prog.advance(self.task)


@contextmanager
def progress(total: int, label: str) -> Iterator[_Bar]:
    """A progress bar on stderr, shown only when stderr is a terminal."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    prog = Progress(
        TextColumn(label),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=_console(sys.stderr),
        transient=True,
        disable=not sys.stderr.isatty(),
    )
    with prog:
        yield _Bar(prog, prog.add_task(label, total=total))
