"""Witness geometry of two-block loops under a between-block relation.

A relation says how the two blocks of a loop must sit relative to each other for the loop to
move with mobility n - 5 (general constraint one). Each builder returns the joint axes in loop
order at a closed configuration, every free parameter drawn from ``rng`` (any set of axes is a
closed configuration of its loop: link i is whatever rigid body joins axes i and i + 1).

Angular relations (Table 3) need nothing beyond the blocks: P axes share a direction, S axes a
point. The linear-angular ones (derived by the project, ``catalog/relations.yaml``):

``s-point-on-bennett-axis4``
    L3 + S_k: the L3 axes are three axes of a Bennett 4R, the S point lies on its fourth axis.
``p-parallel-bennett-axis4``
    L3 + P_k: the L3 axes as above, the P axes parallel to the fourth Bennett axis.
``s-point-on-symmetry-plane``
    L3 or T3 + S_k: the three axes are mirror-symmetric in a plane, the S point lies in it.
``p-parallel-symmetry-plane``
    L3 or T3 + P_k: the mirror triple, the P axes parallel to its plane.
``double-bennett-shared-axis``
    L3 + L4: a second Bennett 4R as the L4 block, its end axis next to the L3 block on the first
    Bennett's fourth axis. Built so, the loop is on its M = 2 assembly mode; the same DH
    parameters also close in a second mode that moves with M = 1 only
    (``tests/design/test_departures.py``), so the witness is never solved from the parameters.

``printed`` builds a loop from the printed block conditions alone (L: equal a/sin alpha and d = 0
along the block; T: alpha = pi/2, equal a, d = 0; the other block placed at random): it is how a
candidate that no relation covers is measured.

>>> from overcon_cli.model.loop import Loop
>>> pts, dirs = build(Loop.of(("L", 3), ("S", 4)), "s-point-on-bennett-axis4", np.random.default_rng(0))
>>> pts.shape
(7, 3)
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from overcon_cli.kinematics import bennett as bn
from overcon_cli.kinematics.geometry import random_axes
from overcon_cli.kinematics.se3 import Array, apply_rigid, line_frame, random_rigid, unit
from overcon_cli.model.errors import NotConstructible

if TYPE_CHECKING:
    from overcon_cli.model.loop import Loop

__all__ = ["BUILDERS", "applies", "build"]

Kinds = list[tuple[str, int]]
Builder = Callable[[Kinds, np.random.Generator], tuple[Array, Array]]
ANGULAR_SIZES = range(3, 7)


def _kinds(loop: Loop) -> Kinds:
    return [(b.kind, b.size) for b in loop.blocks]


def _orient(kinds: Kinds, la: tuple[str, ...], other: str | None, size: int = 3) -> tuple[int, int]:
    """Index of the linear-angular block (kind in ``la``, given size) and of the other block."""
    if len(kinds) != 2:
        raise NotConstructible("a relation joins exactly two blocks")
    for i, (kd, sz) in enumerate(kinds):
        ok, osz = kinds[1 - i]
        if kd in la and sz == size and (other is None or (ok == other and osz in ANGULAR_SIZES)):
            return i, 1 - i
    want = "/".join(f"{k}{size}" for k in la)
    raise NotConstructible(f"the relation needs a {want} block and a {other or 'second'} block of 3..6")


def _assemble(first: int, part_a: tuple[Array, Array], part_b: tuple[Array, Array]) -> tuple[Array, Array]:
    """Both blocks' axes in loop order; ``part_a`` belongs to block ``first``."""
    a, b = (part_a, part_b) if first == 0 else (part_b, part_a)
    return np.vstack([a[0], b[0]]), np.vstack([a[1], b[1]])


def _s_block(centre: Array, k: int, rng: np.random.Generator) -> tuple[Array, Array]:
    return np.tile(centre, (k, 1)), unit(rng.normal(size=(k, 3)))


def _p_block(direction: Array, k: int, rng: np.random.Generator, near: Array) -> tuple[Array, Array]:
    pts = near + rng.uniform(-1.0, 1.0, size=(k, 3))
    sign = rng.choice([-1.0, 1.0], size=(k, 1))
    return pts, sign * unit(direction)[None, :]


def _angular(pair: tuple[str, str]) -> Builder:
    def build_angular(kinds: Kinds, rng: np.random.Generator) -> tuple[Array, Array]:
        if (
            len(kinds) != 2
            or sorted(k for k, _ in kinds) != sorted(pair)
            or not all(s in ANGULAR_SIZES for _, s in kinds)
        ):
            raise NotConstructible(f"the relation needs blocks {pair[0]} and {pair[1]} of 3..6 joints")
        from overcon_cli.model.loop import Loop

        return random_axes(Loop.of(*kinds), rng)

    return build_angular


def _bennett_s(kinds: Kinds, rng: np.random.Generator) -> tuple[Array, Array]:
    i, j = _orient(kinds, ("L",), "S")
    pts, dirs = bn.bennett_axes(*bn.random_bennett(rng), base=random_rigid(rng))
    p = pts[3] + rng.uniform(-1.0, 1.0) * dirs[3]
    return _assemble(i, (pts[:3], dirs[:3]), _s_block(p, kinds[j][1], rng))


def _bennett_p(kinds: Kinds, rng: np.random.Generator) -> tuple[Array, Array]:
    i, j = _orient(kinds, ("L",), "P")
    pts, dirs = bn.bennett_axes(*bn.random_bennett(rng), base=random_rigid(rng))
    return _assemble(i, (pts[:3], dirs[:3]), _p_block(dirs[3], kinds[j][1], rng, pts[3]))


