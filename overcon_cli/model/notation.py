"""Structural-bonding notation and joint-numbered axis conditions.

The paper writes a revolute joint as ``$``, an overline over a run of parallel axes and
parentheses around axes through one point (Table 1). How each block kind is written comes from
the catalog (``joint_conditions.yaml``, one template of three joints per kind and style); a
:class:`Style` holds those marks and the typography of the conditions (``alpha`` or ``α``).

>>> from overcon_cli.model.loop import Loop
>>> st = Style.from_templates("ascii", {"P": "[$$$]", "S": "($$$)"}, ee="*", join="-")
>>> loop_notation(Loop.of(("P", 4), ("P", 3), ee_link=2), st)
'[$$*$$]-[$$$]'
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from overcon_cli.model.errors import DomainError

if TYPE_CHECKING:
    from overcon_cli.model.loop import Loop

__all__ = [
    "BlockMark",
    "Style",
    "loop_notation",
    "loop_relabelings",
    "parse_conditions",
    "relabel_conditions",
    "styled",
]


@dataclass(frozen=True)
class BlockMark:
    """How one block kind is written: ``open + joint (+ sep + joint)* + close``.

    Parameters
    ----------
    open, close : str
        Text before the first and after the last joint.
    joint : str
        The mark of one revolute joint (``$``).
    sep : str
        Text between two joints.
    """

    open: str
    joint: str
    sep: str
    close: str

    @classmethod
    def parse(cls, template: str) -> BlockMark:
        """Read a three-joint template such as ``[$$$]`` or ``$⊥$⊥$``.

        Parameters
        ----------
        template : str
            Three ``$`` with the same separator between them.

        Returns
        -------
        BlockMark
            The marks of the template.

        Raises
        ------
        DomainError
            If the template does not show three joints alike.

        Examples
        --------
        >>> BlockMark.parse("$\\u22a5$\\u22a5$")
        BlockMark(open='', joint='$', sep='⊥', close='')
        """
        parts = template.split("$")
        if len(parts) != 4 or parts[1] != parts[2]:
            raise DomainError(f"block template {template!r} must show three joints '$' alike")
        return cls(parts[0], "$", parts[1], parts[3])

    def render(self, size: int, ee_pos: int | None, ee: str) -> str:
        """Text of a block of ``size`` joints, the end-effector mark after joint ``ee_pos``.

        Parameters
        ----------
        size : int
            Number of joints.
        ee_pos : int or None
            0-based position, in the block, of the joint the end-effector mark follows.
        ee : str
            The end-effector mark.

        Returns
        -------
        str
            The block's notation.

        Examples
        --------
        >>> BlockMark.parse("[$$$]").render(4, 1, "*")
        '[$$*$$]'
        """
        seps = [self.sep] * (size - 1)
        if ee_pos is not None:
            seps[ee_pos] += ee
        return self.open + self.joint + "".join(s + self.joint for s in seps) + self.close


_TYPO = {"ascii": {"alpha": "alpha", "pi": "pi"}, "unicode": {"alpha": "α", "pi": "π"}}


@dataclass(frozen=True)
class Style:
    """Marks of the block kinds (from the catalog) and the typography of conditions.

    Parameters
    ----------
    name : str
        ``ascii`` or ``unicode``: the typography of the conditions.
    marks : mapping of str to BlockMark
        How each block kind is written.
    ee : str
        The end-effector mark.
    join : str
        Text between two blocks.
    """

    name: str
    marks: Mapping[str, BlockMark] = field(hash=False)
    ee: str
    join: str

    @classmethod
    def from_templates(cls, name: str, templates: Mapping[str, str], ee: str, join: str) -> Style:
        """Build a style from catalog templates (``kind -> "[$$$]"``).

        Parameters
        ----------
        name : str
            ``ascii`` or ``unicode``.
        templates : mapping of str to str
            A three-joint template per block kind (see :meth:`BlockMark.parse`).
        ee : str
            The end-effector mark.
        join : str
            Text between two blocks.

        Returns
        -------
        Style
            The style.

        Raises
        ------
        DomainError
            For an unknown style name or a malformed template.

        Examples
        --------
        >>> Style.from_templates("ascii", {"P": "[$$$]"}, ee="*", join="-").marks["P"].close
        ']'
        """
        if name not in _TYPO:
            raise DomainError(f"unknown notation style {name!r} (known: {', '.join(_TYPO)})")
        return cls(name, {k: BlockMark.parse(t) for k, t in templates.items()}, ee, join)

    def sym(self, key: str) -> str:
        """A typographic symbol of this style (``alpha``, ``pi``, ...).

        Parameters
        ----------
        key : str
            ``alpha`` or ``pi``.

        Returns
        -------
        str
            The symbol as this style writes it.

        Examples
        --------
        >>> Style("unicode", {}, "*", "-").sym("alpha")
        'α'
        """
        return _TYPO[self.name][key]


def loop_notation(loop: Loop, style: Style) -> str:
    """Structural-bonding notation, blocks in loop order, the end-effector link marked.

    Parameters
    ----------
    loop : Loop
        The loop.
    style : Style
        Block marks and typography.

    Returns
    -------
    str
        The notation of Table 1's marks, as in Tables 7-8.

    Raises
    ------
    DomainError
        For a block kind the style has no mark for.

    Examples
    --------
    >>> from overcon_cli.model.loop import Loop
    >>> st = Style.from_templates("ascii", {"P": "[$$$]", "S": "($$$)"}, ee="*", join="-")
    >>> loop_notation(Loop.of(("S", 3), ("P", 4)), st)
    '($$$)-[$$$$]'
    """
    parts = []
    for b in loop.blocks:
        if b.kind not in style.marks:
            raise DomainError(f"no notation for block kind {b.kind!r}")
        pos = None
        if loop.ee_link is not None and loop.ee_link in b.joints[:-1]:
            pos = b.joints.index(loop.ee_link)
        parts.append(style.marks[b.kind].render(b.size, pos, style.ee))
    return style.join.join(parts)


_UNI = [
    (re.compile(r"S\(alpha([\d,]+)\)"), r"Sα\1"),
    (re.compile(r"cos\(alpha([\d,]+)\)"), r"Cα\1"),
    (re.compile(r"tan\(alpha([\d,]+)\)\^2"), r"tan²α\1"),
    (re.compile(r"sqrt\("), "√("),
    (re.compile(r"alpha"), "α"),
    (re.compile(r"\^2"), "²"),
    (re.compile(r"\bpi\b"), "π"),
    (re.compile(r"(?<=\w|\))\*(?=\w|\()"), "·"),
]


def styled(condition: str, style: Style) -> str:
    """A condition written in ASCII (``alpha34``, ``S(alpha12)``) in the style's typography.

    Parameters
    ----------
    condition : str
        The condition in ASCII.
    style : Style
        The target typography (``ascii`` returns ``condition`` unchanged).

    Returns
    -------
    str
        The condition in the style's typography.

    Examples
    --------
    >>> st = Style("unicode", {}, "•", "-")
    >>> styled("a12/S(alpha12) = a23/S(alpha23)", st), styled("d3*cos(alpha34) + d1 = 0", st)
    ('a12/Sα12 = a23/Sα23', 'd3·Cα34 + d1 = 0')
    """
    if style.name == "ascii":
        return condition
    for pat, rep in _UNI:
        condition = pat.sub(rep, condition)
    return condition


# ---------------------------------------------------------------------- parsing / comparing

_TERM = re.compile(r"(alpha|α|a|d)(\d+(?:,\d+)?)")


def _term(sym: str, idx: str) -> str:
    if sym == "d":
        return f"d{int(idx)}"
    name = "alpha" if sym in ("alpha", "α") else "a"
    if "," in idx:
        i, j = (int(x) for x in idx.split(","))
    else:
        i, j = int(idx[0]), int(idx[1:])
    return f"{name}({min(i, j)},{max(i, j)})"


def parse_conditions(conditions: Iterable[str]) -> set[frozenset[str]]:
    """Normalise equality chains such as ``alpha17 = alpha34`` for comparison.

    Parameters
    ----------
    conditions : iterable of str
        Conditions in ASCII or Unicode typography.

    Returns
    -------
    set of frozenset of str
        One set of terms per condition: ``a(i,j)`` and ``alpha(i,j)`` with sorted joints, ``dk``, or
        the side's text without spaces.

    Examples
    --------
    >>> parse_conditions(["α17 = α34"]) == parse_conditions(["alpha34 = alpha71"])
    True
    """
    out = set()
    for cond in conditions:
        terms = []
        for side in cond.split("="):
            side = side.strip()
            m = _TERM.fullmatch(side)
            terms.append(_term(m.group(1), m.group(2)) if m else side.replace(" ", ""))
        out.add(frozenset(terms))
    return out


def relabel_conditions(conds: set[frozenset[str]], mapping: Mapping[int, int]) -> set[frozenset[str]]:
    """Apply a joint renumbering to normalised conditions.

    Parameters
    ----------
    conds : set of frozenset of str
        Conditions from :func:`parse_conditions`.
    mapping : mapping of int to int
        New number of each joint.

    Returns
    -------
    set of frozenset of str
        The renumbered conditions.

    Examples
    --------
    >>> c = relabel_conditions(parse_conditions(["alpha12 = alpha23 = 0"]), {1: 2, 2: 3, 3: 1})
    >>> sorted(next(iter(c)))
    ['0', 'alpha(1,3)', 'alpha(2,3)']
    """

    def sub(t: str) -> str:
        m = re.fullmatch(r"(alpha|a)\((\d+),(\d+)\)", t)
        if m:
            i, j = sorted((mapping[int(m.group(2))], mapping[int(m.group(3))]))
            return f"{m.group(1)}({i},{j})"
        m = re.fullmatch(r"d(\d+)", t)
        return f"d{mapping[int(m.group(1))]}" if m else t

    return {frozenset(sub(t) for t in c) for c in conds}


def loop_relabelings(n: int) -> list[dict[int, int]]:
    """The 2n renumberings of a loop's joints (rotations and reflections).

    Parameters
    ----------
    n : int
        Number of joints.

    Returns
    -------
    list of dict
        ``{joint: new joint}`` maps, a rotation and its reflection for each shift.

    Examples
    --------
    >>> len(loop_relabelings(7)), loop_relabelings(3)[1]
    (14, {1: 1, 2: 3, 3: 2})
    """
    maps = []
    for r in range(n):
        maps.append({j: (j - 1 + r) % n + 1 for j in range(1, n + 1)})
        maps.append({j: (r - j + 1) % n + 1 for j in range(1, n + 1)})
    return maps
