"""Plain-text formats of a :class:`~overcon_cli.output.report.Report`: JSON and CSV.

>>> import io
>>> from overcon_cli.output.report import Column, Report, Table
>>> buf = io.StringIO()
>>> write_csv(Report({}, [Table("t", [Column("a"), Column("b")], [[1, "x,y"]])]), buf)
>>> buf.getvalue()
'a,b\\n1,"x,y"\\n'
"""

from __future__ import annotations

import csv
import json
from typing import IO, TYPE_CHECKING, Any

if TYPE_CHECKING:
    from overcon_cli.output.report import Report

__all__ = ["dumps_json", "write_csv", "write_json"]


def dumps_json(data: Any, indent: int | None = 2) -> str:
    """JSON text of plain data (non-ASCII kept, keys in record order)."""
    return json.dumps(data, indent=indent, ensure_ascii=False, allow_nan=False)


def write_json(report: Report, out: IO[str]) -> None:
    """The report's record as indented JSON."""
    out.write(dumps_json(report.record) + "\n")


def write_csv(report: Report, out: IO[str]) -> None:
    """The report's first table as CSV (header + rows); later tables follow after a blank line."""
    w = csv.writer(out, lineterminator="\n")
    for i, t in enumerate(report.tables):
        if i:
            out.write("\n")
        w.writerow([c.header for c in t.columns])
        w.writerows(t.cells())
