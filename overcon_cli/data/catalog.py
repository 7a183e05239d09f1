"""The paper's tables as validated data (one YAML file per kind in the top-level ``catalog/``).

The catalog ships inside the package as ``overcon_cli.catalog_data`` and is read with
:mod:`importlib.resources` (as networkx reads its graph atlas); ``load_catalog(path)`` reads
another directory instead. Every file is checked on load against its declarative spec
(:mod:`overcon_cli.data.schema`): no unknown key, types, unique ids, references of the right
kind, notation templates, and the paper's invariants (Eq. 30 for structural groups, Eq. 34 and
Me <= 2 lambda for end-effector chains, Eq. 33 for the examples). A violation raises
:class:`~overcon_cli.model.errors.CatalogError` naming file, entry and reason. The records are
those of :mod:`overcon_cli.data.records`.

What the code must provide for a catalog (a synthesizer per RRRS family, a construction per
relation) is checked one layer up, by :func:`overcon_cli.design.supported.check_supported`.

>>> cat = load_catalog()
>>> len(cat.structural_groups), len(cat.end_effector_chains), cat.rule.lam
(14, 6, 5)
>>> cat.group("sg-2").blocks[1]
Block(kind='P', joints=(3, 4, 5))
>>> len(repr(cat)) < 300
True
"""

from __future__ import annotations

import hashlib
import os
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

from overcon_cli.data.fields import Field, Spec, read_fields
from overcon_cli.data.files import read_bytes
from overcon_cli.data.records import (
    BondingRule,
    Catalog,
    EndEffectorChain,
    ExampleManipulator,
    FamilyCondition,
    JointCondition,
    LoopCondition,
    PublishedCount,
    Relation,
    RRRSFamily,
    StructuralGroup,
)
from overcon_cli.data.safe_yaml import MAX_BYTES, parse_text
from overcon_cli.data.schema import SPECS, Known
from overcon_cli.model.errors import CatalogError, DomainError, InputError
from overcon_cli.model.notation import Style
from overcon_cli.model.types import STYLES

if TYPE_CHECKING:
    from importlib.abc import Traversable

    from overcon_cli.model.types import StyleName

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

#: The catalog's files, one per kind, in the order they are read.
FILES = {s.kind: f"{s.kind}.yaml" for s in SPECS}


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


def _read_text(root: Traversable | Path, name: str, where: str) -> str:
    """A catalog file's text; a ``--catalog`` directory's files are read as params files are
    (regular files only: a FIFO or device is refused before it is opened, never waited on)."""
    if isinstance(root, Path):
        try:
            data = read_bytes(root / name, MAX_BYTES)
        except InputError as exc:
            raise CatalogError(where, None, exc.reason) from None
    else:  # the packaged catalog
        data = _read_resource(root, name, where)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise CatalogError(where, None, "cannot read: UnicodeDecodeError") from None


def _read_resource(root: Traversable, name: str, where: str) -> bytes:
    try:
        with root.joinpath(name).open("rb") as fh:
            data = fh.read(MAX_BYTES + 1)
    except (FileNotFoundError, IsADirectoryError, NotADirectoryError):
        raise CatalogError(where, None, "file not found") from None
    except OSError as exc:
        raise CatalogError(where, None, f"cannot read: {type(exc).__name__}") from None
    if len(data) > MAX_BYTES:
        raise CatalogError(where, None, f"file larger than {MAX_BYTES} bytes")
    return data


def _document(text: str, where: str, spec: Spec) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """The entries of a parsed file, each with a non-empty string id, and its other top keys."""
    try:
        data = parse_text(text, where)
    except InputError as exc:
        raise CatalogError(
            where, None, exc.reason if exc.key is None else f"{exc.key}: {exc.reason}"
        ) from None
    if not isinstance(data, dict) or not isinstance(data.get("entries"), list):
        raise CatalogError(where, None, "expected a mapping with a list 'entries'")
    if data.get("kind") != spec.kind:
        raise CatalogError(where, None, f"'kind' must be '{spec.kind}', got {data.get('kind')!r}")
    for i, e in enumerate(data["entries"]):
        if not isinstance(e, dict):
            raise CatalogError(where, f"#{i + 1}", "entry must be a mapping")
        if not isinstance(e.get("id"), str) or not e["id"]:
            raise CatalogError(where, f"#{i + 1}", "missing key 'id' (a non-empty string)")
    top_spec = (Field("kind", str), Field("entries", list), *spec.top)
    top = read_fields(top_spec, data, None, lambda key, why: CatalogError(where, None, f"key '{key}': {why}"))
    return data["entries"], top


def _build(spec: Spec, entries: list[dict[str, Any]], known: Known, where: str) -> tuple[Any, ...]:
    """The records of one kind, each entry read by its spec and checked by its invariants."""
    if spec.single and len(entries) != 1:
        raise CatalogError(where, None, "exactly one entry expected")
    out = []
    for e in entries:
        eid = e["id"]

        def fail(key: str | None, why: str, eid: str = eid) -> CatalogError:
            return CatalogError(where, eid, why if key is None else f"key '{key}': {why}")

        values = read_fields(spec.fields, e, known, fail)
        for invariant in spec.invariants:
            try:
                values.update(invariant(values, known) or {})
            except ValueError as exc:  # Invalid, and DomainError from the mobility formulas
                raise CatalogError(where, eid, str(exc)) from None
        attrs = {k: v for k, v in values.items() if not k.startswith("_")}
        out.append(spec.record(**attrs, **spec.fixed))
    return tuple(out)


def _styles(known: Known, where: str) -> dict[StyleName, Style]:
    marks = known.top["joint_conditions"]["marks"]
    jcs: tuple[JointCondition, ...] = known.records["joint_conditions"]
    out = {}
    for s in STYLES:
        templates = {c.block_kind: c.notation[s] for c in jcs if c.block_kind}
        try:
            out[s] = Style.from_templates(s, templates, marks["ee"][s], marks["join"])
        except DomainError as exc:
            raise CatalogError(where, None, str(exc)) from None
    return out


def _load(root: Traversable | Path, label: str) -> Catalog:
    known = Known()
    raw: dict[str, list[dict[str, Any]]] = {}
    seen: dict[str, str] = {}
    sha = hashlib.sha256()
    for spec in SPECS:
        name = FILES[spec.kind]
        where = f"{label}/{name}"
        text = _read_text(root, name, where)
        sha.update(name.encode() + b"\0" + text.encode() + b"\0")
        raw[spec.kind], known.top[spec.kind] = _document(text, where, spec)
        for e in raw[spec.kind]:
            if e["id"] in seen:
                raise CatalogError(where, e["id"], f"duplicate id (also in {seen[e['id']]})")
            seen[e["id"]] = name
    for spec in SPECS:
        known.records[spec.kind] = _build(spec, raw[spec.kind], known, f"{label}/{FILES[spec.kind]}")
    r = known.records
    return Catalog(
        root=label,
        rule=r["bonding_rule"][0],
        joint_conditions=r["joint_conditions"],
        relations=r["relations"],
        angular_conditions=r["angular_conditions"],
        linear_angular_conditions=r["linear_angular_conditions"],
        structural_groups=r["structural_groups"],
        end_effector_chains=r["end_effector_chains"],
        rrrs_families=r["rrrs_families"],
        example_manipulators=r["example_manipulators"],
        published_counts=r["published_counts"],
        styles=_styles(known, f"{label}/{FILES['joint_conditions']}"),
        digest=sha.hexdigest()[:16],
        raw=raw,
    )
