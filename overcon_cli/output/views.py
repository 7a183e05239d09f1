"""The layout of each command's output: result objects in, :class:`Report` out.

The JSON record always comes from the results' own ``to_record()``; this module decides only the
tables people read.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from overcon_cli.output.report import Column, Report, Table

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog
    from overcon_cli.design.compare import Comparison
    from overcon_cli.design.enumeration import Enumeration
    from overcon_cli.design.legs import GroundChoice
    from overcon_cli.design.rrrs_check import CheckResult
    from overcon_cli.kinematics.certify import Verdict
    from overcon_cli.model.mobility import DesignStep

__all__ = ["catalog_entry", "catalog_list", "check_rrrs", "design_step", "enumeration", "verification"]

_STEP_LABELS = {
    "lambda": "lambda",
    "loops": "L",
    "d": "d = 6 - lambda (Eq. 27)",
    "group_joints": "j = (6 - d) L (Eq. 30)",
    "mobility": "M = (d - 6) L + sum f (Eq. 28)",
    "ee_joints": "end-effector joints",
    "me": "Me = lambda + sum f (Eq. 34)",
    "bonding_mobility": "M = Me - lambda (Eq. 33)",
}


def catalog_list(cat: Catalog) -> Report:
    """Every catalog entry by kind."""
    tables = []
    for kind, entries in cat.raw.items():
        rows = [
            [e["id"], e.get("name") or e.get("notation") or e.get("count", ""), e["source"]] for e in entries
        ]
        tables.append(Table(f"{kind} ({len(rows)})", [Column("id"), Column("name"), Column("source")], rows))
    return Report(dict(cat.raw), tables)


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


def design_step(step: DesignStep) -> Report:
    """The quantities of the design procedure."""
    rec = {k: v for k, v in step.to_record().items() if v is not None}
    rows = [[_STEP_LABELS[k], v] for k, v in rec.items()]
    return Report(
        rec, [Table("Design procedure", [Column("quantity"), Column("value", justify="right")], rows)]
    )


def enumeration(
    res: Enumeration,
    comps: Sequence[Comparison],
    grounds: Mapping[str, Sequence[GroundChoice]],
) -> Report:
    """Bondings per M and column, then the counts with the published figures beside them."""
    record = res.to_record()
    record["paper"] = [c.to_record() for c in comps]
    if grounds:
        for rec in record["bondings"]:
            rec["ground_choices"] = [g.to_record() for g in grounds[rec["id"]]]
    cols = [
        Column("id"),
        Column("group"),
        Column("bonding", kind="notation"),
        Column("ee link"),
        Column("conditions", wrap="items", kind="conditions"),
    ]
    tables = []
    for m in res.counts:
        for table, col in sorted({(b.table, b.group.column) for b in res.bondings if b.mobility == m}):
            rows: list[list[Any]] = []
            for b in res.bondings:
                if b.mobility == m and (b.table, b.group.column) == (table, col):
                    rows.append(
                        [
                            b.id,
                            b.group.source.removeprefix("Table "),
                            b.notation("unicode"),
                            f"{b.ee_link[0]}-{b.ee_link[1]}",
                            "; ".join(b.conditions("unicode")),
                        ]
                    )
                    rows += [
                        ["", "", f"  ground {g.ground}", "", g.describe()] for g in grounds.get(b.id, ())
                    ]
            n = sum(1 for b in res.bondings if b.mobility == m and (b.table, b.group.column) == (table, col))
            tables.append(Table(f"M = {m}, Table {table}{col}: {n} bonding(s)", cols, rows))
    tables.append(_counts(res, comps))
    notes = [
        f"differs from the paper: Table {c.table} {c.what}: computed {c.computed}, published {c.published}"
        for c in comps
        if not c.agrees
    ]
    return Report(record, tables, notes, items=record["bondings"])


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


def _counts(res: Enumeration, comps: Sequence[Comparison]) -> Table:
    published = {c.what: c.published for c in comps}
    keys = sorted({k for row in res.counts.values() for k in row if k != "total"})
    header = [Column("M"), *(Column(k, justify="right") for k in keys), Column("total", justify="right")]
    show_pub = bool(comps)
    if show_pub:
        header.append(Column(f"Table {comps[0].table}", justify="right"))
    rows: list[list[Any]] = []
    for m, row in res.counts.items():
        r: list[Any] = [m, *(row.get(k, 0) for k in keys), row["total"]]
        rows.append(r + ([published.get(f"M = {m}")] if show_pub else []))
    total: list[Any] = ["all", *(sum(r.get(k, 0) for r in res.counts.values()) for k in keys), res.total]
    rows.append(total + ([published.get("total")] if show_pub else []))
    title = "Structural bondings (computed" + ("; published beside)" if show_pub else ")")
    caption = f"{res.candidates} candidates; rejected: " + ", ".join(
        f"{k} {v}" for k, v in res.rejected.items()
    )
    return Table(title, header, rows, caption)


def _motion(intervals: Sequence[Sequence[float]]) -> str:
    return ", ".join(f"{a:.1f}..{b:.1f}" for a, b in intervals) or "-"


def check_rrrs(results: Sequence[CheckResult], samples: int, tol: float) -> Report:
    """One row per input file."""
    records = [r.to_record() for r in results]
    rows = []
    for r in records:
        if r["error"]:
            rows.append([r["file"], "", "error", "", "", "", r["error"]])
            continue
        rows.append(
            [
                r["file"],
                r["name"],
                "mobile" if r["mobile"] else "not mobile",
                f"{r['max_residual']:.2e}",
                _motion(r["motion"]),
                r["full_rotation"],
                ", ".join(r["families"]) or "-",
            ]
        )
    cols = [
        Column("file"),
        Column("name"),
        Column("verdict"),
        Column("max residual", justify="right"),
        Column("motion (deg)"),
        Column("full turn"),
        Column("families", wrap="items"),
    ]
    table = Table("RRRS loop closure", cols, rows, f"tolerance {tol:g} x link scale, {samples} samples")
    return Report(records, [table], items=records)


def verification(verdicts: Sequence[Verdict], seed: int, trials: int) -> Report:
    """One row per certified loop."""
    rows = [
        [
            v.id,
            v.expected_mobility,
            v.instantaneous_mobility,
            v.finite_mobility,
            "-" if v.max_residual is None else f"{v.max_residual:.1e}",
            " ".join(map(str, v.locked_joints)) or "-",
            "yes" if v.certified else "NO",
            v.reason,
        ]
        for v in verdicts
    ]
    ok = sum(v.certified for v in verdicts)
    cols = [
        Column("id"),
        Column("expected", justify="right"),
        Column("instantaneous", justify="right"),
        Column("finite", justify="right"),
        Column("max residual", justify="right"),
        Column("locked"),
        Column("certified"),
        Column("note", wrap="items"),
    ]
    table = Table(
        "Mobility certification",
        cols,
        rows,
        f"{ok}/{len(verdicts)} certified; seed {seed}, {trials} trial(s) each",
    )
    records = [v.to_record() for v in verdicts]
    return Report(records, [table], items=records)
