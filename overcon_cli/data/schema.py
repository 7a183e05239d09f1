"""What each catalog file may hold: one declarative :class:`Spec` per kind of entry.

A spec lists its entry's fields (:class:`~overcon_cli.data.fields.Field`: key, type, required or
optional, the rule that checks and converts the value) and the invariants that relate several
fields or other kinds (Eq. 30 for structural groups, Eq. 34 and Me <= 2 lambda for end-effector
chains, Eq. 33 for the examples). Rules and invariants raise
:class:`~overcon_cli.data.fields.Invalid` with the reason; the loader
(:mod:`overcon_cli.data.catalog`) adds the file, the entry and the key. Kinds are read in the
order of :data:`SPECS`, so a rule may look up any kind read before its own in :class:`Known`.

>>> [s.kind for s in SPECS][:3]
['bonding_rule', 'joint_conditions', 'relations']
>>> [f.key for f in spec("end_effector_chains").fields]
['id', 'number', 'name', 'joints', 'sum_f', 'me', 'source']
"""

from __future__ import annotations

import math
import random
from typing import Any

from overcon_cli.data import records as rec
from overcon_cli.data.fields import Check, Field, Invalid, Spec, choice, is_int, rule, str_map, strings, text
from overcon_cli.data.formula import Formula
from overcon_cli.model import mobility
from overcon_cli.model.conditions import DH_RELATIONS
from overcon_cli.model.errors import DomainError
from overcon_cli.model.loop import Block
from overcon_cli.model.rrrs import SYMBOLS
from overcon_cli.model.types import CLASSES, CONFIDENCES, STYLES

__all__ = ["SPECS", "Known", "spec"]

MAX_CONDITIONS = 50
MAX_IDLE_SETS = 20
_SYMBOLS = frozenset(SYMBOLS)  # the names of RRRSParams.symbols()


class Known:
    """What the loader has read so far: records by kind and the top-level values of each file."""

    def __init__(self) -> None:
        self.records: dict[str, tuple[Any, ...]] = {}
        self.top: dict[str, dict[str, Any]] = {}

    def index(self, *kinds: str) -> dict[str, Any]:
        """Records of ``kinds`` by id."""
        return {r.id: r for k in kinds for r in self.records.get(k, ())}

    @property
    def rule(self) -> rec.BondingRule:
        """The bonding rule."""
        rule: rec.BondingRule = self.records["bonding_rule"][0]
        return rule

    @property
    def block_kinds(self) -> frozenset[str]:
        """The block kinds of the joint conditions."""
        return frozenset(c.block_kind for c in self.records["joint_conditions"] if c.block_kind)


# --------------------------------------------------------------------------- rules of one value


def _per_style(v: Any, _: Known) -> dict[str, str]:
    if set(v) != set(STYLES) or not all(isinstance(x, str) for x in v.values()):
        raise Invalid(f"must give a string for each of {', '.join(STYLES)}")
    return dict(v)


def _block_kind(v: Any, known: Known) -> str:
    if not isinstance(v, str) or v not in known.block_kinds:
        raise Invalid(f"unknown block kind {str(v)[:20]!r} (known: {', '.join(sorted(known.block_kinds))})")
    return str(v)


def _kind_list(v: Any, known: Known) -> tuple[str, ...]:
    return tuple(_block_kind(k, known) for k in v)


def _kind_pair(v: Any, known: Known) -> tuple[str, str]:
    if len(v) != 2:
        raise Invalid("must name two block kinds")
    return (_block_kind(v[0], known), _block_kind(v[1], known))


def _blocks(v: Any, known: Known) -> tuple[Block, ...]:
    blocks = []
    for b in v:
        if not isinstance(b, dict) or set(b) != {"kind", "joints"}:
            raise Invalid("each block must be a mapping with 'kind' and 'joints'")
        joints = b["joints"]
        if not isinstance(joints, list) or not 0 < len(joints) <= 64 or not all(is_int(j) for j in joints):
            raise Invalid("block 'joints' must be a non-empty list of joint numbers")
        blocks.append(Block(_block_kind(b["kind"], known), tuple(joints)))
    if not blocks:
        raise Invalid("must not be empty")
    if sorted(j for b in blocks for j in b.joints) != list(range(1, sum(b.size for b in blocks) + 1)):
        raise Invalid("block joints must number the loop 1..n once each")
    for b in blocks:
        if list(b.joints) != list(range(b.joints[0], b.joints[0] + b.size)):
            raise Invalid(f"block {b.kind}{list(b.joints)} is not contiguous")
    return tuple(blocks)


