"""Structural-bonding notation and joint-numbered axis conditions.

The paper writes a revolute joint as ``$``, an overline over a run of parallel axes and
parentheses around axes through one point (Table 1). How each block kind is written comes from
the catalog (``joint_conditions.yaml``, one template of three joints per kind and style); a
:class:`Style` holds those marks and the typography of the conditions (``alpha`` or ``α``).

>>> from overcon_cli.model.loop import Loop
>>> st = Style.from_templates("ascii", {"P": "[$$$]", "S": "($$$)"}, ee="*", join="-")
>>> Loop.of(("P", 4), ("P", 3), ee_link=2).notation(st)
'[$$*$$]-[$$$]'
>>> block_conditions(Loop.of(("P", 4), ("P", 3)).blocks[1], 7, st, "paper")
['alpha56 = alpha67 = 0']
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from overcon_cli.model.errors import DomainError

if TYPE_CHECKING:
    from overcon_cli.model.loop import Block, Loop

__all__ = [
    "BlockMark",
    "Style",
    "block_conditions",
    "junction_conditions",
    "link_label",
    "loop_conditions",
    "loop_notation",
    "loop_relabelings",
    "parse_conditions",
    "relabel_conditions",
]

CONVENTIONS = ("dh", "paper")


@dataclass(frozen=True)
class BlockMark:
    """How one block kind is written: ``open + joint (+ sep + joint)* + close``."""

    open: str
    joint: str
    sep: str
    close: str

    @classmethod
    def parse(cls, template: str) -> BlockMark:
        """Read a three-joint template such as ``[$$$]`` or ``$⊥$⊥$``.

        >>> BlockMark.parse("$\\u22a5$\\u22a5$")
        BlockMark(open='', joint='$', sep='⊥', close='')
        """
        parts = template.split("$")
        if len(parts) != 4 or parts[1] != parts[2]:
            raise DomainError(f"block template {template!r} must show three joints '$' alike")
        return cls(parts[0], "$", parts[1], parts[3])

    def render(self, size: int, ee_pos: int | None, ee: str) -> str:
        """Text of a block of ``size`` joints, the end-effector mark after joint ``ee_pos``."""
        seps = [self.sep] * (size - 1)
        if ee_pos is not None:
            seps[ee_pos] += ee
        return self.open + self.joint + "".join(s + self.joint for s in seps) + self.close


_TYPO = {
    "ascii": {"alpha": "alpha", "sin": "S(alpha{})", "cos": "cos(alpha{})", "pi": "pi", "sq": "^2"},
    "unicode": {"alpha": "α", "sin": "Sα{}", "cos": "Cα{}", "pi": "π", "sq": "²"},
}


@dataclass(frozen=True)
class Style:
    """Marks of the block kinds (from the catalog) and the typography of conditions."""

    name: str
    marks: Mapping[str, BlockMark] = field(hash=False)
    ee: str
    join: str

    @classmethod
    def from_templates(cls, name: str, templates: Mapping[str, str], ee: str, join: str) -> Style:
        """Build a style from catalog templates (``kind -> "[$$$]"``)."""
        if name not in _TYPO:
            raise DomainError(f"unknown notation style {name!r} (known: {', '.join(_TYPO)})")
        return cls(name, {k: BlockMark.parse(t) for k, t in templates.items()}, ee, join)

    def sym(self, key: str) -> str:
        """A typographic symbol of this style (``alpha``, ``pi``, ...)."""
        return _TYPO[self.name][key]

    def alpha(self, label: str) -> str:
        """Twist of a link: ``alpha34`` or ``α34``."""
        return f"{self.sym('alpha')}{label}"

    def sin(self, label: str) -> str:
        """Sine of a twist: ``S(alpha34)`` or ``Sα34``."""
        return self.sym("sin").format(label)

    def cos(self, label: str) -> str:
        """Cosine of a twist: ``cos(alpha34)`` or ``Cα34``."""
        return self.sym("cos").format(label)


def link_label(i: int, j: int, n: int) -> str:
    """Label of the link joining joints i and j (the closing link written 1n, as in α17).

    >>> link_label(7, 1, 7), link_label(3, 4, 7), link_label(9, 10, 10)
    ('17', '34', '9,10')
    """
    a, b = sorted((i, j))
    return f"{a}{b}" if b < 10 else f"{a},{b}"


def loop_notation(loop: Loop, style: Style) -> str:
    """Structural-bonding notation, blocks in loop order, the end-effector link marked."""
    parts = []
    for b in loop.blocks:
        if b.kind not in style.marks:
            raise DomainError(f"no notation for block kind {b.kind!r}")
        pos = None
        if loop.ee_link is not None and loop.ee_link in b.joints[:-1]:
            pos = b.joints.index(loop.ee_link)
        parts.append(style.marks[b.kind].render(b.size, pos, style.ee))
    return style.join.join(parts)


def _inner_links(block: Block, n: int) -> list[str]:
    js = block.joints
    return [link_label(js[k], js[k + 1], n) for k in range(len(js) - 1)]


def block_conditions(block: Block, n: int, style: Style, convention: str) -> list[str]:
    """Conditions a block imposes on its own joints.

    ``paper``: the form of Table 5 (an S block writes equal offsets ``d1 = d2 = d3``). ``dh``:
    standard Denavit-Hartenberg, sufficient to build the block (an S block's interior offsets
    are zero, its end offsets free).
    """
    links = _inner_links(block, n)
    ds = [f"d{j}" for j in block.joints]
    out: list[str] = []
    if block.kind == "P":
        out.append(" = ".join(style.alpha(lk) for lk in links) + " = 0")
    elif block.kind == "S":
        out.append(" = ".join(f"a{lk}" for lk in links) + " = 0")
        if convention == "paper":
            out.append(" = ".join(ds))
        elif len(ds) > 2:
            out.append(" = ".join(ds[1:-1]) + " = 0")
    elif block.kind == "L":
        if len(links) > 1:
            out.append(" = ".join(f"a{lk}/{style.sin(lk)}" for lk in links))
        out.append(" = ".join(ds) + " = 0")
    elif block.kind == "T":
        out.append(" = ".join(style.alpha(lk) for lk in links) + f" = {style.sym('pi')}/2")
        if len(links) > 1:
            out.append(" = ".join(f"a{lk}" for lk in links))
        out.append(" = ".join(ds) + " = 0")
    return out


def junction_conditions(loop: Loop, style: Style, convention: str) -> list[str]:
    """Conditions between the two blocks (equal twists P-P, equal lengths S-S, or none)."""
    if len(loop.blocks) != 2 or loop.junction in ("none", ""):
        return []
    a, b = loop.blocks
    n = loop.n
    links = [link_label(a.joints[-1], b.joints[0], n), link_label(b.joints[-1], a.joints[0], n)]
    if loop.junction == "equal-twist":
        return [f"{style.alpha(links[0])} = {style.alpha(links[1])}"]
    if loop.junction == "equal-length":
        return [f"a{links[0]} = a{links[1]}"]
    return []


def loop_conditions(loop: Loop, style: Style, convention: str = "paper") -> list[str]:
    """All joint-numbered conditions of a loop: block conditions, then junction conditions."""
    if convention not in CONVENTIONS:
        raise DomainError(f"unknown convention {convention!r} (known: {', '.join(CONVENTIONS)})")
    out = [c for b in loop.blocks for c in block_conditions(b, loop.n, style, convention)]
    return out + junction_conditions(loop, style, convention)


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
    """Apply a joint renumbering to normalised conditions."""

    def sub(t: str) -> str:
        m = re.fullmatch(r"(alpha|a)\((\d+),(\d+)\)", t)
        if m:
            i, j = sorted((mapping[int(m.group(2))], mapping[int(m.group(3))]))
            return f"{m.group(1)}({i},{j})"
        m = re.fullmatch(r"d(\d+)", t)
        return f"d{mapping[int(m.group(1))]}" if m else t

    return {frozenset(sub(t) for t in c) for c in conds}


def loop_relabelings(n: int) -> list[dict[int, int]]:
    """The 2n renumberings of a loop's joints (rotations and reflections)."""
    maps = []
    for r in range(n):
        maps.append({j: (j - 1 + r) % n + 1 for j in range(1, n + 1)})
        maps.append({j: (r - j + 1) % n + 1 for j in range(1, n + 1)})
    return maps
