"""Ground-link choice, the last design step of Section 8: two legs between ground and end effector.

The ground may be any link but the end effector; choices related by a symmetry of the tagged loop
(an automorphism fixing the end effector) are the same. A leg is free of redundant motion when
its joint screws are independent (measured on random geometry satisfying the conditions).

>>> from overcon_cli.catalog import load_catalog
>>> from overcon_cli.enumeration import enumerate_bondings
>>> b = enumerate_bondings(load_catalog(), [2], ["angular"]).bondings[0]
>>> [(g.ground, g.legs) for g in ground_choices(b)][:1]
[(2, ((2,), (3, 4, 5, 6, 7, 1)))]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from overcon_cli import chain as chainmod
from overcon_cli.screws import NotConstructible, random_axes, screw_rank


@dataclass(frozen=True)
class GroundChoice:
    ground: int  # link number (joins joints ground and ground + 1)
    legs: tuple[tuple[int, ...], tuple[int, ...]]  # joints of each leg, from the end effector out
    redundant: tuple[bool | None, bool | None]  # None: not constructible, unknown

    def as_dict(self) -> dict[str, object]:
        return {"ground_link": self.ground, "legs": [list(leg) for leg in self.legs],
                "leg_redundant": list(self.redundant)}

    def describe(self) -> str:
        def one(leg: tuple[int, ...], red: bool | None) -> str:
            tag = "unknown" if red is None else "redundant" if red else "free"
            return f"[{' '.join(map(str, leg))}] {tag}"

        return "legs " + " | ".join(one(leg, red) for leg, red in zip(self.legs, self.redundant))


def ground_choices(bonding, seed: int = 0) -> list[GroundChoice]:  # type: ignore[no-untyped-def]
    """Distinct ground links of a bonding with their legs and whether each leg is redundant."""
    n, e = bonding.n, bonding.ee_link[0]
    autos = chainmod.automorphisms(bonding.graph)
    seen: set[int] = set()
    try:
        pts, dirs = random_axes(bonding.blocks, np.random.default_rng(seed))
    except NotConstructible:
        pts = dirs = None
    out = []
    for g in range(1, n + 1):
        if g == e or g in seen:
            continue
        seen |= {a[g] for a in autos}
        leg1 = tuple((e + k - 1) % n + 1 for k in range(1, (g - e) % n + 1))
        leg2 = tuple((g + k - 1) % n + 1 for k in range(1, (e - g) % n + 1))
        red: list[bool | None] = []
        for leg in (leg1, leg2):
            if pts is None:
                red.append(None)
            else:
                idx = [j - 1 for j in leg]
                red.append(screw_rank(pts[idx], dirs[idx]) < len(leg))
        out.append(GroundChoice(g, (leg1, leg2), (red[0], red[1])))
    return out
