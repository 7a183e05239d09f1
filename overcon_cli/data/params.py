"""Reading RRRS parameter files (``params.yaml`` for ``check-rrrs``) into :class:`RRRSParams`.

Keys as in the paper (Fig. 2, Eq. 8), all required: ``a13 a24 a35 a46 a57 a68`` (lengths;
``a24 a46 a68`` >= 0, the offsets signed), ``alpha24 alpha46`` (twists), ``xc yc zc`` (the S
centre); optional ``name`` (at most :data:`MAX_NAME` characters; ``null`` or absent: no name)
and ``angles: deg|rad`` (default deg). Every number must be finite, lengths and coordinates at
most :data:`MAX_LENGTH` in magnitude with a link scale of at least :data:`MIN_SCALE`, angles at
most :data:`MAX_ANGLE_DEG` degrees. ``a13`` and ``zc`` may be anything within those limits: the
text each number is written with is kept (:attr:`~overcon_cli.model.rrrs.RRRSParams.source`), so
the height ``zc - a13`` is exact however far the frame origin is. A mapping may also hold
``Decimal`` or ``Fraction`` values (kept exactly). Files are read by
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
from decimal import Decimal
from fractions import Fraction
from pathlib import Path
from typing import Any

from overcon_cli.data.fields import Fields
from overcon_cli.data.safe_yaml import parse_text, read_document
from overcon_cli.model.errors import InputError, short_repr
from overcon_cli.model.rrrs import (
    ANGLE_KEYS,
    LENGTH_KEYS,
    NONNEG_KEYS,
    NUMERIC_KEYS,
    POINT_KEYS,
    RRRSParams,
)
from overcon_cli.model.types import ANGLE_UNITS, AngleUnit

__all__ = [
    "MAX_ANGLE_DEG",
    "MAX_LENGTH",
    "MAX_NAME",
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


def params_from_mapping(data: Any, file: str = "<params>") -> RRRSParams:
    """Validate a mapping of parameters; raise :class:`InputError` naming file, key and reason.

    Parameters
    ----------
    data : object
        The parsed document: a mapping of the keys of the module docstring.
    file : str
        Names the source in errors.

    Returns
    -------
    RRRSParams
        The linkage, twists in radians.

    Raises
    ------
    InputError
        For a missing, unknown or invalid key, or a linkage beyond the limits.
    """
    mapping, source = _numbers(_mapping(data, file))
    f = Fields(mapping, lambda key, why: InputError(file, key, why))
    unit = _unit(mapping, file)
    values = {key: f.number(key) for key in NUMERIC_KEYS}
    _check_lengths(values, file)
    _check_angles(values, unit, file)
    v = values
    p = RRRSParams(
        v["a13"],
        v["a24"],
        v["a35"],
        v["a46"],
        v["a57"],
        v["a68"],
        v["alpha24"],
        v["alpha46"],
        v["xc"],
        v["yc"],
        v["zc"],
        name=_name(mapping, file),
        unit=unit,
        source={k: t for k, t in source.items() if k in LENGTH_KEYS + POINT_KEYS},
    )
    _check_scale(p, file)
    return p


def _numbers(data: Mapping[str, Any]) -> tuple[dict[str, Any], dict[str, str]]:
    """The mapping with exact numbers (a ``Decimal``, a ``Fraction``, a number read with its text)
    as floats, and the decimal text of each."""
    out, source = dict(data), {}
    for key, v in data.items():
        if isinstance(v, (Decimal, Fraction)) and key in NUMERIC_KEYS:
            if isinstance(v, Decimal) and not v.is_finite():
                continue  # refused as non-finite below
            source[key] = str(v) if isinstance(v, Decimal) else f"{v.numerator}/{v.denominator}"
            out[key] = float(v)
        elif isinstance(getattr(v, "text", None), str) and not isinstance(v, bool):
            source[key] = v.text
    return out, source


def _mapping(data: Any, file: str) -> Mapping[str, Any]:
    if data is None:
        raise InputError(file, None, "file is empty")
    if not isinstance(data, Mapping):
        raise InputError(file, None, f"expected a mapping of parameters, got {short_repr(data)}")
    known = NUMERIC_KEYS + OPTIONAL
    for key in data:
        if not isinstance(key, str) or key not in known:
            near = difflib.get_close_matches(str(key)[:40], known, n=1) if isinstance(key, str) else []
            hint = f" (did you mean '{near[0]}'?)" if near else ""
            raise InputError(file, str(key), f"unknown key{hint}")
    return data


def _unit(data: Mapping[str, Any], file: str) -> AngleUnit:
    unit = data.get("angles", "deg")
    for u in ANGLE_UNITS:
        if unit == u and isinstance(unit, str):
            return u
    raise InputError(file, "angles", f"unknown unit {short_repr(unit)} (use 'deg' or 'rad')")


def _check_lengths(values: Mapping[str, float], file: str) -> None:
    for key in LENGTH_KEYS + POINT_KEYS:
        if abs(values[key]) > MAX_LENGTH:
            raise InputError(file, key, f"must be at most {MAX_LENGTH:g} in magnitude, got {values[key]:g}")
    for key in NONNEG_KEYS:
        if values[key] < 0:
            raise InputError(file, key, f"link length must be >= 0, got {values[key]:g}")


def _check_angles(values: Mapping[str, float], unit: AngleUnit, file: str) -> None:
    limit = MAX_ANGLE_DEG if unit == "deg" else math.radians(MAX_ANGLE_DEG)
    for key in ANGLE_KEYS:
        if abs(values[key]) > limit:
            raise InputError(file, key, f"angle must be at most {limit:g} {unit} in magnitude")


def _name(data: Mapping[str, Any], file: str) -> str:
    name = data.get("name")
    if name is None:
        return ""
    if isinstance(name, bool) or not isinstance(name, (str, int, float)):
        raise InputError(file, "name", f"must be a string, got {short_repr(name)}")
    name = str(name)
    if len(name) > MAX_NAME:
        raise InputError(file, "name", f"longer than {MAX_NAME} characters")
    return name


def _check_scale(p: RRRSParams, file: str) -> None:
    if p.scale < MIN_SCALE:
        raise InputError(file, None, f"the link scale {p.scale:g} is below {MIN_SCALE:g} (every length ~0)")


def load_params(path: str | Path) -> RRRSParams:
    """Read a ``params.yaml`` file (see :func:`params_from_mapping`), keeping each number's text."""
    return params_from_mapping(read_document(path, keep_text=True), str(path))


def parse_params(text: str, label: str = "<stdin>") -> RRRSParams:
    """Parse one params document given as text (for ``check-rrrs -``), keeping each number's text."""
    return params_from_mapping(parse_text(text, label, keep_text=True), label)
