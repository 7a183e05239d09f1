"""Reading RRRS parameter files (``params.yaml`` for ``check-rrrs``) into :class:`RRRSParams`.

>>> params_from_mapping({"a13": 0}, "p.yaml")
Traceback (most recent call last):
...
overcon_cli.model.errors.InputError: p.yaml: a24: missing required key
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from overcon_cli.data.safe_yaml import load_yaml_file
from overcon_cli.kinematics.rrrs import ANGLE_KEYS, NONNEG_KEYS, REQUIRED, RRRSParams
from overcon_cli.model.errors import InputError

__all__ = ["OPTIONAL", "load_params", "params_from_mapping"]

OPTIONAL = ("name", "angles")


def params_from_mapping(data: Any, file: str = "<params>") -> RRRSParams:
    """Validate a mapping of parameters; raise :class:`InputError` naming file, key and reason."""
    if data is None:
        raise InputError(file, None, "file is empty")
    if not isinstance(data, Mapping):
        raise InputError(file, None, f"expected a mapping of parameters, got {type(data).__name__}")
    for key in data:
        if not isinstance(key, str) or key not in REQUIRED + OPTIONAL:
            near = difflib.get_close_matches(str(key), REQUIRED + OPTIONAL, n=1)
            hint = f" (did you mean '{near[0]}'?)" if near else ""
            raise InputError(file, str(key), f"unknown key{hint}")
    for key in REQUIRED:
        if key not in data:
            raise InputError(file, key, "missing required key")
    unit = data.get("angles", "deg")
    if unit not in ("deg", "rad"):
        raise InputError(file, "angles", f"unknown unit {unit!r} (use 'deg' or 'rad')")
    values: dict[str, float] = {}
    for key in REQUIRED:
        v = data[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise InputError(file, key, f"must be a number, got {v!r}")
        if not math.isfinite(v):
            raise InputError(file, key, f"must be finite, got {v}")
        if key in NONNEG_KEYS and v < 0:
            raise InputError(file, key, f"link length must be >= 0, got {v}")
        values[key] = float(v)
    for key in ANGLE_KEYS:
        if unit == "deg":
            values[key] = math.radians(values[key])
    name = data.get("name", "")
    if not isinstance(name, (str, int, float)) or isinstance(name, bool):
        raise InputError(file, "name", "must be a string")
    return RRRSParams(**values, name=str(name))


def load_params(path: str | Path) -> RRRSParams:
    """Read a ``params.yaml`` file (see :func:`params_from_mapping`)."""
    return params_from_mapping(load_yaml_file(path, InputError), str(path))
