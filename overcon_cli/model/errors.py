"""The one error hierarchy of overcon; only the command line catches these.

Every message is one line: user text inside it (file names, keys, values) passes through
:func:`one_line`, which escapes control characters and truncates long values.
"""

from __future__ import annotations

__all__ = [
    "CatalogError",
    "DependencyError",
    "DomainError",
    "InputError",
    "NotConstructible",
    "OutputError",
    "OverconError",
    "one_line",
]

_ESCAPES = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}


def one_line(text: object, limit: int = 200) -> str:
    """Render user text on one line: control characters escaped, long text truncated.

    Parameters
    ----------
    text : object
        Anything; it is converted with ``str``.
    limit : int
        Longest result, in characters (an ellipsis marks a cut).

    Returns
    -------
    str
        Printable text without newlines or other control characters.

    Examples
    --------
    >>> one_line("a\\nb\\x00c")
    'a\\\\nb\\\\x00c'
    >>> one_line("x" * 10, limit=5)
    'xxxx…'
    """
    s = str(text)
    if len(s) > 4 * limit:  # do not walk a huge value character by character
        s = s[: 4 * limit]
    out = []
    for ch in s:
        if ch in _ESCAPES:
            out.append(_ESCAPES[ch])
        elif ord(ch) < 32 or ord(ch) == 127 or 0x80 <= ord(ch) < 0xA0:
            out.append(f"\\x{ord(ch):02x}")
        elif 0xD800 <= ord(ch) <= 0xDFFF or ch in "\u2028\u2029\u0085":
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    res = "".join(out)
    return res if len(res) <= limit else res[: limit - 1] + "…"


class OverconError(Exception):
    """Base class of every error overcon raises on purpose."""


class CatalogError(OverconError):
    """A catalog file is missing, unreadable or violates the schema or an invariant.

    >>> str(CatalogError("catalog/x.yaml", "sg-1", "missing key 'blocks'"))
    "catalog/x.yaml: entry 'sg-1': missing key 'blocks'"
    """

    def __init__(self, file: str, entry: str | None, reason: str) -> None:
        self.file, self.entry, self.reason = file, entry, reason
        where = one_line(file) if entry is None else f"{one_line(file)}: entry '{one_line(entry, 60)}'"
        super().__init__(f"{where}: {one_line(reason)}")


class InputError(OverconError):
    """A user input file is malformed: names the file, the key and the reason.

    >>> str(InputError("p.yaml", "a24", "must be a number"))
    'p.yaml: a24: must be a number'
    """

    def __init__(self, file: str, key: str | None, reason: str) -> None:
        self.file, self.key, self.reason = file, key, reason
        where = one_line(file) if key is None else f"{one_line(file)}: {one_line(key, 60)}"
        super().__init__(f"{where}: {one_line(reason)}")


class OutputError(OverconError):
    """An output file or stream could not be written."""


class DomainError(OverconError, ValueError):
    """A value is outside the domain of a formula (for example lambda not in 2..6)."""


class DependencyError(OverconError):
    """An optional dependency (matplotlib, mujoco) is needed but not installed."""


class NotConstructible(OverconError):
    """A loop whose geometry no construction of the tool can build from its conditions."""
