"""Checking RRRS linkages: the numeric closure joined with the catalog's Table 2 families.

A family names a linkage only when the closure says it moves; the conditions are the catalog's
(``derived`` from Eq. 25, and the ``published`` Table 2 rows as printed). Whatever goes wrong with
one input becomes that input's error; the rest of a batch is not affected.

>>> from overcon_cli.data.catalog import load_catalog
>>> cat = load_catalog()
>>> r = check_params(cat, synthesize(cat, "new-asymmetric"), "p.yaml")
>>> r.verdict if False else r.closure.verdict, r.families
('mobile', ('new-asymmetric',))
"""

from __future__ import annotations

import math
import os
import warnings
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from overcon_cli.data.params import load_params, parse_params
from overcon_cli.kinematics import rrrs
from overcon_cli.kinematics.rrrs.families import BUILDERS, SynthesisError
from overcon_cli.model.errors import InputError, OverconError, one_line, short_repr

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog, FamilyCondition, RRRSFamily

__all__ = [
    "CheckResult",
    "check_input",
    "check_params",
    "display_path",
    "expand_inputs",
    "finite_data",
    "holds",
    "member_of",
    "printed_rows",
    "problem_result",
    "synthesize",
    "unit_scaled",
]

STDIN = "-"
YAML_SUFFIXES = (".yaml", ".yml")


def normalized(p: rrrs.RRRSParams) -> rrrs.RRRSParams:
    """The same linkage with ``a24, a46, a68 >= 0`` (reversing a link is a change of description
    only: ``(a24, alpha24)`` is ``(-a24, -alpha24)``; family conditions use non-negative lengths)."""
    a24, al24, a46, al46 = p.a24, p.alpha24, p.a46, p.alpha46
    if a24 < 0:
        a24, al24 = -a24, -al24
    if a46 < 0:
        a46, al46 = -a46, -al46
    return replace(p, a24=a24, alpha24=al24, a46=a46, alpha46=al46, a68=abs(p.a68))


def _bounded_symbols(p: rrrs.RRRSParams) -> dict[str, rrrs.Bounded]:
    """The family names of ``p`` with first-order error bounds of the data."""
    u = rrrs.U
    out = {k: rrrs.Bounded(getattr(p, k), u * abs(getattr(p, k))) for k in rrrs.LENGTH_KEYS}
    out["zc"] = rrrs.Bounded(p.zc, u * abs(p.zc))
    out["h"] = rrrs.Bounded(p.h, u * (abs(p.zc) + abs(p.a13) + abs(p.h)))
    out["R"] = rrrs.Bounded(p.R, 2 * u * p.R)
    for name, ang in (("24", p.alpha24), ("46", p.alpha46)):
        sn, cs = math.sin(ang), math.cos(ang)
        out["S" + name] = rrrs.Bounded(sn, abs(cs) * u * abs(ang) + u * abs(sn))
        out["C" + name] = rrrs.Bounded(cs, abs(sn) * u * abs(ang) + u * abs(cs))
    return out


def condition_residuals(conds: Sequence[FamilyCondition], p: rrrs.RRRSParams) -> list[float]:
    """``|lhs - rhs| / scale**dim`` of each condition (for display; membership uses :func:`holds`)."""
    vals, L = normalized(p).symbols(), p.scale
    return [abs(c.formula.residual(vals)) / L**c.dim for c in conds]


def holds(conds: Sequence[FamilyCondition], p: rrrs.RRRSParams) -> bool:
    """Whether every condition vanishes within ``IDENTITY_FACTOR`` times its rounding bound
    (scale-free, unchanged by a frame shift: the same test that decides mobility)."""
    vals = _bounded_symbols(normalized(p))
    return all(_as_bounded(c.formula.value(vals)).zero(rrrs.IDENTITY_FACTOR) for c in conds)


def _as_bounded(v: Any) -> rrrs.Bounded:
    return v if isinstance(v, rrrs.Bounded) else rrrs.Bounded(float(v), 0.0)


