"""The one error hierarchy of overcon; only the command line catches these.

Every message is one line: user text inside it (file names, keys, values) passes through
:func:`one_line`, which escapes control characters and truncates long values.
"""

from __future__ import annotations

import itertools
import os
import unicodedata

__all__ = [
    "CatalogError",
    "DependencyError",
    "DomainError",
    "InputError",
    "NotConstructible",
    "OutputError",
    "OverconError",
    "escape_for_line",
    "one_line",
    "short_repr",
]

PATH_LIMIT, KEY_LIMIT, REASON_LIMIT, VALUE_LIMIT = 160, 60, 240, 60
ELLIPSIS = "\u2026"
_NAMED_ESCAPES = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}


def _escape_char(ch: str) -> str:
    named = _NAMED_ESCAPES.get(ch)
    if named is not None:
        return named
    cat = unicodedata.category(ch)
    if cat[0] == "C" or cat in ("Zl", "Zp"):  # Cc Cf Cs Co Cn, line and paragraph separators
        o = ord(ch)
        if o < 0x100:
            return f"\\x{o:02x}"
        if o < 0x10000:
            return f"\\u{o:04x}"
        return f"\\U{o:08x}"
    return ch


def escape_for_line(text: object, limit: int = VALUE_LIMIT) -> str:
    """Make ``text`` safe for one line of a message: escape, then truncate to ``limit`` characters.

    Newline, carriage return and tab become ``\\n``, ``\\r``, ``\\t``; every other control,
    format (bidi overrides, zero-width, BOM), surrogate, private-use or unassigned code point and
    the Unicode line and paragraph separators become ``\\xNN``, ``\\uNNNN`` or ``\\UNNNNNNNN``.
    Backslashes themselves are kept, so escaping twice changes nothing. A result longer than
    ``limit`` is cut (never inside an escape) and ends in ``…``. Work is proportional to
    ``limit``, not to ``len(text)`` (a 50 MB string costs nothing).

    Parameters
    ----------
    text : object
        The text; anything else is first described by :func:`short_repr`.
    limit : int
        Maximum length of the result (>= 1).

    Returns
    -------
    str
        A string without line breaks or control characters, at most ``limit`` long.

    Raises
    ------
    ValueError
        If ``limit < 1``.

    Examples
    --------
    >>> escape_for_line("a\\tb\\u202ec")
    'a\\\\tb\\\\u202ec'
    >>> escape_for_line("x" * 10, 5)
    'xxxx…'
    """
    if limit < 1:
        raise ValueError("limit must be >= 1")
    if not isinstance(text, str):
        text = short_repr(text, limit)
    if len(text) <= limit and text.isprintable():
        return text
    pieces: list[str] = []
    total = 0
    for ch in itertools.islice(text, limit + 1):
        esc = _escape_char(ch)
        pieces.append(esc)
        total += len(esc)
        if total > limit:
            break
    if total <= limit and len(pieces) == len(text):
        return "".join(pieces)
    kept: list[str] = []
    used = 0
    for esc in pieces:
        if used + len(esc) > limit - 1:
            break
        kept.append(esc)
        used += len(esc)
    return "".join(kept) + ELLIPSIS


def short_repr(value: object, limit: int = VALUE_LIMIT) -> str:
    """A bounded, one-line description of a value for an error message.

    Strings are quoted and escaped; numbers, booleans and ``None`` are shown (an integer too long
    to print is described by its size); containers by their size only. Never raises and never
    walks a container.

    Parameters
    ----------
    value : object
        The value to describe.
    limit : int
        Maximum length of an escaped string or number (at least 3 is used).

    Returns
    -------
    str
        The one-line description.

    Examples
    --------
    >>> short_repr("a\\nb"), short_repr(10**5000), short_repr([1, [2]]), short_repr(1.5)
    ("'a\\\\nb'", '<integer of about 5001 digits>', 'a list of 2 items', '1.5')
    """
    limit = max(limit, 3)
    if isinstance(value, str):
        return "'" + escape_for_line(value, limit - 2) + "'"
    if isinstance(value, bool) or value is None or isinstance(value, float):
        return repr(value)
    if isinstance(value, int):
        if value.bit_length() > 200:  # more than 60 digits: describe, never convert
            return f"<integer of about {int(value.bit_length() * 0.30103) + 1} digits>"
        return escape_for_line(str(value), limit)
    if isinstance(value, (bytes, bytearray)):
        return escape_for_line(bytes(value[: limit * 4]).decode("utf-8", "backslashreplace"), limit)
    if isinstance(value, (list, tuple)):
        return f"a list of {len(value)} item{'s' if len(value) != 1 else ''}"
    if isinstance(value, dict):
        return f"a mapping of {len(value)} key{'s' if len(value) != 1 else ''}"
    return f"<{type(value).__name__}>"


