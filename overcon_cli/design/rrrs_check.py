"""Checking one RRRS linkage: the numeric closure joined with the catalog's Table 2 families.

A family names a linkage only when the closure says it moves (:mod:`.rrrs_families`). Whatever
goes wrong with one input becomes that input's error (:func:`check_input` never raises); a batch
of inputs is :mod:`.rrrs_batch`.

>>> from overcon_cli.data.catalog import load_catalog
>>> cat = load_catalog()
>>> r = check_params(cat, synthesize(cat, "new-asymmetric"), "p.yaml")
>>> r.closure.verdict, r.families
('mobile', ('new-asymmetric',))
"""

from __future__ import annotations

import math
import os
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from overcon_cli.data.params import load_params, parse_params
from overcon_cli.design.rrrs_families import FamilySource, member_of, printed_rows, synthesize
from overcon_cli.kinematics.rrrs import DEFAULT_TOL, Closure, RRRSParams, coefficients, solve
from overcon_cli.model.errors import InputError, OverconError, one_line
from overcon_cli.model.html import html_table

if TYPE_CHECKING:
    from overcon_cli.model.types import Verdict

__all__ = [
    "STDIN",
    "CheckResult",
    "FamilySource",
    "check_input",
    "check_params",
    "display_path",
    "finite_data",
    "member_of",
    "problem_result",
    "synthesize",
]

STDIN = "-"


@dataclass(frozen=True, kw_only=True)
class CheckResult:
    """The check of one input: its closure and families, or the error that stopped it.

    Parameters
    ----------
    file : str
        The input as given (``-`` for standard input).
    params : RRRSParams, optional
        The linkage read.
    closure : Closure, optional
        Its closure.
    families : tuple of str
        The Table 2 families it belongs to (only when mobile).
    table2_rows : tuple of str
        The families whose row, as printed, holds.
    error : str, optional
        The one-line error that stopped the check.
    internal : bool
        The error is a bug of the tool (reported, exit code 3), not of the input.
    coefficients : mapping, optional
        A..E of Eq. (24) (``None`` where they overflow).
    trace : str, optional
        The traceback of an error, for ``--debug`` (not recorded).
    """

    file: str
    params: RRRSParams | None = field(default=None, repr=False)
    closure: Closure | None = None
    families: tuple[str, ...] = ()
    table2_rows: tuple[str, ...] = field(default=(), repr=False)
    error: str | None = None
    internal: bool = False
    coefficients: Mapping[str, float | None] | None = field(default=None, repr=False)
    trace: str | None = field(default=None, repr=False, compare=False)

    def __repr__(self) -> str:
        what = f"error={one_line(self.error, 80)!r}" if self.error else f"closure={self.closure!r}"
        return f"CheckResult(file={one_line(self.file, 60)!r}, {what}, families={self.families!r})"

    @property
    def mobile(self) -> bool:
        """True only when the linkage was read and moves genuinely."""
        return self.closure is not None and self.closure.mobile

    @property
    def verdict(self) -> Verdict | None:
        """The closure's verdict (None when the input could not be checked)."""
        return None if self.closure is None else self.closure.verdict

    def _repr_html_(self) -> str:
        c = self.closure
        rows: list[list[object]] = [["file", display_path(self.file)], ["verdict", self.verdict]]
        if c is not None:
            rows += [
                ["reason", c.reason],
                ["motion (deg)", "; ".join(f"{lo:g}..{hi:g}" for lo, hi in c.motion)],
            ]
            rows += [["families", ", ".join(self.families)], ["Table 2 rows", ", ".join(self.table2_rows)]]
        if self.error:
            rows.append(["error", self.error])
        return html_table(rows)

    def to_record(self) -> dict[str, Any]:
        """Plain-data form: the same keys whether the check succeeded or failed.

        Every float is finite (a value that overflows is ``None``) and every string is valid
        Unicode (undecodable bytes of a file name are shown as ``\\xNN``), so the record can
        always be written as JSON.
        """
        c, p = self.closure, self.params
        rec: dict[str, Any] = dict.fromkeys(_RECORD_KEYS)
        rec.update(
            file=display_path(self.file),
            mobile=self.mobile,
            motion=[],
            branches=[],
            assembly_deg=[],
            assemblies=[],
            branch_points_deg=[],
            families=[],
            table2_rows=[],
            notes=[],
            full_rotation=False,
            error=self.error,
        )
        if p is not None:
            coeffs = self.coefficients if self.coefficients is not None else _coefficients(p)
            rec.update(name=p.name, params=p.to_mapping("deg"), scale=p.scale, coefficients=dict(coeffs))
        if c is not None:
            d = c.to_record()
            d.pop("name", None)
            rec.update(d)
            rec.update(
                mobility=1 if c.mobile else 0,
                max_residual=c.max_residual,
                min_residual=c.min_residual,
                families=list(self.families),
                table2_rows=list(self.table2_rows),
            )
        out: dict[str, Any] = finite_data(rec)
        return out


