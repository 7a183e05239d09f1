"""Eq. (10) of the paper transcribed literally (component formulas), for cross-checks."""

from __future__ import annotations

import math

import numpy as np


def eq10(a13: float, a24: float, a35: float, a46: float, a57: float) -> list[np.ndarray]:
    C13, S13, C24, S24 = math.cos(a13), math.sin(a13), math.cos(a24), math.sin(a24)
    C35, S35, C46, S46, C57, S57 = (
        math.cos(a35),
        math.sin(a35),
        math.cos(a46),
        math.sin(a46),
        math.cos(a57),
        math.sin(a57),
    )
    e3 = np.array([C13, S13, 0.0])
    e4 = np.array([S13 * S24, -C13 * S24, C24])
    e5 = np.array([C13 * C35 - C24 * S13 * S35, S13 * C35 + C24 * C13 * S35, S24 * S35])
    e6 = np.array(
        [
            C46 * S13 * S24 + (C24 * S13 * C35 + C13 * S35) * S46,
            S35 * S13 * S46 - (C24 * S46 * C35 + C46 * S24) * C13,
            C24 * C46 - C35 * S24 * S46,
        ]
    )
    e7 = np.array(
        [
            C13 * (C35 * C57 - C46 * S35 * S57)
            - S13 * (-S24 * S46 * S57 + C24 * (C57 * S35 + C35 * C46 * S57)),
            C57 * (C35 * S13 + C13 * C24 * S35)
            + S57 * (-C46 * S13 * S35 + C13 * (C35 * C46 * C24 - S24 * S46)),
            C57 * S24 * S35 + S57 * (C35 * S24 * C46 + C24 * S46),
        ]
    )
    return [e3, e4, e5, e6, e7]
