"""YAML 1.2 core resolution of plain scalars: numbers the way a user means them.

YAML 1.2 core schema, with one deliberate refusal:

    ==========================  ===================================================================
    ``~ null Null NULL``, empty  ``None``
    ``true True TRUE`` ...       ``bool`` (``yes no on off y n`` stay strings, as in YAML 1.2)
    ``12 -3 +0``                 ``int``
    ``040 -007 00``              **error**: a leading zero means octal (32) to YAML 1.1 readers
                                 such as PyYAML's own loaders, but decimal (40) to YAML 1.2
                                 readers; since the same file gives different numbers in
                                 different tools, it is refused: write ``40`` (or ``0o40``).
    ``0o17 0x1F``                ``int`` (1.2 core octal and hexadecimal, unambiguous)
    ``1e308 1E5 .5 -2. 6.02e23`` ``float`` (a dot is not needed, unlike YAML 1.1)
    ``1:30``                     the string ``'1:30'`` (no sexagesimal 90)
    ``1_000``                    the string ``'1_000'`` (no digit separators: YAML 1.2 has none,
                                 and a string can never be silently taken for a number; a caller
                                 expecting a number reports "must be a number, got '1_000'")
    ``2001-12-14``               the string (no timestamps)
    ``1e400 -1e400``             **error**: overflows to infinity
    ``1e-400``                   **error**: a non-zero number that underflows to 0.0
    integer beyond float range   **error** (``|n| > 1.797e308``; checked before conversion, so
                                 10 000 digits cost nothing and never hit Python's int limits)
    ``.inf -.inf .nan``          **error** unless ``allow_nonfinite=True``
    ==========================  ===================================================================


>>> resolve_plain("1e1", False), resolve_plain("1:30", False), resolve_plain("0x1F", False)
(10.0, '1:30', 31)
>>> resolve_plain("040", False)  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
overcon_cli.data.yaml_scalars.ScalarError: ambiguous number '040': a leading zero is octal ...
"""

from __future__ import annotations

import re
import sys

from overcon_cli.model.errors import escape_for_line

__all__ = ["VALUE_LIMIT", "FloatText", "IntText", "ScalarError", "quote", "resolve_plain", "with_text"]

VALUE_LIMIT = 60  #: characters of a value quoted in a message

_NULLS = frozenset({"", "~", "null", "Null", "NULL"})
_TRUE = frozenset({"true", "True", "TRUE"})
_FALSE = frozenset({"false", "False", "FALSE"})
_INT_RE = re.compile(r"[-+]?[0-9]+")
_OCT_RE = re.compile(r"0o[0-7]+")
_HEX_RE = re.compile(r"0x[0-9a-fA-F]+")
_FLOAT_RE = re.compile(r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?")
_INF_RE = re.compile(r"[-+]?\.(?:inf|Inf|INF)")
_NAN_RE = re.compile(r"\.(?:nan|NaN|NAN)")
_NONZERO_RE = re.compile(r"[1-9]")
_MAX_INT = int(sys.float_info.max)
_MAX_DIGITS = 310  # more decimal digits than any integer inside float range


def quote(text: str) -> str:
    """``text`` quoted for a message: escaped, at most :data:`VALUE_LIMIT` characters.

    Examples
    --------
    >>> print(quote("a" + chr(10) + "b"))
    'a\\nb'
    """
    return "'" + escape_for_line(text, VALUE_LIMIT) + "'"


class FloatText(float):
    """A ``float`` that remembers the text it was written as (its exact decimal).

    Examples
    --------
    >>> x = FloatText(0.1, "0.10")
    >>> x == 0.1, x.text
    (True, '0.10')
    """

    text: str

    def __new__(cls, value: float, text: str) -> FloatText:
        self = super().__new__(cls, value)
        self.text = text
        return self


class IntText(int):
    """An ``int`` that remembers the text it was written as."""

    text: str

    def __new__(cls, value: int, text: str) -> IntText:
        self = super().__new__(cls, value)
        self.text = text
        return self


def with_text(value: object, text: str) -> object:
    """``value`` with its ``text`` kept when it is a number (not a bool), else ``value``.

    Examples
    --------
    >>> with_text(3, "0x3").text, with_text(True, "true")
    ('0x3', True)
    """
    if isinstance(value, bool):
        return value
    if isinstance(value, float):
        return FloatText(value, text)
    if isinstance(value, int):
        return IntText(value, text)
    return value


class ScalarError(Exception):
    """A plain scalar that must be refused (reason only)."""


def resolve_plain(text: str, allow_nonfinite: bool) -> object:
    """The value of an untagged plain scalar (YAML 1.2 core schema, with the refusals above).

    Parameters
    ----------
    text : str
        The scalar as written.
    allow_nonfinite : bool
        Accept ``.inf``, ``-.inf``, ``.nan``.

    Returns
    -------
    object
        ``None``, ``bool``, ``int``, ``float`` or the text itself.

    Raises
    ------
    ScalarError
        For the refused forms, with the reason.
    """
    if text in _NULLS:
        return None
    if text in _TRUE:
        return True
    if text in _FALSE:
        return False
    first = text[0]
    if not (first.isdigit() or first in "+-."):
        return text
    if _INT_RE.fullmatch(text):
        return _decimal_int(text)
    if _OCT_RE.fullmatch(text) or _HEX_RE.fullmatch(text):
        return _based_int(text)
    if _FLOAT_RE.fullmatch(text):
        return _float(text)
    if _INF_RE.fullmatch(text) or _NAN_RE.fullmatch(text):
        if not allow_nonfinite:
            raise ScalarError(f"non-finite number {quote(text)} is not allowed")
        return float(text.replace(".", "", 1))
    return text


def _decimal_int(text: str) -> int:
    digits = text.lstrip("+-")
    if len(digits) > 1 and digits[0] == "0":
        raise ScalarError(
            f"ambiguous number {quote(text)}: a leading zero is octal in YAML 1.1 and decimal "
            f"in YAML 1.2; write it without the zero (or 0o... for octal, or quote it for text)"
        )
    value = int(text) if len(digits) <= _MAX_DIGITS else None
    if value is None or abs(value) > _MAX_INT:
        raise ScalarError(
            f"integer out of range ({len(digits)} digits; the limit is about 1.8e308): {quote(text)}"
        )
    return value


def _based_int(text: str) -> int:
    if len(text) > 2 + 4 * _MAX_DIGITS:
        raise ScalarError(f"integer out of range: {quote(text)}")
    value = int(text[2:], 8 if text[1] == "o" else 16)
    if value > _MAX_INT:
        raise ScalarError(f"integer out of range: {quote(text)}")
    return value


def _float(text: str) -> float:
    number = float(text)
    if number in (float("inf"), float("-inf")):
        raise ScalarError(f"number out of range (overflows to infinity): {quote(text)}")
    if number == 0.0 and _NONZERO_RE.search(re.split("[eE]", text, maxsplit=1)[0]):
        raise ScalarError(f"number out of range (a non-zero value that underflows to 0): {quote(text)}")
    return number
