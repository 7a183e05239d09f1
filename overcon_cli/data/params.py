"""Reading RRRS parameter files (``params.yaml`` for ``check-rrrs``) into :class:`RRRSParams`.

Keys as in the paper (Fig. 2, Eq. 8), all required: ``a13 a24 a35 a46 a57 a68`` (lengths;
``a24 a46 a68`` >= 0, the offsets signed), ``alpha24 alpha46`` (twists), ``xc yc zc`` (the S
centre); optional ``name`` (at most :data:`MAX_NAME` characters; ``null`` or absent: no name)
and ``angles: deg|rad`` (default deg). Every number must be finite, lengths and coordinates at
most :data:`MAX_LENGTH` in magnitude with a link scale of at least :data:`MIN_SCALE`, angles at
most :data:`MAX_ANGLE_DEG` degrees. Relative to the link scale (which every length but ``a13``
and the centre height ``zc`` is bounded by), ``a13`` and ``zc`` may be at most
:data:`MAX_OFFSET_RATIO` times it: beyond that the hinge-1 offset they share swamps the
geometry in rounding (shift them together instead). Files are read by
:mod:`overcon_cli.data.safe_yaml` (regular files of at most 1 MiB, no aliases, no duplicate keys).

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

from overcon_cli.data.fields import Fields
from overcon_cli.data.safe_yaml import parse_text, read_document
from overcon_cli.kinematics.rrrs import ANGLE_KEYS, LENGTH_KEYS, NONNEG_KEYS, POINT_KEYS, REQUIRED, RRRSParams
from overcon_cli.model.errors import InputError, short_repr

__all__ = [
    "MAX_ANGLE_DEG",
    "MAX_LENGTH",
    "MAX_NAME",
    "MAX_OFFSET_RATIO",
    "MIN_SCALE",
    "OPTIONAL",
    "load_params",
    "params_from_mapping",
    "parse_params",
]

OPTIONAL = ("name", "angles")
MAX_LENGTH = 1e100
MIN_SCALE = 1e-100
MAX_ANGLE_DEG = 1e6
MAX_NAME = 200
MAX_OFFSET_RATIO = 1e6


def params_from_mapping(data: Any, file: str = "<params>") -> RRRSParams:
    """Validate a mapping of parameters; raise :class:`InputError` naming file, key and reason."""
    if data is None:
        raise InputError(file, None, "file is empty")
    if not isinstance(data, Mapping):
        raise InputError(file, None, f"expected a mapping of parameters, got {short_repr(data)}")
    known = REQUIRED + OPTIONAL
    for key in data:
        if not isinstance(key, str) or key not in known:
            near = difflib.get_close_matches(str(key)[:40], known, n=1) if isinstance(key, str) else []
            hint = f" (did you mean '{near[0]}'?)" if near else ""
            raise InputError(file, str(key), f"unknown key{hint}")
    f = Fields(data, lambda key, why: InputError(file, key, why))
    unit = data.get("angles", "deg")
    if unit not in ("deg", "rad"):
        raise InputError(file, "angles", f"unknown unit {short_repr(unit)} (use 'deg' or 'rad')")
    values = {key: f.number(key) for key in REQUIRED}
    for key in LENGTH_KEYS + POINT_KEYS:
        if abs(values[key]) > MAX_LENGTH:
            raise InputError(file, key, f"must be at most {MAX_LENGTH:g} in magnitude, got {values[key]:g}")
    for key in NONNEG_KEYS:
        if values[key] < 0:
            raise InputError(file, key, f"link length must be >= 0, got {values[key]:g}")
    limit = MAX_ANGLE_DEG if unit == "deg" else math.radians(MAX_ANGLE_DEG)
    for key in ANGLE_KEYS:
        if abs(values[key]) > limit:
            raise InputError(file, key, f"angle must be at most {limit:g} {unit} in magnitude")
        if unit == "deg":
            values[key] = math.radians(values[key])
    name = data.get("name")
    if name is None:
        name = ""
    if isinstance(name, bool) or not isinstance(name, (str, int, float)):
        raise InputError(file, "name", f"must be a string, got {short_repr(name)}")
    name = str(name)
    if len(name) > MAX_NAME:
        raise InputError(file, "name", f"longer than {MAX_NAME} characters")
    p = RRRSParams(**values, name=name)
    if p.scale < MIN_SCALE:
        raise InputError(file, None, f"the link scale {p.scale:g} is below {MIN_SCALE:g} (every length ~0)")
    for key in ("a13", "zc"):
        if abs(values[key]) > MAX_OFFSET_RATIO * p.scale:
            raise InputError(
                file,
                key,
                f"{values[key]:g} is more than {MAX_OFFSET_RATIO:g} times the link scale {p.scale:g} "
                "(shift a13 and zc together by the same amount)",
            )
    return p


def load_params(path: str | Path) -> RRRSParams:
    """Read a ``params.yaml`` file (see :func:`params_from_mapping`)."""
    return params_from_mapping(read_document(path), str(path))


def parse_params(text: str, label: str = "<stdin>") -> RRRSParams:
    """Parse one params document given as text (for ``check-rrrs -``)."""
    return params_from_mapping(parse_text(text, label), label)
