"""The ``verify`` view: the streaming writer of mobility certificates and its rows."""

from __future__ import annotations

from collections.abc import Sequence
from typing import IO, TYPE_CHECKING, Any

from overcon_cli.output.batch import BatchWriter, Case
from overcon_cli.output.report import Column

if TYPE_CHECKING:
    from overcon_cli.design.certification import Certification
    from overcon_cli.design.table9 import ReadingResult
    from overcon_cli.design.verification import Job

__all__ = ["add_verdict", "construction_note", "readings_note", "verification_writer"]


_VERIFY_COLUMNS = [
    Column("id"),
    Column("kind"),
    Column("expected", justify="right"),
    Column("inst.", justify="right"),
    Column("finite", justify="right"),
    Column("path rad", justify="right"),
    Column("ee DoF", justify="right"),
    Column("certified"),
    Column("note", wrap="words"),
]


def verification_writer(fmt: str, out: IO[str], seed: int, trials: int, run: dict[str, Any]) -> BatchWriter:
    """The streaming writer of ``verify``."""
    return BatchWriter(
        fmt,
        out,
        "Mobility certification",
        _VERIFY_COLUMNS,
        suite="verify",
        caption=f"seed {seed}, {trials} geometr{'y' if trials == 1 else 'ies'} per loop",
        run=run,
    )


def readings_note(readings: Sequence[ReadingResult]) -> str:
    """What each reading of a Table 9 example's print measures, in one line.

    Examples
    --------
    >>> from overcon_cli.design.table9 import READINGS, ReadingResult
    >>> r = ReadingResult(READINGS["ex-9.2"][0], 3, 0, None, None, (), (), False, 0.2)
    >>> readings_note([r])
    'as printed: does not assemble (no closure in 3 draws; smallest error 2.0e-01)'
    """
    return "; ".join(f"{r.reading.name}: {r.measures}" for r in readings)


def construction_note(relation: str | None, c: Certification) -> str:
    """The project's construction of an example and its verdict, in one phrase."""
    if relation is None:
        return f"the project's construction: none ({c.reason})"
    return f"the project's construction ({relation}): " + ("certified" if c.certified else c.reason)


def add_verdict(
    writer: BatchWriter, job: Job, c: Certification, readings: Sequence[ReadingResult] = ()
) -> None:
    """Write one ``verify`` result: record, table row, CI test case.

    A Table 9 example also gets its ``readings`` (the print built literally, and named
    departures, each with what it measures) and the project's ``construction``; the
    certificate, witness and verdict are the construction's.
    """
    rec = {**c.to_record(), **job.describe(), "error": None}
    note = c.reason
    if job.kind == "example":
        rec["construction"] = job.construction()
        rec["readings"] = [r.to_record() for r in readings]
        built = construction_note(rec["construction"]["relation"], c)
        note = f"{readings_note(readings)}; {built}"
    cert = c.certificate
    path = cert.get("path_rad")
    row = [
        c.bonding,
        job.kind,
        job.expected,
        cert.get("instantaneous_mobility", "-"),
        cert.get("finite_mobility", "-"),
        f"{path:.2f}" if isinstance(path, float) else "-",
        c.ee_dof if c.ee_dof is not None else "-",
        "yes" if c.certified else "NO",
        note,
    ]
    case = Case(c.bonding, "pass" if c.certified else "failure", c.reason or "certified")
    writer.add(rec, row, case)
