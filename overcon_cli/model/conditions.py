"""Joint-numbered axis conditions of a loop, in two conventions.

``dh``
    Standard Denavit-Hartenberg in loop order, and sufficient: a loop built from these
    conditions alone (every other parameter random, the joint angles solved for closure) has
    mobility n - 5 (``tests/design/test_conditions_build.py`` builds and certifies one for every
    listed bonding). Link ``i`` runs from joint ``i`` to ``i + 1`` and is labelled in loop
    direction (``a34``, ``alpha71`` for the closing link of a 7-loop, ``a9,10``); ``a`` is the
    common-normal length, ``alpha`` the twist about it (in (0, pi) between the directions of a
    P-P junction; signed in the mirror relations), ``d_i`` the offset along axis ``i`` between the
    two adjacent normals. Inside a P block the common normal is not unique: only the sum of its
    offsets is geometric, and the conditions use only that sum.
``paper``
    The form of the paper's Table 5 (an S block writes equal offsets ``d1 = d2 = d3``, the S-S
    junction ``a34 = a51``; links labelled with sorted joint numbers, ``alpha17``), kept beside
    the DH form because it is what the paper prints; it is not sufficient as DH.

>>> from overcon_cli.model.loop import Loop
>>> loop_conditions(Loop.of(("P", 3), ("P", 4), junction="pp-equal-twist"), "dh")
['alpha12 = alpha23 = 0', 'alpha45 = alpha56 = alpha67 = 0', 'alpha71 = alpha34']
>>> loop_conditions(Loop.of(("S", 3), ("P", 4), junction="sp-equal-height"), "dh")[-1]
'd3*cos(alpha34) + d4 + d5 + d6 + d7 + d1*cos(alpha71) = 0'
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from overcon_cli.model.errors import DomainError
from overcon_cli.model.notation import styled
from overcon_cli.model.types import CONVENTIONS

if TYPE_CHECKING:
    from overcon_cli.model.loop import Block, Loop
    from overcon_cli.model.notation import Style
    from overcon_cli.model.types import Convention

__all__ = ["DH_RELATIONS", "dh_label", "loop_conditions", "paper_label"]


def dh_label(i: int, n: int) -> str:
    """Loop-direction label of link ``i`` (from joint ``i`` to ``i + 1``).

    Parameters
    ----------
    i : int
        Link number, 1..n.
    n : int
        Number of joints of the loop.

    Returns
    -------
    str
        The two joint numbers in loop order, comma-separated once one of them has two digits.

    Examples
    --------
    >>> dh_label(7, 7), dh_label(3, 7), dh_label(9, 10), dh_label(10, 10)
    ('71', '34', '9,10', '10,1')
    """
    j = i % n + 1
    return f"{i}{j}" if max(i, j) < 10 else f"{i},{j}"


def paper_label(i: int, j: int) -> str:
    """The paper's label of the link joining joints i and j (sorted: the closing link is ``17``).

    Parameters
    ----------
    i, j : int
        The two joint numbers, in either order.

    Returns
    -------
    str
        The sorted joint numbers, comma-separated once one of them has two digits.

    Examples
    --------
    >>> paper_label(7, 1), paper_label(9, 10)
    ('17', '9,10')
    """
    a, b = sorted((i, j))
    return f"{a}{b}" if b < 10 else f"{a},{b}"


def _eq(terms: list[str], rhs: str | None = None) -> list[str]:
    if not terms:
        return []
    return [" = ".join(terms) + (f" = {rhs}" if rhs is not None else "")]


# ------------------------------------------------------------------------ DH: blocks, junctions


def _dh_block(b: Block, n: int, s_ends_zero: bool = False) -> list[str]:
    inner = [dh_label(j, n) for j in b.joints[:-1]]
    if b.kind == "P":
        return _eq([f"alpha{lk}" for lk in inner], "0")
    if b.kind == "S":
        ds = list(b.joints) if s_ends_zero else list(b.joints[1:-1])
        return _eq([f"a{lk}" for lk in inner], "0") + _eq([f"d{j}" for j in ds], "0")
    raise DomainError(f"no DH block conditions for kind {b.kind}")


def _ends(loop: Loop) -> tuple[Block, Block, str, str]:
    a, b = loop.blocks
    n = loop.n
    return a, b, dh_label(a.joints[-1], n), dh_label(b.joints[-1], n)


def _pp(loop: Loop) -> list[str]:
    a, b, ab, ba = _ends(loop)
    return [*_dh_block(a, loop.n), *_dh_block(b, loop.n), f"alpha{ba} = alpha{ab}"]


def _ss(loop: Loop) -> list[str]:
    a, b, ab, ba = _ends(loop)

    def dist(e: int, s: int, lk: str) -> str:
        return f"a{lk}^2 + d{e}^2 + d{s}^2 + 2*d{e}*d{s}*cos(alpha{lk})"

    eq = f"{dist(a.joints[-1], b.joints[0], ab)} = {dist(b.joints[-1], a.joints[0], ba)}"
    return [*_dh_block(a, loop.n), *_dh_block(b, loop.n), eq]


def _height(s_last: int, into_p: str, p: Block, s_first: int, out_of_p: str) -> str:
    terms = [
        f"d{s_last}*cos(alpha{into_p})",
        *(f"d{j}" for j in p.joints),
        f"d{s_first}*cos(alpha{out_of_p})",
    ]
    return " + ".join(terms) + " = 0"


def _sp(loop: Loop) -> list[str]:
    a, b, ab, ba = _ends(loop)
    s, p, into, out = (a, b, ab, ba) if a.kind == "S" else (b, a, ba, ab)
    return [*_dh_block(a, loop.n), *_dh_block(b, loop.n), _height(s.joints[-1], into, p, s.joints[0], out)]


class _LA:
    """Joint numbers and link labels of a loop seen as LA block (1, 2, 3) + other block (4..n)."""

    def __init__(self, loop: Loop, la_kinds: tuple[str, ...]) -> None:
        a, b = loop.blocks
        la_first = a.kind in la_kinds and a.size == 3
        self.la, self.other = (a, b) if la_first else (b, a)
        self.n = loop.n

    def j(self, k: int) -> int:
        """Joint number of joint ``k`` in the relation's numbering."""
        return self.la.joints[k - 1] if k <= 3 else self.other.joints[k - 4]

    def lk(self, k: int) -> str:
        """Label of the link after joint ``k`` (k = 3: into the other block; last: back)."""
        return dh_label(self.j(k), self.n)

    @property
    def last(self) -> int:
        return 3 + self.other.size


