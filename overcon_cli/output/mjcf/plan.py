"""Where the loop is opened and the tree of bodies MuJoCo simulates, grown from the ground.

MuJoCo simulates trees, so the loop is opened into two branches that grow from the ground link,
one along the loop (forward) and one against it (backward), and closed again by equality
constraints at the cut: a joint (``connect``) or a link split in two bodies (``weld``).

>>> p = plan_tree(7, 7, ("hinge",) * 7, (1, 7), "connect", None)
>>> p.cut, [b.name for b in p.bodies]
(4, ['link7', 'link1', 'link2', 'link3', 'link6', 'link5', 'link4'])
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from overcon_cli.model.loop import joint_links, link_joints

if TYPE_CHECKING:
    from overcon_cli.output.mjcf.spec import Closure

__all__ = ["PlannedBody", "TreePlan", "branch_joints", "choose_cut", "cut_candidates", "plan_tree"]


@dataclass(frozen=True)
class PlannedBody:
    """One body of the tree: the link it is, the loop joint it hangs on, its parent."""

    name: str
    link: int
    joint: int | None  # the loop joint to its parent (None for the ground)
    forward: bool  # reached along the loop direction (else its hinge axis is flipped)
    parent: str | None


@dataclass(frozen=True)
class TreePlan:
    """The opened loop: the cut and the bodies, ground first, the forward branch, the backward one."""

    n: int
    ground: int
    closure: Closure
    cut: int
    bodies: tuple[PlannedBody, ...]
    forward_end: str  # the body at the end of the forward branch
    backward_end: str

    def body_of(self, link: int, near_joint: int) -> str:
        """The body holding the part of ``link`` next to ``near_joint`` (a split link has two)."""
        if self.closure == "weld" and link == self.cut:
            return self.forward_end if near_joint == self.cut else self.backward_end
        return f"link{link}"

    def children(self, name: str) -> list[PlannedBody]:
        """The bodies hanging on ``name``, in tree order."""
        return [b for b in self.bodies if b.parent == name]


def cut_candidates(
    n: int, ground: int, kinds: Sequence[str], actuated: Sequence[int], closure: Closure
) -> list[int]:
    """The joints a ``connect`` closure may cut (hinges, not motors, not on the ground link), or
    the links a ``weld`` closure may split (any but the ground)."""
    if closure == "weld":
        return [lk for lk in range(1, n + 1) if lk != ground]
    on_ground = link_joints(ground, n)
    return [
        j for j in range(1, n + 1) if j not in actuated and kinds[j - 1] == "hinge" and j not in on_ground
    ]


def _loop_distance(a: int, b: int, n: int) -> int:
    return min((a - b) % n, (b - a) % n)


def choose_cut(
    n: int, ground: int, kinds: Sequence[str], actuated: Sequence[int], closure: Closure, cut: int | None
) -> int:
    """The cut: ``cut`` when allowed, else the candidate about half way round from the ground.

    Raises
    ------
    ValueError
        For a ``cut`` that is not a candidate (:func:`cut_candidates`) or an unknown closure.
    """
    if closure not in ("connect", "weld"):
        raise ValueError(f"closure must be 'connect' or 'weld', got {closure!r}")
    cands = cut_candidates(n, ground, kinds, actuated, closure)
    if cut is not None:
        if cut in cands:
            return cut
        if closure == "weld":
            raise ValueError(f"cannot split link {cut}: it must not be the ground link")
        raise ValueError(
            f"cannot cut at joint {cut}: it must be a hinge, not actuated and not on the ground link"
        )
    if closure == "connect":
        target = ground + 1 + (n - 1) // 2  # both branches about n/2 joints
    else:
        target = (ground + n // 2 - 1) % n + 1
    return min(cands, key=lambda j: (_loop_distance(j, target, n), j))


def branch_joints(n: int, ground: int, cut: int, closure: Closure) -> tuple[list[int], list[int]]:
    """The loop joints of the forward and the backward branch, each from the ground outwards.

    ``connect`` leaves the cut joint out of both; ``weld`` ends the forward branch with the cut
    link's first joint.

    Examples
    --------
    >>> branch_joints(7, 7, 4, "connect"), branch_joints(7, 7, 4, "weld")
    (([1, 2, 3], [7, 6, 5]), ([1, 2, 3, 4], [7, 6, 5]))
    """
    reach = (cut - ground - 1) % n if closure == "connect" else (cut - ground) % n
    forward = [(ground + k - 1) % n + 1 for k in range(1, reach + 1)]
    backward = [(ground - k - 1) % n + 1 for k in range((ground - cut) % n)]
    return forward, backward


def _grow(
    n: int, joints: Sequence[int], forward: bool, root: str, last_suffix: str
) -> tuple[list[PlannedBody], str]:
    """The bodies of one branch (each on its inboard joint) and the name of its last body."""
    out: list[PlannedBody] = []
    parent = root
    for idx, j in enumerate(joints):
        link = j if forward else joint_links(j, n)[0]
        name = f"link{link}{last_suffix if idx == len(joints) - 1 else ''}"
        out.append(PlannedBody(name, link, j, forward, parent))
        parent = name
    return out, parent


def plan_tree(
    n: int, ground: int, kinds: Sequence[str], actuated: Sequence[int], closure: Closure, cut: int | None
) -> TreePlan:
    """The tree of bodies of a loop grounded at ``ground``, opened at the chosen cut.

    Parameters
    ----------
    n : int
        Number of joints.
    ground : int
        The ground link (the root body, fixed to the world).
    kinds : sequence of str
        ``"hinge"`` or ``"ball"`` per joint.
    actuated : sequence of int
        The motor joints (never cut).
    closure : {"connect", "weld"}
        Cut a joint or split a link.
    cut : int or None
        The joint or link asked for; None for the default (:func:`choose_cut`).

    Returns
    -------
    TreePlan
        The bodies in tree order.
    """
    cut = choose_cut(n, ground, kinds, actuated, closure, cut)
    fwd, bwd = branch_joints(n, ground, cut, closure)
    root = PlannedBody(f"link{ground}", ground, None, True, None)
    f_bodies, f_end = _grow(n, fwd, True, root.name, "")
    b_bodies, b_end = _grow(n, bwd, False, root.name, "b" if closure == "weld" else "")
    return TreePlan(n, ground, closure, cut, (root, *f_bodies, *b_bodies), f_end, b_end)
