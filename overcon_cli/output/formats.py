"""Plain-text formats of reports: JSON, JSON Lines, CSV, Markdown, LaTeX (booktabs).

>>> import io
>>> from overcon_cli.output.report import Column, Report, Table
>>> rep = Report({}, [Table("t", [Column("a"), Column("b")], [[1, "x,y"]])])
>>> buf = io.StringIO(); write_csv(rep, buf); buf.getvalue()
'a,b\\n1,"x,y"\\n'
>>> buf = io.StringIO(); write_markdown(rep, buf); print(buf.getvalue().strip())
**t**
<BLANKLINE>
| a | b |
| --- | --- |
| 1 | x,y |
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Mapping, Sequence
from typing import IO, TYPE_CHECKING, Any

from overcon_cli.model.text import csv_cell, json_text, markdown_text, terminal_text
from overcon_cli.output.latex import PREAMBLE, latex_table
from overcon_cli.output.report import cell_text

if TYPE_CHECKING:
    from overcon_cli.output.report import Report, Table

__all__ = [
    "REPORT_FORMATS",
    "csv_row",
    "dumps_json",
    "params_yaml",
    "terminal_report",
    "tidy",
    "write_csv",
    "write_json",
    "write_jsonl",
    "write_latex",
    "write_markdown",
    "write_report",
]

REPORT_FORMATS = ("table", "json", "jsonl", "csv", "markdown", "latex")


def dumps_json(data: Any, indent: int | None = 2) -> str:
    """JSON text of plain data (non-ASCII kept, no NaN or infinity), every control character an
    escape (:func:`~overcon_cli.model.text.json_text`).

    >>> dumps_json({"a": "\\x1b\\x9b\\u2028\\ud800"}, indent=None)
    '{"a": "\\\\u001b\\\\u009b\\\\u2028\\\\ud800"}'
    """
    return json_text(json.dumps(data, indent=indent, ensure_ascii=False, allow_nan=False))


def write_json(report: Report, out: IO[str]) -> None:
    """The report's record as indented JSON."""
    out.write(dumps_json(report.record) + "\n")


def write_jsonl(report: Report, out: IO[str]) -> None:
    """One JSON object per line: the report's items (every bonding, file or verdict)."""
    items = report.items if report.items is not None else [report.record]
    for item in items:
        out.write(dumps_json(item, indent=None) + "\n")


def csv_row(values: Sequence[Any]) -> list[str]:
    """The cells of one CSV row: each value as its table text, a string that a spreadsheet would
    run as a formula guarded (:func:`~overcon_cli.model.text.csv_cell`); numbers, and strings
    that are numbers, stay as they are.

    >>> csv_row(["=HYPERLINK(1)", -1.5, "-1.5", float("-inf"), None, True])
    ["'=HYPERLINK(1)", '-1.5', '-1.5', '-inf', '', 'yes']
    """
    return [csv_cell(v) if isinstance(v, str) else cell_text(v) for v in values]


def write_csv(report: Report, out: IO[str]) -> None:
    """The report's one rectangular table as CSV: a header row, then one row per item."""
    t = report.csv or (report.tables[0] if report.tables else None)
    if t is None:
        return
    w = csv.writer(out, lineterminator="\n")
    w.writerow(csv_row([c.header for c in t.columns]))
    w.writerows(csv_row(row) for row in t.rows)


def write_markdown(report: Report, out: IO[str]) -> None:
    """Each table as a GitHub-flavoured Markdown table under its bold title."""
    md = markdown_text
    for t in report.tables:
        out.write(f"**{md(t.title)}**\n\n")
        out.write("| " + " | ".join(md(c.header) for c in t.columns) + " |\n")
        out.write("| " + " | ".join("---:" if c.justify == "right" else "---" for c in t.columns) + " |\n")
        for row in t.cells():
            out.write("| " + " | ".join(md(x) for x in row) + " |\n")
        if t.caption:
            out.write(f"\n{md(t.caption)}\n")
        out.write("\n")
    for line in report.notes:
        out.write(f"> {md(line)}\n")


def write_latex(report: Report, out: IO[str]) -> None:
    """Each table as a LaTeX ``table`` of the text width (:func:`~overcon_cli.output.latex.latex_table`)."""
    out.write(f"% overcon output; needs \\usepackage{{{','.join(PREAMBLE)}}}\n")
    for t in report.tables:
        out.write(latex_table(t) + "\n")
    for line in report.notes:
        out.write(f"% {line}\n")


def tidy(x: float) -> float:
    """``x`` with the noise of a unit conversion removed (29.999999999999996 -> 30.0).

    Snaps to 12 significant digits only when that moves ``x`` by at most 4 units in the last place.

    >>> tidy(29.999999999999996), tidy(0.1 + 0.2), tidy(1.2345678901234)
    (30.0, 0.3, 1.2345678901234)
    """
    y = float(f"{x:.12g}")
    return y if abs(y - x) <= 4 * math.ulp(x) else x


def params_yaml(p: Any, typed: Mapping[str, str] | None = None) -> str:
    """An RRRS linkage as ``params.yaml`` text (degrees): keys the user set keep their typed text;
    only the twists are tidied (lengths are written as their floats, digit for digit)."""
    lines = []
    for k, v in p.to_mapping("deg").items():
        if isinstance(v, str):
            lines.append(f"{k}: {json.dumps(v, ensure_ascii=False)}")
        elif typed and k in typed:
            lines.append(f"{k}: {typed[k]}")
        else:
            lines.append(f"{k}: {tidy(float(v)) if k.startswith('alpha') else float(v)!r}")
    return "\n".join(lines) + "\n"


def terminal_report(report: Report) -> Report:
    """``report`` with every title, header, cell, caption and note made
    :func:`~overcon_cli.model.text.terminal_text` (numbers and the record unchanged): what the
    text formats write, whatever file or catalog the text came from.
    """
    from dataclasses import replace

    def table(t: Table) -> Table:
        rows = [[terminal_text(x) if isinstance(x, str) else x for x in row] for row in t.rows]
        cols = [replace(c, header=terminal_text(c.header)) for c in t.columns]
        return replace(
            t, title=terminal_text(t.title), columns=cols, rows=rows, caption=terminal_text(t.caption)
        )

    return replace(
        report,
        tables=[table(t) for t in report.tables],
        notes=[terminal_text(x) for x in report.notes],
        csv=None if report.csv is None else table(report.csv),
    )


def write_report(report: Report, fmt: str, out: IO[str]) -> None:
    """Write a whole report in one of :data:`REPORT_FORMATS` (``table`` goes through rich).

    Text formats get the report's text escaped (:func:`terminal_report`); JSON escapes itself
    (:func:`dumps_json`).
    """
    if fmt not in ("json", "jsonl"):
        report = terminal_report(report)
    if fmt == "table":
        from overcon_cli.output.render import write_table

        write_table(report, out)
        return
    writers = {
        "json": write_json,
        "jsonl": write_jsonl,
        "csv": write_csv,
        "markdown": write_markdown,
        "latex": write_latex,
    }
    writers[fmt](report, out)