def _ref(*kinds: str) -> Check:
    def check(v: Any, known: Known) -> str:
        if v not in known.index(*kinds):
            raise Invalid(f"unknown id {str(v)[:40]!r}")
        return str(v)

    return check


def _refs(*kinds: str) -> Check:
    one = _ref(*kinds)
    return lambda v, known: tuple(one(x, known) for x in v)


ID = Field("id", str, rule(bool, "must be a non-empty string"))
SOURCE = Field("source", str, rule(bool, "must be a non-empty string"))
CLASS = Field("class", str, choice(CLASSES), attr="cls")
CONFIDENCE = Field("confidence", str, choice(CONFIDENCES))
NAME = Field("name", str)
NUMBER = Field("number", int)
NOTE = Field("note", str, text, optional=True, default="")  # prose: where the project departs from the print


# --------------------------------------------------------------------------- bonding rule


def _lambda(v: int, _: Known) -> int:
    try:
        mobility.general_constraint(v)
    except DomainError as exc:
        raise Invalid(str(exc)) from None
    return v


def _tables(v: Any, _: Known) -> dict[str, int]:
    if set(v) != set(CLASSES) or not all(is_int(x) for x in v.values()):
        raise Invalid(f"must map {' and '.join(CLASSES)} to table numbers")
    return dict(v)


def _rule_sizes(v: dict[str, Any], _: Known) -> None:
    if not 1 <= v["min_block"] <= v["max_block"]:
        raise Invalid("need 1 <= min_block <= max_block")


RULE = Spec(
    "bonding_rule",
    rec.BondingRule,
    (
        ID,
        Field("lambda", int, _lambda, attr="lam"),
        Field("loops", int, rule(lambda v: v >= 1, "must be >= 1")),
        Field("min_block", int),
        Field("max_block", int),
        Field("min_mobility", int, rule(lambda v: v >= 0, "must be >= 0")),
        Field("tables", dict, _tables),
        SOURCE,
    ),
    (_rule_sizes,),
    single=True,
)

# --------------------------------------------------------------------------- joint and loop conditions


def _marks(v: Any, _: Known) -> dict[str, Any]:
    if set(v) != {"ee", "join"} or not isinstance(v["join"], str) or not isinstance(v["ee"], dict):
        raise Invalid("must give 'join' (a string) and 'ee' (a string for each style)")
    return {"join": v["join"], "ee": _per_style(v["ee"], _)}


JOINT_CONDITIONS = Spec(
    "joint_conditions",
    rec.JointCondition,
    (
        ID,
        NAME,
        CLASS,
        Field(
            "block_kind",
            str,
            rule(lambda v: len(v) == 1 and v.isupper(), "must be one capital letter"),
            optional=True,
        ),
        Field("notation", dict, _per_style),
        SOURCE,
    ),
    top=(Field("marks", dict, _marks),),
)


def _loop_conditions(kind: str, cls: str) -> Spec:
    fields = (ID, NUMBER, NAME, Field("blocks", list, _kind_list, optional=True, default=()), SOURCE)
    return Spec(kind, rec.LoopCondition, fields, fixed={"cls": cls})


# --------------------------------------------------------------------------- relations


def _tag(v: str, _: Known) -> str:
    if v and not (v.isalnum() and v.islower() and len(v) <= 4):
        raise Invalid("must be up to 4 lower-case letters or digits")
    return v


def _relation(v: dict[str, Any], _: Known) -> dict[str, Any]:
    if v["id"] not in DH_RELATIONS:
        raise Invalid("no DH conditions for this relation in the code (model/conditions.py)")
    return {"blocks": (v["blocks"],) + ((v["_also"],) if v["_also"] else ())}


RELATIONS = Spec(
    "relations",
    rec.Relation,
    (
        ID,
        CLASS,
        Field("blocks", list, _kind_pair),
        Field("also_blocks", list, _kind_pair, optional=True, attr="_also"),
        Field("la_size", int, optional=True),
        Field("tag", str, _tag),
        Field("sentence", str, text),
        Field("derivation", str, text),
        SOURCE,
    ),
    (_relation,),
)

# --------------------------------------------------------------------------- structural groups and chains


