"""Rich rendering of reports on a terminal or a pipe; progress bars on stderr.

No user text is ever interpreted as markup: every cell is a :class:`rich.text.Text`, and the
report's text arrives escaped (:func:`overcon_cli.output.formats.terminal_report`). A closed or
unwritable stderr never stops a run: the progress bar is shown only on a terminal.
Only this module and :mod:`overcon_cli.cli` import rich.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager
from typing import IO, TYPE_CHECKING, Any

from overcon_cli.output.layout import BORDER_END, BORDER_PER_COLUMN, fit_widths, wrap_cell

if TYPE_CHECKING:
    from overcon_cli.output.report import Report

__all__ = ["is_terminal", "progress", "screen_width", "write_table"]


def screen_width(out: IO[str]) -> int | None:
    """Cells a table may use: ``COLUMNS``, else the terminal's width, else no limit (a pipe)."""
    import os
    import shutil

    cols = os.environ.get("COLUMNS", "")
    if cols.isdigit() and int(cols) > 0:
        return int(cols)
    if is_terminal(out):
        return shutil.get_terminal_size().columns
    return None


def is_terminal(stream: object) -> bool:
    """Whether ``stream`` is a terminal; False for ``None`` (a closed standard stream, as after
    ``2>&-``) and for a stream that cannot tell (closed, or without ``isatty``)."""
    try:
        return bool(stream.isatty())  # type: ignore[attr-defined]
    except (AttributeError, ValueError, OSError):
        return False


def _console(out: IO[str], width: int | None = None) -> Any:
    from rich.console import Console

    class _PipeConsole(Console):
        def on_broken_pipe(self) -> None:  # rich would exit 1 ("a check did not pass") itself
            raise BrokenPipeError(32, "Broken pipe")

    return _PipeConsole(
        file=out,
        highlight=False,
        markup=False,
        emoji=False,
        width=width or 80,
        soft_wrap=False,
        legacy_windows=False,
    )


def write_table(report: Report, out: IO[str]) -> None:
    """Every table of the report as a rich table, then its notes (no token is ever split)."""
    from rich.table import Table as RichTable
    from rich.text import Text

    screen = screen_width(out)
    for t in report.tables:
        cells = t.cells()
        widths = fit_widths(t.columns, cells, screen)
        need = sum(widths) + BORDER_PER_COLUMN * len(widths) + BORDER_END
        con = _console(out, max(screen or need, need))
        rt = RichTable(
            header_style="bold",
            expand=False,
        )
        for c, w in zip(t.columns, widths, strict=True):
            rt.add_column(
                Text(c.header),
                justify=c.justify,  # type: ignore[arg-type]
                width=w,
                no_wrap=True,
                overflow="fold",
            )
        for row in cells:
            rt.add_row(
                *(
                    Text(wrap_cell(x, c.wrap, w), justify=c.justify)  # type: ignore[arg-type]
                    for x, c, w in zip(row, t.columns, widths, strict=True)
                )
            )
        wide = _console(out, screen or 10_000)
        wide.print(Text(t.title, style="bold"), crop=False)
        con.print(rt, crop=False)
        if t.caption:
            wide.print(Text(t.caption), crop=False)
    con = _console(out, screen or 10_000)
    for line in report.notes:
        con.print(Text(line), crop=False)


class _Bar:
    """Counts progress; the rich display starts only once the run has taken ``delay`` seconds."""

    def __init__(self, total: int | None, label: str, enabled: bool, delay: float) -> None:
        import time

        self.total, self.label, self.enabled, self.delay = total, label, enabled, delay
        self.start, self.done = time.monotonic(), 0
        self.prog: Any = None
        self.task: Any = None

    def advance(self, n: int = 1) -> None:
        import time

        self.done += n
        if self.prog is None and self.enabled and time.monotonic() - self.start >= self.delay:
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

            self.prog = Progress(
                TextColumn(self.label),
                BarColumn(),
                MofNCompleteColumn(),
                TimeElapsedColumn(),
                console=_console(sys.stderr),
                transient=True,
            )
            self.prog.start()
            self.task = self.prog.add_task(self.label, total=self.total, completed=self.done)
        elif self.prog is not None:
            self.prog.update(self.task, completed=self.done)

    def stop(self) -> None:
        if self.prog is not None:
            self.prog.stop()


@contextmanager
def progress(total: int | None, label: str, delay: float = 1.0) -> Iterator[_Bar]:
    """A progress bar on stderr: only on a terminal, and only for runs longer than ``delay`` s."""
    bar = _Bar(total, label, is_terminal(sys.stderr), delay)
    try:
        yield bar
    finally:
        bar.stop()
