"""The Table 2 families of RRRS linkages: which a linkage belongs to, and members built from keys.

A family's conditions are the catalog's (``derived`` from Eq. 25, and the ``published`` Table 2
rows as printed). Membership is decided like mobility: every condition, evaluated from the exact
frame-free dimensions, must vanish within ``IDENTITY_FACTOR`` times a first-order bound of what
rounding those dimensions can do to it (scale-free, unchanged by a frame shift).

>>> from overcon_cli.data.catalog import load_catalog
>>> cat = load_catalog()
>>> p = synthesize(cat, "new-asymmetric", {"alpha46": 70.0, "s": 0.5})
>>> member_of(cat, p)
('new-asymmetric',)
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import TYPE_CHECKING, Protocol

import numpy as np

from overcon_cli.kinematics.numeric import IDENTITY_FACTOR
from overcon_cli.kinematics.precise import Precise, precise
from overcon_cli.kinematics.rrrs import solve
from overcon_cli.kinematics.rrrs.families import BUILDERS, SynthesisError
from overcon_cli.kinematics.rrrs.intrinsic import intrinsic
from overcon_cli.model.errors import short_repr

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog, FamilyCondition, RRRSFamily
    from overcon_cli.model.rrrs import RRRSParams
    from overcon_cli.model.types import AngleUnit

__all__ = [
    "MAX_SETTING_ANGLE_DEG",
    "MAX_SETTING_LENGTH",
    "FamilySource",
    "condition_residuals",
    "holds",
    "is_member",
    "member_of",
    "printed_rows",
    "synthesize",
]

MAX_SETTING_ANGLE_DEG = 360.0  #: largest |angle| a family key takes, degrees
MAX_SETTING_LENGTH = 1e12  #: largest |length| a family key takes


class FamilySource(Protocol):
    """What membership needs of the catalog: its Table 2 families (a Catalog has them)."""

    @property
    def rrrs_families(self) -> Sequence[RRRSFamily]: ...


def condition_residuals(conds: Sequence[FamilyCondition], p: RRRSParams) -> list[float]:
    """``|lhs - rhs| / scale**dim`` of each condition, from the exact dimensions (membership is
    :func:`holds`).

    Parameters
    ----------
    conds : sequence of FamilyCondition
        Conditions of a family.
    p : RRRSParams
        The linkage.

    Returns
    -------
    list of float
        One scale-free residual per condition.
    """
    vals = _symbols(p)
    return [abs(precise(c.formula.value(vals)).f) for c in conds]


def holds(conds: Sequence[FamilyCondition], p: RRRSParams) -> bool:
    """Whether every condition vanishes within ``IDENTITY_FACTOR`` times its rounding bound.

    The names are the exact frame-free dimensions of ``p`` over its link scale (60 digits), each
    uncertain by half an ulp, as for the closure itself; ``a13`` and ``zc`` (which only the
    printed Table 2 rows use) are the frame's own.

    Parameters
    ----------
    conds : sequence of FamilyCondition
        Conditions of a family.
    p : RRRSParams
        The linkage.

    Returns
    -------
    bool
        The same test that decides mobility: scale-free, unchanged by a frame shift.
    """
    return _holds(conds, _symbols(p))


def _symbols(p: RRRSParams) -> dict[str, Precise]:
    """The names of the family conditions for ``p``: its exact frame-free dimensions."""
    return intrinsic(p).data(normalize_signs=True)


def _holds(conds: Sequence[FamilyCondition], vals: Mapping[str, Precise]) -> bool:
    return all(precise(c.formula.value(vals)).zero(IDENTITY_FACTOR) for c in conds)


def is_member(fam: RRRSFamily, p: RRRSParams) -> bool:
    """``p`` meets the family's conditions of genuine motion and none of its idle sub-families."""
    return _is_member(fam, _symbols(p))


def _is_member(fam: RRRSFamily, vals: Mapping[str, Precise]) -> bool:
    return _holds(fam.derived, vals) and not any(_holds(s, vals) for s in fam.idle_if)


def member_of(catalog: FamilySource, p: RRRSParams) -> tuple[str, ...]:
    """Ids of every family whose genuine-motion conditions hold for ``p`` (its symbols formed once
    for all families)."""
    vals = _symbols(p)
    return tuple(f.id for f in catalog.rrrs_families if _is_member(f, vals))


def printed_rows(catalog: FamilySource, p: RRRSParams) -> tuple[str, ...]:
    """Ids of the families whose Table 2 row, as printed, holds for ``p``."""
    vals = _symbols(p)
    return tuple(f.id for f in catalog.rrrs_families if _holds(f.published, vals))


def _is_angle(key: str) -> bool:
    return key.startswith("alpha") or key == "phi"


def _setting(fam: RRRSFamily, key: str, value: object, unit: AngleUnit) -> float:
    """One family key's value, checked, angles converted to degrees."""
    if key not in fam.keys:
        raise SynthesisError(
            f"{key}: not a key of family {fam.id} (its keys: {', '.join(sorted(fam.keys))})", key=key
        )
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise SynthesisError(f"{key}: must be a finite number, got {short_repr(value)}", key=key)
    v = math.degrees(value) if _is_angle(key) and unit == "rad" else float(value)
    limit, what = (
        (MAX_SETTING_ANGLE_DEG, "|angle| <= 360 degrees")
        if _is_angle(key)
        else (MAX_SETTING_LENGTH, "|length| <= 1e12")
    )
    if abs(v) > limit:
        raise SynthesisError(f"{key}: out of range ({what})", key=key)
    return v


def synthesize(
    catalog: Catalog,
    family: str,
    overrides: Mapping[str, float] | None = None,
    name: str | None = None,
    check: bool = True,
    *,
    unit: AngleUnit = "deg",
) -> RRRSParams:
    """A genuinely mobile linkage of a family from its keys.

    Parameters
    ----------
    catalog : Catalog
        Holds the families (keys, defaults, conditions).
    family : str
        The family id.
    overrides : mapping, optional
        Values of the family's keys replacing its defaults.
    name : str, optional
        The linkage's name (default: the family id).
    check : bool
        Solve the closure and refuse a linkage that is not mobile.
    unit : {"deg", "rad"}, keyword-only
        Unit of the angles among ``overrides`` (the catalog's defaults are in degrees).

    Returns
    -------
    RRRSParams
        The linkage.

    Raises
    ------
    SynthesisError
        With a one-line reason naming the key (``key`` set): not a key of the family, not finite,
        out of range; or a placement that does not move genuinely (checked with
        :func:`~overcon_cli.kinematics.rrrs.solve`).
    """
    fam = catalog.family(family)
    given = dict(overrides or {})
    vals = dict(fam.defaults)
    vals.update({k: _setting(fam, k, v, unit) for k, v in given.items()})
    if "a57" in given and "s" in vals and "s" not in given:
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
        c = solve(p, samples=720)
    if not c.mobile:
        raise SynthesisError(f"{family}: not genuinely mobile ({c.verdict}: {c.reason})")
    return p
