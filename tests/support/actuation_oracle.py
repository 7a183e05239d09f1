"""Independent re-check of the recommended motors (numpy and scipy only; imports nothing of overcon).

Input: a certification record as ``verify``/``show``/``enumerate --ground --format json`` write it
(``witness.axes``, ``ground_choices[*].actuation``) -- only those numbers.

Method, chosen to differ from ``design/actuation.py`` (which takes singular values of the
columns of the closure Jacobian, scale-free, about the centre of the axes):

* each joint line is written in Pluecker coordinates ``(u, p x u)`` from the witness row as it
  stands (no scaling, no change of origin: the rank does not depend on either);
* the rank of a set of lines is the number of diagonal entries of the column-pivoted QR factor
  (scipy) above ``QR_TOL`` times the largest;
* the admissible sets are counted by brute force over every set of M joints.

The claims checked: the recommended motors are M distinct joints; holding them leaves the 6 x 5
passive screw matrix of rank ``n - M = 5`` (nothing else can move); the number of admissible
sets; how many of the motors are joints of the ground link.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import qr

Array = NDArray[np.float64]

QR_TOL = 1e-9


def lines(axes: Sequence[Sequence[float]]) -> Array:
    """Pluecker coordinates ``(u, p x u)`` of the witness axes, one column per joint."""
    a = np.asarray(axes, dtype=float)
    u = a[:, 3:] / np.linalg.norm(a[:, 3:], axis=1, keepdims=True)
    return np.vstack([u.T, np.cross(a[:, :3], u).T])


def rank(columns: Array) -> int:
    """Numerical rank by column-pivoted QR."""
    if columns.shape[1] == 0:
        return 0
    r = np.abs(np.diag(qr(columns, mode="r", pivoting=True)[0]))
    return int((r > QR_TOL * max(1.0, float(r[0]))).sum())


def passive_rank(axes: Sequence[Sequence[float]], motors: Sequence[int]) -> int:
    """Rank of the screws of the joints that are not motors."""
    L = lines(axes)
    keep = [j for j in range(L.shape[1]) if j + 1 not in set(motors)]
    return rank(L[:, keep])


def admissible_sets(axes: Sequence[Sequence[float]], m: int) -> list[tuple[int, ...]]:
    """Every set of ``m`` joints whose holding leaves passive screws of full rank ``n - m``."""
    n = len(axes)
    return [s for s in itertools.combinations(range(1, n + 1), m) if passive_rank(axes, s) == n - m]


def check(record: Mapping[str, Any], mobility: int) -> list[str]:
    """Problems with the actuation of every ground choice of one certification record."""
    axes = record["witness"]["axes"]
    n = len(axes)
    sets = admissible_sets(axes, mobility)
    out = []
    for g in record["ground_choices"]:
        a = g["actuation"]
        motors, ground = a["motors"], g["ground_link"]
        on_ground = {ground, ground % n + 1}
        if len(set(motors)) != mobility or any(not 1 <= j <= n for j in motors):
            out.append(f"ground {ground}: motors {motors} are not {mobility} distinct joints")
        if passive_rank(axes, motors) != n - mobility:
            out.append(f"ground {ground}: holding {motors} leaves rank {passive_rank(axes, motors)}")
        if a["admissible_sets"] != len(sets):
            out.append(f"ground {ground}: {a['admissible_sets']} admissible sets, recounted {len(sets)}")
        if a["base_mounted"] != len(on_ground & set(motors)):
            out.append(f"ground {ground}: base_mounted {a['base_mounted']} for motors {motors}")
    return out