def _group(v: dict[str, Any], known: Known) -> dict[str, Any]:
    rule, blocks, cls = known.rule, v["blocks"], v["cls"]
    j, need = (
        sum(b.size for b in blocks),
        mobility.group_joint_count(mobility.general_constraint(rule.lam), rule.loops),
    )
    if j != need:
        raise Invalid(f"a structural group of lambda = {rule.lam} needs j = {need} joints (Eq. 30), has {j}")
    if len(blocks) != 2 or sorted(b.size for b in blocks) != [2, 3]:
        raise Invalid("a group needs one block of 3 joints and one of 2")
    cond = known.index("angular_conditions", "linear_angular_conditions")[v["condition"]]
    if cond.cls != cls:
        raise Invalid(f"a {cls} group cannot take the {cond.cls} condition '{cond.id}'")
    pair = tuple(sorted(b.kind for b in blocks))
    for r in (known.index("relations")[r] for r in v["relations"]):
        if r.cls != cls:
            raise Invalid(f"a {cls} group cannot take the {r.cls} relation '{r.id}'")
        if pair not in {tuple(sorted(p)) for p in r.blocks}:
            raise Invalid(f"relation '{r.id}' joins {r.blocks}, not the group's blocks")
    return {"name": cond.name}


GROUPS = Spec(
    "structural_groups",
    rec.StructuralGroup,
    (
        ID,
        NUMBER,
        CLASS,
        Field("condition", str, _ref("angular_conditions", "linear_angular_conditions")),
        Field("column", str, rule(lambda v: len(v) == 1 and v in "abcde", "must be one letter a-e")),
        Field("blocks", list, _blocks),
        Field("relations", list, _refs("relations")),
        Field("printed", list, strings),
        CONFIDENCE,
        NOTE,
        SOURCE,
    ),
    (_group,),
)


def _chain(v: dict[str, Any], known: Known) -> None:
    lam, joints, sum_f, me = known.rule.lam, v["joints"], v["sum_f"], v["me"]
    if joints < 0 or sum_f < 0:
        raise Invalid("joint counts must be >= 0")
    if sum_f != joints:
        raise Invalid("chains of 1-DoF joints need sum_f == joints")
    if me != mobility.ee_chain_mobility(sum_f, lam):
        raise Invalid(
            f"Me must be {lam} + sum f = {mobility.ee_chain_mobility(sum_f, lam)} (Eq. 34), got {me}"
        )
    if me > 2 * lam:
        raise Invalid(f"Me = {me} exceeds 2 lambda = {2 * lam}")


CHAINS = Spec(
    "end_effector_chains",
    rec.EndEffectorChain,
    (ID, NUMBER, NAME, Field("joints", int), Field("sum_f", int), Field("me", int), SOURCE),
    (_chain,),
)

# --------------------------------------------------------------------------- RRRS families


def _probes(symbols: frozenset[str]) -> list[dict[str, float]]:
    """Plain positive values of every symbol (a formula that overflows there is refused)."""
    out = []
    for seed in range(3):
        rnd = random.Random(seed)
        out.append({k: rnd.uniform(0.3, 2.0) for k in sorted(symbols)})
    return out


def _condition(c: Any, known: Known) -> rec.FamilyCondition:
    if not isinstance(c, dict) or set(c) != {"expr", "dim"} or not isinstance(c["expr"], str):
        raise Invalid("each condition is a mapping of a string 'expr' and a 'dim'")
    expr, dim = c["expr"], c["dim"]
    if not is_int(dim) or not 0 <= dim <= 4:
        raise Invalid(f"condition {expr[:60]!r}: 'dim' must be an integer 0..4")
    try:
        formula = Formula.parse(expr, _SYMBOLS)
    except ValueError as exc:
        raise Invalid(f"condition {expr[:60]!r}: {exc}") from None
    if not formula.polynomial:
        raise Invalid(f"condition {expr[:60]!r}: family conditions must be polynomial (+ - * **)")
    for probe in _probes(_SYMBOLS):
        if not math.isfinite(formula.residual(probe)):
            raise Invalid(f"condition {expr[:60]!r} cannot be evaluated at probe values")
    return rec.FamilyCondition(formula, dim)


def _conditions(v: Any, known: Known) -> tuple[rec.FamilyCondition, ...]:
    if not isinstance(v, list) or len(v) > MAX_CONDITIONS:
        raise Invalid(f"must be a list of at most {MAX_CONDITIONS} conditions")
    return tuple(_condition(c, known) for c in v)


