"""Numeric certification of the mobility of bondings, groups and examples (``overcon verify``).

For each loop, ``trials`` random geometries satisfying its joint-axis conditions are drawn
(seeded) and measured with :func:`overcon_cli.screws.measure`. A bonding is certified when the
instantaneous and the finite mobility both equal the expected one in every trial.

>>> from overcon_cli.catalog import load_catalog
>>> v = verify_blocks("sg-2", load_catalog().group("sg-2").blocks, expected=0, seed=0, trials=2)
>>> v.certified, v.instantaneous_mobility
(True, 0)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from overcon_cli.catalog import Block
from overcon_cli.screws import NotConstructible, measure, random_axes


@dataclass(frozen=True)
class Verdict:
    id: str
    expected_mobility: int
    instantaneous_mobility: int | None
    finite_mobility: int | None
    max_residual: float | None
    locked_joints: tuple[int, ...]
    certified: bool
    constructible: bool
    reason: str = ""

    def as_dict(self) -> dict[str, object]:
        return {
            "id": self.id, "expected_mobility": self.expected_mobility,
            "instantaneous_mobility": self.instantaneous_mobility, "finite_mobility": self.finite_mobility,
            "max_residual": self.max_residual, "locked_joints": list(self.locked_joints),
            "certified": self.certified, "constructible": self.constructible, "reason": self.reason,
        }


def verify_blocks(ident: str, blocks: Sequence[Block], expected: int, seed: int = 0, trials: int = 3) -> Verdict:
    """Measure ``trials`` random geometries of a loop given by its blocks."""
    rng = np.random.default_rng([seed, _stable_hash(ident)])
    insts, fins, res, locked = [], [], 0.0, set()
    for _ in range(trials):
        try:
            pts, dirs = random_axes(blocks, rng)
        except NotConstructible as exc:
            return Verdict(ident, expected, None, None, None, (), False, False, str(exc))
        m = measure(pts, dirs, rng)
        insts.append(m.instantaneous)
        fins.append(m.finite)
        res = max(res, m.max_residual)
        locked |= set(m.locked)
    certified = all(i == expected for i in insts) and all(f == expected for f in fins)
    reason = "" if certified else f"instantaneous {insts}, finite {fins}, expected {expected}"
    return Verdict(ident, expected, min(insts), min(fins), res, tuple(sorted(locked)), certified, True, reason)


def _stable_hash(text: str) -> int:
    h = 0
    for ch in text.encode():
        h = (h * 131 + ch) % 2**31
    return h