def is_member(fam: RRRSFamily, p: rrrs.RRRSParams) -> bool:
    """``p`` meets the family's conditions of genuine motion and none of its idle sub-families."""
    return holds(fam.derived, p) and not any(holds(s, p) for s in fam.idle_if)


def member_of(catalog: Catalog, p: rrrs.RRRSParams) -> tuple[str, ...]:
    """Ids of every family whose genuine-motion conditions hold for ``p``."""
    return tuple(f.id for f in catalog.rrrs_families if is_member(f, p))


def printed_rows(catalog: Catalog, p: rrrs.RRRSParams) -> tuple[str, ...]:
    """Ids of the families whose Table 2 row, as printed, holds for ``p``."""
    return tuple(f.id for f in catalog.rrrs_families if holds(f.published, p))


def synthesize(
    catalog: Catalog,
    family: str,
    overrides: Mapping[str, float] | None = None,
    name: str | None = None,
    check: bool = True,
) -> rrrs.RRRSParams:
    """A genuinely mobile linkage of a family from its settable keys (angles in degrees).

    Raises
    ------
    SynthesisError
        With a one-line reason: unknown key, non-finite or out-of-range value, or a placement
        that does not move genuinely (checked with :func:`~overcon_cli.kinematics.rrrs.solve`).
    """
    fam = catalog.family(family)
    vals = dict(fam.defaults)
    for k, v in (overrides or {}).items():
        if k not in fam.keys:
            raise SynthesisError(
                f"--set {k}: not settable for {family} (settable: {', '.join(sorted(fam.keys))})"
            )
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise SynthesisError(f"--set {k}: must be a finite number, got {short_repr(v)}")
        angle = k.startswith("alpha") or k == "phi"
        if abs(v) > (360.0 if angle else 1e12):
            raise SynthesisError(
                f"--set {k}: out of range ({'|angle| <= 360 degrees' if angle else '|length| <= 1e12'})"
            )
        vals[k] = float(v)
    if "a57" in (overrides or {}) and "s" in vals and "s" not in (overrides or {}):
        del vals["s"]  # a57 given instead of the position on the Bennett axis
    try:
        p = BUILDERS[family](vals)
    except SynthesisError as exc:
        raise SynthesisError(f"{family}: {exc}") from None
    except (ValueError, ArithmeticError) as exc:
        raise SynthesisError(f"{family}: cannot build the linkage ({exc})") from None
    p = replace(p, name=name or family)
    if not check:
        return p
    with np.errstate(all="ignore"):
        c = rrrs.solve(p, samples=720)
    if not c.mobile:
        raise SynthesisError(f"{family}: not genuinely mobile ({c.verdict}: {c.reason})")
    return p


@dataclass(frozen=True)
class CheckResult:
    """The check of one input: its closure and families, or the error that stopped it.

    ``internal`` marks an error that is a bug of the tool (reported, exit code 3), not of the input.
    """

    file: str
    params: rrrs.RRRSParams | None = None
    closure: rrrs.Closure | None = None
    families: tuple[str, ...] = ()
    table2_rows: tuple[str, ...] = ()
    error: str | None = None
    internal: bool = False
    coefficients: Mapping[str, float | None] | None = None
    trace: str | None = field(default=None, repr=False, compare=False)  # for --debug, not recorded

    @property
    def mobile(self) -> bool:
        """True only when the linkage was read and moves genuinely."""
        return self.closure is not None and self.closure.mobile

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
            d = c.to_dict()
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


def _coefficients(p: rrrs.RRRSParams) -> dict[str, float | None]:
    """The coefficients A..E of Eq. (24), ``None`` for one that overflows or cannot be computed."""
    try:
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            raw = rrrs.coefficients(p)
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


RESCALE_BEYOND = 2.0**32  #: link scales outside [1/RESCALE_BEYOND, RESCALE_BEYOND] are rescaled


