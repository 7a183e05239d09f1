"""Synthesis of RRRS linkages of the Table 2 families: parameters that satisfy a family.

A family's conditions live in the catalog (``rrrs_families.yaml``); this module only builds
parameters that meet them. Whether a linkage moves is decided by the closure
(:func:`overcon_cli.kinematics.rrrs.solve`), never by the family.

>>> p = synthesize("new-asymmetric")
>>> round(p.a46 * math.sin(p.alpha24) - p.a24 * math.sin(p.alpha46), 12)
0.0
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import replace

from overcon_cli.kinematics.rrrs import RRRSParams
from overcon_cli.model.errors import DomainError

__all__ = ["SETTABLE", "SYNTH", "synthesize"]


# ------------------------------------------------------------------------------ synthesis

_DEFAULTS = {
    "a13": 0.3,
    "a24": 1.0,
    "a35": 0.2,
    "a46": 1.2,
    "a57": 0.6,
    "a68": 1.3,
    "alpha24": 40.0,
    "alpha46": 65.0,
    "phi": 30.0,
    "h": 0.5,
    "R": 1.0,
}


def _base(v: Mapping[str, float], **fixed: float) -> dict[str, float]:
    out = {k: v[k] for k in ("a13", "a24", "a35", "a46", "a57", "a68", "alpha24", "alpha46")}
    out.update(fixed)
    return out


def _place(d: dict[str, float], R: float, h: float, phi: float) -> RRRSParams:
    return RRRSParams(
        d["a13"],
        d["a24"],
        d["a35"],
        d["a46"],
        d["a57"],
        d["a68"],
        math.radians(d["alpha24"]),
        math.radians(d["alpha46"]),
        R * math.cos(math.radians(phi)),
        R * math.sin(math.radians(phi)),
        d["a13"] + h,
    )


def _need(cond: bool, why: str) -> None:
    if not cond:
        raise DomainError(why)


def _bennett_spherical(v: Mapping[str, float]) -> RRRSParams:
    d = _base(v, a24=0.0, a46=0.0, a35=0.0)
    r2 = d["a57"] ** 2 + d["a68"] ** 2 - v["h"] ** 2
    _need(r2 >= 0, "h^2 exceeds a57^2 + a68^2: the S centre cannot be placed")
    return _place(d, math.sqrt(r2), v["h"], v["phi"])


def _plano_spherical(v: Mapping[str, float]) -> RRRSParams:
    d = _base(v, alpha24=0.0, alpha46=0.0, a24=v.get("a24", 0.5))
    return _place(d, v["R"], d["a35"] + d["a57"], v["phi"])


def _harrisberger(v: Mapping[str, float]) -> RRRSParams:
    d = _base(v, alpha24=90.0, alpha46=90.0, a35=0.0)
    d["a46"] = d["a24"]
    return _place(d, d["a68"], d["a57"], v["phi"])


def _waldron(v: Mapping[str, float]) -> RRRSParams:
    d = _base(v, a35=0.0, a57=0.0)
    s24, s46 = math.sin(math.radians(d["alpha24"])), math.sin(math.radians(d["alpha46"]))
    _need(abs(s24) > 1e-9, "sin(alpha24) = 0: a46 = a24 S46 / S24 is singular")
    _need(d["a24"] > 0, "a24 must be > 0 (R = a46 a68 / a24)")
    d["a46"], d["a68"] = d["a24"] * abs(s46 / s24), d["a24"]
    return _place(d, d["a46"] * d["a68"] / d["a24"], 0.0, v["phi"])


def _symmetric(v: Mapping[str, float]) -> RRRSParams:
    d = _base(v, a35=0.0)
    d["alpha46"], d["a46"] = d["alpha24"], d["a24"]
    return _place(d, d["a68"], d["a57"], v["phi"])


def _asymmetric(v: Mapping[str, float]) -> RRRSParams:
    d = _base(v, a35=0.0)
    a24r, a46r = math.radians(d["alpha24"]), math.radians(d["alpha46"])
    _need(abs(math.sin(a24r)) > 1e-9, "sin(alpha24) = 0: a46 = a24 S46 / S24 is singular (Eq. 26)")
    _need(abs(math.cos(a24r)) > 1e-9, "cos(alpha24) = 0: zc and a68 of Eq. (26) are singular")
    _need(d["a24"] > 0, "a24 must be > 0 (R = a46 a68 / a24, Eq. 26)")
    d["a46"] = d["a24"] * abs(math.sin(a46r) / math.sin(a24r))
    d["a68"] = math.sqrt(d["a24"] ** 2 + d["a57"] ** 2 * math.tan(a24r) ** 2)
    h = d["a57"] * math.cos(a46r) / math.cos(a24r)
    return _place(d, d["a46"] * d["a68"] / d["a24"], h, v["phi"])


# family id -> (generator, keys the conditions determine)
SYNTH: dict[str, tuple[Callable[[Mapping[str, float]], RRRSParams], frozenset[str]]] = {
    "bennett-spherical": (_bennett_spherical, frozenset({"a24", "a46", "a35", "R", "xc", "yc", "zc"})),
    "bennett-plano-spherical": (_plano_spherical, frozenset({"alpha24", "alpha46", "xc", "yc", "zc", "h"})),
    "harrisberger-sphero-orthogonal": (
        _harrisberger,
        frozenset({"alpha24", "alpha46", "a35", "a46", "R", "xc", "yc", "zc", "h"}),
    ),
    "waldron-spherical-bennett": (
        _waldron,
        frozenset({"a35", "a57", "a46", "a68", "R", "xc", "yc", "zc", "h"}),
    ),
    "new-symmetric": (_symmetric, frozenset({"a35", "alpha46", "a46", "R", "xc", "yc", "zc", "h"})),
    "new-asymmetric": (_asymmetric, frozenset({"a35", "a46", "a68", "R", "xc", "yc", "zc", "h"})),
}
SETTABLE = frozenset(_DEFAULTS)


def synthesize(
    family: str, overrides: Mapping[str, float] | None = None, name: str | None = None
) -> RRRSParams:
    """Parameters that satisfy a family's conditions; angles in ``overrides`` are degrees.

    Raises
    ------
    DomainError
        When a key is unknown or fixed by the family, or where the formulas are singular.
    """
    if family not in SYNTH:
        raise DomainError(f"no synthesis rule for family '{family}'")
    gen, fixed = SYNTH[family]
    over = dict(overrides or {})
    for k in over:
        if k not in SETTABLE:
            raise DomainError(f"--set {k}: unknown key (settable: {', '.join(sorted(SETTABLE - fixed))})")
        if k in fixed:
            raise DomainError(f"--set {k}: determined by the conditions of {family}")
    for k in ("a24", "a46", "a68"):
        if over.get(k, 0.0) < 0:
            raise DomainError(f"--set {k}: link length must be >= 0")
    p = gen({**_DEFAULTS, **over})
    return replace(p, name=name or family)
