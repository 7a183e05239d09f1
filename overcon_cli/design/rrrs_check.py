"""Checking RRRS linkages: the numeric closure joined with the catalog's Table 2 families.

A family names a linkage only when the closure says it moves; the conditions are the catalog's
(``derived`` from Eq. 25, and the ``published`` Table 2 rows as printed).

>>> from overcon_cli.data.catalog import load_catalog
>>> from overcon_cli.kinematics.families import synthesize
>>> r = check_params(load_catalog(), synthesize("new-asymmetric"), "p.yaml")
>>> r.mobile, r.families
(True, ('new-asymmetric',))
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from overcon_cli.data.params import load_params
from overcon_cli.kinematics import rrrs
from overcon_cli.model.errors import InputError

if TYPE_CHECKING:
    from collections.abc import Sequence

    from overcon_cli.data.catalog import Catalog, FamilyCondition

__all__ = ["FAMILY_TOL", "CheckResult", "check_file", "check_params", "holds", "member_of", "printed_rows"]

FAMILY_TOL = 1e-6


def condition_residuals(conds: Sequence[FamilyCondition], p: rrrs.RRRSParams) -> list[float]:
    """Residual of each condition divided by scale**dim."""
    vals, L = p.symbols(), p.scale
    return [abs(c.formula.residual(vals)) / L**c.dim for c in conds]


def holds(conds: Sequence[FamilyCondition], p: rrrs.RRRSParams, tol: float = FAMILY_TOL) -> bool:
    """Whether every condition holds to ``tol`` (scale-free)."""
    return all(r <= tol for r in condition_residuals(conds, p))


def member_of(catalog: Catalog, p: rrrs.RRRSParams, tol: float = FAMILY_TOL) -> tuple[str, ...]:
    """Ids of every family whose derived conditions hold for ``p``."""
    return tuple(f.id for f in catalog.rrrs_families if holds(f.derived, p, tol))


def printed_rows(catalog: Catalog, p: rrrs.RRRSParams, tol: float = FAMILY_TOL) -> tuple[str, ...]:
    """Ids of the families whose Table 2 row, as printed, holds for ``p``."""
    return tuple(f.id for f in catalog.rrrs_families if holds(f.published, p, tol))


@dataclass(frozen=True)
class CheckResult:
    """The check of one input: its closure and families, or the error that stopped it."""

    file: str
    params: rrrs.RRRSParams | None = None
    closure: rrrs.Closure | None = None
    families: tuple[str, ...] = ()
    table2_rows: tuple[str, ...] = ()
    error: str | None = None

    @property
    def mobile(self) -> bool:
        """True only when the linkage was read and moves."""
        return self.closure is not None and self.closure.mobile

    def to_record(self) -> dict[str, Any]:
        """Plain-data form: the same keys whether the check succeeded or failed."""
        c, p = self.closure, self.params
        return {
            "file": self.file,
            "name": p.name if p is not None else None,
            "mobile": self.mobile,
            "mobility": (1 if self.mobile else 0) if c is not None else None,
            "max_residual": c.max_residual if c is not None else None,
            "motion": [list(iv) for iv in c.motion] if c is not None else [],
            "full_rotation": c.full_rotation if c is not None else False,
            "branches": [
                {
                    "motion": [list(iv) for iv in b.motion],
                    "full_rotation": b.full_rotation,
                    "max_residual": float(b.residual.max()),
                }
                for b in c.branches
            ]
            if c is not None
            else [],
            "families": list(self.families),
            "table2_rows": list(self.table2_rows),
            "coefficients": rrrs.coefficients(p) if p is not None else None,
            "notes": list(c.notes) if c is not None else [],
            "error": self.error,
        }


def check_params(
    catalog: Catalog, p: rrrs.RRRSParams, file: str, samples: int = 3600, tol: float = 1e-9
) -> CheckResult:
    """Solve the closure of ``p`` and name its families when it moves."""
    c = rrrs.solve(p, samples=samples, tol=tol)
    fams = member_of(catalog, p) if c.mobile else ()
    rows = printed_rows(catalog, p) if c.mobile else ()
    return CheckResult(file, p, c, fams, rows)


def check_file(catalog: Catalog, path: str | Path, samples: int = 3600, tol: float = 1e-9) -> CheckResult:
    """Read and check one params file; a bad file gives a result carrying its error."""
    try:
        p = load_params(path)
    except InputError as exc:
        return CheckResult(str(path), error=str(exc))
    return check_params(catalog, p, str(path), samples, tol)
