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
from dataclasses import dataclass, replace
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
    "expand_inputs",
    "holds",
    "member_of",
    "printed_rows",
    "synthesize",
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

    @property
    def mobile(self) -> bool:
        """True only when the linkage was read and moves genuinely."""
        return self.closure is not None and self.closure.mobile

    def to_record(self) -> dict[str, Any]:
        """Plain-data form: the same keys whether the check succeeded or failed."""
        c, p = self.closure, self.params
        rec: dict[str, Any] = dict.fromkeys(_RECORD_KEYS)
        rec.update(
            file=self.file,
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
            rec.update(
                name=p.name, params=p.to_mapping("deg"), scale=p.scale, coefficients=rrrs.coefficients(p)
            )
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
        return rec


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


def check_params(
    catalog: Catalog, p: rrrs.RRRSParams, file: str, samples: int = 3600, tol: float = 1e-9
) -> CheckResult:
    """Solve the closure of ``p`` and name its families when it moves."""
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        c = rrrs.solve(p, samples=samples, tol=tol)
        fams = member_of(catalog, p) if c.mobile else ()
        rows = printed_rows(catalog, p)
    return CheckResult(file, p, c, fams, rows)


def check_input(
    catalog: Catalog, source: str, samples: int = 3600, tol: float = rrrs.DEFAULT_TOL, text: str | None = None
) -> CheckResult:
    """Read and check one input (a file, or ``text`` read from stdin); never raises.

    A bad input gives a result carrying its one-line error; a failure of the computation is an
    error of that input too, marked ``internal`` when it is not a numeric limit of the data.
    """
    try:
        if text is None and os.path.isdir(source):
            why = "not a regular file (a directory; use --recursive to check the YAML files in it)"
            return CheckResult(source, error=str(InputError(source, None, why)))
        p = parse_params(text, "<stdin>") if text is not None else load_params(source)
        return check_params(catalog, p, source, samples, tol)
    except OverconError as exc:
        return CheckResult(source, error=str(exc))
    except (ArithmeticError, MemoryError, RecursionError) as exc:
        why = one_line(f"{source}: cannot compute ({type(exc).__name__}: {exc})")
        return CheckResult(source, error=why)
    except Exception as exc:  # a bug: report it for this input, keep the batch going
        why = one_line(f"{source}: internal error ({type(exc).__name__}: {exc}); please report it")
        return CheckResult(source, error=why, internal=True)


def expand_inputs(args: Sequence[str], recursive: bool) -> Iterator[str]:
    """The inputs of ``check-rrrs``: each argument, ``-`` for stdin, a directory's YAML files with
    ``recursive`` (sorted, symbolic links to directories not followed)."""
    for arg in args:
        if recursive and arg != STDIN and os.path.isdir(arg):
            for root, dirs, files in os.walk(arg, followlinks=False):
                dirs.sort()
                for name in sorted(files):
                    if name.endswith(YAML_SUFFIXES):
                        yield str(Path(root) / name)
        else:
            yield arg
