"""overcon: structural synthesis of overconstrained parallel manipulators (general constraint one).

Implements the structural design procedure of "Structural design of parallel manipulators with
general constraint one" (Mechanism and Machine Theory, 2010): the catalog of its tables, the
mobility formulas (Eqs. 27-34), the enumeration of structural bondings in subspace lambda = 5, the
RRRS loop closure (Eqs. 7-26) and a numeric certification of mobility.

The Python API is this package's flat namespace (the layers below are not imported until a name
is used, so ``import overcon_cli`` stays cheap)::

    import overcon_cli as oc
    cat = oc.catalogue()                                   # certified bondings (cached)
    cat.select(mobility=3, conditions="angular")           # also group=, column=, ee_full=
    b = cat["sg2-M4-P4S5-e1"]                              # b.certified, b.ee_dof, b.graph()
    r = oc.check_rrrs(oc.synth_rrrs("new-asymmetric", alpha46=70, s=0.5))   # r.verdict
    oc.export(b, "mjcf")                                   # also graphml, gml, json, dot

Layers, each importing only the ones below it::

    cli         parse options, call the core, render (click)
    output      reports, tables and machine formats, exports, pictures (rich in render only)
    design      enumeration, ground choices, certification of bondings, RRRS checks
    data        the validated catalog and the users' parameter files (YAML)
    kinematics  screws, loop geometry, certification, the RRRS closure (numpy)
    model       blocks, loops, graphs, notation, mobility formulas, errors
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.2.0"

#: Every public name and the module it lives in (imported on first use).
_HOMES = {
    "catalogue": "overcon_cli.api",
    "check_rrrs": "overcon_cli.api",
    "synth_rrrs": "overcon_cli.api",
    "export": "overcon_cli.api",
    "load_catalog": "overcon_cli.data.catalog",
    "Catalog": "overcon_cli.data.records",
    "CertifiedBondings": "overcon_cli.design.certified",
    "CertifiedBonding": "overcon_cli.design.certified_bonding",
    "Selection": "overcon_cli.design.certified_bonding",
    "CheckResult": "overcon_cli.design.rrrs_check",
    "RRRSParams": "overcon_cli.model.rrrs",
    "OverconError": "overcon_cli.model.errors",
    "CatalogError": "overcon_cli.model.errors",
    "InputError": "overcon_cli.model.errors",
    "DomainError": "overcon_cli.model.errors",
    "NotConstructible": "overcon_cli.model.errors",
    "ParameterError": "overcon_cli.model.errors",
    "ConditionClass": "overcon_cli.model.types",
    "ExportFormat": "overcon_cli.model.types",
    "Verdict": "overcon_cli.model.types",
    "AngleUnit": "overcon_cli.model.types",
}

__all__ = [  # the curated public names (tests/test_api.py checks they are those of _HOMES)
    "AngleUnit",
    "Catalog",
    "CatalogError",
    "CertifiedBonding",
    "CertifiedBondings",
    "CheckResult",
    "ConditionClass",
    "DomainError",
    "ExportFormat",
    "InputError",
    "NotConstructible",
    "OverconError",
    "ParameterError",
    "RRRSParams",
    "Selection",
    "Verdict",
    "__version__",
    "catalogue",
    "check_rrrs",
    "export",
    "load_catalog",
    "synth_rrrs",
]

if TYPE_CHECKING:
    from overcon_cli.api import catalogue, check_rrrs, export, synth_rrrs
    from overcon_cli.data.catalog import load_catalog
    from overcon_cli.data.records import Catalog
    from overcon_cli.design.certified import CertifiedBondings
    from overcon_cli.design.certified_bonding import CertifiedBonding, Selection
    from overcon_cli.design.rrrs_check import CheckResult
    from overcon_cli.model.errors import (
        CatalogError,
        DomainError,
        InputError,
        NotConstructible,
        OverconError,
        ParameterError,
    )
    from overcon_cli.model.rrrs import RRRSParams
    from overcon_cli.model.types import AngleUnit, ConditionClass, ExportFormat, Verdict


def __getattr__(name: str) -> Any:
    if name not in _HOMES:
        raise AttributeError(f"module 'overcon_cli' has no attribute {name!r}")
    value = getattr(importlib.import_module(_HOMES[name]), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(__all__)
