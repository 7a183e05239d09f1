"""Synthesis of RRRS linkages of the Table 2 families: parameters that meet a family's conditions.

The conditions, settable keys and defaults of each family live in the catalog
(``rrrs_families.yaml``); this module only builds a linkage from the values of those keys (angles
in degrees), refusing placements that cannot move genuinely. Whether a linkage moves is decided by
the closure (:func:`overcon_cli.kinematics.rrrs.closure.solve`), never by the family.

Derivation of the families from Eq. (25) (``R > 0``, ``a68 != 0``): in the generic case
``a46 S46 != 0`` mobility is the identity A = B = C = D = E = 0 of Eq. (24): ``a35 = 0`` and
``r3 = 0``; A gives ``a46^2 S24^2 = a24^2 S46^2``, B gives ``h C24 = a57 C46`` and E gives
``R a24 = a46 a68``. ``r3 = 0`` factors as ``(S46^2 - S24^2) [(a68^2 - a24^2) C24^2 - a57^2 S24^2]``:
the symmetric branch or Eq. (26). These are a Bennett 4R on hinges 1, 2, 3 with the S centre on
its fourth axis at ``s = a57 / C24`` (Waldron's hybrid is ``s = 0``); the motion is idle where that
Bennett linkage is the folded one, ``sin(alpha46 - alpha24) = 0``. ``a46 = 0`` gives Bennett's
spherical hybrid, ``S46 = 0`` the plano-spherical one (docs/rrrs.md has the whole argument).

>>> v = {"a13": 0.3, "phi": 30.0, "a24": 1.0, "alpha24": 40.0, "alpha46": 65.0, "s": 0.8}
>>> p = BUILDERS["new-asymmetric"](v)
>>> round(p.a46 * math.sin(p.alpha24) - p.a24 * math.sin(p.alpha46), 12)
0.0
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from fractions import Fraction

from overcon_cli.kinematics.rrrs.params import RRRSParams
from overcon_cli.model.errors import DomainError

__all__ = ["BUILDERS", "SynthesisError"]


class SynthesisError(DomainError):
    """A family linkage cannot be built (bad key or value, or it would not move genuinely).

    Parameters
    ----------
    message : str
        One line; it names the key when the error is about one.
    key : str, optional
        The family key at fault (the command line names its flag with it).
    """

    def __init__(self, message: str, key: str | None = None) -> None:
        super().__init__(message)
        self.key = key


def _need(cond: bool, why: str) -> None:
    if not cond:
        raise SynthesisError(why)


def _place(
    a13: float,
    a24: float,
    a35: float,
    a46: float,
    a57: float,
    a68: float,
    al24: float,
    al46: float,
    R: float,
    h: float,
    phi: float,
) -> RRRSParams:
    """Build parameters from intrinsic ones; angles in degrees."""
    ph = math.radians(phi)
    return RRRSParams(
        a13, a24, a35, a46, a57, a68, al24, al46, R * math.cos(ph), R * math.sin(ph), a13 + h, unit="deg"
    )


def _height(a13: float, h: float) -> float:
    """The height the frame realises: with ``zc = a13 + h`` rounded to a float, ``zc - a13`` of
    the decimals the two are written as (their ``repr``), as a float. The dimensions that depend on
    ``h`` are computed from it, so a member stays exact however far ``a13`` moves the frame."""
    return float(Fraction(repr(a13 + h)) - Fraction(repr(a13)))


def _sd(deg: float) -> float:
    return math.sin(math.radians(deg))


def _cd(deg: float) -> float:
    return math.cos(math.radians(deg))


def _is_zero(x: float) -> bool:
    return abs(x) <= 1e-12


def _bennett_spherical(v: Mapping[str, float]) -> RRRSParams:
    _need(v["a68"] > 0, "a68 must be > 0 (a68 = 0 puts the S centre on hinge 3: idle)")
    _need(not _is_zero(_sd(v["alpha24"])), "sin(alpha24) = 0 makes hinges 1 and 2 coaxial (idle)")
    _need(not _is_zero(_sd(v["alpha46"])), "sin(alpha46) = 0 makes hinges 2 and 3 coaxial (idle)")
    h = _height(v["a13"], v["h"])
    r2 = v["a57"] ** 2 + v["a68"] ** 2 - h**2
    _need(r2 > 0, "h^2 >= a57^2 + a68^2: the S centre would lie on hinge 1 (R = 0) or cannot be placed")
    R = math.sqrt(r2)
    q0 = _cd(v["alpha24"]) * h - v["a57"] * _cd(v["alpha46"])
    _need(
        abs(q0) < v["a68"] * abs(_sd(v["alpha46"])) + abs(_sd(v["alpha24"])) * R,
        "|C24 h - a57 C46| >= a68 |S46| + |S24| R: Eq. (22) has no solution on an interval",
    )
    return _place(v["a13"], 0.0, 0.0, 0.0, v["a57"], v["a68"], v["alpha24"], v["alpha46"], R, h, v["phi"])


def _plano_spherical(v: Mapping[str, float]) -> RRRSParams:
    for k in ("a24", "a46", "a68", "R"):
        _need(v[k] > 0, f"{k} must be > 0 (a planar four-bar needs every link)")
    for k in ("alpha24", "alpha46"):
        _need(v[k] in (0.0, 180.0, -180.0), f"{k} must be 0 or 180 (parallel hinges)")
    c24, c46 = _cd(v["alpha24"]), _cd(v["alpha46"])
    links = sorted((v["a24"], v["a46"], v["a68"], v["R"]))
    _need(
        links[3] < links[0] + links[1] + links[2],
        "the longest link is not shorter than the sum of the "
        "other three: the four-bar a24, a46, a68, R cannot move",
    )
    h = _height(v["a13"], c24 * (v["a35"] + v["a57"] * c46))
    return _place(
        v["a13"],
        v["a24"],
        c24 * h - v["a57"] * c46,  # a35 again, from the height realised
        v["a46"],
        v["a57"],
        v["a68"],
        v["alpha24"],
        v["alpha46"],
        v["R"],
        h,
        v["phi"],
    )


def _harrisberger(v: Mapping[str, float]) -> RRRSParams:
    for k in ("alpha24", "alpha46"):
        _need(v[k] in (90.0, -90.0), f"{k} must be 90 or -90 (skew-perpendicular hinges)")
    _need(v["a24"] > 0 and v["a68"] > 0, "a24 and a68 must be > 0")
    _need(v["a57"] != 0, "a57 = 0 puts the linkage in its coaxial (idle) placement")
    s24, s46 = (1.0 if v[k] > 0 else -1.0 for k in ("alpha24", "alpha46"))
    h = _height(v["a13"], -v["a57"] * s24 * s46)
    return _place(
        v["a13"],
        v["a24"],
        0.0,
        v["a24"],
        -h * s24 * s46,
        v["a68"],
        v["alpha24"],
        v["alpha46"],
        v["a68"],
        h,
        v["phi"],
    )


def _bennett_twists(v: Mapping[str, float]) -> tuple[float, float]:
    s24, s46 = _sd(v["alpha24"]), _sd(v["alpha46"])
    _need(v["a24"] > 0, "a24 must be > 0")
    _need(not _is_zero(s24), "sin(alpha24) = 0: a46 = a24 S46 / S24 is singular")
    _need(not _is_zero(s46), "sin(alpha46) = 0: the Bennett linkage degenerates")
    _need(
        not _is_zero(math.sin(math.radians(v["alpha46"] - v["alpha24"]))),
        "sin(alpha46 - alpha24) = 0: folded Bennett linkage, hinge 3 on hinge 1 (idle)",
    )
    return s24, s46


def _waldron(v: Mapping[str, float]) -> RRRSParams:
    s24, s46 = _bennett_twists(v)
    a46 = v["a24"] * abs(s46 / s24)
    return _place(v["a13"], v["a24"], 0.0, a46, 0.0, v["a24"], v["alpha24"], v["alpha46"], a46, 0.0, v["phi"])


def _symmetric(v: Mapping[str, float]) -> RRRSParams:
    _need(v["a24"] > 0 and v["a68"] > 0, "a24 and a68 must be > 0")
    al46 = v.get("alpha46", 180.0 - v["alpha24"])
    _need(not _is_zero(_sd(v["alpha24"])), "sin(alpha24) = 0: hinges 1 and 2 parallel (see plano-spherical)")
    _need(
        _is_zero(math.sin(math.radians(v["alpha24"] + al46))),
        "alpha46 must be 180 - alpha24 or -alpha24 (alpha46 = alpha24 is the idle placement)",
    )
    sign = round(math.cos(math.radians(v["alpha24"] + al46)))
    _need(not (_is_zero(_cd(v["alpha24"])) and v["a57"] == 0), "alpha24 = 90 with a57 = 0 is idle")
    h = _height(v["a13"], v["a57"] * sign)
    return _place(
        v["a13"], v["a24"], 0.0, v["a24"], h * sign, v["a68"], v["alpha24"], al46, v["a68"], h, v["phi"]
    )


def _asymmetric(v: Mapping[str, float]) -> RRRSParams:
    s24, s46 = _bennett_twists(v)
    c24, c46 = _cd(v["alpha24"]), _cd(v["alpha46"])
    if "a57" in v and "s" in v:
        raise SynthesisError("set either s or a57, not both")
    if "a57" in v:
        _need(not _is_zero(c24), "cos(alpha24) = 0: a57 must be 0 there; set s instead")
        s = v["a57"] / c24
    else:
        s = v["s"]
    h = _height(v["a13"], s * c46)
    if not _is_zero(c46):
        s = h / c46  # the position on the Bennett axis that the realised height says
    a46 = v["a24"] * abs(s46 / s24)
    a68 = math.sqrt(v["a24"] ** 2 + (s * s24) ** 2)
    return _place(
        v["a13"],
        v["a24"],
        0.0,
        a46,
        s * c24,
        a68,
        v["alpha24"],
        v["alpha46"],
        a46 * a68 / v["a24"],
        h if not _is_zero(c46) else 0.0,
        v["phi"],
    )


BUILDERS: dict[str, Callable[[Mapping[str, float]], RRRSParams]] = {
    "bennett-spherical": _bennett_spherical,
    "bennett-plano-spherical": _plano_spherical,
    "harrisberger-sphero-orthogonal": _harrisberger,
    "waldron-spherical-bennett": _waldron,
    "new-symmetric": _symmetric,
    "new-asymmetric": _asymmetric,
}
