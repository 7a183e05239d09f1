"""Loop geometry from joint-axis conditions: axes (points and directions) satisfying the blocks.

Angular blocks are drawn directly: a P block's axes share one random direction at random
positions, an S block's axes pass through one random point in random directions. Any such set of
axes is a closed configuration of its loop (link i is whatever rigid body joins axes i and i+1).

>>> import numpy as np
>>> from overcon_cli.model.loop import Loop
>>> pts, dirs = random_axes(Loop.of(("P", 3), ("S", 3)), np.random.default_rng(0))
>>> pts.shape, bool(np.allclose(dirs[0], dirs[2]))
((6, 3), True)
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from overcon_cli.kinematics.se3 import Array, unit
from overcon_cli.model.errors import NotConstructible

if TYPE_CHECKING:
    from overcon_cli.model.loop import Loop

__all__ = ["CONSTRUCTIBLE", "random_axes"]

CONSTRUCTIBLE = frozenset({"P", "S"})


def random_axes(loop: Loop, rng: np.random.Generator) -> tuple[Array, Array]:
    """Axis points and unit directions satisfying the loop's angular blocks.

    Parameters
    ----------
    loop : Loop
        A loop of P and S blocks.
    rng : numpy.random.Generator
        Source of the directions, points and centres.

    Returns
    -------
    points, dirs : (n, 3) arrays
        A point and a unit direction of each joint axis, in joint order.

    Raises
    ------
    NotConstructible
        For a block kind this module cannot draw from its conditions.
    """
    n = loop.n
    pts, dirs = np.zeros((n, 3)), np.zeros((n, 3))
    for b in loop.blocks:
        if b.kind not in CONSTRUCTIBLE:
            raise NotConstructible(f"block kind {b.kind} has no construction from its conditions")
        idx = [j - 1 for j in b.joints]
        if b.kind == "P":
            dirs[idx] = unit(rng.normal(size=3))
            pts[idx] = rng.uniform(-1, 1, size=(len(idx), 3))
        else:
            pts[idx] = rng.uniform(-1, 1, size=3)
            dirs[idx] = unit(rng.normal(size=(len(idx), 3)))
    return pts, dirs
