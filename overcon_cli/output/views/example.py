"""The ``show`` view of a Table 9 example: the entry as printed, its readings, the construction."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from overcon_cli.output.report import Column, Report, Table
from overcon_cli.output.views.catalog import catalog_entry
from overcon_cli.output.views.verify import construction_note

if TYPE_CHECKING:
    from overcon_cli.design.certification import Certification
    from overcon_cli.design.table9 import ReadingResult

__all__ = ["example_detail"]


def example_detail(
    entry: Mapping[str, Any],
    readings: Sequence[ReadingResult],
    construction: Mapping[str, Any],
    c: Certification,
) -> Report:
    """Everything ``show`` says about a Table 9 example.

    The catalog entry as printed; one row per reading of its printed conditions (the print taken
    literally first, then the named departures) with what it measures; then the project's
    construction, its DH conditions and verdict, separately.
    """
    base = catalog_entry("example_manipulators", entry)
    rec = {
        **base.record,
        "readings": [r.to_record() for r in readings],
        "construction": {**construction, "certified": c.certified, "certification": c.to_record()},
    }
    rows = [[r.reading.name, "; ".join(r.reading.conditions), r.reading.note, r.measures] for r in readings]
    cols = [
        Column("reading"),
        Column("conditions", kind="conditions"),
        Column("note", wrap="words"),
        Column("measures", wrap="words"),
    ]
    tables = [
        *base.tables,
        Table("Readings of the printed conditions (each built literally and measured)", cols, rows),
    ]
    crow = [["verdict", construction_note(construction["relation"], c)]]
    crow += [[f"condition {i}", x] for i, x in enumerate(construction["conditions"], 1)]
    tables.append(Table("The project's construction", [Column("key"), Column("value", wrap="words")], crow))
    return Report(rec, tables)
