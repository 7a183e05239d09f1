"""Structural-bonding notation and joint-numbered conditions in the paper's style.

The paper writes a revolute joint as ``$``, puts an overline over a run of parallel axes and
parentheses around axes through one point (Table 1). The ASCII form writes the overline as
square brackets; skew-perpendicular blocks as ``<...>`` (Unicode ``$⊥$⊥$``) and Bennett-type
blocks as ``{...}``. ``*`` (Unicode ``•``) marks the end-effector link.

>>> from overcon_cli.catalog import Block
>>> bl = (Block("P", (1, 2, 3, 4)), Block("P", (5, 6, 7)))
>>> notation(bl, ee_link=2, unicode=False)
'[$$*$$]-[$$$]'
>>> block_conditions(bl[1], 7, unicode=False)
['alpha56 = alpha67 = 0']
"""

from __future__ import annotations

import re
from typing import Iterable, Sequence

from overcon_cli.catalog import Block

_OVER = "\u0305"


def link_label(i: int, j: int, n: int) -> str:
    """Paper-style label of the link joining joints i and j (closing link written 1n, as α17).

    >>> link_label(7, 1, 7), link_label(3, 4, 7), link_label(9, 10, 10)
    ('17', '34', '9,10')
    """
    a, b = sorted((i, j))
    return f"{a}{b}" if b < 10 else f"{a},{b}"


def _sym(unicode: bool) -> dict[str, str]:
    if unicode:
        return {"alpha": "α", "S": "Sα", "pi2": "π/2"}
    return {"alpha": "alpha", "S": "S(alpha", "pi2": "pi/2"}


def _links(block: Block, n: int) -> list[str]:
    js = block.joints
    return [link_label(js[k], js[k + 1], n) for k in range(len(js) - 1)]


def block_conditions(block: Block, n: int, unicode: bool = True) -> list[str]:
    """Conditions a block imposes on its own joints (Table 5 style)."""
    s = _sym(unicode)
    links = _links(block, n)
    ds = [f"d{j}" for j in block.joints]
    out: list[str] = []
    if block.kind == "P":
        out.append(" = ".join(f"{s['alpha']}{lk}" for lk in links) + " = 0")
    elif block.kind == "S":
        out.append(" = ".join(f"a{lk}" for lk in links) + " = 0")
        out.append(" = ".join(ds))
    elif block.kind == "L":
        close = "" if unicode else ")"
        if len(links) > 1:
            out.append(" = ".join(f"a{lk}/{s['S']}{lk}{close}" for lk in links))
        out.append(" = ".join(ds) + " = 0")
    elif block.kind == "T":
        out.append(" = ".join(f"{s['alpha']}{lk}" for lk in links) + f" = {s['pi2']}")
        if len(links) > 1:
            out.append(" = ".join(f"a{lk}" for lk in links))
        out.append(" = ".join(ds) + " = 0")
    return out


def junction_conditions(blocks: Sequence[Block], junction: str, n: int, unicode: bool = True) -> list[str]:
    """Conditions between the two blocks: equal twists (P-P), equal lengths (S-S) or none."""
    if len(blocks) != 2 or junction in ("none", "") or junction.startswith("group"):
        return []
    a, b = blocks
    links = [link_label(a.joints[-1], b.joints[0], n), link_label(b.joints[-1], a.joints[0], n)]
    sym = _sym(unicode)["alpha"] if junction == "equal-twist" else "a"
    return [f"{sym}{links[0]} = {sym}{links[1]}"]


def loop_conditions(blocks: Sequence[Block], junction: str, unicode: bool = True) -> list[str]:
    """All joint-numbered conditions of a loop: block conditions, then junction conditions."""
    n = sum(len(b.joints) for b in blocks)
    out = [c for b in blocks for c in block_conditions(b, n, unicode)]
    return out + junction_conditions(blocks, junction, n, unicode)


def _block_text(block: Block, ee_pos: int | None, unicode: bool) -> str:
    k = len(block.joints)
    mark = "$" + _OVER if unicode and block.kind == "P" else "$"
    sep = ["⊥" if unicode and block.kind == "T" else ""] * (k - 1)
    if ee_pos is not None:
        sep[ee_pos] += "•" if unicode else "*"
    body = mark + "".join(s + mark for s in sep)
    if block.kind == "S":
        return f"({body})"
    if not unicode:
        return {"P": f"[{body}]", "T": f"<{body}>", "L": f"{{{body}}}"}[block.kind]
    return f"{{{body}}}" if block.kind == "L" else body


def notation(blocks: Sequence[Block], ee_link: int | None = None, unicode: bool = True) -> str:
    """Structural-bonding notation, blocks in loop order, the end-effector link marked."""
    parts = []
    for b in blocks:
        pos = None
        if ee_link is not None and ee_link in b.joints[:-1]:
            pos = b.joints.index(ee_link)
        parts.append(_block_text(b, pos, unicode))
    return "-".join(parts)


# ---------------------------------------------------------------------- parsing / comparing

_TERM = re.compile(r"(alpha|α|a|d)(\d+(?:,\d+)?)")


def _term(sym: str, idx: str, n: int) -> str:
    if sym == "d":
        return f"d{int(idx)}"
    name = "alpha" if sym in ("alpha", "α") else "a"
    if "," in idx:
        i, j = (int(x) for x in idx.split(","))
    elif len(idx) == 2 or n < 10:
        i, j = int(idx[0]), int(idx[1:])
    else:  # pragma: no cover - ambiguous three-digit label
        i, j = int(idx[0]), int(idx[1:])
    return f"{name}({min(i, j)},{max(i, j)})"


def parse_conditions(conditions: Iterable[str], n: int) -> set[frozenset[str]]:
    """Normalise equality chains such as ``alpha17 = alpha34`` for comparison (joint pairs sorted).

    >>> parse_conditions(["α17 = α34"], 7) == parse_conditions(["alpha34 = alpha71"], 7)
    True
    """
    out = set()
    for cond in conditions:
        terms = []
        for side in cond.split("="):
            side = side.strip()
            m = _TERM.fullmatch(side)
            terms.append(_term(m.group(1), m.group(2), n) if m else side.replace(" ", ""))
        out.add(frozenset(terms))
    return out


def relabel_conditions(conds: set[frozenset[str]], mapping: dict[int, int]) -> set[frozenset[str]]:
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