def _triple(kind: str, rng: np.random.Generator) -> tuple[Array, Array]:
    alpha = float(rng.choice([-1.0, 1.0])) * np.pi / 2 if kind == "T" else None
    return bn.mirror_triple(rng, alpha)


def _mirror_s(kinds: Kinds, rng: np.random.Generator) -> tuple[Array, Array]:
    i, j = _orient(kinds, ("L", "T"), "S")
    pts, dirs = _triple(kinds[i][0], rng)
    sp, sd = _s_block(np.r_[rng.uniform(-1.5, 1.5, 2), 0.0], kinds[j][1], rng)
    m = random_rigid(rng)
    return _assemble(i, apply_rigid(m, pts, dirs), apply_rigid(m, sp, sd))


def _mirror_p(kinds: Kinds, rng: np.random.Generator) -> tuple[Array, Array]:
    i, j = _orient(kinds, ("L", "T"), "P")
    pts, dirs = _triple(kinds[i][0], rng)
    u = np.r_[unit(rng.normal(size=2)), 0.0]
    pp, pd = _p_block(u, kinds[j][1], rng, pts[1])
    m = random_rigid(rng)
    return _assemble(i, apply_rigid(m, pts, dirs), apply_rigid(m, pp, pd))


def _double_bennett(kinds: Kinds, rng: np.random.Generator) -> tuple[Array, Array]:
    if sorted(kinds) != [("L", 3), ("L", 4)]:
        raise NotConstructible("the relation needs an L3 and an L4 block")
    pa, da = bn.bennett_axes(*bn.random_bennett(rng), base=random_rigid(rng))
    pb, db = bn.bennett_axes(*bn.random_bennett(rng))
    # put B's fourth axis on A's fourth axis: a random turn about it and slide along it
    m_b = line_frame(pb[3], db[3], rng.normal(size=3))
    m_a = line_frame(pa[3], da[3], rng.normal(size=3))
    ang = rng.uniform(-np.pi, np.pi)
    turn = np.eye(4)
    turn[:2, :2] = [[np.cos(ang), -np.sin(ang)], [np.sin(ang), np.cos(ang)]]
    turn[2, 3] = rng.uniform(-0.8, 0.8)
    pb, db = apply_rigid(m_a @ turn @ np.linalg.inv(m_b), pb, db)
    if kinds[0][1] == 3:  # L3 first: joints 1-3 = A1..A3, joints 4-7 = B1..B4 (B4 next to A1)
        return np.vstack([pa[:3], pb]), np.vstack([da[:3], db])
    return np.vstack([pb, pa[:3]]), np.vstack([db, da[:3]])  # B4 = joint 4, next to A1 = joint 5


def _printed_block(kind: str, k: int, rng: np.random.Generator) -> tuple[Array, Array]:
    """A block of k axes built from its printed conditions alone."""
    if kind == "L":
        alphas = rng.uniform(0.35, np.pi - 0.35, k - 1)
        ratio = rng.uniform(0.6, 1.6)
        lengths = ratio * np.sin(alphas)
    elif kind == "T":
        alphas = np.full(k - 1, np.pi / 2)
        lengths = np.full(k - 1, rng.uniform(0.6, 1.4))
    else:
        raise NotConstructible(f"no printed construction for block kind {kind}")
    theta = rng.uniform(-np.pi, np.pi, k).tolist()
    return bn.dh_axes([*lengths, 0.0], [*alphas, 0.0], [0.0] * k, theta, random_rigid(rng))


def _printed(kinds: Kinds, rng: np.random.Generator) -> tuple[Array, Array]:
    parts = []
    for kind, k in kinds:
        if kind == "S":
            parts.append(_s_block(rng.uniform(-1.0, 1.0, 3), k, rng))
        elif kind == "P":
            parts.append(_p_block(rng.normal(size=3), k, rng, rng.uniform(-1.0, 1.0, 3)))
        else:
            parts.append(_printed_block(kind, k, rng))
    return np.vstack([p for p, _ in parts]), np.vstack([d for _, d in parts])


BUILDERS: dict[str, Builder] = {
    "pp-equal-twist": _angular(("P", "P")),
    "sp-equal-height": _angular(("S", "P")),
    "ss-centre-distance": _angular(("S", "S")),
    "s-point-on-bennett-axis4": _bennett_s,
    "p-parallel-bennett-axis4": _bennett_p,
    "s-point-on-symmetry-plane": _mirror_s,
    "p-parallel-symmetry-plane": _mirror_p,
    "double-bennett-shared-axis": _double_bennett,
    "printed": _printed,
}


def applies(relation: str, loop: Loop) -> bool:
    """Whether ``relation`` can build this loop's blocks (kinds and sizes).

    Parameters
    ----------
    relation : str
        A key of :data:`BUILDERS`.
    loop : Loop
        The loop.

    Returns
    -------
    bool
        False when :func:`build` raises :class:`NotConstructible` (unknown relation included).
    """
    try:
        build(loop, relation, np.random.default_rng(0))
    except NotConstructible:
        return False
    return True


def build(loop: Loop, relation: str, rng: np.random.Generator) -> tuple[Array, Array]:
    """Witness axes of ``loop`` under ``relation`` (a key of :data:`BUILDERS`).

    Parameters
    ----------
    loop : Loop
        The loop; only its blocks' kinds and sizes are used.
    relation : str
        The between-block relation.
    rng : numpy.random.Generator
        Source of every free parameter.

    Returns
    -------
    points, dirs : (n, 3) arrays
        A point and a unit direction of each joint axis, in joint order, at a closed configuration.

    Raises
    ------
    NotConstructible
        When the relation does not apply to the loop's blocks, or is unknown.
    """
    if relation not in BUILDERS:
        raise NotConstructible(f"no construction for the relation {relation!r}")
    return BUILDERS[relation](_kinds(loop), rng)
