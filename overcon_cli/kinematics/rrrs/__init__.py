"""The RRRS linkage of Section 3: its parameters, the closed-form closure and its verdict.

``params`` (dimensions), ``algebra`` (the overconstraint polynomial with rounding bounds),
``chain`` (forward kinematics of Eq. 10 and the closed-form inverse), ``closure`` (``solve``:
mobile, idle, rigid or unassemblable) and ``families`` (synthesis of the Table 2 families).
"""

from overcon_cli.kinematics.rrrs.algebra import Bounded, coefficients
from overcon_cli.kinematics.rrrs.closure import Branch, Closure, solve
from overcon_cli.kinematics.rrrs.params import (
    ANGLE_KEYS,
    DEFAULT_TOL,
    IDENTITY_FACTOR,
    LENGTH_KEYS,
    NUMERIC_KEYS,
    POINT_KEYS,
    SYMBOLS,
    VERDICTS,
    RRRSParams,
    U,
)

NONNEG_KEYS = ("a24", "a46", "a68")
REQUIRED = NUMERIC_KEYS

__all__ = [
    "ANGLE_KEYS",
    "DEFAULT_TOL",
    "IDENTITY_FACTOR",
    "LENGTH_KEYS",
    "NONNEG_KEYS",
    "NUMERIC_KEYS",
    "POINT_KEYS",
    "REQUIRED",
    "SYMBOLS",
    "VERDICTS",
    "Bounded",
    "Branch",
    "Closure",
    "RRRSParams",
    "U",
    "coefficients",
    "solve",
]
