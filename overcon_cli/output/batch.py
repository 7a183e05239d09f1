"""Streaming output of a batch (``check-rrrs`` files, ``verify`` loops): one record at a time.

Each result is written as soon as it is done (JSON, JSON Lines, CSV, GitHub annotations), so
memory does not grow with the batch; the formats that need the whole batch (table, Markdown,
LaTeX, JUnit XML) keep only one small row per result. :meth:`BatchWriter.close` always leaves
a well-formed document, also after an interruption.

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
from collections.abc import Sequence
from dataclasses import dataclass
from typing import IO, Any
from xml.etree import ElementTree as ET

from overcon_cli.output.formats import dumps_json, write_report
from overcon_cli.output.report import Column, Report, Table

__all__ = ["BATCH_FORMATS", "BatchWriter", "Case", "github_escape"]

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
        self._csv = csv.writer(out, lineterminator="\n") if fmt == "csv" else None
        if self._csv is not None:
            self._csv.writerow([c.header for c in self.columns])
        self.closed = False

    def add(self, record: dict[str, Any], row: Sequence[Any], case: Case) -> None:
        """Write (or keep the row of) one result."""
        if self.run is not None:
            record = {**record, "run": self.run}
        if self.fmt == "json":
            self.out.write(("[\n" if self.count == 0 else ",\n") + _indent(dumps_json(record)))
        elif self.fmt == "jsonl":
            self.out.write(dumps_json(record, indent=None) + "\n")
        elif self._csv is not None:
            self._csv.writerow(Table("", self.columns, [row]).cells()[0])
        elif self.fmt == "github":
            self._annotate(case)
        else:
            self.rows.append(list(row))
            self.cases.append(case)
        self.count += 1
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
            tc = ET.SubElement(suite, "testcase", name=_xml_safe(c.name), classname=f"overcon.{self.suite}")
            if c.file:
                tc.set("file", _xml_safe(c.file))
            if c.status in ("failure", "error"):
                el = ET.SubElement(tc, c.status, message=_xml_safe(c.message), type=c.status)
                el.text = _xml_safe(c.message)
        ET.indent(suites)
        return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(suites, encoding="unicode") + "\n"


def _indent(text: str) -> str:
    return "\n".join("  " + line for line in text.split("\n"))


def _xml_safe(text: str) -> str:
    """XML 1.0 cannot hold most control characters even escaped: show them as \\xNN."""
    return "".join(ch if ch in "\t\n\r" or ord(ch) >= 32 else f"\\x{ord(ch):02x}" for ch in text)
