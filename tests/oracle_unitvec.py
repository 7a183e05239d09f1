"""Recurrent unit vectors (Eq. 7) and the RRRS chain of Eq. (10), vectorised with numpy.

``e_k = (e_j x e_i) sin(alpha_ik) + e_i cos(alpha_ik)``: e_k is e_i turned by alpha_ik about e_j
(e_j perpendicular to e_i). With e1 = x and e2 = z the chain e3..e7 of Fig. 2 follows.

>>> import numpy as np
>>> e = rrrs_unit_vectors(np.pi / 2, 0.0, 0.0, 0.0, 0.0)
>>> np.round(e[3], 12).tolist()   # e3 = (C13, S13, 0)
[0.0, 1.0, 0.0]
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray


def recurrent(e_i: ArrayLike, e_j: ArrayLike, alpha_ik: ArrayLike) -> NDArray[np.float64]:
    """Eq. (7): the unit vector e_k from e_i, e_j and the angle alpha_ik (broadcasts on axis -1).

    >>> recurrent([1, 0, 0], [0, 0, 1], np.pi / 2).round(12).tolist()
    [0.0, 1.0, 0.0]
    """
    ei, ej = np.asarray(e_i, dtype=float), np.asarray(e_j, dtype=float)
    a = np.asarray(alpha_ik, dtype=float)[..., None]
    return np.cross(ej, ei) * np.sin(a) + ei * np.cos(a)


def rrrs_unit_vectors(
    alpha13: ArrayLike, alpha24: ArrayLike, alpha35: ArrayLike, alpha46: ArrayLike, alpha57: ArrayLike
) -> dict[int, NDArray[np.float64]]:
    """Unit vectors e1..e7 of the RRRS linkage (Eq. 10) for arrays of joint angles.

    alpha13, alpha35, alpha57 are the hinge angles; alpha24, alpha46 the constant twists.
    """
    a13 = np.asarray(alpha13, dtype=float)
    shape = np.broadcast_shapes(
        a13.shape, np.shape(alpha24), np.shape(alpha35), np.shape(alpha46), np.shape(alpha57)
    )
    e = {1: np.broadcast_to([1.0, 0.0, 0.0], (*shape, 3)), 2: np.broadcast_to([0.0, 0.0, 1.0], (*shape, 3))}
    for k, ang in zip(range(3, 8), (alpha13, alpha24, alpha35, alpha46, alpha57), strict=False):
        e[k] = recurrent(e[k - 2], e[k - 1], np.broadcast_to(ang, shape))
    return e


def closure_point(
    lengths: tuple[float, float, float, float, float, float],
    alpha13: ArrayLike,
    alpha24: float,
    alpha35: ArrayLike,
    alpha46: float,
    alpha57: ArrayLike,
) -> NDArray[np.float64]:
    """Left side of Eq. (8): a13 e2 + a24 e3 + a35 e4 + a46 e5 + a57 e6 + a68 e7.

    ``lengths`` is (a13, a24, a35, a46, a57, a68); the loop closes where this equals (xc, yc, zc).

    >>> closure_point((1, 2, 0, 0, 0, 0), 0.0, 0.0, 0.0, 0.0, 0.0).tolist()
    [2.0, 0.0, 1.0]
    """
    e = rrrs_unit_vectors(alpha13, alpha24, alpha35, alpha46, alpha57)
    return sum(a * e[i] for a, i in zip(lengths, range(2, 8), strict=False))  # type: ignore[return-value]
