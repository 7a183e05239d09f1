"""A cache of computed certificates on disk, so that a second listing does not redo the numerics.

Nothing in it is typed in: every entry is what :mod:`overcon_cli.design.certified` computed on
this machine, stored with its witness geometry so it can be re-checked. The file is named after
the package version, the certification engine and the catalog digest, so any change of code or
catalog starts a new one. Where it lives: ``$OVERCON_CACHE_DIR``, else ``$XDG_CACHE_HOME/overcon``,
else ``~/.cache/overcon``. ``OVERCON_CACHE=off`` (or ``--no-cache``) turns it off; a cache that
cannot be read or written is simply not used.

>>> import tempfile, os
>>> with tempfile.TemporaryDirectory() as d:
...     c = Cache(Path(d) / "x.json")
...     c.put("k", {"v": 1})
...     saved = c.save()
...     Cache(Path(d) / "x.json").get("k")
{'v': 1}
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

__all__ = ["Cache", "cache_dir", "cache_for"]

MAX_BYTES = 64 * 1024 * 1024


def cache_dir() -> Path | None:
    """The cache directory, or None when caching is off."""
    if os.environ.get("OVERCON_CACHE", "").lower() in ("off", "0", "no", "false"):
        return None
    if os.environ.get("OVERCON_CACHE_DIR"):
        return Path(os.environ["OVERCON_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "overcon"


class Cache:
    """A JSON mapping on disk; reads once, writes atomically on :meth:`save`."""

    def __init__(self, path: Path | None) -> None:
        self.path = path
        self.data: dict[str, Any] = {}
        self.dirty = False
        if path is not None:
            try:
                if path.is_file() and path.stat().st_size <= MAX_BYTES:
                    loaded = json.loads(path.read_text(encoding="utf-8"))
                    self.data = loaded if isinstance(loaded, dict) else {}
            except (OSError, ValueError):
                self.data = {}

    def get(self, key: str) -> Any:
        """The stored value, or None."""
        return self.data.get(key)

    def put(self, key: str, value: Any) -> None:
        """Store a value (kept in memory until :meth:`save`)."""
        self.data[key] = value
        self.dirty = True

    def save(self) -> bool:
        """Write the cache if it changed; False when it could not be written."""
        if self.path is None or not self.dirty:
            return True
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=self.path.parent, prefix=".tmp-", suffix=".json")
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                json.dump(self.data, fh, separators=(",", ":"))
            os.replace(tmp, self.path)
        except OSError:
            return False
        self.dirty = False
        return True


def cache_for(name: str, enabled: bool = True) -> Cache:
    """The cache file ``name`` in :func:`cache_dir` (an in-memory cache when off)."""
    base = cache_dir() if enabled else None
    return Cache(base / name if base is not None else None)
