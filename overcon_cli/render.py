"""Rendering of results: rich tables and JSON/CSV text on stdout, progress on stderr.

Only this module and ``cli.py`` import click or rich.
"""

from __future__ import annotations

import csv
import io
import json
import sys
from typing import Any, Iterable, Sequence


def console(stderr: bool = False) -> Any:
    from rich.console import Console

    return Console(file=sys.stderr if stderr else sys.stdout, width=None if sys.stdout.isatty() else 160)


def emit_json(data: Any) -> None:
    sys.stdout.write(json.dumps(data, indent=2, ensure_ascii=False) + "\n")


def emit_csv(header: Sequence[str], rows: Iterable[Sequence[Any]]) -> None:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    w.writerows(rows)
    sys.stdout.write(buf.getvalue())


def table(title: str, header: Sequence[str], rows: Iterable[Sequence[Any]], caption: str | None = None) -> None:
    from rich.table import Table

    t = Table(title=title, caption=caption, show_lines=False, header_style="bold")
    for h in header:
        t.add_column(h, overflow="fold")
    for r in rows:
        t.add_row(*("" if x is None else str(x) for x in r))
    console().print(t)


def text(line: str) -> None:
    console().print(line, highlight=False, markup=False)


def progress(total: int, label: str) -> Any:
    """A rich progress bar on stderr (a context manager with ``advance()``)."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    prog = Progress(
        TextColumn(label), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
        console=console(stderr=True), transient=True, disable=not sys.stderr.isatty(),
    )

    class _Bar:
        def __enter__(self) -> "_Bar":
            prog.start()
            self.task = prog.add_task(label, total=total)
            return self

        def advance(self) -> None:
            prog.advance(self.task)

        def __exit__(self, *exc: object) -> None:
            prog.stop()

    return _Bar()
