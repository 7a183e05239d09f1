"""The ``mobility`` view: the quantities of the design procedure (Eqs. 27-34)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from overcon_cli.output.report import Column, Report, Table

if TYPE_CHECKING:
    from overcon_cli.model.mobility import DesignStep

__all__ = ["design_step", "two_mobilities"]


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


def two_mobilities(step: DesignStep) -> str | None:
    """Why M (Eq. 28) and M (Eq. 33) differ when both are asked for, or None.

    Eq. 28 is the mobility of a loop made of the ``--dofs`` joints; Eq. 33 the mobility of the
    manipulator made by bonding an end-effector chain of ``--ee-joints`` one-DoF joints into a
    structural group of ``j`` joints, a loop of ``j + ee_joints`` joints whose Eq. 28 mobility is
    the Eq. 33 value.

    Examples
    --------
    >>> from overcon_cli.model.mobility import design
    >>> text = two_mobilities(design(5, 1, [1] * 6, 5))
    >>> text.startswith("M (Eq. 28) = 1 is the mobility of a loop of the given joints (sum f = 6)")
    True
    >>> text.endswith("whose Eq. 28 mobility is (d - 6) L + 10 = 5. They describe different chains.")
    True
    """
    if step.mobility is None or step.bonding_mobility is None or step.ee_joints is None:
        return None
    n = step.group_joints + step.ee_joints
    bonded = (step.d - 6) * step.loops + n
    sum_f = step.mobility - (step.d - 6) * step.loops
    out = (
        f"M (Eq. 28) = {step.mobility} is the mobility of a loop of the given joints (sum f = {sum_f}); "
        f"M (Eq. 33) = {step.bonding_mobility} is the mobility of the manipulator that bonds an "
        f"end-effector chain of {step.ee_joints} one-DoF joints into a structural group of "
        f"j = {step.group_joints} joints: a loop of {n} joints, whose Eq. 28 mobility is "
        f"(d - 6) L + {n} = {bonded}."
    )
    return out + (" They describe different chains." if step.mobility != step.bonding_mobility else "")


def design_step(step: DesignStep) -> Report:
    """The quantities of the design procedure (with a remark when both mobilities are shown)."""
    rec: dict[str, object] = {k: v for k, v in step.to_record().items() if v is not None}
    rows = [[_STEP_LABELS[k], v] for k, v in rec.items()]
    remark = two_mobilities(step)
    if remark:
        rec["remark"] = remark
    return Report(
        rec,
        [Table("Design procedure", [Column("quantity"), Column("value", justify="right")], rows)],
        notes=[remark] if remark else [],
    )
