"""The one error hierarchy of overcon; only the command line catches these.

Every message is one line: user text inside it (file names, keys, values) passes through
:func:`one_line`, which escapes control characters and truncates long values (the escapes of
:mod:`overcon_cli.model.text`, re-exported here: :func:`escape_for_line`, :func:`short_repr`).
"""

from __future__ import annotations

import os

from overcon_cli.model.text import escape_for_line, short_repr

__all__ = [
    "CatalogError",
    "DependencyError",
    "DomainError",
    "InputError",
    "NotConstructible",
    "OutputError",
    "OverconError",
    "ParameterError",
    "escape_for_line",
    "one_line",
    "short_repr",
]

PATH_LIMIT, KEY_LIMIT, REASON_LIMIT = 160, 60, 240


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


class ParameterError(DomainError):
    """The value given for a named parameter is refused.

    The message names the parameter as the Python API spells it; the command line shows the
    option that sets it in its place (:meth:`naming`), so a core error never speaks of flags.

    >>> e = ParameterError("ground", 7, "link 7 is the end effector")
    >>> str(e), e.naming("--ground")
    ('ground 7: link 7 is the end effector', '--ground 7: link 7 is the end effector')
    """

    def __init__(self, param: str, value: object, reason: str) -> None:
        self.param, self.value, self.reason = param, value, reason
        super().__init__(self.naming(param))

    def naming(self, name: str) -> str:
        """The message with the parameter called ``name`` (an option of the command line)."""
        shown = "" if self.value is None else f" {self.value}"
        return f"{name}{shown}: {self.reason}"

    def __reduce__(self) -> tuple[object, ...]:
        return (type(self), (self.param, self.value, self.reason))


class DependencyError(OverconError):
    """An optional dependency (matplotlib, mujoco) is needed but not installed."""


class NotConstructible(OverconError):
    """A loop whose geometry no construction of the tool can build from its conditions."""