def unit_scaled(p: rrrs.RRRSParams) -> rrrs.RRRSParams:
    """``p`` itself, or, when its link scale is beyond :data:`RESCALE_BEYOND` either way, the same
    linkage scaled by an exact power of two to a link scale in [0.5, 1).

    The closure, the verdict and the family conditions are scale-free, and multiplying by a
    power of two is exact in floating point, so nothing changes except that products of
    lengths (up to the fourth power in Eq. 24) no longer overflow or underflow.

    >>> from overcon_cli.kinematics.rrrs import RRRSParams
    >>> q = unit_scaled(RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5).scaled(1e90))
    >>> 0.5 <= q.scale < 1.0
    True
    """
    s = p.scale
    if 1.0 / RESCALE_BEYOND <= s <= RESCALE_BEYOND:
        return p
    return p.scaled(math.ldexp(1.0, -math.frexp(s)[1]))


def check_params(
    catalog: Catalog, p: rrrs.RRRSParams, file: str, samples: int = 3600, tol: float = 1e-9
) -> CheckResult:
    """Solve the closure of ``p`` and name its families when it moves (at a link scale near 1
    when ``p``'s is extreme, see :func:`unit_scaled`; the record keeps ``p``'s own numbers)."""
    q = unit_scaled(p)
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        c = rrrs.solve(q, samples=samples, tol=tol)
        fams = member_of(catalog, q) if c.mobile else ()
        rows = printed_rows(catalog, q)
    return CheckResult(file, p, c, fams, rows, coefficients=_coefficients(p))


def check_input(
    catalog: Catalog,
    source: str,
    samples: int = 3600,
    tol: float = rrrs.DEFAULT_TOL,
    text: str | bytes | None = None,
) -> CheckResult:
    """Read and check one input (a file, or ``text`` read from stdin); never raises.

    A bad input gives a result carrying its one-line error; a failure of the computation is an
    error of that input too, marked ``internal`` when it is not a numeric limit of the data.
    ``text`` given as bytes is held to the rules of a file (size limit, strict UTF-8, no NUL).
    Only ``KeyboardInterrupt`` and ``SystemExit`` pass through.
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
        return CheckResult(source, error=one_line(str(exc), 1000), trace=_trace())
    except (ArithmeticError, MemoryError, RecursionError) as exc:
        why = one_line(f"{label}: cannot compute ({type(exc).__name__}: {_exc_text(exc)})", 1000)
        return CheckResult(source, error=why, trace=_trace())
    except Exception as exc:  # a bug: report it for this input, keep the batch going
        why = f"{label}: internal error ({type(exc).__name__}: {_exc_text(exc)}); please report it"
        return CheckResult(source, error=one_line(why, 1000), internal=True, trace=_trace())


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
    return CheckResult(source, error=str(InputError(source, None, problem)))


def expand_inputs(args: Sequence[str], recursive: bool) -> Iterator[tuple[str, str | None]]:
    """The inputs of ``check-rrrs`` as ``(source, problem)``: each argument, ``-`` for stdin, a
    directory's YAML files with ``recursive`` (sorted, symbolic links to directories not
    followed). ``problem`` is None, or why a directory gave no file to check: a directory
    without YAML files, or one that cannot be read, is an input error, never silently nothing.

    Examples
    --------
    >>> list(expand_inputs(["a.yaml", "-"], recursive=False))
    [('a.yaml', None), ('-', None)]
    """
    for arg in args:
        if not (recursive and arg != STDIN and os.path.isdir(arg)):
            yield arg, None
            continue
        found = 0
        unreadable: list[OSError] = []
        for root, dirs, files in os.walk(arg, onerror=unreadable.append, followlinks=False):
            dirs.sort()
            for name in sorted(files):
                if name.endswith(YAML_SUFFIXES):
                    found += 1
                    yield str(Path(root) / name), None
        for err in unreadable:
            where = str(err.filename) if err.filename is not None else arg
            yield where, f"cannot read the directory ({err.strerror or err})"
        if not found and not unreadable:
            yield arg, f"no {' or '.join('*' + x for x in YAML_SUFFIXES)} file in this directory"
