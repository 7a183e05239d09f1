"""The ``enumerate`` view: bondings per M and column, the counts beside the published ones."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from overcon_cli.output.report import Column, Report, Table

if TYPE_CHECKING:
    from overcon_cli.design.certification import Certification, GroundChoice
    from overcon_cli.design.certified import CertifiedBondings
    from overcon_cli.design.compare import Comparison
    from overcon_cli.design.enumeration import Bonding, Enumeration

__all__ = ["bonding_record", "comparison_lines", "enumeration", "ground_text"]


def _groups_label(b: Bonding) -> str:
    return ", ".join(g.source.removeprefix("Table ") for g in b.groups)


def bonding_record(b: Bonding, c: Certification, with_grounds: bool) -> dict[str, Any]:
    """A bonding's record with what its certification says (the ``enumerate`` item)."""
    rec = b.to_record()
    rec.update(
        certified=c.certified,
        reason=c.reason or None,
        ee_dof=c.ee_dof,
        path_rad=c.certificate.get("path_rad"),
    )
    if with_grounds:
        rec["ground_choices"] = [g.to_record() for g in c.ground_choices]
    return rec


def enumeration(
    catalogue: CertifiedBondings,
    listed: Sequence[Bonding],
    comps: Sequence[Comparison],
    with_grounds: bool = False,
    include_uncertified: bool = False,
) -> Report:
    """Bondings per M and column, then the counts with the published figures beside them."""
    res, certs = catalogue.enumeration, catalogue.certifications
    items = [bonding_record(b, certs[b.id], with_grounds) for b in listed]
    counts = _listed_counts(listed, res.mobilities)
    uncertified = sum(1 for b in res.bondings if not certs[b.id].certified)
    record = {
        "bondings": items,
        "counts": {str(m): row for m, row in counts.items()},
        "total": len(listed),
        "ee_full": {str(m): _ee_full(listed, certs, m) for m in res.mobilities},
        "rule": {
            "candidates": res.candidates,
            "distinct": res.total,
            "uncertified": uncertified,
            "rejected": res.rejected,
        },
        "paper": [c.to_record() for c in comps],
    }
    cols = [
        Column("id"),
        Column("group"),
        Column("bonding", kind="notation"),
        Column("ee link"),
        Column("ee DoF", justify="right"),
        Column("conditions (DH)", wrap="items", kind="conditions"),
    ]
    if include_uncertified:
        cols.insert(5, Column("certified", wrap="words"))
    tables = []
    for m in res.mobilities:
        for table, col in sorted({(b.table, b.group.column) for b in listed if b.mobility == m}):
            group_rows = [b for b in listed if b.mobility == m and (b.table, b.group.column) == (table, col)]
            rows: list[list[Any]] = []
            for b in group_rows:
                c = certs[b.id]
                row: list[Any] = [
                    b.id,
                    _groups_label(b),
                    b.notation("unicode"),
                    f"{b.ee_link[0]}-{b.ee_link[1]}",
                    c.ee_dof if c.ee_dof is not None else "-",
                    "; ".join(b.conditions("unicode")),
                ]
                if include_uncertified:
                    row.insert(5, "yes" if c.certified else f"no: {c.reason}")
                rows.append(row)
                if with_grounds:
                    for g in c.ground_choices:
                        sub = ["", "", f"  ground {g.ground}", "", g.ee_dof, ground_text(g)]
                        if include_uncertified:
                            sub.insert(5, "")
                        rows.append(sub)
            tables.append(Table(f"M = {m}, Table {table}{col}: {len(group_rows)} bonding(s)", cols, rows))
    tables.append(_counts(counts, comps, res, uncertified, len(listed)))
    tables.append(_ee_table(listed, certs, res.mobilities))
    notes = [
        f"differs from the paper: Table {c.table} {c.what}: computed {c.computed}, published {c.published}"
        for c in comps
        if not c.agrees
    ]
    return Report(record, tables, notes, items=items, csv=_bondings_csv(listed, certs))


def ground_text(g: GroundChoice) -> str:
    """A ground choice in one cell: legs, ee DoF, the recommended motors and their singularities."""
    out = g.describe()
    if g.actuation is not None:
        a = g.actuation
        out += f"; motors {' '.join(map(str, a.motors))}, min sigma {a.min_sigma:.3g}"
        if a.singular_at:
            out += f", actuation singular at {', '.join(p.describe() for p in a.singular_at)}"
    if g.ee_singular_at:
        out += f"; ee DoF drops at {', '.join(p.describe() for p in g.ee_singular_at)}"
    return out