def _path_text(path: object) -> str:
    """A file name as text (bytes decoded as the file system does, surrogates kept)."""
    if isinstance(path, os.PathLike):
        path = os.fspath(path)
    if isinstance(path, (bytes, bytearray)):
        return os.fsdecode(bytes(path))
    return path if isinstance(path, str) else str(path)


def one_line(text: object, limit: int = REASON_LIMIT) -> str:
    """:func:`escape_for_line` with the length of a message part (a reason) by default.

    Parameters
    ----------
    text : object
        The text; anything else is converted with ``str`` first.
    limit : int
        Maximum length of the result (>= 1).

    Returns
    -------
    str
        The escaped, truncated text.

    Raises
    ------
    ValueError
        If ``limit < 1``.

    Examples
    --------
    >>> one_line("a\\nb"), one_line(KeyError("k"))
    ('a\\\\nb', "'k'")
    """
    return escape_for_line(text if isinstance(text, str) else str(text), limit)


class OverconError(Exception):
    """Base class of every error overcon raises on purpose."""


class CatalogError(OverconError):
    """A catalog file is missing, unreadable or violates the schema or an invariant.

    Parameters
    ----------
    file : str
        The catalog file.
    entry : str or None
        Id of the offending entry, if any.
    reason : str
        What is wrong.

    Examples
    --------
    >>> str(CatalogError("catalog/x.yaml", "sg-1", "missing key 'blocks'"))
    "catalog/x.yaml: entry 'sg-1': missing key 'blocks'"
    """

    def __init__(self, file: str, entry: str | None, reason: str) -> None:
        self.file, self.entry, self.reason = file, entry, reason
        where = escape_for_line(file, PATH_LIMIT)
        if entry is not None:
            where += f": entry '{escape_for_line(entry, KEY_LIMIT)}'"
        super().__init__(f"{where}: {escape_for_line(reason, REASON_LIMIT)}")


class InputError(OverconError):
    """A user input file is malformed: names the file, the key and the reason.

    Parameters
    ----------
    file : str, bytes or os.PathLike
        The input file (bytes are decoded as the file system does).
    key : str or None
        The offending key, if any.
    reason : str
        What is wrong.

    Examples
    --------
    >>> str(InputError("p.yaml", "a24", "must be a number"))
    'p.yaml: a24: must be a number'
    """

    def __init__(self, file: str | bytes | os.PathLike[str], key: str | None, reason: str) -> None:
        file = _path_text(file)
        self.file, self.key, self.reason = file, key, reason
        self.path = file
        where = escape_for_line(file, PATH_LIMIT)
        if key is not None:
            where += ": " + escape_for_line(key, KEY_LIMIT)
        super().__init__(f"{where}: {escape_for_line(reason, REASON_LIMIT)}")

    def __reduce__(self) -> tuple[object, ...]:
        return (type(self), (self.file, self.key, self.reason))

    @property
    def message(self) -> str:
        """The one-line message (same as ``str(self)``)."""
        return str(self.args[0])


class OutputError(OverconError):
    """An output file or stream could not be written."""


class DomainError(OverconError, ValueError):
    """A value is outside the domain of a formula (for example lambda not in 2..6)."""


class DependencyError(OverconError):
    """An optional dependency (matplotlib, mujoco) is needed but not installed."""


class NotConstructible(OverconError):
    """A loop whose geometry no construction of the tool can build from its conditions."""
