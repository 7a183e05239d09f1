"""Blocks and single loops of revolute joints: the value objects every layer above builds on.

A loop of ``n`` revolute joints numbered 1..n is made of contiguous *blocks*, runs of joints that
share one axis condition (kind ``P`` parallel, ``S`` through one point, ``T`` skew-perpendicular,
``L`` Bennett-type; Table 1). Link ``i`` is the rigid body between joints ``i`` and ``i + 1``
(link ``n`` closes the loop to joint 1). A link that joins two blocks carries the loop's
*junction* tag (the relation between the blocks); one link may be the end effector.

The identity of a loop is its :meth:`Loop.canonical_form`: the least, over the 2n rotations and
reflections of the loop, of the sequence of joint kinds and link tags. Two loops are the same
architecture exactly when their canonical forms are equal (networkx isomorphism of
:func:`~overcon_cli.model.chain.loop_graph` decides the same; the tests use it as the cross-check).

A loop is a value: it knows its joints, links and symmetries and nothing that is computed from
it (its graph is :func:`~overcon_cli.model.chain.loop_graph`, its notation
:func:`~overcon_cli.model.notation.loop_notation`, its conditions
:func:`~overcon_cli.model.conditions.loop_conditions`; each of those modules imports this one,
never the reverse).

>>> a = Loop.of(("P", 3), ("S", 4), ee_link=1, junction="none")
>>> b = Loop.of(("S", 4), ("P", 3), ee_link=6, junction="none")
>>> a.canonical_form() == b.canonical_form()
True
>>> a.kinds
('P', 'P', 'P', 'S', 'S', 'S', 'S')
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from overcon_cli.model.types import LinkRole
__all__ = ["Block", "Loop", "joint_links", "link_joints"]


def link_joints(link: int, n: int) -> tuple[int, int]:
    """The two joints a link joins.

    Parameters
    ----------
    link : int
        Link number, 1..n (link ``i`` runs from joint ``i`` to joint ``i + 1``).
    n : int
        Number of joints of the loop.

    Returns
    -------
    tuple of int
        ``(link, link % n + 1)``.

    Examples
    --------
    >>> link_joints(7, 7)
    (7, 1)
    """
    return (link, link % n + 1)


def joint_links(joint: int, n: int) -> tuple[int, int]:
    """The two links a joint connects (the link before it and the link after it).

    Parameters
    ----------
    joint : int
        Joint number, 1..n.
    n : int
        Number of joints of the loop.

    Returns
    -------
    tuple of int
        ``(link before, link after)``.

    Examples
    --------
    >>> joint_links(1, 7)
    (7, 1)
    """
    return ((joint - 2) % n + 1, joint)


@dataclass(frozen=True)
class Block:
    """A run of joints sharing one axis condition.

    Parameters
    ----------
    kind : str
        Axis-condition code (``P``, ``S``, ``T`` or ``L``).
    joints : tuple of int
        Joint numbers in loop order.
    """

    kind: str
    joints: tuple[int, ...]

    @property
    def size(self) -> int:
        """Number of joints."""
        return len(self.joints)


@dataclass(frozen=True)
class Loop:
    """A single loop of revolute joints made of contiguous blocks.

    Parameters
    ----------
    blocks : tuple of Block
        Blocks in loop order; their joints number the loop 1..n once each.
    ee_link : int, optional
        The end-effector link, if any.
    junction : str
        Tag of the links joining two blocks (the relation between the blocks).
    ground_link : int, optional
        The ground link, if chosen.
    """

    blocks: tuple[Block, ...]
    ee_link: int | None = None
    junction: str = "none"
    ground_link: int | None = None

    @classmethod
    def of(cls, *spec: tuple[str, int], ee_link: int | None = None, junction: str = "none") -> Loop:
        """Build a loop from ``(kind, size)`` pairs, numbering the joints from 1.

        Parameters
        ----------
        *spec : tuple of (str, int)
            Block kind and number of joints, blocks in loop order.
        ee_link : int, optional
            The end-effector link.
        junction : str
            Tag of the links joining two blocks.

        Returns
        -------
        Loop
            The loop, without a ground link.

        Examples
        --------
        >>> Loop.of(("S", 3), ("P", 2)).blocks[1]
        Block(kind='P', joints=(4, 5))
        """
        blocks, j = [], 1
        for kind, size in spec:
            blocks.append(Block(kind, tuple(range(j, j + size))))
            j += size
        return cls(tuple(blocks), ee_link=ee_link, junction=junction)

    @cached_property
    def n(self) -> int:
        """Number of joints (and of links)."""
        return sum(b.size for b in self.blocks)

    @cached_property
    def kinds(self) -> tuple[str, ...]:
        """Axis-condition code of each joint, in joint order."""
        out = [""] * self.n
        for b in self.blocks:
            for j in b.joints:
                out[j - 1] = b.kind
        return tuple(out)

    @cached_property
    def block_index(self) -> tuple[int, ...]:
        """Index of the block each joint belongs to, in joint order."""
        out = [0] * self.n
        for bi, b in enumerate(self.blocks):
            for j in b.joints:
                out[j - 1] = bi
        return tuple(out)

    def link_role(self, link: int) -> LinkRole:
        """``ee``, ``ground`` or ``link``.

        Parameters
        ----------
        link : int
            Link number, 1..n.

        Returns
        -------
        str
            The role of the link.

        Examples
        --------
        >>> lp = Loop.of(("P", 3), ("S", 4), ee_link=1).with_ground(4)
        >>> lp.link_role(1), lp.link_role(4), lp.link_role(2)
        ('ee', 'ground', 'link')
        """
        return "ee" if link == self.ee_link else "ground" if link == self.ground_link else "link"

    def link_junction(self, link: int) -> str:
        """The junction tag of a link joining two blocks, else ``""``.

        Parameters
        ----------
        link : int
            Link number, 1..n.

        Returns
        -------
        str
            ``self.junction`` when the link's two joints lie in different blocks, else ``""``.

        Examples
        --------
        >>> lp = Loop.of(("P", 3), ("S", 4), junction="x")
        >>> lp.link_junction(3), lp.link_junction(2)
        ('x', '')
        """
        j1, j2 = link_joints(link, self.n)
        return self.junction if self.block_index[j1 - 1] != self.block_index[j2 - 1] else ""

    def block_of(self, joint: int) -> Block:
        """The block a joint belongs to.

        Parameters
        ----------
        joint : int
            Joint number, 1..n.

        Returns
        -------
        Block
            The block holding the joint.

        Examples
        --------
        >>> Loop.of(("P", 3), ("S", 4)).block_of(5)
        Block(kind='S', joints=(4, 5, 6, 7))
        """
        return self.blocks[self.block_index[joint - 1]]

    def canonical_form(self) -> tuple[str, ...]:
        """The least rotation or reflection of the loop's joint kinds and link tags.

        The sequence alternates joint kind and the tag of the link after that joint
        (``role/junction``); equal forms mean the same architecture.

        Returns
        -------
        tuple of str
            ``2 n`` items, the least over the 2n rotations and reflections.

        Examples
        --------
        >>> Loop.of(("P", 2), ("S", 3)).canonical_form()[:4]
        ('P', 'link/', 'P', 'link/none')
        """
        n = self.n
        seq: list[str] = []
        for j in range(1, n + 1):
            seq += [self.kinds[j - 1], f"{self.link_role(j)}/{self.link_junction(j)}"]
        rev = seq[::-1]
        rev = rev[1:] + rev[:1]  # start the reflection on a joint again
        cands = [tuple(s[i:] + s[:i]) for s in (seq, rev) for i in range(0, 2 * n, 2)]
        return min(cands)

    def symmetries(self) -> list[dict[int, int]]:
        """The rotations and reflections of the loop that keep every tag (as link maps).

        Returns
        -------
        list of dict
            One ``{link: image link}`` map per symmetry, the identity first.

        Examples
        --------
        >>> len(Loop.of(("P", 4), ("P", 3), ee_link=2, junction="x").symmetries())
        2
        """
        n = self.n
        tags = [(self.kinds[j - 1], self.link_role(j), self.link_junction(j)) for j in range(1, n + 1)]
        out = []
        for r in range(n):
            for flip in (False, True):
                # joint j -> joint f(j); link l (joints l, l+1) -> the link between f(l), f(l+1)
                def f(j: int, r: int = r, flip: bool = flip) -> int:
                    return (r - j) % n + 1 if flip else (j - 1 + r) % n + 1

                def g(link: int, f: Callable[[int], int] = f) -> int:
                    a, b = f(link), f(link % n + 1)
                    return a if b == a % n + 1 else b

                if all(
                    (self.kinds[f(j) - 1], self.link_role(g(j)), self.link_junction(g(j))) == tags[j - 1]
                    for j in range(1, n + 1)
                ):
                    out.append({link: g(link) for link in range(1, n + 1)})
        return out

    @cached_property
    def _distinct_grounds(self) -> tuple[int, ...]:
        ee = self.ee_link
        if ee is None:
            return ()
        symmetries = [s for s in self.symmetries() if s[ee] == ee]
        seen: set[int] = set()
        out = []
        for g in range(1, self.n + 1):
            if g != ee and g not in seen:
                seen |= {s[g] for s in symmetries}
                out.append(g)
        return tuple(out)

    def distinct_grounds(self) -> tuple[int, ...]:
        """The ground links that differ up to the symmetries keeping the ee link, lowest first.

        Returns
        -------
        tuple of int
            The lowest link of each orbit, the ee link excluded (empty without an ee link).

        Examples
        --------
        >>> Loop.of(("P", 3), ("P", 3), ee_link=6).distinct_grounds()  # the mirror through link 6
        (1, 2, 3)
        """
        return self._distinct_grounds

    def with_ground(self, ground_link: int | None) -> Loop:
        """The same loop with a ground link chosen.

        Parameters
        ----------
        ground_link : int or None
            The ground link, or None for none.

        Returns
        -------
        Loop
            A copy with ``ground_link`` set.

        Examples
        --------
        >>> Loop.of(("P", 3), ("S", 4)).with_ground(4).ground_link
        4
        """
        return Loop(self.blocks, self.ee_link, self.junction, ground_link)
