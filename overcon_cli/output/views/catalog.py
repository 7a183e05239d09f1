"""The ``catalog list``, ``catalog show`` and ``catalog validate`` views."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from overcon_cli.output.report import Column, Report, Table

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog

__all__ = ["catalog_entry", "catalog_list", "catalog_validation"]


def catalog_list(cat: Catalog) -> Report:
    """Every catalog entry by kind."""
    flat = [
        [kind, e["id"], e.get("name") or e.get("notation") or e.get("count", ""), e["source"]]
        for kind, entries in cat.raw.items()
        for e in entries
    ]
    csv_table = Table("catalog", [Column("kind"), Column("id"), Column("name"), Column("source")], flat)
    tables = []
    for kind, entries in cat.raw.items():
        rows = [
            [e["id"], e.get("name") or e.get("notation") or e.get("count", ""), e["source"]] for e in entries
        ]
        tables.append(Table(f"{kind} ({len(rows)})", [Column("id"), Column("name"), Column("source")], rows))
    return Report(dict(cat.raw), tables, items=[{"kind": r[0], "id": r[1]} for r in flat], csv=csv_table)


def catalog_validation(cat: Catalog) -> Report:
    """The catalog passed its checks: where it is, its size and digest."""
    n = sum(len(v) for v in cat.raw.values())
    rec = {"catalog": cat.root, "valid": True, "entries": n, "digest": cat.digest}
    rows = [[cat.root, "valid", n, cat.digest]]
    cols = [Column("catalog"), Column("status"), Column("entries", justify="right"), Column("digest")]
    return Report(rec, [Table("Catalog validation", cols, rows)])


def catalog_entry(kind: str, entry: Mapping[str, Any]) -> Report:
    """One catalog entry as key/value rows."""
    rows = [[k, _plain(v)] for k, v in entry.items()]
    return Report(
        {"kind": kind, **entry},
        [Table(f"{kind}: {entry['id']}", [Column("key"), Column("value", wrap="items")], rows)],
    )


def _plain(v: Any) -> str:
    if isinstance(v, list):
        return "; ".join(_plain(x) for x in v)
    if isinstance(v, dict):
        return ", ".join(f"{k}: {_plain(x)}" for k, x in v.items())
    return "" if v is None else str(v)
