"""The paper's tables as validated data (one YAML file per kind in the top-level ``catalog/``).

The catalog ships inside the package as ``overcon_cli.catalog_data`` and is read with
:mod:`importlib.resources` (as networkx reads its graph atlas); ``load_catalog(path)`` reads
another directory instead. Every file is checked on load: schema, unique ids, references of the
right kind, notation templates, and the paper's invariants (Eq. 30 for structural groups, Eq. 34
and Me <= 2 lambda for end-effector chains, Eq. 33 for the examples). A violation raises
:class:`~overcon_cli.model.errors.CatalogError` naming file, entry and reason.

>>> cat = load_catalog()
>>> len(cat.structural_groups), len(cat.end_effector_chains), cat.rule.lam
(14, 6, 5)
>>> cat.group("sg-2").blocks[1]
Block(kind='P', joints=(3, 4, 5))
"""

from __future__ import annotations

import hashlib
import math
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

from overcon_cli.data.fields import Fields
from overcon_cli.data.formula import Formula
from overcon_cli.data.safe_yaml import MAX_BYTES, parse_text
from overcon_cli.kinematics.rrrs import SYMBOLS
from overcon_cli.kinematics.rrrs.families import BUILDERS
from overcon_cli.model import mobility
from overcon_cli.model.errors import CatalogError, DomainError, InputError
from overcon_cli.model.loop import Block
from overcon_cli.model.notation import Style

if TYPE_CHECKING:
    from importlib.abc import Traversable

__all__ = [
    "FILES",
    "BondingRule",
    "Catalog",
    "EndEffectorChain",
    "ExampleManipulator",
    "FamilyCondition",
    "JointCondition",
    "LoopCondition",
    "PublishedCount",
    "RRRSFamily",
    "Relation",
    "StructuralGroup",
    "default_root",
    "load_catalog",
]

FILES = {
    "bonding_rule": "bonding_rule.yaml",
    "joint_conditions": "joint_conditions.yaml",
    "relations": "relations.yaml",
    "angular_conditions": "angular_conditions.yaml",
    "linear_angular_conditions": "linear_angular_conditions.yaml",
    "structural_groups": "structural_groups.yaml",
    "end_effector_chains": "end_effector_chains.yaml",
    "rrrs_families": "rrrs_families.yaml",
    "example_manipulators": "example_manipulators.yaml",
    "published_counts": "published_counts.yaml",
}
CLASSES = ("angular", "linear-angular")
STYLES = ("ascii", "unicode")
T = TypeVar("T")


@dataclass(frozen=True)
class BondingRule:
    """The subspace of the catalog and the parameters of the project's bonding rule."""

    id: str
    lam: int
    loops: int
    min_block: int
    max_block: int
    min_mobility: int
    tables: Mapping[str, int] = field(hash=False)
    source: str


@dataclass(frozen=True)
class JointCondition:
    """A joint-axis condition of Table 1 and how its block is written."""

    id: str
    name: str
    cls: str
    block_kind: str | None
    notation: Mapping[str, str] = field(hash=False)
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
class Relation:
    """A between-block relation: how two blocks must sit for their loop to have mobility n - 5."""

    id: str
    cls: str
    blocks: tuple[tuple[str, str], ...]  # the kind pairs it joins (either order)
    la_size: int | None
    tag: str
    sentence: str
    derivation: str
    source: str


@dataclass(frozen=True)
class StructuralGroup:
    """A 5R structural group of Table 5 (M = 0 by Eq. 28)."""

    id: str
    number: int
    name: str
    cls: str
    condition: str
    column: str
    blocks: tuple[Block, Block]
    relations: tuple[str, ...]
    printed: tuple[str, ...]
    confidence: str
    source: str

    @property
    def three_block(self) -> Block:
        """The group's 3-joint block (the end-effector link is placed in its grown form)."""
        return next(b for b in self.blocks if b.size == 3)

    @property
    def two_block(self) -> Block:
        """The group's 2-joint block."""
        return next(b for b in self.blocks if b.size == 2)


