"""The ``check-rrrs`` view: the streaming writer, its rows, the per-sample trace CSV."""

from __future__ import annotations

from collections.abc import Sequence
from typing import IO, TYPE_CHECKING, Any

import numpy as np

from overcon_cli.model.text import csv_cell
from overcon_cli.output.batch import BatchWriter, Case
from overcon_cli.output.report import Column

if TYPE_CHECKING:
    from overcon_cli.design.rrrs_check import CheckResult

__all__ = ["TraceFile", "add_check", "check_writer", "small_trace"]


def _motion(intervals: Sequence[Sequence[float]]) -> str:
    return ", ".join(f"{a:.1f}..{b:.1f}" for a, b in intervals) or "-"


_CHECK_COLUMNS = [
    Column("file"),
    Column("name"),
    Column("verdict"),
    Column("max residual", justify="right"),
    Column("motion (deg)"),
    Column("families / why", wrap="words"),
]


def check_writer(fmt: str, out: IO[str], samples: int, tol: float, run: dict[str, Any]) -> BatchWriter:
    """The streaming writer of ``check-rrrs``."""
    caption = f"tolerance {tol:g} x link scale, {samples} samples"
    return BatchWriter(
        fmt, out, "RRRS loop closure", _CHECK_COLUMNS, suite="check-rrrs", caption=caption, run=run
    )


def _why_not(rec: dict[str, Any]) -> str:
    """The reason of a verdict that is not mobile, with the closure gap: how far from moving."""
    gap, at = rec.get("closure_gap"), rec.get("closure_gap_at_deg")
    where = f" at alpha13 = {at:.4g} deg" if isinstance(at, float) else ""
    extra = f"; closure gap {gap:.3g} of the link scale{where}" if isinstance(gap, float) else ""
    return (rec.get("reason") or "") + extra


def add_check(writer: BatchWriter, r: CheckResult) -> None:
    """Write one ``check-rrrs`` result: record, table row, CI test case."""
    rec = r.to_record()
    name = rec["file"]  # shown as in the record: valid Unicode, stdin as <stdin>
    if r.error:
        row = [name, "", "error", "", "", r.error]
        case = Case(name, "error", r.error, file=name)
    else:
        verdict = rec.get("verdict") or ("mobile" if rec["mobile"] else "not mobile")
        res = rec["max_residual"]
        why = ", ".join(rec["families"]) if rec["mobile"] else _why_not(rec)
        row = [
            name,
            rec["name"] or "",
            verdict,
            f"{res:.2e}" if isinstance(res, float) else "",
            _motion(rec["motion"]),
            why or "-",
        ]
        case = Case(
            name, "pass" if r.mobile else "failure", f"{verdict}: {why}" if why else verdict, file=name
        )
    writer.add(rec, row, case)


class TraceFile:
    """The per-sample trace CSV of ``check-rrrs --table``, written file by file.

    A file that cannot be written is reported once (``error``); the checks go on.
    """

    def __init__(self, path: str) -> None:
        import csv

        self.path, self.error = path, ""
        self.fh: IO[str] | None = None
        try:
            self.fh = open(path, "w", newline="", encoding="utf-8")  # noqa: SIM115 - closed in close()
            self.w = csv.writer(self.fh)
            self.w.writerow(
                ["file", "branch", "alpha13_deg", "alpha35_deg", "alpha57_deg", "residual", "closed"]
            )
        except OSError as exc:
            self.error = f"{path}: cannot write the trace: {exc.strerror or exc}"

    def write(self, file: str, c: Any) -> bool:
        """Append one closure's samples; False (and ``error`` set) when writing failed."""
        if self.fh is None:
            return not self.error
        file = csv_cell(file)  # a name a spreadsheet would run as a formula gets a leading '
        try:
            deg = np.degrees(c.alpha13)
            for bi, b in enumerate(c.branches):
                a35, a57 = np.degrees(b.alpha35), np.degrees(b.alpha57)
                for k in range(len(deg)):
                    self.w.writerow(
                        [
                            file,
                            bi + 1,
                            f"{deg[k]:.6f}",
                            f"{a35[k]:.6f}",
                            f"{a57[k]:.6f}",
                            f"{b.residual[k]:.3e}",
                            int(b.closed[k]),
                        ]
                    )
            self.fh.flush()
        except OSError as exc:
            self.error = f"{self.path}: cannot write the trace: {exc.strerror or exc}"
            self.close()
            return False
        return True

    def close(self) -> None:
        if self.fh is not None:
            try:
                self.fh.close()
            except OSError as exc:
                self.error = self.error or f"{self.path}: cannot write the trace: {exc.strerror or exc}"
            self.fh = None


def small_trace(c: Any, most: int = 2000) -> Any:
    """A copy of a closure's samples thinned to at most ``most`` (for plots of big batches)."""
    from overcon_cli.output.plots import BranchTrace, Trace

    step = max(1, len(c.alpha13) // most)
    sl = slice(None, None, step)
    branches = tuple(
        BranchTrace(b.alpha35[sl].copy(), b.alpha57[sl].copy(), b.residual[sl].copy(), b.closed[sl].copy())
        for b in c.branches
    )
    asm = tuple((float(a), float(b), float(g)) for a, b, g in getattr(c, "assemblies", ()))
    return Trace(
        c.alpha13[sl].copy(),
        branches,
        getattr(c, "tol", None),
        verdict=str(getattr(c, "verdict", "")),
        assemblies=asm,
    )
