"""The entries of the catalog as frozen records, and the :class:`Catalog` that holds them.

One record class per kind of entry (one YAML file each, see :mod:`overcon_cli.data.catalog`);
what a file may hold and how it is checked is declared in :mod:`overcon_cli.data.schema`. Every
record has a plain-data :meth:`~Record.to_record` and a short ``repr``.

>>> from overcon_cli.data.catalog import load_catalog
>>> g = load_catalog().group("sg-2")
>>> g
StructuralGroup(id='sg-2', number=2, name='Sphere on plane', cls='angular', condition='ang-2', ...)
>>> g.to_record()["blocks"][1]
{'kind': 'P', 'joints': [3, 4, 5]}
"""

from __future__ import annotations

import reprlib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, fields, is_dataclass
from typing import TYPE_CHECKING, Any, TypeVar

from overcon_cli.model import mobility

if TYPE_CHECKING:
    from overcon_cli.data.formula import Formula
    from overcon_cli.model.loop import Block
    from overcon_cli.model.notation import Style
    from overcon_cli.model.types import ConditionClass, Confidence, StyleName

__all__ = [
    "BondingRule",
    "Catalog",
    "EndEffectorChain",
    "ExampleManipulator",
    "FamilyCondition",
    "JointCondition",
    "LoopCondition",
    "PublishedCount",
    "RRRSFamily",
    "Record",
    "Relation",
    "StructuralGroup",
    "plain",
]

T = TypeVar("T")
REPR_LIMIT = 280
_KEYS = {"cls": "class", "lam": "lambda"}  # attribute -> the key the files and records use
_SHORT = reprlib.Repr()
_SHORT.maxstring, _SHORT.maxother, _SHORT.maxtuple, _SHORT.maxlist, _SHORT.maxdict = 48, 48, 3, 3, 2


def plain(value: Any) -> Any:
    """``value`` as plain data (dicts, lists, strings, numbers, None) for JSON and YAML.

    Parameters
    ----------
    value : object
        A record, a block, a formula, a mapping, a sequence or a scalar.

    Returns
    -------
    object
        Records through their ``to_record``, dataclasses field by field, formulas as their text,
        mappings as dicts, tuples as lists.

    Examples
    --------
    >>> from overcon_cli.model.loop import Block
    >>> plain({"b": (Block("P", (1, 2)),)})
    {'b': [{'kind': 'P', 'joints': [1, 2]}]}
    """
    if hasattr(value, "to_record"):
        return value.to_record()
    if is_dataclass(value) and not isinstance(value, type):
        return {_KEYS.get(f.name, f.name): plain(getattr(value, f.name)) for f in fields(value)}
    if isinstance(value, Mapping):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (tuple, list)):
        return [plain(v) for v in value]
    return value


class Record:
    """Plain-data form and a short ``repr`` for the records of this module."""

    def to_record(self) -> dict[str, Any]:
        """Plain-data form, keyed as in the catalog files (``class``, ``lambda``).

        Returns
        -------
        dict
            One item per field (see :func:`plain`).
        """
        return {_KEYS.get(f.name, f.name): plain(getattr(self, f.name)) for f in fields(self)}  # type: ignore[arg-type]

    def __repr__(self) -> str:
        out = type(self).__name__ + "("
        for i, f in enumerate(f for f in fields(self) if f.repr):  # type: ignore[arg-type]
            item = f"{', ' if i else ''}{f.name}={_SHORT.repr(getattr(self, f.name))}"
            if len(out) + len(item) > REPR_LIMIT:
                return out + ", ...)"
            out += item
        return out + ")"


@dataclass(frozen=True, repr=False)
class BondingRule(Record):
    """The subspace of the catalog and the parameters of the project's bonding rule."""

    id: str
    lam: int
    loops: int
    min_block: int
    max_block: int
    min_mobility: int
    tables: Mapping[ConditionClass, int] = field(hash=False)
    source: str


@dataclass(frozen=True, repr=False)
class JointCondition(Record):
    """A joint-axis condition of Table 1 and how its block is written."""

    id: str
    name: str
    cls: ConditionClass
    block_kind: str | None
    notation: Mapping[StyleName, str] = field(hash=False)
    source: str


@dataclass(frozen=True, repr=False)
class LoopCondition(Record):
    """An angular (Table 3) or linear-angular (Table 4) condition of lambda = 5."""

    id: str
    number: int
    name: str
    cls: ConditionClass
    blocks: tuple[str, ...]
    source: str


