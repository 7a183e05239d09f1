"""The paper's tables as validated data (one YAML file per kind in ``catalog/``).

The catalog ships inside the package as ``overcon_cli.catalog_data`` and is read with
:mod:`importlib.resources`; ``load_catalog(path)`` reads another directory instead. Every file is
checked on load: schema, unique ids, known references, and the paper's invariants (Eq. 30 for
structural groups, Eq. 34 and Me <= 2 lambda for end-effector chains, Eq. 33 for the examples).
A violation raises :class:`~overcon_cli.errors.CatalogError` naming file, entry and reason.

>>> cat = load_catalog()
>>> len(cat.structural_groups), len(cat.end_effector_chains)
(14, 6)
>>> cat.group("sg-2").blocks[1]
Block(kind='P', joints=(3, 4, 5))
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, Iterable

import yaml

from overcon_cli import mobility
from overcon_cli.errors import CatalogError
from overcon_cli.formula import Formula

_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
LAMBDA = 5  # subspace number of the whole catalog
FAMILY_NAMES = frozenset(
    {"a13", "a24", "a35", "a46", "a57", "a68", "zc", "h", "R", "S24", "C24", "S46", "C46"}
)
FILES = {
    "joint_conditions": "joint_conditions.yaml",
    "angular_conditions": "angular_conditions.yaml",
    "linear_angular_conditions": "linear_angular_conditions.yaml",
    "structural_groups": "structural_groups.yaml",
    "end_effector_chains": "end_effector_chains.yaml",
    "rrrs_families": "rrrs_families.yaml",
    "example_manipulators": "example_manipulators.yaml",
    "published_counts": "published_counts.yaml",
}
JUNCTIONS = ("equal-length", "equal-twist", "none", "group")


@dataclass(frozen=True)
class Block:
    """A run of joints sharing one axis condition (kind P, S, T or L)."""

    kind: str
    joints: tuple[int, ...]


@dataclass(frozen=True)
class JointCondition:
    id: str
    name: str
    cls: str
    block_kind: str | None
    ascii: str
    unicode: str
    source: str


@dataclass(frozen=True)
class LoopCondition:
    """An angular (Table 3) or linear-angular (Table 4) condition of lambda = 5."""

    id: str
    number: int
    name: str
    cls: str
    blocks: tuple[str, ...]
    source: str


@dataclass(frozen=True)
class StructuralGroup:
    """A 5R structural group of Table 5 (M = 0 by Eq. 28)."""

    id: str
    number: int
    cls: str
    condition: str
    column: str
    blocks: tuple[Block, Block]
    junction: str
    dh: tuple[str, ...]
    confidence: str
    source: str

    @property
    def three_block(self) -> Block:
        """The group's 3-joint block (the one the end-effector link is placed in)."""
        return next(b for b in self.blocks if len(b.joints) == 3)

    @property
    def two_block(self) -> Block:
        return next(b for b in self.blocks if len(b.joints) == 2)


@dataclass(frozen=True)
class EndEffectorChain:
    """An end-effector chain of Table 6 without branch loops (Me = 5 + sum f, Eq. 34)."""

    id: str
    number: int
    name: str
    joints: int
    sum_f: int
    me: int
    source: str


@dataclass(frozen=True)
class FamilyCondition:
    formula: Formula
    dim: int

    @property
    def text(self) -> str:
        return self.formula.text


@dataclass(frozen=True)
class RRRSFamily:
    id: str
    name: str
    notation: str
    published: tuple[FamilyCondition, ...]
    derived: tuple[FamilyCondition, ...]
    note: str
    source: str


@dataclass(frozen=True)
class ExampleManipulator:
    id: str
    number: str
    cls: str
    group: str
    ee_chain: str
    mobility: int
    notation: str
    blocks: tuple[Block, ...]
    conditions: tuple[str, ...]
    confidence: str
    source: str


@dataclass(frozen=True)
class PublishedCount:
    """A published figure, kept only as a labelled reference to compare against."""

    id: str
    table: int
    cls: str
    mobility: int | None
    count: int
    per_column: dict[str, int] | None
    source: str


