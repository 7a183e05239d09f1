"""Typed access to the fields of a parsed YAML mapping, one error format for every reader, and
declarative specs of what a mapping may hold (:class:`Field`, :class:`Spec`, :func:`read_fields`).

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
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from overcon_cli.model.errors import short_repr

__all__ = [
    "Field",
    "Fields",
    "Invalid",
    "Spec",
    "choice",
    "is_int",
    "read_fields",
    "rule",
    "str_map",
    "strings",
    "text",
    "type_name",
]

Fail = Callable[[str | None, str], Exception]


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
        ``fail(key, reason) -> Exception`` building the error to raise.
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


# --------------------------------------------------------------------------- declarative specs


class Invalid(ValueError):
    """A value breaks the rule of its field (the reader adds file, entry and key)."""


Check = Callable[[Any, Any], Any]


@dataclass(frozen=True)
class Field:
    """One key of a mapping: its type, whether it may be absent, and its rule.

    Parameters
    ----------
    key : str
        The key in the file.
    type : type or tuple of type
        What the value must be (a bool is never an int).
    check : callable, optional
        ``check(value, known) -> value``: validates (raising :class:`Invalid` with the reason)
        and converts; ``known`` is whatever the reader was given (what is already loaded).
    optional : bool
        The key may be absent or null (then the value is ``default``).
    default : object
        The value of an absent optional key.
    attr : str, optional
        The attribute the value goes to (default: ``key``); a name starting with ``_`` is read
        and checked but kept only for the spec's invariants.

    Examples
    --------
    >>> from overcon_cli.model.errors import InputError
    >>> spec = (Field("n", int, lambda v, _: v * 2), Field("tag", str, optional=True, default=""))
    >>> read_fields(spec, {"n": 2}, None, lambda key, why: InputError("f.yaml", key, why))
    {'n': 4, 'tag': ''}
    >>> read_fields(spec, {"n": 2, "x": 1}, None, lambda key, why: InputError("f.yaml", key, why))
    Traceback (most recent call last):
    ...
    overcon_cli.model.errors.InputError: f.yaml: x: unknown key (known: n, tag)
    """

    key: str
    type: type | tuple[type, ...]
    check: Check | None = None
    optional: bool = False
    default: Any = None
    attr: str | None = None

    @property
    def name(self) -> str:
        """The attribute the value goes to."""
        return self.attr or self.key


def read_fields(spec: Sequence[Field], data: Mapping[str, Any], known: Any, fail: Fail) -> dict[str, Any]:
    """Read every field of ``spec`` from ``data``: no unknown key, each typed and checked.

    Parameters
    ----------
    spec : sequence of Field
        The declared keys, read in this order.
    data : mapping
        The parsed mapping.
    known : object
        Handed to every check.
    fail : callable
        ``fail(key, reason) -> Exception`` building the error to raise.

    Returns
    -------
    dict
        Attribute name to checked value.

    Raises
    ------
    Exception
        Built by ``fail`` for the first unknown key, missing key, wrong type or broken rule.
    """
    declared = [f.key for f in spec]
    for key in data:
        if key not in declared:
            raise fail(
                short_repr(key, 40) if not isinstance(key, str) else key,
                f"unknown key (known: {', '.join(declared)})",
            )
    get = Fields(data, fail)
    out: dict[str, Any] = {}
    for f in spec:
        value = get.get(f.key, f.type, optional=f.optional)
        if value is None:
            out[f.name] = f.default
            continue
        try:
            out[f.name] = value if f.check is None else f.check(value, known)
        except Invalid as exc:
            raise fail(f.key, str(exc)) from None
    return out


Invariant = Callable[[dict[str, Any], Any], "dict[str, Any] | None"]


@dataclass(frozen=True)
class Spec:
    """One kind of entry: its file's top-level keys, its fields, invariants and record.

    Parameters
    ----------
    kind : str
        The kind (the file's ``kind`` and a key of :data:`~overcon_cli.data.catalog.FILES`).
    record : callable
        The record class; called with every field's attribute (``_`` names excepted), the
        ``fixed`` ones and what the invariants return.
    fields : tuple of Field
        The keys of an entry (``id`` and ``source`` included).
    invariants : tuple of callable
        ``invariant(values, known) -> dict or None``: checks the entry as a whole (raising
        :class:`Invalid`) and may return attributes derived from other kinds.
    fixed : mapping
        Attributes the kind gives every entry (the class of a loop condition).
    top : tuple of Field
        Keys of the file besides ``kind`` and ``entries``.
    single : bool
        The file holds exactly one entry.
    """

    kind: str
    record: Callable[..., Any]
    fields: tuple[Field, ...]
    invariants: tuple[Invariant, ...] = ()
    fixed: Mapping[str, Any] = field(default_factory=dict)
    top: tuple[Field, ...] = ()
    single: bool = False


# --------------------------------------------------------------------------- rules of one value


def rule(test: Callable[[Any], bool], why: str) -> Check:
    """A check that keeps a value for which ``test`` holds and refuses the others with ``why``.

    >>> rule(lambda v: v > 0, "must be > 0")(-1, None)
    Traceback (most recent call last):
    ...
    overcon_cli.data.fields.Invalid: must be > 0
    """

    def check(v: Any, _: Any) -> Any:
        if not test(v):
            raise Invalid(why)
        return v

    return check


def choice(choices: Sequence[str]) -> Check:
    """A check that keeps one of ``choices`` (a vocabulary of :mod:`overcon_cli.model.types`)."""
    return rule(lambda v: v in choices, f"must be one of {', '.join(choices)}")


def is_int(v: Any) -> bool:
    """An int that is not a bool."""
    return isinstance(v, int) and not isinstance(v, bool)


def strings(v: Any, _: Any) -> tuple[str, ...]:
    """A list of strings, as a tuple."""
    if not all(isinstance(x, str) for x in v):
        raise Invalid("must be a list of strings")
    return tuple(v)


def text(v: Any, _: Any) -> str:
    """A string with its runs of white space made single spaces (folded YAML prose)."""
    return " ".join(v.split())


def str_map(v: Any, _: Any) -> dict[str, str]:
    """A mapping of strings to strings, as a dict."""
    if not all(isinstance(k, str) and isinstance(x, str) for k, x in v.items()):
        raise Invalid("must map strings to strings")
    return dict(v)
