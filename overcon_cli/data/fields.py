"""Typed access to the fields of a parsed YAML mapping, one error format for every reader.

>>> from overcon_cli.model.errors import InputError
>>> f = Fields({"a": 1, "b": "x"}, lambda key, why: InputError("p.yaml", key, why))
>>> f.get("a", int), f.number("a")
(1, 1.0)
>>> f.number("b")
Traceback (most recent call last):
...
overcon_cli.model.errors.InputError: p.yaml: b: must be a number, got 'x'
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

from overcon_cli.model.errors import OverconError, short_repr

__all__ = ["Fields", "type_name"]

Fail = Callable[[str | None, str], OverconError]


def type_name(typ: type | tuple[type, ...]) -> str:
    """``int`` or ``str or int`` for messages."""
    return typ.__name__ if isinstance(typ, type) else " or ".join(t.__name__ for t in typ)


class Fields:
    """Typed getters over one mapping; failures go through ``fail(key, reason)``.

    Parameters
    ----------
    data : mapping
        The parsed entry.
    fail : callable
        ``fail(key, reason) -> OverconError`` building the error to raise.
    """

    def __init__(self, data: Mapping[str, Any], fail: Fail) -> None:
        self.data, self.fail = data, fail

    def get(self, key: str, typ: type | tuple[type, ...], optional: bool = False) -> Any:
        """The value of ``key``, checked to be of ``typ`` (a bool is never an int)."""
        if key not in self.data or (optional and self.data[key] is None):
            if optional:
                return None
            raise self.fail(key, "missing required key")
        val = self.data[key]
        types = typ if isinstance(typ, tuple) else (typ,)
        if (isinstance(val, bool) and bool not in types) or not isinstance(val, types):
            raise self.fail(key, f"must be {type_name(typ)}, got {type(val).__name__}")
        return val

    def number(self, key: str) -> float:
        """A finite real number (int or float, not bool)."""
        if key not in self.data:
            raise self.fail(key, "missing required key")
        v = self.data[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.fail(key, f"must be a number, got {short_repr(v, 40)}")
        try:
            x = float(v)
        except OverflowError:
            raise self.fail(key, "number too large") from None
        if not math.isfinite(x):
            raise self.fail(key, f"must be finite, got {x}")
        return x