def _la_triple_bennett(m: _LA) -> list[str]:
    return [f"d{m.j(2)} = 0", f"a{m.lk(1)}/S(alpha{m.lk(1)}) = a{m.lk(2)}/S(alpha{m.lk(2)})"]


def _la_triple_mirror(m: _LA) -> list[str]:
    if m.la.kind == "T":
        return [f"alpha{m.lk(1)} = alpha{m.lk(2)} = pi/2", f"a{m.lk(1)} = a{m.lk(2)}", f"d{m.j(2)} = 0"]
    return [f"a{m.lk(1)} = a{m.lk(2)}", f"d{m.j(2)} = 0", f"alpha{m.lk(2)} = -alpha{m.lk(1)}"]


def _p_height(m: _LA) -> str:
    return _height(m.j(3), m.lk(3), m.other, m.j(1), m.lk(m.last))


def _bennett_s(loop: Loop) -> list[str]:
    m = _LA(loop, ("L",))
    d1, d3 = f"d{m.j(1)}", f"d{m.j(3)}"
    l12, l23, l34, ln1 = m.lk(1), m.lk(2), m.lk(3), m.lk(m.last)
    return [
        *_la_triple_bennett(m),
        *_dh_block(m.other, loop.n, s_ends_zero=True),
        f"{d1} = -{d3}*cos(alpha{l23})/cos(alpha{l12})",
        f"a{l34} = sqrt(a{l12}^2 + {d3}^2*tan(alpha{l12})^2)",
        f"a{ln1} = sqrt(a{l23}^2 + {d1}^2*tan(alpha{l23})^2)",
    ]


def _bennett_p(loop: Loop) -> list[str]:
    m = _LA(loop, ("L",))
    return [
        *_la_triple_bennett(m),
        f"alpha{m.lk(3)} = alpha{m.lk(1)}",
        f"alpha{m.lk(m.last)} = alpha{m.lk(2)}",
        *_dh_block(m.other, loop.n),
        _p_height(m),
    ]


def _mirror_s(loop: Loop) -> list[str]:
    m = _LA(loop, ("L", "T"))
    height = f"d{m.j(1)} = d{m.j(3)}" if m.la.kind == "T" else f"d{m.j(1)} = -d{m.j(3)}"
    return [
        *_la_triple_mirror(m),
        *_dh_block(m.other, loop.n, s_ends_zero=True),
        f"a{m.lk(3)} = a{m.lk(m.last)}",
        height,
    ]


def _mirror_p(loop: Loop) -> list[str]:
    m = _LA(loop, ("L", "T"))
    ang = "pi - " if m.la.kind == "T" else ""
    return [
        *_la_triple_mirror(m),
        f"alpha{m.lk(m.last)} = {ang}alpha{m.lk(3)}",
        *_dh_block(m.other, loop.n),
        _p_height(m),
    ]


