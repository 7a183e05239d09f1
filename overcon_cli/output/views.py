"""The layout of each command's output: result objects in, :class:`Report` out.

The JSON record always comes from the results' own ``to_record()``; this module decides only the
tables people read.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import IO, TYPE_CHECKING, Any

import numpy as np

from overcon_cli.output.batch import BatchWriter, Case
from overcon_cli.output.report import Column, Report, Table

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog
    from overcon_cli.design.certification import Certification
    from overcon_cli.design.certified import Catalogue
    from overcon_cli.design.compare import Comparison
    from overcon_cli.design.enumeration import Bonding, Enumeration
    from overcon_cli.design.rrrs_check import CheckResult
    from overcon_cli.design.verification import Job
    from overcon_cli.model.mobility import DesignStep

__all__ = [
    "add_verdict",
    "bonding_record",
    "catalog_entry",
    "catalog_list",
    "comparison_lines",
    "design_step",
    "enumeration",
    "verification_writer",
]

_STEP_LABELS = {
    "lambda": "lambda",
    "loops": "L",
    "d": "d = 6 - lambda (Eq. 27)",
    "group_joints": "j = (6 - d) L (Eq. 30)",
    "mobility": "M = (d - 6) L + sum f (Eq. 28)",
    "ee_joints": "end-effector joints",
    "me": "Me = lambda + sum f (Eq. 34)",
    "bonding_mobility": "M = Me - lambda (Eq. 33)",
    "kind": "the joints make",
}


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


def design_step(step: DesignStep) -> Report:
    """The quantities of the design procedure."""
    rec = {k: v for k, v in step.to_record().items() if v is not None}
    rows = [[_STEP_LABELS[k], v] for k, v in rec.items()]
    return Report(
        rec, [Table("Design procedure", [Column("quantity"), Column("value", justify="right")], rows)]
    )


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
    catalogue: Catalogue,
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
                        sub = ["", "", f"  ground {g.ground}", "", g.ee_dof, g.describe()]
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


def _motion(intervals: Sequence[Sequence[float]]) -> str:
    return ", ".join(f"{a:.1f}..{b:.1f}" for a, b in intervals) or "-"


_CHECK_COLUMNS = [
    Column("file"),
    Column("name"),
    Column("verdict"),
    Column("max residual", justify="right"),
    Column("motion (deg)"),
    Column("families / why", wrap="words"),
]


def check_writer(fmt: str, out: IO[str], samples: int, tol: float, run: dict[str, Any]) -> BatchWriter:
    """The streaming writer of ``check-rrrs``."""
    caption = f"tolerance {tol:g} x link scale, {samples} samples"
    return BatchWriter(
        fmt, out, "RRRS loop closure", _CHECK_COLUMNS, suite="check-rrrs", caption=caption, run=run
    )


def add_check(writer: BatchWriter, r: CheckResult) -> None:
    """Write one ``check-rrrs`` result: record, table row, CI test case."""
    rec = r.to_record()
    name = rec["file"]  # shown as in the record: valid Unicode, stdin as <stdin>
    if r.error:
        row = [name, "", "error", "", "", r.error]
        case = Case(name, "error", r.error, file=name)
    else:
        verdict = rec.get("verdict") or ("mobile" if rec["mobile"] else "not mobile")
        res = rec["max_residual"]
        why = ", ".join(rec["families"]) if rec["mobile"] else (rec.get("reason") or "")
        row = [
            name,
            rec["name"] or "",
            verdict,
            f"{res:.2e}" if isinstance(res, float) else "",
            _motion(rec["motion"]),
            why or "-",
        ]
        case = Case(
            name, "pass" if r.mobile else "failure", f"{verdict}: {why}" if why else verdict, file=name
        )
    writer.add(rec, row, case)


class TraceFile:
    """The per-sample trace CSV of ``check-rrrs --table``, written file by file.

    A file that cannot be written is reported once (``error``); the checks go on.
    """

    def __init__(self, path: str) -> None:
        import csv

        self.path, self.error = path, ""
        self.fh: IO[str] | None = None
        try:
            self.fh = open(path, "w", newline="", encoding="utf-8")  # noqa: SIM115 - closed in close()
            self.w = csv.writer(self.fh)
            self.w.writerow(
                ["file", "branch", "alpha13_deg", "alpha35_deg", "alpha57_deg", "residual", "closed"]
            )
        except OSError as exc:
            self.error = f"{path}: cannot write the trace: {exc.strerror or exc}"

    def write(self, file: str, c: Any) -> bool:
        """Append one closure's samples; False (and ``error`` set) when writing failed."""
        if self.fh is None:
            return not self.error
        try:
            deg = np.degrees(c.alpha13)
            for bi, b in enumerate(c.branches):
                a35, a57 = np.degrees(b.alpha35), np.degrees(b.alpha57)
                for k in range(len(deg)):
                    self.w.writerow(
                        [
                            file,
                            bi + 1,
                            f"{deg[k]:.6f}",
                            f"{a35[k]:.6f}",
                            f"{a57[k]:.6f}",
                            f"{b.residual[k]:.3e}",
                            int(b.closed[k]),
                        ]
                    )
            self.fh.flush()
        except OSError as exc:
            self.error = f"{self.path}: cannot write the trace: {exc.strerror or exc}"
            self.close()
            return False
        return True

    def close(self) -> None:
        if self.fh is not None:
            try:
                self.fh.close()
            except OSError as exc:
                self.error = self.error or f"{self.path}: cannot write the trace: {exc.strerror or exc}"
            self.fh = None


