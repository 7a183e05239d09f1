"""The ``mobility`` view: the quantities of the design procedure (Eqs. 27-34)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from overcon_cli.output.report import Column, Report, Table

if TYPE_CHECKING:
    from overcon_cli.model.mobility import DesignStep

__all__ = ["design_step"]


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


def design_step(step: DesignStep) -> Report:
    """The quantities of the design procedure."""
    rec = {k: v for k, v in step.to_record().items() if v is not None}
    rows = [[_STEP_LABELS[k], v] for k, v in rec.items()]
    return Report(
        rec, [Table("Design procedure", [Column("quantity"), Column("value", justify="right")], rows)]
    )