@dataclass(frozen=True)
class Catalog:
    root: str
    joint_conditions: tuple[JointCondition, ...]
    angular_conditions: tuple[LoopCondition, ...]
    linear_angular_conditions: tuple[LoopCondition, ...]
    structural_groups: tuple[StructuralGroup, ...]
    end_effector_chains: tuple[EndEffectorChain, ...]
    rrrs_families: tuple[RRRSFamily, ...]
    example_manipulators: tuple[ExampleManipulator, ...]
    published_counts: tuple[PublishedCount, ...]
    raw: dict[str, list[dict[str, Any]]] = field(repr=False, compare=False)

    def by_id(self) -> dict[str, tuple[str, dict[str, Any]]]:
        """Map every id to (kind, raw entry)."""
        return {e["id"]: (kind, e) for kind, entries in self.raw.items() for e in entries}

    def group(self, gid: str) -> StructuralGroup:
        return _find(self.structural_groups, gid, "structural group")

    def chain(self, cid: str) -> EndEffectorChain:
        return _find(self.end_effector_chains, cid, "end-effector chain")

    def family(self, fid: str) -> RRRSFamily:
        return _find(self.rrrs_families, fid, "RRRS family")

    def example(self, eid: str) -> ExampleManipulator:
        return _find(self.example_manipulators, eid, "example manipulator")


def _find(items: Iterable[Any], key: str, what: str) -> Any:
    for item in items:
        if item.id == key:
            return item
    raise KeyError(f"unknown {what} '{key}'")


# --------------------------------------------------------------------------- loading


def default_root() -> Any:
    """The packaged catalog (a Traversable), or the checkout's ``catalog/`` when run from source."""
    try:
        return resources.files("overcon_cli.catalog_data")
    except ModuleNotFoundError:  # running from a source tree that is not installed
        return Path(__file__).resolve().parent.parent / "catalog"