def small_trace(c: Any, most: int = 2000) -> Any:
    """A copy of a closure's samples thinned to at most ``most`` (for plots of big batches)."""
    from overcon_cli.output.plots import BranchTrace, Trace

    step = max(1, len(c.alpha13) // most)
    sl = slice(None, None, step)
    branches = tuple(
        BranchTrace(b.alpha35[sl].copy(), b.alpha57[sl].copy(), b.residual[sl].copy(), b.closed[sl].copy())
        for b in c.branches
    )
    asm = tuple((float(a), float(b), float(g)) for a, b, g in getattr(c, "assemblies", ()))
    return Trace(
        c.alpha13[sl].copy(),
        branches,
        getattr(c, "tol", None),
        verdict=str(getattr(c, "verdict", "")),
        assemblies=asm,
    )


_VERIFY_COLUMNS = [
    Column("id"),
    Column("kind"),
    Column("expected", justify="right"),
    Column("inst.", justify="right"),
    Column("finite", justify="right"),
    Column("path rad", justify="right"),
    Column("ee DoF", justify="right"),
    Column("certified"),
    Column("note", wrap="words"),
]


def verification_writer(fmt: str, out: IO[str], seed: int, trials: int, run: dict[str, Any]) -> BatchWriter:
    """The streaming writer of ``verify``."""
    return BatchWriter(
        fmt,
        out,
        "Mobility certification",
        _VERIFY_COLUMNS,
        suite="verify",
        caption=f"seed {seed}, {trials} geometr{'y' if trials == 1 else 'ies'} per loop",
        run=run,
    )


def add_verdict(writer: BatchWriter, job: Job, c: Certification) -> None:
    """Write one ``verify`` result: record, table row, CI test case."""
    rec = {**c.to_record(), **job.describe(), "error": None}
    cert = c.certificate
    path = cert.get("path_rad")
    row = [
        c.bonding,
        job.kind,
        job.expected,
        cert.get("instantaneous_mobility", "-"),
        cert.get("finite_mobility", "-"),
        f"{path:.2f}" if isinstance(path, float) else "-",
        c.ee_dof if c.ee_dof is not None else "-",
        "yes" if c.certified else "NO",
        c.reason,
    ]
    case = Case(c.bonding, "pass" if c.certified else "failure", c.reason or "certified")
    writer.add(rec, row, case)


def bonding_detail(b: Bonding, c: Certification) -> Report:
    """Everything ``show`` says about a bonding: identity, conditions, ground choices, witness."""
    rec = {**b.to_record(), "certification": c.to_record()}
    cert = c.certificate
    kv: list[list[Any]] = [
        ["groups", "; ".join(f"{g.id} ({g.source}, {g.name})" for g in b.groups)],
        ["class, table", f"{b.group.cls}, Table {b.table}{b.group.column}"],
        ["mobility M", b.mobility],
        ["joints n", b.n],
        ["blocks", "; ".join(f"{bl.kind} joints {bl.joints[0]}-{bl.joints[-1]}" for bl in b.blocks)],
        ["end-effector link", f"{b.ee_link[0]}-{b.ee_link[1]}"],
        ["notation", f"{b.notation('unicode')}   {b.notation('ascii')}"],
        [
            "relation",
            f"{b.relation.id}: {b.relation.sentence}" if b.relation else "none (no relation builds it)",
        ],
        ["certified", "yes" if c.certified else f"no: {c.reason}"],
        [
            "mobility measured",
            f"instantaneous {cert.get('instantaneous_mobility', '-')}, "
            f"finite {cert.get('finite_mobility', '-')}, path {cert.get('path_rad', '-')} rad",
        ],
        ["witness seed", f"{c.seed} ({c.trials} geometr{'y' if c.trials == 1 else 'ies'} tried)"],
        ["end-effector DoF", "-" if c.ee_dof is None else f"{c.ee_dof} (best ground link)"],
    ]
    tables = [Table(f"Bonding {b.id}", [Column("key"), Column("value", wrap="words")], kv)]
    conds = [[i + 1, "dh", x] for i, x in enumerate(b.conditions("unicode", "dh"))]
    conds += [[i + 1, "paper", x] for i, x in enumerate(b.conditions("unicode", "paper"))]
    tables.append(
        Table(
            "Joint-numbered conditions",
            [Column("#", justify="right"), Column("convention"), Column("condition", kind="conditions")],
            conds,
        )
    )
    if c.ground_choices:
        rows = [
            [
                g.ground,
                " ".join(map(str, g.legs[0])),
                "yes" if g.redundant[0] else "no",
                " ".join(map(str, g.legs[1])),
                "yes" if g.redundant[1] else "no",
                g.ee_dof,
            ]
            for g in c.ground_choices
        ]
        cols = [
            Column("ground link", justify="right"),
            Column("leg 1"),
            Column("self-motion"),
            Column("leg 2"),
            Column("self-motion"),
            Column("ee DoF", justify="right"),
        ]
        tables.append(Table("Ground choices (up to the loop's symmetries)", cols, rows))
    if c.witness:
        rows = [[i + 1, *(f"{x:.6f}" for x in ax)] for i, ax in enumerate(c.witness["axes"])]
        cols = [
            Column("joint", justify="right"),
            *(Column(h, justify="right") for h in ("px", "py", "pz", "ux", "uy", "uz")),
        ]
        tables.append(Table("Witness geometry (axes at a closed configuration)", cols, rows))
    flat = [[t.title, *row[:2]] for t in tables for row in t.cells()]
    csv_table = Table(
        "bonding", [Column("table"), Column("key"), Column("value")], [r + [""] * (3 - len(r)) for r in flat]
    )
    return Report(rec, tables, items=[rec], csv=csv_table)
