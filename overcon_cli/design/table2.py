"""Table 2's printed rows built literally: what a placement that meets a printed row measures.

The catalog keeps each family's row as printed (``published``) beside the conditions of genuine
motion (``derived``, from Eq. 25). A printed row is a set of equations in the linkage's
dimensions; this module builds placements that meet it, to rounding, and solves their closure:

1. start from the family's genuine member (the ``synth-rrrs`` defaults), perturbed by a seeded
   random step of 5 % in every dimension;
2. Gauss-Newton (minimum-norm steps, central-difference Jacobian) onto the printed equations;
3. dimensions within 1e-9 of zero, and twists within 1e-9 rad of a multiple of 90 degrees, are
   set exactly (a printed ``a35 = 0`` or ``C24 = 0``), and Newton polishes the others;
4. a placement counts only when every printed equation holds to rounding
   (:func:`~overcon_cli.design.rrrs_families.holds`, the test that decides membership); its closure
   verdict (:func:`~overcon_cli.kinematics.rrrs.solve`) is what the printed row measures.

Overconstrained mobility is a property of exact dimensions, hence step 4: a placement 1e-16 off
the printed equations is not a placement of the row.

>>> from overcon_cli.data.catalog import load_catalog
>>> row = measure_printed_row(load_catalog(), "harrisberger-sphero-orthogonal", wanted=1)
>>> row.verdicts, row.member_meets_row
(('idle',), False)
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from overcon_cli.design.rrrs_families import holds, synthesize
from overcon_cli.kinematics import rrrs

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog, FamilyCondition

__all__ = ["PrintedRow", "measure_printed_row", "printed_placement"]

KEYS = ("a13", "a24", "a35", "a46", "a57", "a68", "alpha24", "alpha46", "xc", "yc", "zc")
STEP = 0.05  #: relative size of the random start off the genuine member
SNAP = 1e-9  #: values this close to 0 (twists: to a multiple of 90 degrees) are set exactly


@dataclass(frozen=True)
class PrintedRow:
    """What placements meeting one family's printed Table 2 row measure.

    Parameters
    ----------
    family : str
        The family id.
    tried : int
        Random starts tried.
    verdicts : tuple of str
        The closure verdict of each placement found that meets the printed row to rounding.
    reasons : tuple of str
        The one-line reason of each verdict.
    member_meets_row : bool
        Whether the family's genuine member (the ``synth-rrrs`` defaults) meets the printed row.
    """

    family: str
    tried: int
    verdicts: tuple[str, ...]
    reasons: tuple[str, ...]
    member_meets_row: bool

    @property
    def summary(self) -> str:
        """``idle (3 of 3 placements)``, or ``no placement found (24 tries)``.

        Examples
        --------
        >>> PrintedRow("f", 5, ("rigid", "rigid"), ("", ""), True).summary
        'rigid (2 of 2 placements)'
        """
        if not self.verdicts:
            return f"no placement found ({self.tried} tries)"
        counts = Counter(self.verdicts)
        k = len(self.verdicts)
        return ", ".join(
            f"{v} ({c} of {k} placement{'s' if k > 1 else ''})" for v, c in sorted(counts.items())
        )

    def to_record(self) -> dict[str, Any]:
        """Plain-data form: ``family``, ``tried``, ``verdicts``, ``reasons``, ``member_meets_row``."""
        return {
            "family": self.family,
            "tried": self.tried,
            "verdicts": list(self.verdicts),
            "reasons": list(self.reasons),
            "member_meets_row": self.member_meets_row,
        }


def _params(x: np.ndarray, name: str = "") -> rrrs.RRRSParams:
    a13, a24, a35, a46, a57, a68, al24, al46, xc, yc, zc = (float(v) for v in x)
    return rrrs.RRRSParams(a13, a24, a35, a46, a57, a68, al24, al46, xc, yc, zc, name)


def _residuals(conds: Sequence[FamilyCondition], x: np.ndarray) -> np.ndarray:
    p = _params(x)
    vals, scale = p.symbols(), p.scale
    return np.array([c.formula.residual(vals) / scale**c.dim for c in conds])


def _newton(conds: Sequence[FamilyCondition], x: np.ndarray, free: np.ndarray, steps: int) -> np.ndarray:
    for _ in range(steps):
        r = _residuals(conds, x)
        if not np.isfinite(r).all():
            return x
        jac = np.zeros((len(r), len(x)))
        for k in np.flatnonzero(free):
            h = 1e-7 * max(1.0, abs(x[k]))
            e = np.zeros(len(x))
            e[k] = h
            jac[:, k] = (_residuals(conds, x + e) - _residuals(conds, x - e)) / (2 * h)
        if not np.isfinite(jac).all():
            return x
        dx = np.linalg.lstsq(jac, -r, rcond=None)[0]
        x = x + dx
        if np.abs(dx).max() < 1e-17:
            break
    return x


def _snap(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Values near 0 (twists near a multiple of 90 degrees) set exactly, and which stay free."""
    x = x.copy()
    free = np.ones(len(x), dtype=bool)
    for k, key in enumerate(KEYS):
        target = round(x[k] / (math.pi / 2)) * (math.pi / 2) if key.startswith("alpha") else 0.0
        if abs(x[k] - target) < SNAP:
            x[k], free[k] = target, False
    return x, free


def printed_placement(
    conds: Sequence[FamilyCondition], start: rrrs.RRRSParams, rng: np.random.Generator
) -> rrrs.RRRSParams | None:
    """A placement near ``start`` that meets ``conds`` to rounding, or None (see the module notes).

    Parameters
    ----------
    conds : sequence of FamilyCondition
        The printed row's equations.
    start : RRRSParams
        Where to start (a random step of :data:`STEP` is taken first).
    rng : numpy.random.Generator
        Source of the random step.

    Returns
    -------
    RRRSParams or None
        The placement, or None when Newton did not reach the row to rounding.
    """
    x0 = np.array([getattr(start, k) for k in KEYS], dtype=float)
    x = x0 + STEP * max(1.0, start.scale) * rng.standard_normal(len(x0))
    with np.errstate(all="ignore"):
        x = _newton(conds, x, np.ones(len(x), dtype=bool), 40)
        x, free = _snap(x)
        x = _newton(conds, x, free, 10)
    if not np.isfinite(x).all():
        return None
    try:
        p = _params(x, start.name)
    except ValueError:
        return None
    return p if holds(conds, p) else None


def measure_printed_row(
    catalog: Catalog, family: str, seed: int = 0, wanted: int = 3, tries: int = 24
) -> PrintedRow:
    """Build up to ``wanted`` placements of a family's printed row and solve each.

    Parameters
    ----------
    catalog : Catalog
        Source of the family.
    family : str
        Family id.
    seed : int
        Seed of the random starts.
    wanted : int
        Placements to measure.
    tries : int
        Random starts at most.

    Returns
    -------
    PrintedRow
        The verdicts measured.
    """
    fam = catalog.family(family)
    member = synthesize(catalog, family)
    verdicts: list[str] = []
    reasons: list[str] = []
    tried = 0
    for t in range(tries):
        if len(verdicts) >= wanted:
            break
        tried = t + 1
        p = printed_placement(fam.published, member, np.random.default_rng([seed, t]))
        if p is None:
            continue
        with np.errstate(all="ignore"):
            c = rrrs.solve(p, samples=720)
        verdicts.append(c.verdict)
        reasons.append(c.reason)
    return PrintedRow(family, tried, tuple(verdicts), tuple(reasons), holds(fam.published, member))