def _read_file(root: Any, kind: str) -> list[dict[str, Any]]:
    name = FILES[kind]
    label = f"{_label(root)}/{name}"
    node = root.joinpath(name)
    try:
        text = node.read_text(encoding="utf-8")
    except (FileNotFoundError, IsADirectoryError, NotADirectoryError):
        raise CatalogError(label, None, "file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise CatalogError(label, None, f"cannot read: {exc}") from None
    try:
        data = yaml.load(text, Loader=_LOADER)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or "invalid YAML"
        raise CatalogError(label, None, f"YAML syntax error{where}: {problem}") from None
    if not isinstance(data, dict) or not isinstance(data.get("entries"), list):
        raise CatalogError(label, None, "expected a mapping with a list 'entries'")
    if data.get("kind") != kind:
        raise CatalogError(label, None, f"'kind' must be '{kind}', got {data.get('kind')!r}")
    for i, e in enumerate(data["entries"]):
        if not isinstance(e, dict):
            raise CatalogError(label, f"#{i + 1}", "entry must be a mapping")
        if not isinstance(e.get("id"), str) or not e["id"]:
            raise CatalogError(label, f"#{i + 1}", "missing key 'id' (a non-empty string)")
    return data["entries"]


def _label(root: Any) -> str:
    return "catalog" if not isinstance(root, Path) and "catalog_data" in str(root) else str(root)


class _Checker:
    """Schema helpers bound to one file, raising CatalogError with file and entry."""

    def __init__(self, label: str) -> None:
        self.label = label

    def fail(self, entry: dict[str, Any] | str, reason: str) -> CatalogError:
        eid = entry if isinstance(entry, str) else entry.get("id")
        return CatalogError(self.label, eid, reason)

    def get(self, e: dict[str, Any], key: str, typ: type | tuple[type, ...], optional: bool = False) -> Any:
        if key not in e:
            if optional:
                return None
            raise self.fail(e, f"missing key '{key}'")
        val = e[key]
        if optional and val is None:
            return None
        if isinstance(val, bool) and typ is not bool or not isinstance(val, typ):
            names = typ.__name__ if isinstance(typ, type) else " or ".join(t.__name__ for t in typ)
            raise self.fail(e, f"key '{key}' must be {names}, got {type(val).__name__}")
        return val


def _blocks(ck: _Checker, e: dict[str, Any], kinds: frozenset[str]) -> tuple[Block, ...]:
    raw = ck.get(e, "blocks", list)
    blocks = []
    for b in raw:
        if not isinstance(b, dict):
            raise ck.fail(e, "each block must be a mapping with 'kind' and 'joints'")
        kind = ck.get(b | {"id": e["id"]}, "kind", str)
        if kind not in kinds:
            raise ck.fail(e, f"unknown block kind '{kind}' (known: {', '.join(sorted(kinds))})")
        joints = ck.get(b | {"id": e["id"]}, "joints", list)
        if not joints or not all(isinstance(j, int) and not isinstance(j, bool) for j in joints):
            raise ck.fail(e, "block 'joints' must be a non-empty list of joint numbers")
        blocks.append(Block(kind, tuple(joints)))
    numbers = sorted(j for b in blocks for j in b.joints)
    if numbers != list(range(1, len(numbers) + 1)):
        raise ck.fail(e, "block joints must number the loop 1..n once each")
    for b in blocks:
        if list(b.joints) != list(range(b.joints[0], b.joints[0] + len(b.joints))):
            raise ck.fail(e, f"block {b.kind}{list(b.joints)} is not contiguous")
    return tuple(blocks)


def _family_conditions(ck: _Checker, e: dict[str, Any], key: str) -> tuple[FamilyCondition, ...]:
    out = []
    for c in ck.get(e, key, list):
        if not isinstance(c, dict) or not isinstance(c.get("expr"), str):
            raise ck.fail(e, f"each '{key}' condition needs a string 'expr'")
        dim = c.get("dim")
        if not isinstance(dim, int) or isinstance(dim, bool) or dim < 0:
            raise ck.fail(e, f"condition {c['expr']!r}: 'dim' must be an integer >= 0")
        try:
            out.append(FamilyCondition(Formula.parse(c["expr"], FAMILY_NAMES), dim))
        except ValueError as exc:
            raise ck.fail(e, f"condition {c['expr']!r}: {exc}") from None
    return tuple(out)


def load_catalog(path: str | os.PathLike[str] | None = None) -> Catalog:
    """Load and validate a catalog directory (default: the packaged one).

    Parameters
    ----------
    path : path-like, optional
        A directory holding the eight YAML files; ``None`` reads the packaged catalog.

    Raises
    ------
    CatalogError
        On the first file, entry and reason that violates the schema or an invariant.
    """
    if path is None:
        return _load_default()
    root = Path(path)
    if not root.is_dir():
        raise CatalogError(str(root), None, "catalog directory not found")
    return _load(root)


@lru_cache(maxsize=1)
def _load_default() -> Catalog:
    return _load(default_root())


def _load(root: Any) -> Catalog:
    raw = {kind: _read_file(root, kind) for kind in FILES}
    seen: dict[str, str] = {}
    for kind, entries in raw.items():
        for e in entries:
            if e["id"] in seen:
                raise CatalogError(
                    f"{_label(root)}/{FILES[kind]}", e["id"], f"duplicate id (also in {seen[e['id']]})"
                )
            seen[e["id"]] = FILES[kind]
    ck = {kind: _Checker(f"{_label(root)}/{FILES[kind]}") for kind in FILES}

    jcs = tuple(_joint_condition(ck["joint_conditions"], e) for e in raw["joint_conditions"])
    kinds = frozenset(c.block_kind for c in jcs if c.block_kind)
    ang = tuple(_loop_condition(ck["angular_conditions"], e, "angular", kinds) for e in raw["angular_conditions"])
    lin = tuple(
        _loop_condition(ck["linear_angular_conditions"], e, "linear-angular", kinds)
        for e in raw["linear_angular_conditions"]
    )
    cond_ids = {c.id for c in ang + lin}
    groups = tuple(_group(ck["structural_groups"], e, kinds, cond_ids) for e in raw["structural_groups"])
    chains = tuple(_chain(ck["end_effector_chains"], e) for e in raw["end_effector_chains"])
    fams = tuple(_family(ck["rrrs_families"], e) for e in raw["rrrs_families"])
    exs = tuple(
        _example(ck["example_manipulators"], e, kinds, {g.id for g in groups}, {c.id: c for c in chains})
        for e in raw["example_manipulators"]
    )
    pubs = tuple(_published(ck["published_counts"], e) for e in raw["published_counts"])
    return Catalog(str(root), jcs, ang, lin, groups, chains, fams, exs, pubs, raw)


def _joint_condition(ck: _Checker, e: dict[str, Any]) -> JointCondition:
    cls = ck.get(e, "class", str)
    if cls not in ("angular", "linear-angular"):
        raise ck.fail(e, "'class' must be 'angular' or 'linear-angular'")
    notation = ck.get(e, "notation", dict)
    return JointCondition(
        e["id"], ck.get(e, "name", str), cls, ck.get(e, "block_kind", str, optional=True),
        str(notation.get("ascii", "")), str(notation.get("unicode", "")), ck.get(e, "source", str),
    )


def _loop_condition(ck: _Checker, e: dict[str, Any], cls: str, kinds: frozenset[str]) -> LoopCondition:
    blocks = tuple(ck.get(e, "blocks", list, optional=True) or ())
    for k in blocks:
        if k not in kinds:
            raise ck.fail(e, f"unknown block kind '{k}'")
    return LoopCondition(
        e["id"], ck.get(e, "number", int), ck.get(e, "name", str), cls, blocks, ck.get(e, "source", str)
    )


def _group(ck: _Checker, e: dict[str, Any], kinds: frozenset[str], conds: set[str]) -> StructuralGroup:
    blocks = _blocks(ck, e, kinds)
    j = sum(len(b.joints) for b in blocks)
    d = mobility.general_constraint(LAMBDA)
    if j != mobility.group_joint_count(d, 1):
        raise ck.fail(e, f"a structural group of lambda = {LAMBDA} needs j = {mobility.group_joint_count(d, 1)} joints (Eq. 30), has {j}")
    if mobility.mobility(d, 1, [1] * j) != 0:  # pragma: no cover - implied by Eq. 30
        raise ck.fail(e, "mobility by Eq. 28 is not zero")
    if sorted(len(b.joints) for b in blocks) != [2, 3]:
        raise ck.fail(e, "a group needs one block of 3 joints and one of 2")
    cond = ck.get(e, "condition", str)
    if cond not in conds:
        raise ck.fail(e, f"unknown condition '{cond}'")
    junction = ck.get(e, "junction", str)
    if junction not in JUNCTIONS:
        raise ck.fail(e, f"unknown junction '{junction}' (known: {', '.join(JUNCTIONS)})")
    column = ck.get(e, "column", str)
    if len(column) != 1 or column not in "abcde":
        raise ck.fail(e, "'column' must be one letter a-e")
    cls = ck.get(e, "class", str)
    if cls not in ("angular", "linear-angular"):
        raise ck.fail(e, "'class' must be 'angular' or 'linear-angular'")
    dh = ck.get(e, "dh", list)
    return StructuralGroup(
        e["id"], ck.get(e, "number", int), cls, cond, column, (blocks[0], blocks[1]), junction,
        tuple(str(x) for x in dh), ck.get(e, "confidence", str), ck.get(e, "source", str),
    )


def _chain(ck: _Checker, e: dict[str, Any]) -> EndEffectorChain:
    joints, sum_f, me = (ck.get(e, k, int) for k in ("joints", "sum_f", "me"))
    if joints < 0 or sum_f < 0:
        raise ck.fail(e, "joint counts must be >= 0")
    if sum_f != joints:
        raise ck.fail(e, "chains of 1-DoF joints need sum_f == joints")
    expect = mobility.ee_chain_mobility(sum_f, LAMBDA)
    if me != expect:
        raise ck.fail(e, f"Me must be 5 + sum f = {expect} (Eq. 34), got {me}")
    if me > 2 * LAMBDA:
        raise ck.fail(e, f"Me = {me} exceeds 2 lambda = {2 * LAMBDA}")
    return EndEffectorChain(e["id"], ck.get(e, "number", int), ck.get(e, "name", str), joints, sum_f, me, ck.get(e, "source", str))


def _family(ck: _Checker, e: dict[str, Any]) -> RRRSFamily:
    return RRRSFamily(
        e["id"], ck.get(e, "name", str), ck.get(e, "notation", str),
        _family_conditions(ck, e, "published"), _family_conditions(ck, e, "derived"),
        str(e.get("note", "")).strip(), ck.get(e, "source", str),
    )


def _example(
    ck: _Checker, e: dict[str, Any], kinds: frozenset[str], groups: set[str], chains: dict[str, EndEffectorChain]
) -> ExampleManipulator:
    blocks = _blocks(ck, e, kinds)
    group, chain = ck.get(e, "group", str), ck.get(e, "ee_chain", str)
    if group not in groups:
        raise ck.fail(e, f"unknown structural group '{group}'")
    if chain not in chains:
        raise ck.fail(e, f"unknown end-effector chain '{chain}'")
    m = ck.get(e, "mobility", int)
    expect = mobility.manipulator_mobility(chains[chain].me, LAMBDA)
    if m != expect:
        raise ck.fail(e, f"mobility {m} disagrees with Eq. 33 (Me - lambda = {expect})")
    n = sum(len(b.joints) for b in blocks)
    if n != 5 + chains[chain].joints:
        raise ck.fail(e, f"{n} joints, but group + chain give {5 + chains[chain].joints}")
    return ExampleManipulator(
        e["id"], str(ck.get(e, "number", (str, int, float))), ck.get(e, "class", str), group, chain, m,
        ck.get(e, "notation", str), blocks, tuple(str(c) for c in ck.get(e, "conditions", list)),
        ck.get(e, "confidence", str), ck.get(e, "source", str),
    )


def _published(ck: _Checker, e: dict[str, Any]) -> PublishedCount:
    per_col = ck.get(e, "per_column", dict, optional=True)
    count = ck.get(e, "count", int)
    if per_col is not None and sum(per_col.values()) != count:
        raise ck.fail(e, "per_column does not add up to count")
    return PublishedCount(
        e["id"], ck.get(e, "table", int), ck.get(e, "class", str), ck.get(e, "mobility", int, optional=True),
        count, per_col, ck.get(e, "source", str),
    )
