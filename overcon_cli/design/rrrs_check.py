"""Checking RRRS linkages: the numeric closure joined with the catalog's Table 2 families.

A family names a linkage only when the closure says it moves; the conditions are the catalog's
(``derived`` from Eq. 25, and the ``published`` Table 2 rows as printed). Whatever goes wrong with
one input becomes that input's error; the rest of a batch is not affected.

>>> from overcon_cli.data.catalog import load_catalog
>>> from overcon_cli.kinematics.families import synthesize
>>> r = check_params(load_catalog(), synthesize("new-asymmetric"), "p.yaml")
>>> r.mobile, r.families
(True, ('new-asymmetric',))
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from overcon_cli.data.params import load_params, parse_params
from overcon_cli.kinematics import rrrs
from overcon_cli.model.errors import InputError, OverconError, one_line

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog, FamilyCondition

__all__ = [
    "FAMILY_TOL",
    "CheckResult",
    "check_input",
    "check_params",
    "expand_inputs",
    "holds",
    "member_of",
    "printed_rows",
]

FAMILY_TOL = 1e-6
STDIN = "-"
YAML_SUFFIXES = (".yaml", ".yml")


def condition_residuals(conds: Sequence[FamilyCondition], p: rrrs.RRRSParams) -> list[float]:
    """Residual of each condition divided by scale**dim (``inf`` where it cannot be evaluated)."""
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
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        c = rrrs.solve(p, samples=samples, tol=tol)
        fams = member_of(catalog, p) if c.mobile else ()
        rows = printed_rows(catalog, p) if c.mobile else ()
    return CheckResult(file, p, c, fams, rows)


def check_input(
    catalog: Catalog, source: str, samples: int = 3600, tol: float = 1e-9, text: str | None = None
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
