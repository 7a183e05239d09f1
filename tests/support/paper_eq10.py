"""Eq. (10) of the paper transcribed literally (component formulas), for cross-checks.

The angles may be floats or numpy arrays of one shape (each unit vector then has the components
along its first axis).
"""

from __future__ import annotations

from typing import Any

import numpy as np


def _vec(*components: Any) -> np.ndarray:
    return np.array(np.broadcast_arrays(*components), dtype=float)


def eq10(a13: Any, a24: Any, a35: Any, a46: Any, a57: Any) -> list[np.ndarray]:
    if any(np.ndim(a) for a in (a13, a24, a35, a46, a57)):
        a13, a24, a35, a46, a57 = np.broadcast_arrays(a13, a24, a35, a46, a57)
    C13, S13, C24, S24 = np.cos(a13), np.sin(a13), np.cos(a24), np.sin(a24)
    C35, S35, C46, S46, C57, S57 = (
        np.cos(a35),
        np.sin(a35),
        np.cos(a46),
        np.sin(a46),
        np.cos(a57),
        np.sin(a57),
    )
    e3 = _vec(C13, S13, 0.0 * C13)
    e4 = _vec(S13 * S24, -C13 * S24, C24)
    e5 = _vec(C13 * C35 - C24 * S13 * S35, S13 * C35 + C24 * C13 * S35, S24 * S35)
    e6 = _vec(
        C46 * S13 * S24 + (C24 * S13 * C35 + C13 * S35) * S46,
        S35 * S13 * S46 - (C24 * S46 * C35 + C46 * S24) * C13,
        C24 * C46 - C35 * S24 * S46,
    )
    e7 = _vec(
        C13 * (C35 * C57 - C46 * S35 * S57) - S13 * (-S24 * S46 * S57 + C24 * (C57 * S35 + C35 * C46 * S57)),
        C57 * (C35 * S13 + C13 * C24 * S35) + S57 * (-C46 * S13 * S35 + C13 * (C35 * C46 * C24 - S24 * S46)),
        C57 * S24 * S35 + S57 * (C35 * S24 * C46 + C24 * S46),
    )
    return [e3, e4, e5, e6, e7]
