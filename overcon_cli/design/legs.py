"""Ground-link choice, the last design step of Section 8: two legs between ground and end effector.

The ground may be any link but the end effector; choices related by a symmetry of the tagged loop
(an automorphism fixing the end effector) are the same. A leg is free of redundant motion when
its joint screws are independent (measured on random geometry satisfying the conditions).

>>> from overcon_cli.data.catalog import load_catalog
>>> from overcon_cli.design.enumeration import enumerate_bondings
>>> b = enumerate_bondings(load_catalog(), [2], ["angular"]).bondings[0]
>>> [(g.ground, g.legs) for g in ground_choices(b)][:1]
[(2, ((2,), (3, 4, 5, 6, 7, 1)))]
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from overcon_cli.kinematics.geometry import random_axes
from overcon_cli.kinematics.screws import screw_rank
from overcon_cli.model.chain import automorphisms
from overcon_cli.model.errors import NotConstructible

if TYPE_CHECKING:
    from overcon_cli.design.enumeration import Bonding

__all__ = ["GroundChoice", "ground_choices", "legs_of"]


@dataclass(frozen=True)
class GroundChoice:
    """A ground link, the two legs it leaves, and whether each leg has a self-motion."""

    ground: int
    legs: tuple[tuple[int, ...], tuple[int, ...]]
    redundant: tuple[bool | None, bool | None]  # None: geometry not constructible here

    def to_record(self) -> dict[str, Any]:
        """Plain-data form."""
        return {
            "ground_link": self.ground,
            "legs": [list(leg) for leg in self.legs],
            "leg_redundant": list(self.redundant),
        }

    def describe(self) -> str:
        """One line: ``legs [1 2] free | [3 4 5] redundant``."""

        def one(leg: tuple[int, ...], red: bool | None) -> str:
            tag = "unknown" if red is None else "redundant" if red else "free"
            return f"[{' '.join(map(str, leg))}] {tag}"

        return "legs " + " | ".join(
            one(leg, red) for leg, red in zip(self.legs, self.redundant, strict=False)
        )


def legs_of(n: int, ee: int, ground: int) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """The joints of the two legs from the end-effector link ``ee`` to the ground link.

    >>> legs_of(7, 1, 3)
    ((2, 3), (4, 5, 6, 7, 1))
    """
    leg1 = tuple((ee + k - 1) % n + 1 for k in range(1, (ground - ee) % n + 1))
    leg2 = tuple((ground + k - 1) % n + 1 for k in range(1, (ee - ground) % n + 1))
    return leg1, leg2


def ground_choices(bonding: Bonding, seed: int = 0) -> list[GroundChoice]:
    """Distinct ground links of a bonding with their legs and whether each leg is redundant."""
    loop = bonding.loop
    n, e = loop.n, loop.ee_link or 1
    autos = automorphisms(loop.graph())
    seen: set[int] = set()
    try:
        pts, dirs = random_axes(loop, np.random.default_rng(seed))
        constructible = True
    except NotConstructible:
        constructible = False
    out = []
    for g in range(1, n + 1):
        if g == e or g in seen:
            continue
        seen |= {a[g] for a in autos}
        legs = legs_of(n, e, g)
        red: list[bool | None] = []
        for leg in legs:
            idx = [j - 1 for j in leg]
            red.append(screw_rank(pts[idx], dirs[idx]) < len(leg) if constructible else None)
        out.append(GroundChoice(g, legs, (red[0], red[1])))
    return out
