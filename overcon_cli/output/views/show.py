"""The ``show`` view of a bonding: identity, conditions, ground choices, witness."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from overcon_cli.design.departures import DEPARTURES
from overcon_cli.output.report import Column, Report, Table

if TYPE_CHECKING:
    from collections.abc import Sequence

    from overcon_cli.design.actuation import PathPoint
    from overcon_cli.design.certification import Certification
    from overcon_cli.design.enumeration import Bonding

__all__ = ["bonding_detail", "points_text"]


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
        *(
            [["departure from the print", DEPARTURES[b.relation.id]]]
            if b.relation and b.relation.id in DEPARTURES
            else []
        ),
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
    tables += [t for t in (_grounds_table(c), _actuation_table(c), _witness_table(c)) if t is not None]
    flat = [[t.title, *row[:2]] for t in tables for row in t.cells()]
    csv_table = Table(
        "bonding", [Column("table"), Column("key"), Column("value")], [r + [""] * (3 - len(r)) for r in flat]
    )
    return Report(rec, tables, items=[rec], csv=csv_table)


def _grounds_table(c: Certification) -> Table | None:
    """Per ground choice: the two legs, their self-motion and the end effector's DoF."""
    if not c.ground_choices:
        return None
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
    return Table("Ground choices (up to the loop's symmetries)", cols, rows)


def points_text(points: Sequence[PathPoint]) -> str:
    """``path 2 at 0.43 rad, path 3 at 0.91 rad`` or ``none``."""
    return ", ".join(p.describe() for p in points) or "none"


def _actuation_table(c: Certification) -> Table | None:
    """Per ground choice: the recommended motors and where the certified motion makes them, or
    the end effector, singular."""
    acts = [(g, g.actuation) for g in c.ground_choices if g.actuation is not None]
    if not acts:
        return None
    rows = [
        [
            g.ground,
            " ".join(map(str, a.motors)),
            a.base_mounted,
            f"{a.min_sigma:.3g}",
            points_text(a.singular_at),
            a.admissible,
            points_text(g.ee_singular_at),
        ]
        for g, a in acts
    ]
    cols = [
        Column("ground", justify="right"),
        Column("motors"),
        Column("on ground", justify="right"),
        Column("min sigma", justify="right"),
        Column("singular at", wrap="words"),
        Column("admissible", justify="right"),
        Column("ee DoF drops", wrap="words"),
    ]
    caption = (
        "motors: motor1 first; holding them leaves the loop rigid (passive screw matrix of rank n - M); "
        "sigma: its smallest singular value, lengths in witness sizes, along the certified paths; "
        "singular at: where on those paths it vanishes; admissible: how many sets of M joints hold the loop; "
        "ee DoF drops: where the end effector's DoF falls below its value at the witness"
    )
    return Table("Actuation (recommended motors per ground choice)", cols, rows, caption)


def _witness_table(c: Certification) -> Table | None:
    """The witness axes, one row per joint."""
    if not c.witness:
        return None
    rows = [[i + 1, *(f"{x:.6f}" for x in ax)] for i, ax in enumerate(c.witness["axes"])]
    cols = [
        Column("joint", justify="right"),
        *(Column(h, justify="right") for h in ("px", "py", "pz", "ux", "uy", "uz")),
    ]
    return Table("Witness geometry (axes at a closed configuration)", cols, rows)
