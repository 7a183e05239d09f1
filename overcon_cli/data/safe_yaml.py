"""Reading YAML documents from files: one reader and one error format for catalog and inputs.

>>> from overcon_cli.model.errors import InputError
>>> load_yaml_text("a: 1", "p.yaml", InputError)
{'a': 1}
>>> load_yaml_text("a: [1", "p.yaml", InputError)  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
overcon_cli.model.errors.InputError: p.yaml: YAML syntax error at line 2: ...
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from overcon_cli.model.errors import OverconError

__all__ = ["ErrorFactory", "load_yaml_file", "load_yaml_text"]

ErrorFactory = Callable[[str, "str | None", str], OverconError]
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_yaml_text(text: str, label: str, error: ErrorFactory) -> Any:
    """Parse one YAML document; a syntax error becomes ``error(label, None, reason)``."""
    try:
        return yaml.load(text, Loader=_LOADER)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or "invalid YAML"
        raise error(label, None, f"YAML syntax error{where}: {problem}") from None


def load_yaml_file(path: str | Path, error: ErrorFactory, label: str | None = None) -> Any:
    """Read and parse a YAML file; unreadable files become ``error(label, None, reason)``."""
    label = str(path) if label is None else label
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise error(label, None, "file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise error(label, None, f"cannot read: {type(exc).__name__}") from None
    return load_yaml_text(text, label, error)
