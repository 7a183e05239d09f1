"""The RRRS linkage of Section 3: its parameters, the closed-form closure and its verdict.

Modules, bottom to top: ``params`` (constants; the dimensions come from
:mod:`overcon_cli.model.rrrs`), ``algebra`` (the overconstraint polynomials of Eqs. 21-25 with
rounding bounds), ``arcs`` (the closure set of alpha13), ``chain`` (forward kinematics of Eq. 10
and the closed-form inverse), ``result`` (:class:`Branch`, :class:`Closure`), ``branches``
(tracing and certifying each branch), ``assemblies`` (isolated closures), ``verdict`` (mobile,
idle, rigid or unassemblable), ``closure`` (:func:`solve`, composing them), ``families``
(synthesis of the Table 2 families) and ``walk`` (one curve along the motion).
"""

from overcon_cli.kinematics.rrrs.algebra import Case, coefficients
from overcon_cli.kinematics.rrrs.closure import solve
from overcon_cli.kinematics.rrrs.params import (
    ANGLE_KEYS,
    DEFAULT_TOL,
    IDENTITY_FACTOR,
    LENGTH_KEYS,
    NONNEG_KEYS,
    NUMERIC_KEYS,
    POINT_KEYS,
    SYMBOLS,
    RRRSParams,
    U,
)
from overcon_cli.kinematics.rrrs.result import Branch, Closure
from overcon_cli.model.types import VERDICTS, Verdict

__all__ = [
    "ANGLE_KEYS",
    "DEFAULT_TOL",
    "IDENTITY_FACTOR",
    "LENGTH_KEYS",
    "NONNEG_KEYS",
    "NUMERIC_KEYS",
    "POINT_KEYS",
    "SYMBOLS",
    "VERDICTS",
    "Branch",
    "Case",
    "Closure",
    "RRRSParams",
    "U",
    "Verdict",
    "coefficients",
    "solve",
]