@dataclass(frozen=True)
class EndEffectorChain:
    """An end-effector chain of Table 6 without branch loops (Me = lambda + sum f, Eq. 34)."""

    id: str
    number: int
    name: str
    joints: int
    sum_f: int
    me: int
    source: str


@dataclass(frozen=True)
class FamilyCondition:
    """One condition of an RRRS family, with the length dimension of its residual."""

    formula: Formula
    dim: int

    @property
    def text(self) -> str:
        """The condition as written in the catalog."""
        return self.formula.text


@dataclass(frozen=True)
class RRRSFamily:
    """A Table 2 family of RRRS linkages: the printed row and the conditions of Eq. (25)."""

    id: str
    name: str
    notation: str
    published: tuple[FamilyCondition, ...]
    derived: tuple[FamilyCondition, ...]
    idle_if: tuple[tuple[FamilyCondition, ...], ...]
    requires: tuple[str, ...]
    keys: Mapping[str, str] = field(hash=False)
    defaults: Mapping[str, float] = field(hash=False)
    note: str
    source: str


@dataclass(frozen=True)
class ExampleManipulator:
    """A Table 9 example manipulator as printed."""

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
    per_column: Mapping[str, int] | None = field(hash=False)
    source: str


@dataclass(frozen=True)
class Catalog:
    """Every table of the catalog, validated, plus the notation styles and a digest."""

    root: str
    rule: BondingRule
    joint_conditions: tuple[JointCondition, ...]
    relations: tuple[Relation, ...]
    angular_conditions: tuple[LoopCondition, ...]
    linear_angular_conditions: tuple[LoopCondition, ...]
    structural_groups: tuple[StructuralGroup, ...]
    end_effector_chains: tuple[EndEffectorChain, ...]
    rrrs_families: tuple[RRRSFamily, ...]
    example_manipulators: tuple[ExampleManipulator, ...]
    published_counts: tuple[PublishedCount, ...]
    styles: Mapping[str, Style] = field(repr=False, compare=False)
    digest: str
    raw: Mapping[str, list[dict[str, Any]]] = field(repr=False, compare=False)

    def by_id(self) -> dict[str, tuple[str, dict[str, Any]]]:
        """Map every id to (kind, raw entry)."""
        return {e["id"]: (kind, e) for kind, entries in self.raw.items() for e in entries}

    def relation(self, rid: str) -> Relation:
        """A between-block relation by id."""
        return _find(self.relations, rid, "relation")

    def group(self, gid: str) -> StructuralGroup:
        """A structural group by id (``sg-N``)."""
        return _find(self.structural_groups, gid, "structural group")

    def chain(self, cid: str) -> EndEffectorChain:
        """An end-effector chain by id (``ee-N``)."""
        return _find(self.end_effector_chains, cid, "end-effector chain")

    def family(self, fid: str) -> RRRSFamily:
        """An RRRS family by id."""
        return _find(self.rrrs_families, fid, "RRRS family")

    def example(self, eid: str) -> ExampleManipulator:
        """A Table 9 example by id (``ex-9.N``)."""
        return _find(self.example_manipulators, eid, "example manipulator")

    def style(self, name: str) -> Style:
        """The ``ascii`` or ``unicode`` notation style."""
        return self.styles[name]

    def mobilities(self) -> list[int]:
        """Manipulator mobilities the chains give (Eq. 33 with Me from Eq. 34), M >= min."""
        lam = self.rule.lam
        ms = (mobility.manipulator_mobility(c.me, lam) for c in self.end_effector_chains)
        return sorted(m for m in ms if m >= self.rule.min_mobility)

    def chain_for(self, m: int) -> EndEffectorChain | None:
        """The end-effector chain that gives mobility ``m`` (Eq. 33)."""
        for c in self.end_effector_chains:
            if mobility.manipulator_mobility(c.me, self.rule.lam) == m:
                return c
        return None


