"""The one error hierarchy of overcon; only the CLI catches these."""

from __future__ import annotations


class OverconError(Exception):
    """Base class of every error overcon raises on purpose."""


class CatalogError(OverconError):
    """A catalog file is missing, unreadable or violates the schema or an invariant.

    >>> str(CatalogError("catalog/x.yaml", "sg-1", "missing key 'blocks'"))
    "catalog/x.yaml: entry 'sg-1': missing key 'blocks'"
    """

    def __init__(self, file: str, entry: str | None, reason: str) -> None:
        self.file, self.entry, self.reason = file, entry, reason
        where = f"{file}: entry '{entry}'" if entry is not None else file
        super().__init__(f"{where}: {reason}")


class InputError(OverconError):
    """A user input file is malformed: names the file, the key and the reason.

    >>> str(InputError("p.yaml", "a24", "must be a number"))
    'p.yaml: a24: must be a number'
    """

    def __init__(self, file: str, key: str | None, reason: str) -> None:
        self.file, self.key, self.reason = file, key, reason
        where = f"{file}: {key}" if key is not None else file
        super().__init__(f"{where}: {reason}")


class DomainError(OverconError, ValueError):
    """A value is outside the domain of a formula (for example lambda not in 2..6)."""


class DependencyError(OverconError):
    """An optional dependency (matplotlib) is needed but not installed."""