def _double_bennett(loop: Loop) -> list[str]:
    a, b = loop.blocks
    l3, l4 = (a, b) if a.size == 3 else (b, a)
    n = loop.n
    j = [*l3.joints, *l4.joints]  # relation numbering 1..7: A = 1, 2, 3, 7 and B = 4, 5, 6, 7

    def lk(k: int) -> str:
        return dh_label(j[k - 1], n)

    return [
        " = ".join(f"d{x}" for x in sorted(j)) + " = 0",
        f"a{lk(1)}/S(alpha{lk(1)}) = a{lk(2)}/S(alpha{lk(2)})",
        f"a{lk(4)}/S(alpha{lk(4)}) = a{lk(5)}/S(alpha{lk(5)})",
        f"a{lk(6)} = a{lk(4)}",
        f"alpha{lk(6)} = alpha{lk(4)}",
        f"a{lk(7)} = a{lk(2)}",
        f"alpha{lk(7)} = alpha{lk(2)}",
        f"a{lk(3)} = a{lk(1)} + a{lk(5)}",
        f"alpha{lk(3)} = alpha{lk(1)} + alpha{lk(5)}",
    ]


DH_RELATIONS: dict[str, Callable[[Loop], list[str]]] = {
    "pp-equal-twist": _pp,
    "sp-equal-height": _sp,
    "ss-centre-distance": _ss,
    "s-point-on-bennett-axis4": _bennett_s,
    "p-parallel-bennett-axis4": _bennett_p,
    "s-point-on-symmetry-plane": _mirror_s,
    "p-parallel-symmetry-plane": _mirror_p,
    "double-bennett-shared-axis": _double_bennett,
}


# ------------------------------------------------------------------------ paper form


def _paper_block(b: Block, n: int) -> list[str]:
    js = b.joints
    links = [paper_label(js[k], js[k + 1]) for k in range(len(js) - 1)]
    ds = [f"d{j}" for j in js]
    if b.kind == "P":
        return _eq([f"alpha{lk}" for lk in links], "0")
    if b.kind == "S":
        return [*_eq([f"a{lk}" for lk in links], "0"), " = ".join(ds)]
    if b.kind == "L":
        ratio = [" = ".join(f"a{lk}/S(alpha{lk})" for lk in links)] if len(links) > 1 else []
        return ratio + _eq(ds, "0")
    if b.kind == "T":
        eq_a = [" = ".join(f"a{lk}" for lk in links)] if len(links) > 1 else []
        return _eq([f"alpha{lk}" for lk in links], "pi/2") + eq_a + _eq(ds, "0")
    return []


def _paper_junction(loop: Loop) -> list[str]:
    if len(loop.blocks) != 2:
        return []
    a, b = loop.blocks
    links = [paper_label(a.joints[-1], b.joints[0]), paper_label(b.joints[-1], a.joints[0])]
    if loop.junction == "pp-equal-twist":
        return [f"alpha{links[0]} = alpha{links[1]}"]
    if loop.junction == "ss-centre-distance":
        return [f"a{links[0]} = a{links[1]}"]
    return []


def loop_conditions(loop: Loop, convention: Convention = "dh", style: Style | None = None) -> list[str]:
    """The joint-numbered conditions of a loop, in ASCII or in a style's typography.

    ``dh`` needs a relation the module knows (``loop.junction``); a loop without one (a candidate
    no relation covers) gets its block conditions in the paper's form only.

    Parameters
    ----------
    loop : Loop
        The loop; its ``junction`` names the between-block relation (a key of :data:`DH_RELATIONS`).
    convention : {"dh", "paper"}
        ``dh`` (sufficient Denavit-Hartenberg conditions) or ``paper`` (the form of Table 5).
    style : Style, optional
        Typography (:func:`~overcon_cli.model.notation.styled`); ASCII when None.

    Returns
    -------
    list of str
        One equation (or equality chain) per item.

    Raises
    ------
    DomainError
        For an unknown ``convention``.

    Examples
    --------
    >>> from overcon_cli.model.loop import Loop
    >>> loop_conditions(Loop.of(("P", 3), ("P", 4), junction="pp-equal-twist"), "paper")[-1]
    'alpha34 = alpha17'
    >>> loop_conditions(Loop.of(("S", 3), ("P", 4)), "dh")
    ['a12 = a23 = 0', 'd1 = d2 = d3', 'alpha45 = alpha56 = alpha67 = 0']
    >>> from overcon_cli.model.notation import Style
    >>> pp = Loop.of(("P", 3), ("P", 4), junction="pp-equal-twist")
    >>> loop_conditions(pp, "dh", Style("unicode", {}, "*", "-"))[-1]
    'α71 = α34'
    """
    if convention not in CONVENTIONS:
        raise DomainError(f"convention must be one of {', '.join(CONVENTIONS)}, got {convention!r}")
    if convention == "dh" and loop.junction in DH_RELATIONS:
        out = DH_RELATIONS[loop.junction](loop)
    else:
        out = [c for b in loop.blocks for c in _paper_block(b, loop.n)] + _paper_junction(loop)
    return out if style is None else [styled(c, style) for c in out]
