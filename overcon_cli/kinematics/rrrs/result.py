"""The results of the RRRS closure: one :class:`Branch` per closed-form root, and the :class:`Closure`.

Both are frozen, built with keyword arguments, have a short ``repr`` (the per-sample arrays are
left out) and serialize with ``to_record()`` to plain lists and numbers.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal, get_args

if TYPE_CHECKING:
    from overcon_cli.kinematics.rrrs.algebra import Case
    from overcon_cli.kinematics.rrrs.params import BoolArray, FloatArray, RRRSParams
    from overcon_cli.model.types import Verdict

__all__ = ["HINGES", "Branch", "Closure", "Hinge"]

#: The hinge angles of the loop: the input alpha13 and the two others.
Hinge = Literal["alpha13", "alpha35", "alpha57"]
HINGES: tuple[Hinge, ...] = get_args(Hinge)

Interval = tuple[float, float]


def _intervals(ivs: tuple[Interval, ...], most: int = 3) -> str:
    shown = ", ".join(f"{a:.6g}..{b:.6g}" for a, b in ivs[:most])
    return "[" + shown + (f", +{len(ivs) - most}" if len(ivs) > most else "") + "]"


def _numbers(xs: tuple[float, ...], most: int = 4) -> str:
    shown = ", ".join(f"{x:.6g}" for x in xs[:most])
    return "[" + shown + (f", +{len(xs) - most}" if len(xs) > most else "") + "]"


def _short(text: str, most: int = 60) -> str:
    return text if len(text) <= most else text[: most - 1] + "\u2026"


@dataclass(frozen=True, eq=False, kw_only=True)
class Branch:
    """One closed-form assembly branch over the samples of alpha13.

    Parameters
    ----------
    label : str
        Which root of Eq. (21)/(22) the branch takes.
    alpha35, alpha57 : ndarray
        Refined hinge angles at the samples, radians.
    residual : ndarray
        Residual of Eq. (8) at the samples, relative to the link scale.
    closed : ndarray of bool
        Sample certified closed: inside the algebraic closure set and residual <= tolerance.
    motion : tuple of (float, float)
        Intervals of alpha13 (degrees, within [-180, 180]) on which the branch closes.
    joint_ranges_deg : dict
        ``{"alpha13": [lo, hi], "alpha35": ..., "alpha57": ...}`` over the motion, degrees, ``lo``
        in (-180, 180]: the shortest arc holding every angle the hinge takes on the branch (see
        :mod:`~overcon_cli.kinematics.rrrs.branches`).
    interval_ranges_deg : tuple of dict
        The same per interval of the algebraic closure set (an interval crossing 180 deg is one).
    locked : tuple of str
        Hinge angles that do not vary over the motion (empty when genuine).
    genuine : bool
        Closes on an interval on which every hinge angle varies.
    max_residual : float
        Largest residual on the motion (over all samples when there is no motion).
    min_residual : float
        Smallest residual over the samples.
    full_rotation : bool
        Closes at every alpha13.
    """

    label: str
    alpha35: FloatArray = field(repr=False)
    alpha57: FloatArray = field(repr=False)
    residual: FloatArray = field(repr=False)
    closed: BoolArray = field(repr=False)
    motion: tuple[Interval, ...]
    joint_ranges_deg: dict[str, list[float]] = field(repr=False)
    interval_ranges_deg: tuple[dict[str, list[float]], ...] = field(repr=False)
    locked: tuple[Hinge, ...]
    genuine: bool
    max_residual: float
    min_residual: float
    full_rotation: bool

    def __repr__(self) -> str:
        return (
            f"Branch(label={_short(self.label, 40)!r}, genuine={self.genuine}, "
            f"motion={_intervals(self.motion)}, locked={self.locked!r})"
        )

    def to_record(self) -> dict[str, object]:
        """Plain-data summary (no per-sample arrays).

        Returns
        -------
        dict
            ``label``, ``motion``, ``joint_ranges_deg``, ``interval_ranges_deg``, ``locked``,
            ``genuine``, ``full_rotation``, ``max_residual``, ``min_residual``.
        """
        return {
            "label": self.label,
            "motion": [list(m) for m in self.motion],
            "joint_ranges_deg": {k: list(v) for k, v in self.joint_ranges_deg.items()},
            "interval_ranges_deg": [{k: list(v) for k, v in iv.items()} for iv in self.interval_ranges_deg],
            "locked": list(self.locked),
            "genuine": self.genuine,
            "full_rotation": self.full_rotation,
            "max_residual": self.max_residual,
            "min_residual": self.min_residual,
        }


@dataclass(frozen=True, eq=False, kw_only=True)
class Closure:
    """Result of :func:`~overcon_cli.kinematics.rrrs.closure.solve`.

    Parameters
    ----------
    params : RRRSParams
        The linkage solved.
    alpha13 : ndarray
        The sample inputs, radians (:func:`~overcon_cli.kinematics.rrrs.closure.sample_grid`).
    verdict : Verdict
        ``mobile``, ``idle``, ``rigid`` or ``unassemblable``.
    reason : str
        One line: for idle which hinge is locked and why, for rigid the isolated inputs.
    assembly_deg : tuple of float
        Isolated alpha13 (degrees) where a rigid (or idly spinning) linkage closes.
    assemblies : tuple of (float, float, float)
        (alpha13, alpha35, alpha57) in degrees at those inputs, each certified.
    branches : tuple of Branch
        One per closed-form root.
    branch_points_deg : tuple of float
        alpha13 where two branches meet and the motion passes from one to the other.
    full_rotation : bool
        Some branch closes at every alpha13.
    tol : float
        Tolerance asked for (relative to the link scale).
    tol_used : float
        Tolerance applied to the samples: ``max(tol, rounding floor)``, relative to the scale.
    case : Case
        Closed form used (see :class:`~overcon_cli.kinematics.rrrs.algebra.Structure`).
    identity : bool
        Whether the overconstraint vanishes identically (within its error bound).
    closure_gap : float
        The largest, over the inputs the linkage has to run through, of the smallest residual of
        Eq. (8), relative to the link scale: 0 within rounding when it closes on all of them, else
        the joint play that would let it run through them
        (:mod:`~overcon_cli.kinematics.rrrs.gap`).
    closure_gap_at_deg : float
        The input alpha13 where that largest residual is, degrees.
    notes : tuple of str
        Remarks on the certification (samples of the algebraic closure set that did not close).
    """

    params: RRRSParams = field(repr=False)
    alpha13: FloatArray = field(repr=False)
    verdict: Verdict
    reason: str = field(repr=False)
    assembly_deg: tuple[float, ...] = field(repr=False)
    assemblies: tuple[tuple[float, float, float], ...] = field(repr=False)
    branches: tuple[Branch, ...] = field(repr=False)
    branch_points_deg: tuple[float, ...] = field(repr=False)
    full_rotation: bool
    tol: float = field(repr=False)
    tol_used: float = field(repr=False)
    case: Case
    identity: bool = field(repr=False)
    closure_gap: float
    closure_gap_at_deg: float = field(repr=False)
    notes: tuple[str, ...] = field(default=(), repr=False)

    def __repr__(self) -> str:
        where = (
            f"motion={_intervals(self.motion)}"
            if self.motion
            else f"assembly_deg={_numbers(self.assembly_deg)}"
        )
        return (
            f"Closure(name={_short(self.params.name, 40)!r}, verdict={self.verdict!r}, "
            f"case={self.case!r}, {where}, closure_gap={self.closure_gap:.3g}, branches={len(self.branches)})"
        )

    @property
    def mobile(self) -> bool:
        """True only for the verdict ``mobile``."""
        return self.verdict == "mobile"

    @property
    def motion(self) -> tuple[Interval, ...]:
        """Union (as listed) of the branches' intervals of motion, degrees."""
        if self.full_rotation:
            return ((-180.0, 180.0),)
        seen: list[Interval] = []
        for b in self.branches:
            for iv in b.motion:
                if not any(abs(iv[0] - s[0]) < 1e-9 and abs(iv[1] - s[1]) < 1e-9 for s in seen):
                    seen.append(iv)
        return tuple(sorted(seen))

    @property
    def max_residual(self) -> float:
        """Largest residual on the motion of the moving branches (over all samples if none)."""
        moving = [b.max_residual for b in self.branches if b.motion]
        return max(moving) if moving else max(b.max_residual for b in self.branches)

    @property
    def min_residual(self) -> float:
        """Smallest residual over all branches and samples."""
        return min(b.min_residual for b in self.branches)

    def to_record(self) -> dict[str, object]:
        """JSON-ready summary (no per-sample arrays).

        Returns
        -------
        dict
            The verdict, reason, case, tolerances, motion, assemblies, branch points, per-branch
            summaries and notes, in plain lists and numbers.
        """
        return {
            "name": self.params.name,
            "verdict": self.verdict,
            "mobile": self.mobile,
            "reason": self.reason,
            "case": self.case,
            "tol": self.tol,
            "tol_used": self.tol_used,
            "full_rotation": self.full_rotation,
            "motion": [list(m) for m in self.motion],
            "assembly_deg": list(self.assembly_deg),
            "assemblies": [list(a) for a in self.assemblies],
            "branch_points_deg": list(self.branch_points_deg),
            "closure_gap": self.closure_gap,
            "closure_gap_at_deg": self.closure_gap_at_deg,
            "branches": [b.to_record() for b in self.branches],
            "notes": list(self.notes),
        }