def display_path(path: str) -> str:
    """``path`` as valid Unicode: bytes that are not UTF-8 (kept by the file system decoding as
    lone surrogates) become ``\\xNN``; ``-`` (standard input) is ``<stdin>``, as in its errors;
    anything else is unchanged.

    >>> display_path("ok.yaml"), display_path(os.fsdecode(b"bad\\xff.yaml")), display_path("-")
    ('ok.yaml', 'bad\\\\xff.yaml', '<stdin>')
    """
    if path == STDIN:
        return "<stdin>"
    try:
        path.encode("utf-8")
        return path
    except UnicodeEncodeError:
        pass
    try:
        return path.encode("utf-8", "surrogateescape").decode("utf-8", "backslashreplace")
    except UnicodeEncodeError:  # a surrogate that does not stand for a byte
        return path.encode("utf-8", "backslashreplace").decode("utf-8")


def finite_data(value: Any) -> Any:
    """A copy of plain data with every non-finite float (and numpy float) replaced by ``None``.

    >>> finite_data({"a": [1.0, float("nan")], "b": float("inf"), "c": "x"})
    {'a': [1.0, None], 'b': None, 'c': 'x'}
    """
    if isinstance(value, dict):
        return {k: finite_data(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite_data(v) for v in value]
    if isinstance(value, (float, np.floating)):
        x = float(value)
        return x if math.isfinite(x) else None
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


def _coefficients(p: RRRSParams) -> dict[str, float | None]:
    """The coefficients A..E of Eq. (24), ``None`` for one that overflows or cannot be computed."""
    try:
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            raw = coefficients(p)
    except (ArithmeticError, ValueError):
        return dict.fromkeys("ABCDE")
    return {k: (float(v) if math.isfinite(v) else None) for k, v in raw.items()}


_RECORD_KEYS = (
    "file",
    "name",
    "verdict",
    "mobile",
    "mobility",
    "reason",
    "motion",
    "full_rotation",
    "branches",
    "branch_points_deg",
    "closure_gap",
    "closure_gap_at_deg",
    "assembly_deg",
    "assemblies",
    "max_residual",
    "min_residual",
    "tol",
    "tol_used",
    "case",
    "families",
    "table2_rows",
    "params",
    "scale",
    "coefficients",
    "notes",
    "error",
)


def check_params(
    catalog: FamilySource, p: RRRSParams, file: str, samples: int = 3600, tol: float = DEFAULT_TOL
) -> CheckResult:
    """Solve the closure of ``p`` and name its families when it moves.

    Both are decided from the exact frame-free dimensions of ``p`` over its link scale, so any
    scale and any frame give the same result; the record keeps ``p``'s own numbers.

    Parameters
    ----------
    catalog : Catalog or CheckSettings
        Anything with the catalog's ``rrrs_families``.
    p : RRRSParams
        The linkage.
    file : str
        Where it came from.
    samples : int
        Samples of alpha13 (the verdict does not depend on it).
    tol : float
        Certification tolerance of the samples, relative to the link scale.

    Returns
    -------
    CheckResult
        The closure, families and Table 2 rows of ``p``.
    """
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        c = solve(p, samples=samples, tol=tol)
        fams = member_of(catalog, p) if c.mobile else ()
        rows = printed_rows(catalog, p)
    return CheckResult(
        file=file, params=p, closure=c, families=fams, table2_rows=rows, coefficients=_coefficients(p)
    )


def check_input(
    catalog: FamilySource,
    source: str,
    samples: int = 3600,
    tol: float = DEFAULT_TOL,
    text: str | bytes | None = None,
) -> CheckResult:
    """Read and check one input (a file, or ``text`` read from stdin); never raises.

    A bad input gives a result carrying its one-line error; a failure of the computation is an
    error of that input too, marked ``internal`` when it is not a numeric limit of the data.
    ``text`` given as bytes is held to the rules of a file (size limit, strict UTF-8, no NUL).
    Only ``KeyboardInterrupt`` and ``SystemExit`` pass through.

    Parameters
    ----------
    catalog : Catalog or CheckSettings
        Anything with the catalog's ``rrrs_families``.
    source : str
        A file name, or ``-`` with ``text``.
    samples, tol
        As for :func:`check_params`.
    text : str or bytes, optional
        The document read from standard input.

    Returns
    -------
    CheckResult
        The result, or the error of this input.
    """
    label = one_line(source, 160) if source != STDIN else "<stdin>"
    try:
        if text is None and os.path.isdir(source):
            why = "not a regular file (a directory; use --recursive to check the YAML files in it)"
            return problem_result(source, why)
        if isinstance(text, bytes):
            text = _stdin_text(text)
        p = parse_params(text, "<stdin>") if text is not None else load_params(source)
        return check_params(catalog, p, source, samples, tol)
    except OverconError as exc:
        return CheckResult(file=source, error=one_line(str(exc), 1000), trace=_trace())
    except (ArithmeticError, MemoryError, RecursionError) as exc:
        why = one_line(f"{label}: cannot compute ({type(exc).__name__}: {_exc_text(exc)})", 1000)
        return CheckResult(file=source, error=why, trace=_trace())
    except Exception as exc:  # a bug: report it for this input, keep the batch going
        why = f"{label}: internal error ({type(exc).__name__}: {_exc_text(exc)}); please report it"
        return CheckResult(file=source, error=one_line(why, 1000), internal=True, trace=_trace())


def _trace() -> str | None:
    """The traceback of the exception being handled, bounded (``--debug`` prints it)."""
    import traceback

    try:
        return "".join(traceback.format_exc(limit=30))[-20_000:]
    except (RecursionError, MemoryError):
        return None


def _exc_text(exc: BaseException) -> str:
    """A bounded description of an exception (its ``str`` could be huge or fail)."""
    try:
        return one_line(str(exc), 200)
    except Exception:
        return "?"


def _stdin_text(data: bytes) -> str:
    """Standard input under the rules of a file: at most 1 MiB, strict UTF-8, no NUL."""
    from overcon_cli.data.safe_yaml import MAX_BYTES, decode_utf8

    if len(data) > MAX_BYTES:
        raise InputError("<stdin>", None, f"input too large (more than {MAX_BYTES >> 20} MiB)")
    return decode_utf8(data, "<stdin>")


def problem_result(source: str, problem: str) -> CheckResult:
    """The error record of an input that gave nothing to check (see :func:`expand_inputs`).

    Examples
    --------
    >>> problem_result("d", "no *.yaml file in this directory").error
    'd: no *.yaml file in this directory'
    """
    return CheckResult(file=source, error=str(InputError(source, None, problem)))