def _idle_sets(v: Any, known: Known) -> tuple[tuple[rec.FamilyCondition, ...], ...]:
    if len(v) > MAX_IDLE_SETS:
        raise Invalid(f"must hold at most {MAX_IDLE_SETS} sets")
    return tuple(_conditions(s, known) for s in v)


def _number(x: Any) -> float | None:
    """``x`` as a finite float, or None when it is not a finite int or float."""
    if not (is_int(x) or isinstance(x, float)):
        return None
    try:
        f = float(x)
    except OverflowError:
        return None
    return f if math.isfinite(f) else None


def _defaults(v: Any, _: Known) -> dict[str, float]:
    out = {}
    for k, x in v.items():
        f = _number(x)
        if f is None:
            raise Invalid(f"'{k}' must be a finite number")
        out[str(k)] = f
    return out


def _family(v: dict[str, Any], _: Known) -> None:
    if not v["keys"]:
        raise Invalid("'keys' must map each settable key to its meaning")
    for k in v["defaults"]:
        if k not in v["keys"]:
            raise Invalid(f"default for '{k}', which is not a settable key")


FAMILIES = Spec(
    "rrrs_families",
    rec.RRRSFamily,
    (
        ID,
        NAME,
        Field("notation", str),
        Field("published", list, _conditions),
        Field("derived", list, _conditions),
        Field("idle_if", list, _idle_sets),
        Field("requires", list, strings),
        Field("keys", dict, str_map),
        Field("defaults", dict, _defaults),
        NOTE,
        SOURCE,
    ),
    (_family,),
)

# --------------------------------------------------------------------------- examples and published counts


def _example(v: dict[str, Any], known: Known) -> None:
    group, chain, lam = (
        known.index("structural_groups")[v["group"]],
        known.index("end_effector_chains")[v["ee_chain"]],
        known.rule.lam,
    )
    if v["cls"] != group.cls:
        raise Invalid(f"class '{v['cls']}' differs from its group's '{group.cls}'")
    expect = mobility.manipulator_mobility(chain.me, lam)
    if v["mobility"] != expect:
        raise Invalid(f"mobility {v['mobility']} disagrees with Eq. 33 (Me - lambda = {expect})")
    n, want = sum(b.size for b in v["blocks"]), sum(b.size for b in group.blocks) + chain.joints
    if n != want:
        raise Invalid(f"{n} joints, but group + chain give {want}")


EXAMPLES = Spec(
    "example_manipulators",
    rec.ExampleManipulator,
    (
        ID,
        Field("number", (str, int, float), lambda v, _: str(v)),
        CLASS,
        Field("group", str, _ref("structural_groups")),
        Field("ee_chain", str, _ref("end_effector_chains")),
        Field("mobility", int),
        Field("notation", str),
        Field("blocks", list, _blocks),
        Field("conditions", list, strings),
        Field("ground", str, optional=True),
        CONFIDENCE,
        SOURCE,
    ),
    (_example,),
)


def _per_column(v: Any, _: Known) -> dict[str, int]:
    if not all(isinstance(k, str) and is_int(x) for k, x in v.items()):
        raise Invalid("must map columns to integers")
    return dict(v)


def _published(v: dict[str, Any], _: Known) -> None:
    if v["per_column"] is not None and sum(v["per_column"].values()) != v["count"]:
        raise Invalid("per_column does not add up to count")


PUBLISHED = Spec(
    "published_counts",
    rec.PublishedCount,
    (
        ID,
        Field("table", int),
        CLASS,
        Field("mobility", int, optional=True),
        Field("count", int),
        Field("per_column", dict, _per_column, optional=True),
        Field("first_entries", dict, str_map, optional=True),
        SOURCE,
    ),
    (_published,),
)

SPECS: tuple[Spec, ...] = (
    RULE,
    JOINT_CONDITIONS,
    RELATIONS,
    _loop_conditions("angular_conditions", "angular"),
    _loop_conditions("linear_angular_conditions", "linear-angular"),
    GROUPS,
    CHAINS,
    FAMILIES,
    EXAMPLES,
    PUBLISHED,
)


def spec(kind: str) -> Spec:
    """The spec of a kind of entry.

    Parameters
    ----------
    kind : str
        A key of :data:`~overcon_cli.data.catalog.FILES`.

    Returns
    -------
    Spec
        Its spec.
    """
    return next(s for s in SPECS if s.kind == kind)
