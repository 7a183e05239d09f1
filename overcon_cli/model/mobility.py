"""Mobility formulas of the structural design procedure (Eqs. 27-34).

>>> d = general_constraint(5)
>>> d, group_joint_count(d, loops=1)
(1, 5)
>>> mobility(d, 1, [1] * 7)
2
>>> manipulator_mobility(ee_chain_mobility(3, 5), 5)
3
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from overcon_cli.model.errors import DomainError

__all__ = [
    "DesignStep",
    "design",
    "ee_chain_mobility",
    "ee_chain_mobility_general",
    "general_constraint",
    "group_dof_sum",
    "group_joint_count",
    "manipulator_mobility",
    "mobility",
]


def _check_lambda(lam: int) -> None:
    if not 2 <= lam <= 6:
        raise DomainError(f"lambda must be in 2..6, got {lam}")


def _check_count(name: str, value: int) -> None:
    if value < 0:
        raise DomainError(f"{name} must be >= 0, got {value}")


def general_constraint(lam: int) -> int:
    """General constraint d = 6 - lambda (Eq. 27).

    Parameters
    ----------
    lam : int
        Space or subspace number lambda, 2..6.

    Returns
    -------
    int
        The general constraint d.

    Raises
    ------
    DomainError
        If lambda is not in 2..6.

    Examples
    --------
    >>> general_constraint(6), general_constraint(2)
    (0, 4)
    >>> general_constraint(7)
    Traceback (most recent call last):
    ...
    overcon_cli.model.errors.DomainError: lambda must be in 2..6, got 7
    """
    _check_lambda(lam)
    return 6 - lam


def mobility(d: int, loops: int, dofs: Sequence[int]) -> int:
    """Structural mobility M = (d - 6) L + sum f_i (Eq. 28).

    Parameters
    ----------
    d : int
        General constraint.
    loops : int
        Number of independent loops L.
    dofs : sequence of int
        Degrees of freedom f_i of the joints.

    Returns
    -------
    int
        The mobility M.

    Raises
    ------
    DomainError
        If ``loops`` or a joint DoF is negative.

    Examples
    --------
    >>> mobility(1, 1, [1, 1, 1, 1, 1])
    0
    """
    _check_count("loops", loops)
    for f in dofs:
        _check_count("joint DoF", f)
    return (d - 6) * loops + sum(dofs)


def group_dof_sum(d: int, loops: int) -> int:
    """DoF sum of a structural group, sum f = (6 - d) L (Eq. 29).

    Parameters
    ----------
    d : int
        General constraint.
    loops : int
        Number of independent loops L.

    Returns
    -------
    int
        The sum of the joint DoF that gives the group mobility zero.

    Raises
    ------
    DomainError
        If ``loops`` is negative.

    Examples
    --------
    >>> group_dof_sum(1, 2)
    10
    """
    _check_count("loops", loops)
    return (6 - d) * loops


def group_joint_count(d: int, loops: int) -> int:
    """Joint count of a structural group of 1-DoF joints, j = (6 - d) L (Eq. 30).

    Parameters
    ----------
    d : int
        General constraint.
    loops : int
        Number of independent loops L.

    Returns
    -------
    int
        The number of joints j.

    Raises
    ------
    DomainError
        If ``loops`` is negative.

    Examples
    --------
    >>> group_joint_count(2, 1)
    4
    """
    return group_dof_sum(d, loops)


def ee_chain_mobility_general(
    lam_e: int, single_dofs: Sequence[int], branch_loops: Sequence[tuple[int, int]] = ()
) -> int:
    """End-effector chain mobility Me = lambda_e + sum f_s + sum (f_L - lambda_L) (Eq. 31).

    ``branch_loops`` holds (f_L, lambda_L) pairs.

    Parameters
    ----------
    lam_e : int
        Subspace number lambda_e of the end effector, 2..6.
    single_dofs : sequence of int
        DoF f_s of the single pairs (outside the branch loops).
    branch_loops : sequence of (int, int)
        One ``(f_L, lambda_L)`` pair per branch loop: its DoF sum and its subspace number.

    Returns
    -------
    int
        The end-effector chain mobility Me.

    Raises
    ------
    DomainError
        If lambda_e is not in 2..6.

    Examples
    --------
    >>> ee_chain_mobility_general(5, [1, 1], [(4, 3)])
    8
    """
    _check_lambda(lam_e)
    return lam_e + sum(single_dofs) + sum(f - lam for f, lam in branch_loops)


def ee_chain_mobility(sum_f: int, lam_e: int) -> int:
    """Me = lambda_e + sum f_i for a chain without branch loops (Eq. 32 -> Eq. 34).

    Parameters
    ----------
    sum_f : int
        DoF sum of the chain's pairs.
    lam_e : int
        Subspace number lambda_e of the end effector, 2..6 (5 gives Eq. 34, Table 6).

    Returns
    -------
    int
        The end-effector chain mobility Me.

    Raises
    ------
    DomainError
        If lambda_e is not in 2..6 or ``sum_f`` is negative.

    Examples
    --------
    >>> [ee_chain_mobility(k, 5) for k in range(6)]
    [5, 6, 7, 8, 9, 10]
    """
    _check_lambda(lam_e)
    _check_count("sum f", sum_f)
    return lam_e + sum_f


def manipulator_mobility(me: int, lam: int, q: int = 0, jp: int = 0) -> int:
    """Manipulator mobility M = Me - lambda + q - j_p (Eq. 33).

    Parameters
    ----------
    me : int
        End-effector chain mobility Me.
    lam : int
        Subspace number lambda of the structural group, 2..6.
    q : int
        Number of redundant links.
    jp : int
        Number of passive joints j_p.

    Returns
    -------
    int
        The manipulator mobility M.

    Raises
    ------
    DomainError
        If lambda is not in 2..6 or ``q`` or ``jp`` is negative.

    Examples
    --------
    >>> manipulator_mobility(10, 5)
    5
    """
    _check_lambda(lam)
    _check_count("q", q)
    _check_count("j_p", jp)
    return me - lam + q - jp


@dataclass(frozen=True)
class DesignStep:
    """Result of the design procedure of Section 4 for given lambda and loop count.

    Parameters
    ----------
    lam : int
        Subspace number lambda.
    loops : int
        Number of loops L.
    d : int
        General constraint (Eq. 27).
    group_joints : int
        Joints j of a structural group (Eq. 30).
    mobility : int, optional
        Mobility M of the given joint DoF (Eq. 28).
    ee_joints : int, optional
        Joints of the end-effector chain.
    me : int, optional
        End-effector chain mobility Me (Eq. 34 for lambda = 5).
    bonding_mobility : int, optional
        Manipulator mobility Me - lambda (Eq. 33).
    """

    lam: int
    loops: int
    d: int
    group_joints: int
    mobility: int | None = None
    ee_joints: int | None = None
    me: int | None = None
    bonding_mobility: int | None = None

    def to_record(self) -> dict[str, int | str | None]:
        """The quantities of the step, keyed as in the README's schema.

        Returns
        -------
        dict
            ``lambda``, ``loops``, ``d``, ``group_joints``, ``mobility``, ``ee_joints``, ``me``,
            ``bonding_mobility`` and ``kind`` (None where not computed).

        Examples
        --------
        >>> design(5, 1).to_record()["group_joints"]
        5
        """
        return {
            "lambda": self.lam,
            "loops": self.loops,
            "d": self.d,
            "group_joints": self.group_joints,
            "mobility": self.mobility,
            "ee_joints": self.ee_joints,
            "me": self.me,
            "bonding_mobility": self.bonding_mobility,
            "kind": self.kind,
        }

    @property
    def kind(self) -> str | None:
        """What Eq. (28)'s M makes of the joints: a mechanism (M > 0), a structure (M = 0) or a
        structure with -M redundant constraints (M < 0); None without joint DoFs.

        Examples
        --------
        >>> design(5, 1, [1] * 7).kind, design(5, 1, [1] * 5).kind, design(5, 1, [1] * 3).kind
        ('mechanism', 'structure', 'structure with 2 redundant constraints')
        """
        if self.mobility is None:
            return None
        if self.mobility > 0:
            return "mechanism"
        if self.mobility == 0:
            return "structure"
        return f"structure with {-self.mobility} redundant constraints"


def design(
    lam: int, loops: int, dofs: Sequence[int] | None = None, ee_joints: int | None = None
) -> DesignStep:
    """Run the Section 4 procedure: d (Eq. 27), j (Eq. 30), optionally M (Eq. 28) and Me, M (Eqs. 33-34).

    Parameters
    ----------
    lam : int
        Subspace number lambda, 2..6.
    loops : int
        Number of loops L.
    dofs : sequence of int, optional
        Joint DoF, for the mobility M of Eq. (28).
    ee_joints : int, optional
        Number of 1-DoF joints of the end-effector chain, for Me and the manipulator's M.

    Returns
    -------
    DesignStep
        The computed quantities (None where not asked for).

    Raises
    ------
    DomainError
        If lambda is not in 2..6, a count is negative, a joint DoF is not in 1..lambda, or Me
        exceeds 2 lambda (redundant motion).

    Examples
    --------
    >>> design(5, 1, ee_joints=3)
    DesignStep(lam=5, loops=1, d=1, group_joints=5, mobility=None, ee_joints=3, me=8, bonding_mobility=3)
    """
    d = general_constraint(lam)
    j = group_joint_count(d, loops)
    if dofs is not None and any(not 1 <= f <= lam for f in dofs):
        bad = next(f for f in dofs if not 1 <= f <= lam)
        raise DomainError(f"a joint in subspace lambda = {lam} has 1..{lam} DoF, not {bad}")
    m = mobility(d, loops, dofs) if dofs is not None else None
    me = bm = None
    if ee_joints is not None:
        _check_count("end-effector joints", ee_joints)
        me = ee_chain_mobility(ee_joints, lam)
        if me > 2 * lam:
            raise DomainError(f"Me = {me} exceeds 2 lambda = {2 * lam} (redundant motion)")
        bm = manipulator_mobility(me, lam)
    return DesignStep(lam, loops, d, j, m, ee_joints, me, bm)
