"""What a cached certificate must be before it is believed: its schema, and its witness re-checked.

A certificate read back from the cache (:mod:`overcon_cli.data.cache`) is used only when

1. it has exactly the keys of a certificate, each of its type (booleans are booleans, integers
   are not floats) and in its range (DoFs within 0..M, joints and links within 1..n), declared
   once per record in :data:`CERTIFICATION_FIELDS`, :data:`GROUND_FIELDS`,
   :data:`ACTUATION_FIELDS`, :data:`PATH_POINT_FIELDS` and :data:`WITNESS_FIELDS` (a new field
   of the record is a new line there);
2. it agrees with what its bonding implies: id, relation, seed and trials; the mobility it
   claims; its ground links (one per orbit of the loop's symmetries), their legs; the reason of a
   candidate no relation covers;
3. its witness, re-checked at its own configuration
   (:func:`~overcon_cli.kinematics.witness.check_witness`), shows what it claims: the
   instantaneous mobility, a closure that holds to second order (not a shaky loop), and per
   ground link the ee DoF and the legs' redundancy.

What was measured along the certified paths (path length, residuals, the motors' singularities)
cannot be re-checked cheaply: it is checked for its schema, and kept by the cache's digest.

Anything else raises :class:`~overcon_cli.data.fields.Invalid` with the reason; the caller
recomputes the certificate.

>>> from overcon_cli.data.catalog import load_catalog
>>> from overcon_cli.design.certification import certify_bonding
>>> from overcon_cli.design.enumeration import enumerate_bondings
>>> b = enumerate_bondings(load_catalog(), [2], ["angular"]).bondings[0]
>>> rec = certify_bonding(b).to_record()
>>> read_certification(rec, b, seed=0, trials=1).certified
True
>>> read_certification({**rec, "certified": "true"}, b, seed=0, trials=1)
Traceback (most recent call last):
...
overcon_cli.data.fields.Invalid: certified: must be bool, got str
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from overcon_cli.data.fields import Field, Invalid, is_int, read_fields
from overcon_cli.design.certification import Certification, uncovered_reason
from overcon_cli.design.enumeration import NO_RELATION
from overcon_cli.kinematics.se3 import legs

if TYPE_CHECKING:
    from overcon_cli.design.enumeration import Bonding

__all__ = [
    "ACTUATION_FIELDS",
    "CERTIFICATION_FIELDS",
    "GROUND_FIELDS",
    "PATH_POINT_FIELDS",
    "WITNESS_FIELDS",
    "read_certification",
]

UNIT_TOL = 1e-9  # |direction| of a stored witness axis is 1 within this


@dataclass(frozen=True)
class _Context:
    """What the bonding implies about its certificate."""

    bonding: Bonding
    seed: int
    trials: int
    ident: str
    relation: str | None

    @property
    def n(self) -> int:
        return self.bonding.n

    @property
    def m(self) -> int:
        return self.bonding.mobility


def _count(limit: str) -> Any:
    """A check of an int within 0..``getattr(context, limit)`` (``n`` joints, ``m`` DoF)."""

    def check(v: Any, ctx: _Context) -> int:
        top = int(getattr(ctx, limit))
        if not 0 <= v <= top:
            raise Invalid(f"must be within 0..{top}, got {v}")
        return int(v)

    return check


def _equal(attr: str) -> Any:
    def check(v: Any, ctx: _Context) -> Any:
        want = getattr(ctx, attr)
        if v != want:
            raise Invalid(f"must be {want!r}")
        return v

    return check


def _finite_nonneg(v: Any, _: _Context) -> float:
    if not math.isfinite(v) or v < 0:
        raise Invalid("must be a finite number >= 0")
    return float(v)


def _joints(v: Any, ctx: _Context) -> list[int]:
    if not all(is_int(j) and 1 <= j <= ctx.n for j in v) or len(set(v)) != len(v):
        raise Invalid(f"must be distinct joint numbers 1..{ctx.n}")
    return list(v)


def _pairs(v: Any, ctx: _Context) -> list[list[int]]:
    if not all(isinstance(p, list) and len(p) == 2 for p in v):
        raise Invalid("must be a list of joint pairs")
    return [_joints(p, ctx) for p in v]


def _path_numbers(v: Any, _: _Context) -> list[int]:
    if not all(is_int(k) and k >= 1 for k in v):
        raise Invalid("must be path numbers >= 1")
    return list(v)


def _two_bools(v: Any, _: _Context) -> list[bool]:
    if len(v) != 2 or not all(isinstance(x, bool) for x in v):
        raise Invalid("must be two booleans")
    return list(v)


def _axes(v: Any, ctx: _Context) -> list[list[float]]:
    if len(v) != ctx.n:
        raise Invalid(f"must hold the {ctx.n} joint axes")
    for row in v:
        ok = isinstance(row, list) and len(row) == 6
        ok = ok and all(
            isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in row
        )
        if not ok or abs(math.hypot(*row[3:]) - 1.0) > UNIT_TOL:
            raise Invalid("each axis is [px, py, pz, ux, uy, uz] with a unit direction")
    return [list(map(float, row)) for row in v]


def _ints(v: Any) -> bool:
    """A list of ints (no bool, no float that equals an int)."""
    return isinstance(v, list) and all(is_int(x) for x in v)


def _ee_joints(v: Any, ctx: _Context) -> list[int]:
    k = ctx.bonding.loop.ee_link
    if k is None or not _ints(v) or v != [k, k % ctx.n + 1]:
        raise Invalid("must be the joints of the bonding's end-effector link")
    return list(v)


def _ground(v: Any, ctx: _Context) -> int:
    if v not in ctx.bonding.loop.distinct_grounds():
        raise Invalid("must be a ground link of the loop (one per orbit of its symmetries)")
    return int(v)


def _record_list(fields: tuple[Field, ...]) -> Any:
    def check(v: Any, ctx: _Context) -> list[dict[str, Any]]:
        if not all(isinstance(x, dict) for x in v):
            raise Invalid("must be a list of mappings")
        return [read_fields(fields, x, ctx, _fail) for x in v]

    return check


def _record(fields: tuple[Field, ...]) -> Any:
    return lambda v, ctx: read_fields(fields, v, ctx, _fail) if v else {}


def _no(what: str) -> Any:
    raise Invalid(f"must be {what}")


def _fail(key: str | None, why: str) -> Invalid:
    return Invalid(why if key is None else f"{key}: {why}")


#: The keys of a stored witness (:func:`~overcon_cli.kinematics.certify.to_witness`).
WITNESS_FIELDS: tuple[Field, ...] = (Field("axes", list, _axes), Field("ee_link", list, _ee_joints))


def _at_least(lo: int) -> Any:
    return lambda v, _: v if v >= lo else _no(f">= {lo}")


def _angles(v: Any, ctx: _Context) -> list[float]:
    ok = len(v) == ctx.n and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)
    if not ok or not all(math.isfinite(x) for x in v):
        raise Invalid(f"must be {ctx.n} finite joint angles")
    return [float(x) for x in v]


def _motors(v: Any, ctx: _Context) -> list[int]:
    if len(v) != ctx.m:
        raise Invalid(f"must name M = {ctx.m} joints")
    return _joints(v, ctx)


def _legs(v: Any, _: _Context) -> list[list[int]]:
    if len(v) != 2 or not all(_ints(x) for x in v):
        raise Invalid("must be two lists of joints")
    return [list(x) for x in v]


#: The keys of a point on a certified path (:meth:`~overcon_cli.design.actuation.PathPoint.to_record`).
PATH_POINT_FIELDS: tuple[Field, ...] = (
    Field("path", int, _at_least(1)),
    Field("turn", (int, float), _finite_nonneg),
    Field("theta", list, _angles),
)

#: The keys of the motors of a ground choice (:meth:`~overcon_cli.design.actuation.Actuation.to_record`).
ACTUATION_FIELDS: tuple[Field, ...] = (
    Field("motors", list, _motors),
    Field("min_sigma", (int, float), _finite_nonneg),
    Field("singular_at", list, _record_list(PATH_POINT_FIELDS)),
    Field("admissible_sets", int, _at_least(0)),
    Field("base_mounted", int, _count("m")),
)

#: The keys of a ground choice (:meth:`~overcon_cli.design.certification.GroundChoice.to_record`).
GROUND_FIELDS: tuple[Field, ...] = (
    Field("ground_link", int, _ground),
    Field("legs", list, _legs),
    Field("leg_redundant", list, _two_bools),
    Field("ee_dof", int, _count("m")),
    Field("actuation", dict, lambda v, ctx: read_fields(ACTUATION_FIELDS, v, ctx, _fail), optional=True),
    Field("ee_singular_at", list, _record_list(PATH_POINT_FIELDS)),
)

#: The keys of a certificate (:meth:`~overcon_cli.design.certification.Certification.to_record`);
#: those of the numeric certificate are absent for a candidate that was not built.
CERTIFICATION_FIELDS: tuple[Field, ...] = (
    Field("id", str, _equal("ident")),
    Field("relation", str, optional=True),
    Field("certified", bool),
    Field("reason", str, optional=True, default=""),
    Field("expected_mobility", int, _equal("m"), optional=True),
    Field("instantaneous_mobility", int, _count("n"), optional=True),
    Field("finite_mobility", int, _count("n"), optional=True),
    Field("path_rad", (int, float), _finite_nonneg, optional=True),
    Field("bounded_paths", list, _path_numbers, optional=True),
    Field("locked_joints", list, _joints, optional=True),
    Field("idle_pairs", list, _pairs, optional=True),
    Field("max_residual", (int, float), _finite_nonneg, optional=True),
    Field("ee_dof", int, _count("m"), optional=True),
    Field("ground_choices", list, _record_list(GROUND_FIELDS)),
    Field("witness", dict, _record(WITNESS_FIELDS)),
    Field("seed", int, _equal("seed")),
    Field("trials", int, _equal("trials")),
)
_NUMERIC = [f.key for f in CERTIFICATION_FIELDS[4:12]]  # what certify() measured


def _consistent(v: dict[str, Any], ctx: _Context) -> None:
    """What the fields must say together and with the bonding."""
    b, measured = ctx.bonding, [v[k] is not None for k in _NUMERIC]
    if v["relation"] != ctx.relation:
        raise Invalid(f"relation: must be {ctx.relation!r}")
    if any(measured) and not all(measured):
        raise Invalid("the numeric certificate is incomplete")
    if v["certified"] != (not v["reason"]):
        raise Invalid("a certificate is certified exactly when it gives no reason")
    if b.loop.junction == NO_RELATION:
        want = uncovered_reason(b.loop, b.mobility, v["finite_mobility"])
        if v["certified"] or v["reason"] != want:
            raise Invalid("a candidate no relation covers is not certified, for the reason of its blocks")
    if any(measured) != bool(v["witness"]):
        raise Invalid("a witness goes with a numeric certificate, and only with one")
    for g in v["ground_choices"]:
        if g["legs"] != [list(x) for x in legs(ctx.n, b.loop.ee_link or 0, g["ground_link"])]:
            raise Invalid(f"ground_choices: the legs of ground link {g['ground_link']} are not its legs")
    if not v["certified"]:
        if v["ground_choices"] or v["ee_dof"] is not None:
            raise Invalid("only a certified bonding has ground choices and an ee DoF")
        return
    grounds = [g["ground_link"] for g in v["ground_choices"]]
    if tuple(grounds) != b.loop.distinct_grounds():
        raise Invalid("ground_choices must hold each distinct ground link once, in order")
    if v["ee_dof"] != max((g["ee_dof"] for g in v["ground_choices"]), default=None):
        raise Invalid("ee_dof must be the largest over the ground choices")
    claims = (v["instantaneous_mobility"], v["finite_mobility"], v["locked_joints"], v["idle_pairs"])
    if claims != (b.mobility, b.mobility, [], []):
        raise Invalid(f"a certified bonding moves with M = {b.mobility}, no joint locked, no pair idle")


def _recheck(v: dict[str, Any], ctx: _Context) -> None:
    """The witness shows, at its own configuration, what the certificate claims."""
    from overcon_cli.kinematics.certify import from_witness
    from overcon_cli.kinematics.witness import SECOND_ORDER_TOL, check_witness

    if not v["witness"]:
        return
    grounds = [g["ground_link"] for g in v["ground_choices"]]
    w = check_witness(*from_witness(v["witness"]), ctx.bonding.loop.ee_link, grounds)
    if w.mobility != v["instantaneous_mobility"]:
        raise Invalid(
            f"the witness has instantaneous mobility {w.mobility}, not {v['instantaneous_mobility']}"
        )
    if not v["certified"]:
        return
    if w.second_order > SECOND_ORDER_TOL:
        raise Invalid(f"the witness does not close to second order (residual {w.second_order:.2g})")
    for g in v["ground_choices"]:
        k = g["ground_link"]
        if (w.ee_dof[k], list(w.redundant[k])) != (g["ee_dof"], g["leg_redundant"]):
            raise Invalid(
                f"ground link {k}: the witness gives ee DoF {w.ee_dof[k]}, legs redundant {w.redundant[k]}"
            )


def read_certification(record: Any, bonding: Bonding, *, seed: int, trials: int) -> Certification:
    """A cached certificate of ``bonding``, validated and re-checked against its witness.

    Parameters
    ----------
    record : object
        What the cache holds (:meth:`~overcon_cli.design.certification.Certification.to_record`).
    bonding : Bonding
        The candidate it must certify.
    seed, trials : int, keyword-only
        The seed and number of geometries the certificate must have been computed with.

    Returns
    -------
    Certification
        The certificate.

    Raises
    ------
    Invalid
        With the first reason the record is not to be believed.
    """
    if not isinstance(record, dict):
        raise Invalid("a certificate is a mapping")
    relation = bonding.loop.junction if bonding.loop.junction != NO_RELATION else None
    ctx = _Context(bonding, seed, trials, bonding.id, relation)
    v = read_fields(CERTIFICATION_FIELDS, record, ctx, _fail)
    _consistent(v, ctx)
    _recheck(v, ctx)
    try:
        return Certification.from_record(record)
    except (KeyError, TypeError, ValueError, IndexError) as exc:  # a record the schema let through
        raise Invalid(f"cannot be read back ({type(exc).__name__})") from None