@dataclass(frozen=True, repr=False)
class Relation(Record):
    """A between-block relation: how two blocks must sit for their loop to have mobility n - 5."""

    id: str
    cls: ConditionClass
    blocks: tuple[tuple[str, str], ...]  # the kind pairs it joins (either order)
    la_size: int | None
    tag: str
    sentence: str = field(repr=False)
    derivation: str = field(repr=False)
    source: str


@dataclass(frozen=True, repr=False)
class StructuralGroup(Record):
    """A 5R structural group of Table 5 (M = 0 by Eq. 28)."""

    id: str
    number: int
    name: str
    cls: ConditionClass
    condition: str
    column: str
    blocks: tuple[Block, Block]
    relations: tuple[str, ...]
    printed: tuple[str, ...] = field(repr=False)
    confidence: Confidence
    note: str = field(repr=False)
    source: str

    @property
    def three_block(self) -> Block:
        """The group's 3-joint block (the end-effector link is placed in its grown form)."""
        return next(b for b in self.blocks if b.size == 3)

    @property
    def two_block(self) -> Block:
        """The group's 2-joint block."""
        return next(b for b in self.blocks if b.size == 2)


@dataclass(frozen=True, repr=False)
class EndEffectorChain(Record):
    """An end-effector chain of Table 6 without branch loops (Me = lambda + sum f, Eq. 34)."""

    id: str
    number: int
    name: str
    joints: int
    sum_f: int
    me: int
    source: str


@dataclass(frozen=True, repr=False)
class FamilyCondition(Record):
    """One condition of an RRRS family, with the length dimension of its residual."""

    formula: Formula
    dim: int

    @property
    def text(self) -> str:
        """The condition as written in the catalog."""
        return self.formula.text

    def to_record(self) -> dict[str, Any]:
        """As in the catalog file: ``{"expr": text, "dim": dim}``.

        Returns
        -------
        dict
            The condition's text and dimension.
        """
        return {"expr": self.text, "dim": self.dim}

    def __repr__(self) -> str:
        return f"FamilyCondition({self.text!r}, dim={self.dim})"


@dataclass(frozen=True, repr=False)
class RRRSFamily(Record):
    """A Table 2 family of RRRS linkages: the printed row and the conditions of Eq. (25)."""

    id: str
    name: str
    notation: str
    published: tuple[FamilyCondition, ...] = field(repr=False)
    derived: tuple[FamilyCondition, ...] = field(repr=False)
    idle_if: tuple[tuple[FamilyCondition, ...], ...] = field(repr=False)
    requires: tuple[str, ...] = field(repr=False)
    keys: Mapping[str, str] = field(hash=False, repr=False)
    defaults: Mapping[str, float] = field(hash=False, repr=False)
    note: str = field(repr=False)
    source: str


@dataclass(frozen=True, repr=False)
class ExampleManipulator(Record):
    """A Table 9 example manipulator as printed."""

    id: str
    number: str
    cls: ConditionClass
    group: str
    ee_chain: str
    mobility: int
    notation: str
    blocks: tuple[Block, ...]
    conditions: tuple[str, ...] = field(repr=False)
    ground: str | None = field(repr=False)
    confidence: Confidence
    source: str


@dataclass(frozen=True, repr=False)
class PublishedCount(Record):
    """A published figure, kept only as a labelled reference to compare against."""

    id: str
    table: int
    cls: ConditionClass
    mobility: int | None
    count: int
    per_column: Mapping[str, int] | None = field(hash=False)
    first_entries: Mapping[str, str] | None = field(hash=False, repr=False)
    source: str


@dataclass(frozen=True)
class Catalog:
    """Every table of the catalog, validated, plus the notation styles and a digest of the files."""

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
    styles: Mapping[StyleName, Style] = field(repr=False, compare=False)
    digest: str
    raw: Mapping[str, list[dict[str, Any]]] = field(repr=False, compare=False)

    def __repr__(self) -> str:
        sizes = ", ".join(f"{k}={len(v)}" for k, v in self.raw.items() if k != "bonding_rule")
        return f"Catalog(root={self.root!r}, digest={self.digest!r}, {sizes})"

    def to_record(self) -> dict[str, Any]:
        """Plain-data form: root, digest, and every kind's entries.

        Returns
        -------
        dict
            ``root``, ``digest``, then one list of records per kind.
        """
        kinds = {k: [e.to_record() for e in getattr(self, k)] for k in self.raw if k != "bonding_rule"}
        return {"root": self.root, "digest": self.digest, "bonding_rule": [self.rule.to_record()], **kinds}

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

    def style(self, name: StyleName) -> Style:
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