def _find(items: Iterable[T], key: str, what: str) -> T:
    for item in items:
        if getattr(item, "id", None) == key:
            return item
    raise KeyError(f"unknown {what} '{key}'")


# --------------------------------------------------------------------------- loading


def default_root() -> Traversable | Path:
    """The packaged catalog, or the checkout's ``catalog/`` when run from an uninstalled tree."""
    try:
        root = resources.files("overcon_cli.catalog_data")
        if root.joinpath(FILES["bonding_rule"]).is_file():
            return root
    except ModuleNotFoundError:
        pass
    return Path(__file__).resolve().parents[2] / "catalog"


def load_catalog(path: str | os.PathLike[str] | None = None) -> Catalog:
    """Load and validate a catalog directory (default: the packaged one).

    Parameters
    ----------
    path : path-like, optional
        A directory holding the YAML files of :data:`FILES`; ``None`` reads the packaged one.

    Returns
    -------
    Catalog
        The validated tables.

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
    return _load(root, str(root))


@lru_cache(maxsize=1)
def _load_default() -> Catalog:
    return _load(default_root(), "catalog")


class _Files:
    """Raw entries of every file, read once, with their labels and a digest of the bytes."""

    def __init__(self, root: Traversable | Path, label: str) -> None:
        self.label = label
        self.raw: dict[str, list[dict[str, Any]]] = {}
        self.top: dict[str, dict[str, Any]] = {}
        sha = hashlib.sha256()
        for kind, name in FILES.items():
            text = self._text(root, name)
            sha.update(name.encode() + b"\0" + text.encode() + b"\0")
            try:
                data = parse_text(text, self.where(kind))
            except InputError as exc:
                raise CatalogError(
                    self.where(kind), None, exc.reason if exc.key is None else f"{exc.key}: {exc.reason}"
                ) from None
            self.raw[kind], self.top[kind] = self._entries(kind, data)
        self.digest = sha.hexdigest()[:16]

    def where(self, kind: str) -> str:
        return f"{self.label}/{FILES[kind]}"

    def _text(self, root: Traversable | Path, name: str) -> str:
        node = root.joinpath(name)
        where = f"{self.label}/{name}"
        try:
            with node.open("rb") as fh:
                data = fh.read(MAX_BYTES + 1)
            if len(data) > MAX_BYTES:
                raise CatalogError(where, None, f"file larger than {MAX_BYTES} bytes")
            return data.decode("utf-8")
        except (FileNotFoundError, IsADirectoryError, NotADirectoryError):
            raise CatalogError(where, None, "file not found") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise CatalogError(where, None, f"cannot read: {type(exc).__name__}") from None

    def _entries(self, kind: str, data: Any) -> tuple[list[dict[str, Any]], dict[str, Any]]:
        where = self.where(kind)
        if not isinstance(data, dict) or not isinstance(data.get("entries"), list):
            raise CatalogError(where, None, "expected a mapping with a list 'entries'")
        if data.get("kind") != kind:
            raise CatalogError(where, None, f"'kind' must be '{kind}', got {data.get('kind')!r}")
        for i, e in enumerate(data["entries"]):
            if not isinstance(e, dict):
                raise CatalogError(where, f"#{i + 1}", "entry must be a mapping")
            if not isinstance(e.get("id"), str) or not e["id"]:
                raise CatalogError(where, f"#{i + 1}", "missing key 'id' (a non-empty string)")
            if not isinstance(e.get("source"), str) or not e["source"]:
                raise CatalogError(where, e["id"], "missing key 'source' (a non-empty string)")
        return data["entries"], {k: v for k, v in data.items() if k != "entries"}


class _Entry(Fields):
    """Fields of one catalog entry; errors name the file and the entry."""

    def __init__(self, files: _Files, kind: str, e: dict[str, Any]) -> None:
        where, eid = files.where(kind), str(e.get("id"))
        super().__init__(e, lambda key, why: CatalogError(where, eid, f"key '{key}': {why}"))
        self.where, self.id = where, eid

    def error(self, reason: str) -> CatalogError:
        return CatalogError(self.where, self.id, reason)


def _load(root: Traversable | Path, label: str) -> Catalog:
    files = _Files(root, label)
    seen: dict[str, str] = {}
    for kind, entries in files.raw.items():
        for e in entries:
            if e["id"] in seen:
                raise CatalogError(files.where(kind), e["id"], f"duplicate id (also in {seen[e['id']]})")
            seen[e["id"]] = FILES[kind]

    def each(kind: str) -> Iterable[_Entry]:
        return (_Entry(files, kind, e) for e in files.raw[kind])

    rules = [_rule(f) for f in each("bonding_rule")]
    if len(rules) != 1:
        raise CatalogError(files.where("bonding_rule"), None, "exactly one rule entry expected")
    rule = rules[0]
    jcs = tuple(_joint_condition(f) for f in each("joint_conditions"))
    kinds = frozenset(c.block_kind for c in jcs if c.block_kind)
    styles = _styles(files, jcs)
    ang = tuple(_loop_condition(f, "angular", kinds) for f in each("angular_conditions"))
    lin = tuple(_loop_condition(f, "linear-angular", kinds) for f in each("linear_angular_conditions"))
    conds = {c.id: c for c in ang + lin}
    rels = tuple(_relation(f, kinds) for f in each("relations"))
    groups = tuple(_group(f, rule, kinds, conds, {r.id: r for r in rels}) for f in each("structural_groups"))
    chains = tuple(_chain(f, rule) for f in each("end_effector_chains"))
    fams = tuple(_family(f) for f in each("rrrs_families"))
    gids = {g.id: g for g in groups}
    exs = tuple(
        _example(f, rule, kinds, gids, {c.id: c for c in chains}) for f in each("example_manipulators")
    )
    pubs = tuple(_published(f) for f in each("published_counts"))
    return Catalog(
        label, rule, jcs, rels, ang, lin, groups, chains, fams, exs, pubs, styles, files.digest, files.raw
    )


def _rule(f: _Entry) -> BondingRule:
    lam, loops = f.get("lambda", int), f.get("loops", int)
    lo, hi, mmin = f.get("min_block", int), f.get("max_block", int), f.get("min_mobility", int)
    try:
        mobility.general_constraint(lam)
    except DomainError as exc:
        raise f.error(str(exc)) from None
    if not 1 <= lo <= hi or loops < 1 or mmin < 0:
        raise f.error("need 1 <= min_block <= max_block, loops >= 1, min_mobility >= 0")
    tables = f.get("tables", dict)
    if set(tables) != set(CLASSES) or not all(isinstance(v, int) for v in tables.values()):
        raise f.error(f"'tables' must map {' and '.join(CLASSES)} to table numbers")
    return BondingRule(f.id, lam, loops, lo, hi, mmin, dict(tables), f.get("source", str))


def _joint_condition(f: _Entry) -> JointCondition:
    cls = f.get("class", str)
    if cls not in CLASSES:
        raise f.error(f"'class' must be one of {', '.join(CLASSES)}")
    notation = f.get("notation", dict)
    if set(notation) != set(STYLES) or not all(isinstance(v, str) for v in notation.values()):
        raise f.error(f"'notation' must give a string for each of {', '.join(STYLES)}")
    kind = f.get("block_kind", str, optional=True)
    if kind is not None and (len(kind) != 1 or not kind.isupper()):
        raise f.error("'block_kind' must be one capital letter")
    return JointCondition(f.id, f.get("name", str), cls, kind, dict(notation), f.get("source", str))


def _styles(files: _Files, jcs: tuple[JointCondition, ...]) -> dict[str, Style]:
    marks = files.top["joint_conditions"].get("marks")
    where = files.where("joint_conditions")
    if not isinstance(marks, dict) or not isinstance(marks.get("join"), str):
        raise CatalogError(where, None, "'marks' must give 'join' and 'ee' for each style")
    ee = marks.get("ee")
    if not isinstance(ee, dict) or not all(isinstance(ee.get(s), str) for s in STYLES):
        raise CatalogError(where, None, f"'marks.ee' must give a string for {', '.join(STYLES)}")
    out = {}
    for s in STYLES:
        templates = {c.block_kind: c.notation[s] for c in jcs if c.block_kind}
        try:
            out[s] = Style.from_templates(s, templates, ee[s], marks["join"])
        except DomainError as exc:
            raise CatalogError(where, None, str(exc)) from None
    return out


def _relation(f: _Entry, kinds: frozenset[str]) -> Relation:
    from overcon_cli.kinematics.relations import BUILDERS
    from overcon_cli.model.conditions import DH_RELATIONS

    cls = f.get("class", str)
    if cls not in CLASSES:
        raise f.error(f"'class' must be one of {', '.join(CLASSES)}")
    pairs = []
    for key in ("blocks", "also_blocks"):
        pair = f.get(key, list, optional=key == "also_blocks")
        if pair is None:
            continue
        if len(pair) != 2 or not all(isinstance(k, str) and k in kinds for k in pair):
            raise f.error(f"'{key}' must name two known block kinds")
        pairs.append((str(pair[0]), str(pair[1])))
    la_size = f.get("la_size", int, optional=True)
    if f.id not in BUILDERS or f.id not in DH_RELATIONS:
        raise f.error("no construction or DH conditions for this relation in the code")
    tag = f.get("tag", str)
    if tag and not (tag.isalnum() and tag.islower() and len(tag) <= 4):
        raise f.error("'tag' must be up to 4 lower-case letters or digits")
    return Relation(
        f.id,
        cls,
        tuple(pairs),
        la_size,
        tag,
        " ".join(f.get("sentence", str).split()),
        " ".join(f.get("derivation", str).split()),
        f.get("source", str),
    )


def _loop_condition(f: _Entry, cls: str, kinds: frozenset[str]) -> LoopCondition:
    blocks = tuple(f.get("blocks", list, optional=True) or ())
    for k in blocks:
        if not isinstance(k, str) or k not in kinds:
            raise f.error(f"unknown block kind {str(k)[:20]!r}")
    return LoopCondition(f.id, f.get("number", int), f.get("name", str), cls, blocks, f.get("source", str))


def _blocks(f: _Entry, kinds: frozenset[str]) -> tuple[Block, ...]:
    blocks = []
    for b in f.get("blocks", list):
        if not isinstance(b, dict):
            raise f.error("each block must be a mapping with 'kind' and 'joints'")
        kind, joints = b.get("kind"), b.get("joints")
        if not isinstance(kind, str) or kind not in kinds:
            raise f.error(f"unknown block kind {str(kind)[:20]!r} (known: {', '.join(sorted(kinds))})")
        if (
            not isinstance(joints, list)
            or not 0 < len(joints) <= 64
            or not all(isinstance(j, int) and not isinstance(j, bool) for j in joints)
        ):
            raise f.error("block 'joints' must be a non-empty list of joint numbers")
        blocks.append(Block(str(kind), tuple(joints)))
    if not blocks:
        raise f.error("'blocks' must not be empty")
    numbers = sorted(j for b in blocks for j in b.joints)
    if numbers != list(range(1, len(numbers) + 1)):
        raise f.error("block joints must number the loop 1..n once each")
    for b in blocks:
        if list(b.joints) != list(range(b.joints[0], b.joints[0] + b.size)):
            raise f.error(f"block {b.kind}{list(b.joints)} is not contiguous")
    return tuple(blocks)


def _group(
    f: _Entry,
    rule: BondingRule,
    kinds: frozenset[str],
    conds: Mapping[str, LoopCondition],
    relations: Mapping[str, Relation],
) -> StructuralGroup:
    blocks = _blocks(f, kinds)
    j = sum(b.size for b in blocks)
    d = mobility.general_constraint(rule.lam)
    need = mobility.group_joint_count(d, rule.loops)
    if j != need:
        raise f.error(f"a structural group of lambda = {rule.lam} needs j = {need} joints (Eq. 30), has {j}")
    if len(blocks) != 2 or sorted(b.size for b in blocks) != [2, 3]:
        raise f.error("a group needs one block of 3 joints and one of 2")
    cls = f.get("class", str)
    if cls not in CLASSES:
        raise f.error(f"'class' must be one of {', '.join(CLASSES)}")
    cond = f.get("condition", str)
    if cond not in conds:
        raise f.error(f"unknown condition '{cond}'")
    if conds[cond].cls != cls:
        raise f.error(f"a {cls} group cannot take the {conds[cond].cls} condition '{cond}'")
    rels = f.get("relations", list)
    kinds_of_group = tuple(sorted(b.kind for b in blocks))
    for r in rels:
        if not isinstance(r, str) or r not in relations:
            raise f.error(f"unknown relation {str(r)[:40]!r}")
        if relations[r].cls != cls:
            raise f.error(f"a {cls} group cannot take the {relations[r].cls} relation '{r}'")
        if kinds_of_group not in {tuple(sorted(p)) for p in relations[r].blocks}:
            raise f.error(f"relation '{r}' joins {relations[r].blocks}, not the group's blocks")
    column = f.get("column", str)
    if len(column) != 1 or column not in "abcde":
        raise f.error("'column' must be one letter a-e")
    printed = f.get("printed", list)
    if not all(isinstance(x, str) for x in printed):
        raise f.error("'printed' must be a list of strings")
    return StructuralGroup(
        f.id,
        f.get("number", int),
        conds[cond].name,
        cls,
        cond,
        column,
        (blocks[0], blocks[1]),
        tuple(rels),
        tuple(printed),
        f.get("confidence", str),
        f.get("source", str),
    )


def _chain(f: _Entry, rule: BondingRule) -> EndEffectorChain:
    joints, sum_f, me = (f.get(k, int) for k in ("joints", "sum_f", "me"))
    if joints < 0 or sum_f < 0:
        raise f.error("joint counts must be >= 0")
    if sum_f != joints:
        raise f.error("chains of 1-DoF joints need sum_f == joints")
    expect = mobility.ee_chain_mobility(sum_f, rule.lam)
    if me != expect:
        raise f.error(f"Me must be {rule.lam} + sum f = {expect} (Eq. 34), got {me}")
    if me > 2 * rule.lam:
        raise f.error(f"Me = {me} exceeds 2 lambda = {2 * rule.lam}")
    return EndEffectorChain(
        f.id, f.get("number", int), f.get("name", str), joints, sum_f, me, f.get("source", str)
    )


def _family_conditions(f: _Entry, key: str, raw: Any = None) -> tuple[FamilyCondition, ...]:
    out = []
    items = f.get(key, list) if raw is None else raw
    if not isinstance(items, list) or len(items) > 50:
        raise f.error(f"'{key}' must be a list of at most 50 conditions")
    for c in items:
        if not isinstance(c, dict) or not isinstance(c.get("expr"), str):
            raise f.error(f"each '{key}' condition needs a string 'expr'")
        dim = c.get("dim")
        if not isinstance(dim, int) or isinstance(dim, bool) or not 0 <= dim <= 4:
            raise f.error(f"condition {c['expr']!r}: 'dim' must be an integer 0..4")
        try:
            formula = Formula.parse(c["expr"], frozenset(SYMBOLS))
        except ValueError as exc:
            raise f.error(f"condition {c['expr'][:60]!r}: {exc}") from None
        if not formula.polynomial:
            raise f.error(f"condition {c['expr'][:60]!r}: family conditions must be polynomial (+ - * **)")
        for probe in _PROBES:
            try:
                ok = math.isfinite(formula.value(probe))
            except (ArithmeticError, ValueError):
                ok = False
            if not ok:
                raise f.error(f"condition {c['expr'][:60]!r} cannot be evaluated at probe values")
        out.append(FamilyCondition(formula, dim))
    return tuple(out)


def _probe(seed: int) -> dict[str, float]:
    """Values of every family symbol at a plain, non-degenerate linkage (for validation)."""
    import random

    rnd = random.Random(seed)
    vals = {k: rnd.uniform(0.3, 2.0) for k in SYMBOLS}
    a24, a46 = rnd.uniform(0.2, 1.4), rnd.uniform(0.2, 1.4)
    vals.update(S24=math.sin(a24), C24=math.cos(a24), S46=math.sin(a46), C46=math.cos(a46))
    return vals


_PROBES = tuple(_probe(s) for s in range(3))


def _family(f: _Entry) -> RRRSFamily:
    if f.id not in BUILDERS:
        raise f.error(f"no synthesizer for this family (known: {', '.join(sorted(BUILDERS))})")
    idle = f.get("idle_if", list)
    if len(idle) > 20:
        raise f.error("'idle_if' must hold at most 20 sets")
    keys = f.get("keys", dict)
    if not keys or not all(isinstance(k, str) and isinstance(v, str) for k, v in keys.items()):
        raise f.error("'keys' must map each settable key to its meaning")
    defaults = f.get("defaults", dict)
    for k, v in defaults.items():
        if k not in keys:
            raise f.error(f"default for '{k}', which is not a settable key")
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise f.error(f"default '{k}' must be a finite number")
    requires = f.get("requires", list)
    if not all(isinstance(r, str) for r in requires):
        raise f.error("'requires' must be a list of strings")
    return RRRSFamily(
        f.id,
        f.get("name", str),
        f.get("notation", str),
        _family_conditions(f, "published"),
        _family_conditions(f, "derived"),
        tuple(_family_conditions(f, "idle_if", s) for s in idle),
        tuple(requires),
        dict(keys),
        {k: float(v) for k, v in defaults.items()},
        " ".join(str(f.data.get("note", "")).split()),
        f.get("source", str),
    )


def _example(
    f: _Entry,
    rule: BondingRule,
    kinds: frozenset[str],
    groups: Mapping[str, StructuralGroup],
    chains: Mapping[str, EndEffectorChain],
) -> ExampleManipulator:
    blocks = _blocks(f, kinds)
    group, chain = f.get("group", str), f.get("ee_chain", str)
    if group not in groups:
        raise f.error(f"unknown structural group '{group}'")
    if chain not in chains:
        raise f.error(f"unknown end-effector chain '{chain}'")
    cls = f.get("class", str)
    if cls != groups[group].cls:
        raise f.error(f"class '{cls}' differs from its group's '{groups[group].cls}'")
    m = f.get("mobility", int)
    expect = mobility.manipulator_mobility(chains[chain].me, rule.lam)
    if m != expect:
        raise f.error(f"mobility {m} disagrees with Eq. 33 (Me - lambda = {expect})")
    n = sum(b.size for b in blocks)
    want = sum(b.size for b in groups[group].blocks) + chains[chain].joints
    if n != want:
        raise f.error(f"{n} joints, but group + chain give {want}")
    conditions = f.get("conditions", list)
    return ExampleManipulator(
        f.id,
        str(f.get("number", (str, int, float))),
        cls,
        group,
        chain,
        m,
        f.get("notation", str),
        blocks,
        tuple(str(c) for c in conditions),
        f.get("confidence", str),
        f.get("source", str),
    )


def _published(f: _Entry) -> PublishedCount:
    per_col = f.get("per_column", dict, optional=True)
    count = f.get("count", int)
    if per_col is not None:
        if not all(isinstance(v, int) and not isinstance(v, bool) for v in per_col.values()):
            raise f.error("per_column values must be integers")
        if sum(per_col.values()) != count:
            raise f.error("per_column does not add up to count")
    cls = f.get("class", str)
    if cls not in CLASSES:
        raise f.error(f"'class' must be one of {', '.join(CLASSES)}")
    return PublishedCount(
        f.id,
        f.get("table", int),
        cls,
        f.get("mobility", int, optional=True),
        count,
        per_col,
        f.get("source", str),
    )