def _bondings_csv(listed: Sequence[Bonding], certs: Mapping[str, Certification]) -> Table:
    heads = (
        "id",
        "mobility",
        "table",
        "column",
        "groups",
        "notation",
        "ee_link",
        "relation",
        "certified",
        "ee_dof",
        "conditions",
        "conditions_paper",
        "reason",
    )
    rows = []
    for b in listed:
        c = certs[b.id]
        rows.append(
            [
                b.id,
                b.mobility,
                b.table,
                b.group.column,
                " ".join(g.id for g in b.groups),
                b.notation("ascii"),
                f"{b.ee_link[0]}-{b.ee_link[1]}",
                b.relation.id if b.relation else "",
                c.certified,
                "" if c.ee_dof is None else c.ee_dof,
                "; ".join(b.conditions("ascii", "dh")),
                "; ".join(b.conditions("ascii", "paper")),
                c.reason,
            ]
        )
    return Table("bondings", [Column(h) for h in heads], rows)


def _listed_counts(listed: Sequence[Bonding], ms: Sequence[int]) -> dict[int, dict[str, int]]:
    mixed = len({b.table for b in listed}) > 1
    out: dict[int, dict[str, int]] = {}
    for m in ms:
        row: dict[str, int] = {}
        for b in listed:
            if b.mobility == m:
                key = f"{b.table}{b.group.column}" if mixed else b.group.column
                row[key] = row.get(key, 0) + 1
        out[m] = dict(sorted(row.items())) | {"total": sum(row.values())}
    return out


def _ee_full(listed: Sequence[Bonding], certs: Mapping[str, Certification], m: int) -> dict[str, int]:
    mine = [b for b in listed if b.mobility == m]
    return {"bondings": len(mine), "ee_full": sum(1 for b in mine if certs[b.id].ee_dof == m)}


def _ee_table(listed: Sequence[Bonding], certs: Mapping[str, Certification], ms: Sequence[int]) -> Table:
    rows = []
    for m in ms:
        e = _ee_full(listed, certs, m)
        rows.append([m, e["bondings"], e["ee_full"], e["bondings"] - e["ee_full"]])
    cols = [
        Column("M"),
        Column("bondings", justify="right"),
        Column("ee gets M DoF", justify="right"),
        Column("never", justify="right"),
    ]
    return Table("End-effector DoF (best ground link, on the witness geometry)", cols, rows)


def comparison_lines(comps: Sequence[Comparison], classes: Sequence[str], published: set[str]) -> list[str]:
    """The ``--compare-paper`` lines: each published figure beside the computed one."""
    out = [
        f"Table {c.table} {c.what}: computed {c.computed}, published {c.published}"
        + (" (agrees)" if c.agrees else " (DIFFERS)")
        for c in comps
    ]
    for cls in classes:
        if cls not in published:
            out.append(f"{cls}: no published table to compare with (the source has none)")
    return out


def _counts(
    counts: Mapping[int, Mapping[str, int]],
    comps: Sequence[Comparison],
    res: Enumeration,
    uncertified: int,
    total: int,
) -> Table:
    published = {c.what: c.published for c in comps}
    keys = sorted({k for row in counts.values() for k in row if k != "total"})
    header = [Column("M"), *(Column(k, justify="right") for k in keys), Column("total", justify="right")]
    show_pub = bool(comps) and len({b.group.cls for b in res.bondings}) == 1
    if show_pub:
        header.append(Column(f"Table {comps[0].table}", justify="right"))
    rows: list[list[Any]] = []
    for m, row in counts.items():
        r: list[Any] = [m, *(row.get(k, 0) for k in keys), row["total"]]
        rows.append(r + ([published.get(f"M = {m}")] if show_pub else []))
    all_row: list[Any] = ["all", *(sum(r.get(k, 0) for r in counts.values()) for k in keys), total]
    rows.append(all_row + ([published.get("total")] if show_pub else []))
    title = "Certified bondings (computed" + ("; published beside)" if show_pub else ")")
    caption = (
        f"{res.candidates} candidates of the rule, {res.total} distinct, {uncertified} not certified, "
        f"{total} listed; "
        "rejected: " + ", ".join(f"{k} {v}" for k, v in res.rejected.items())
    )
    return Table(title, header, rows, caption)
