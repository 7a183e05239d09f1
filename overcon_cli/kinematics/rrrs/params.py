"""The constants of the RRRS closure check, and the linkage's dimensions it works on.

:class:`~overcon_cli.model.rrrs.RRRSParams` (the dimensions, a pure value object of the model
layer) and its key names are re-exported here for the modules of this package.

>>> p = RRRSParams(0.3, 1.0, 0.0, 1.2, 0.5, 1.1, 0.7, 1.0, 1.0, 0.5, 0.8)
>>> p.shifted(2.0).scale == p.scale, round(p.h, 12)
(True, 0.5)
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from overcon_cli.kinematics.numeric import IDENTITY_FACTOR, FloatArray, U
from overcon_cli.kinematics.se3 import TWO_PI
from overcon_cli.model.rrrs import (
    ANGLE_KEYS,
    LENGTH_KEYS,
    NONNEG_KEYS,
    NUMERIC_KEYS,
    POINT_KEYS,
    SYMBOLS,
    RRRSParams,
)

__all__ = [
    "AMBIGUOUS",
    "ANGLE_KEYS",
    "CERT_POINTS",
    "DEFAULT_TOL",
    "GN_STEPS",
    "IDENTITY_FACTOR",
    "JIGGLE",
    "JIGGLES",
    "LENGTH_KEYS",
    "LOCK_FACTOR",
    "LOCK_FLOOR",
    "MERGE_FACTOR",
    "NONNEG_KEYS",
    "NUMERIC_KEYS",
    "POINT_KEYS",
    "RESIDUAL_FACTOR",
    "SUSPECT",
    "SYMBOLS",
    "TWO_PI",
    "BoolArray",
    "FloatArray",
    "RRRSParams",
    "U",
    "Vec",
]

BoolArray = NDArray[np.bool_]
Vec = tuple[FloatArray, FloatArray, FloatArray]

DEFAULT_TOL: float = 1e-12  #: default certification tolerance, relative to the link scale
RESIDUAL_FACTOR: float = 64.0  #: rounding floor of the residual: RESIDUAL_FACTOR * u * M
LOCK_FLOOR: float = 1e-10  #: a hinge whose angle ranges over <= LOCK_FLOOR rad (6e-9 deg) is locked
LOCK_FACTOR: float = 10.0  #: ... and so is one whose range is <= LOCK_FACTOR times its data noise
SUSPECT: float = 1e-2  #: ranges below this (rad) get their data noise estimated
JIGGLE: float = 64.0  #: relative size (in units of u) of the data perturbations of that estimate
JIGGLES: int = 3  #: number of perturbed copies
CERT_POINTS: int = 62  #: fixed certification points inside every interval of motion
GN_STEPS: int = 2  #: Gauss-Newton steps per sample
MERGE_FACTOR: float = 4.0  #: assemblies closer than the rounding band of this width are one
AMBIGUOUS: float = 1e-8  #: error of C57 or S57 above which both signs of the other are tried
