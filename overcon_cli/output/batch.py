"""Streaming output of a batch (``check-rrrs`` files, ``verify`` loops): one record at a time.

Each result is written as soon as it is done (JSON, JSON Lines, CSV, GitHub annotations), so
memory does not grow with the batch; the formats that need the whole batch (table, Markdown,
LaTeX, JUnit XML) keep only one small row per result. :meth:`BatchWriter.close` always leaves
a well-formed document, also after an interruption.

User text never reaches the output raw: in table, CSV, Markdown, LaTeX, JUnit and GitHub
output every control character of a cell (newline, carriage return, ESC, ...) is shown as an
escape (``\\n``, ``\\x1b``), so each row stays one line and no terminal sequence is sent; a
record that JSON cannot hold as it is (a non-finite float, a lone surrogate) is written with
those values replaced (``null``, ``\\udcff``) rather than lost. In JSON and JSON Lines, DEL, the
C1 controls and the Unicode line separators are written as ``\\uXXXX`` escapes, so that only
``\\n`` ends a line.

>>> import io
>>> from overcon_cli.output.report import Column
>>> out = io.StringIO()
>>> w = BatchWriter("json", out, "t", [Column("file")], suite="check-rrrs")
>>> w.add({"file": "a.yaml"}, ["a.yaml"], Case("a.yaml", "pass", ""))
>>> w.close()
>>> import json; json.loads(out.getvalue())
[{'file': 'a.yaml'}]
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import IO, Any
from xml.etree import ElementTree as ET

from overcon_cli.model.text import short_repr, terminal_text, xml_text
from overcon_cli.output.formats import csv_row, dumps_json, write_report
from overcon_cli.output.report import Column, Report, Table

__all__ = ["BATCH_FORMATS", "BatchWriter", "Case", "github_escape", "safe_cells"]

BATCH_FORMATS = ("table", "json", "jsonl", "csv", "markdown", "latex", "junit", "github")


@dataclass(frozen=True)
class Case:
    """How one result reads as a CI test case: ``pass``, ``failure`` (a check did not pass) or
    ``error`` (the input could not be read)."""

    name: str
    status: str
    message: str
    file: str | None = None


def github_escape(text: str, prop: bool = False) -> str:
    """Escape text for a GitHub workflow command (``prop``: a property value such as file=).

    >>> github_escape("a:b,c\\n", prop=True)
    'a%3Ab%2Cc%0A'
    """
    out = text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")
    return out.replace(":", "%3A").replace(",", "%2C") if prop else out


class BatchWriter:
    """Write the records of a batch in one output format as they arrive."""

    def __init__(
        self,
        fmt: str,
        out: IO[str],
        title: str,
        columns: Sequence[Column],
        suite: str,
        caption: str = "",
        run: dict[str, Any] | None = None,
    ) -> None:
        self.fmt, self.out, self.title, self.columns = fmt, out, title, list(columns)
        self.suite, self.caption, self.run = suite, caption, run
        self.rows: list[list[Any]] = []
        self.cases: list[Case] = []
        self.count = 0
        self.passed = 0
        self._csv = csv.writer(out, lineterminator="\n") if fmt == "csv" else None
        if self._csv is not None:
            self._csv.writerow([c.header for c in self.columns])
        self.closed = False

    def add(self, record: dict[str, Any], row: Sequence[Any], case: Case) -> None:
        """Write (or keep the row of) one result."""
        if self.run is not None:
            record = {**record, "run": self.run}
        if self.fmt == "json":
            text = _json_text(record, 2, self.out)
            self.out.write(("[\n" if self.count == 0 else ",\n") + _indent(text))
        elif self.fmt == "jsonl":
            self.out.write(_json_text(record, None, self.out) + "\n")
        elif self._csv is not None:
            self._csv.writerow(csv_row(safe_cells(row)))
        elif self.fmt == "github":
            self._annotate(_safe_case(case))
        else:
            self.rows.append(safe_cells(row))
            self.cases.append(_safe_case(case))
        self.count += 1
        self.passed += case.status == "pass"
        self.out.flush()

    def _annotate(self, case: Case) -> None:
        if case.status == "pass":
            return
        level = "warning" if case.status == "warning" else "error"
        props = f"file={github_escape(case.file, True)}," if case.file else ""
        title = github_escape(f"overcon {self.suite}: {case.name}", True)
        self.out.write(f"::{level} {props}title={title}::{github_escape(case.message)}\n")

    def close(self, notes: Sequence[str] = ()) -> None:
        """Finish the document (idempotent)."""
        if self.closed:
            return
        self.closed = True
        if self.fmt == "json":
            self.out.write("[]\n" if self.count == 0 else "\n]\n")
        elif self.fmt == "junit":
            self.out.write(self._junit())
        elif self.fmt == "github":
            title = github_escape(f"overcon {self.suite}", True)
            self.out.write(f"::notice title={title}::{self.passed} of {self.count} passed\n")
        elif self.fmt in ("table", "markdown", "latex"):
            report = Report(None, [Table(self.title, self.columns, self.rows, self.caption)], list(notes))
            write_report(report, self.fmt, self.out)
        self.out.flush()

    def _junit(self) -> str:
        failures = sum(c.status == "failure" for c in self.cases)
        errors = sum(c.status == "error" for c in self.cases)
        suites = ET.Element(
            "testsuites",
            name="overcon",
            tests=str(len(self.cases)),
            failures=str(failures),
            errors=str(errors),
        )
        suite = ET.SubElement(
            suites,
            "testsuite",
            name=f"overcon {self.suite}",
            tests=str(len(self.cases)),
            failures=str(failures),
            errors=str(errors),
            skipped="0",
        )
        for c in self.cases:
            tc = ET.SubElement(suite, "testcase", name=xml_text(c.name), classname=f"overcon.{self.suite}")
            if c.file:
                tc.set("file", xml_text(c.file))
            if c.status in ("failure", "error"):
                el = ET.SubElement(tc, c.status, message=xml_text(c.message), type=c.status)
                el.text = xml_text(c.message)
        ET.indent(suites)
        return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(suites, encoding="unicode") + "\n"


def safe_cells(row: Sequence[Any]) -> list[Any]:
    """A row whose strings are :func:`~overcon_cli.model.text.terminal_text` (other values
    unchanged)."""
    return [terminal_text(x) if isinstance(x, str) else x for x in row]


def _safe_case(case: Case) -> Case:
    return Case(
        terminal_text(case.name),
        case.status,
        terminal_text(case.message),
        None if case.file is None else terminal_text(case.file),
    )


def _json_text(record: dict[str, Any], indent: int | None, out: IO[str] | None = None) -> str:
    """JSON of one record; a value JSON cannot hold is replaced (never a lost batch), and the
    text is ASCII (``\\uXXXX`` escapes) when ``out``'s encoding cannot hold it."""
    try:
        text = dumps_json(record, indent=indent)
    except (ValueError, TypeError):
        record = _plain(record)
        text = dumps_json(record, indent=indent)
    encoding = getattr(out, "encoding", None)
    if isinstance(encoding, str) and not text.isascii():
        try:
            text.encode(encoding)
        except (UnicodeEncodeError, LookupError):  # e.g. PYTHONIOENCODING=ascii
            text = json.dumps(json.loads(text), indent=indent, ensure_ascii=True)
    return text


def _plain(value: Any) -> Any:
    """JSON-ready data: non-finite floats become ``None``, unknown objects their (bounded) text."""
    if isinstance(value, dict):
        return {terminal_text(str(k)): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, (int, str)):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    try:
        x = float(value)
    except (TypeError, ValueError, OverflowError):
        return short_repr(value, 200)
    return x if math.isfinite(x) else None


def _indent(text: str) -> str:
    return "\n".join("  " + line for line in text.split("\n"))
