"""The ``verify`` view: the streaming writer of mobility certificates and its rows."""

from __future__ import annotations

from typing import IO, TYPE_CHECKING, Any

from overcon_cli.output.batch import BatchWriter, Case
from overcon_cli.output.report import Column

if TYPE_CHECKING:
    from overcon_cli.design.certification import Certification
    from overcon_cli.design.verification import Job

__all__ = ["add_verdict", "verification_writer"]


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


def add_verdict(writer: BatchWriter, job: Job, c: Certification) -> None:
    """Write one ``verify`` result: record, table row, CI test case."""
    rec = {**c.to_record(), **job.describe(), "error": None}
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
        c.reason,
    ]
    case = Case(c.bonding, "pass" if c.certified else "failure", c.reason or "certified")
    writer.add(rec, row, case)
