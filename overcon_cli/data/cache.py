"""A cache of computed certificates on disk, so that a second listing does not redo the numerics.

Nothing in it is typed in: every entry is what :mod:`overcon_cli.design.certified` computed,
stored with its witness geometry so it can be re-checked (the design layer validates and
re-checks every entry it reads, :mod:`overcon_cli.design.cached`). The file is named after the
package version, a hash of the certification sources and the catalog digest
(:mod:`overcon_cli.design.engine`), so any change of code or catalog starts a new one. Where it
lives: ``$OVERCON_CACHE_DIR``, else ``$XDG_CACHE_HOME/overcon``, else ``~/.cache/overcon``.
``OVERCON_CACHE=off`` (or ``--no-cache``) turns it off.

What this layer guarantees:

* reading never fails: a file that is not a regular file, too large, not UTF-8 JSON, nested too
  deeply, or not a cache document is not used (:attr:`Cache.problem` says why);
* every entry carries the SHA-256 of its canonical JSON, so an entry edited by hand or corrupted
  is dropped (:attr:`Cache.dropped` counts them) before anyone sees it;
* writing is atomic and never leaves its temporary file, whatever fails;
* concurrent runs never lose or mix entries: :meth:`Cache.save` takes a lock, re-reads the file
  and writes the union (its own entries win), so a run that computed a subset adds to the file.

>>> import tempfile, os
>>> with tempfile.TemporaryDirectory() as d:
...     c = Cache(Path(d) / "x.json")
...     c.put("k", {"v": 1})
...     saved = c.save()
...     Cache(Path(d) / "x.json").get("k")
{'v': 1}
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from overcon_cli.data.files import read_bytes
from overcon_cli.model.errors import OverconError

__all__ = ["FORMAT", "MAX_BYTES", "Cache", "cache_dir", "cache_for", "canonical_digest"]

MAX_BYTES = 64 * 1024 * 1024
FORMAT = "overcon-cache-1"


def cache_dir() -> Path | None:
    """The cache directory, or None when caching is off."""
    if os.environ.get("OVERCON_CACHE", "").lower() in ("off", "0", "no", "false"):
        return None
    if os.environ.get("OVERCON_CACHE_DIR"):
        return Path(os.environ["OVERCON_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "overcon"


def canonical_digest(value: Any) -> str:
    """SHA-256 of the canonical JSON of ``value`` (sorted keys, no spaces, no NaN).

    Examples
    --------
    >>> canonical_digest({"b": 1, "a": [True]}) == canonical_digest({"a": [True], "b": 1})
    True
    """
    text = json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False, ensure_ascii=True)
    return hashlib.sha256(text.encode()).hexdigest()


def _read(path: Path) -> tuple[dict[str, Any], str | None]:
    """The entries of a cache file and why it is not used (None when it is), never raising."""
    if not path.exists():
        return {}, None
    try:
        doc = json.loads(read_bytes(path, MAX_BYTES).decode("utf-8"))
    except RecursionError:
        return {}, "nested too deeply"
    except (OverconError, OSError, ValueError, MemoryError) as exc:
        return {}, f"unreadable ({type(exc).__name__})"
    if not isinstance(doc, dict) or doc.get("format") != FORMAT or not isinstance(doc.get("entries"), dict):
        return {}, "not a cache document of this version"
    return doc["entries"], None


def _intact(entry: Any) -> bool:
    """An entry ``{"value": ..., "sha256": <its canonical digest>}``."""
    if not isinstance(entry, dict) or set(entry) != {"value", "sha256"}:
        return False
    try:
        return bool(entry["sha256"] == canonical_digest(entry["value"]))
    except (TypeError, ValueError, RecursionError):
        return False


@contextlib.contextmanager
def _locked(path: Path) -> Iterator[None]:
    """Hold an exclusive lock on ``path.lock`` (POSIX ``flock``; elsewhere no lock)."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        yield
        return
    fd = os.open(f"{path}.lock", os.O_RDWR | os.O_CREAT, 0o600)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)


class Cache:
    """A JSON mapping on disk; read once, every entry checked against its digest; merged on save.

    Parameters
    ----------
    path : Path or None
        The file (None: an in-memory cache that is never written).

    Attributes
    ----------
    problem : str or None
        Why the file was not used (None when it was, or there was none).
    dropped : int
        Entries not returned because their digest did not match, or refused by the caller
        (:meth:`refuse`).
    """

    def __init__(self, path: Path | None) -> None:
        self.path = path
        self.fresh: dict[str, Any] = {}
        self.dropped = 0
        self.entries, self.problem = _read(path) if path is not None else ({}, None)

    def get(self, key: str) -> Any:
        """The stored value, or None (also for an entry whose digest does not match)."""
        entry = self.entries.get(key)
        if entry is None:
            return None
        if not _intact(entry):
            self.refuse(key)
            return None
        return entry["value"]

    def refuse(self, key: str) -> None:
        """Forget an entry the caller found wrong (it is replaced by what the caller puts)."""
        if self.entries.pop(key, None) is not None:
            self.dropped += 1

    def put(self, key: str, value: Any) -> None:
        """Store a value (kept in memory until :meth:`save`)."""
        self.fresh[key] = value

    def save(self) -> bool:
        """Add the new entries to the file; False when it could not be written.

        Under a lock, the file is read again and written as the union of its intact entries and
        this run's, to a temporary file in the same directory that replaces it atomically; the
        temporary file is removed whatever fails.
        """
        if self.path is None or not self.fresh:
            return True
        tmp: str | None = None
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with _locked(self.path):
                current, _ = _read(self.path)
                merged = {k: v for k, v in current.items() if _intact(v) and k not in self.fresh}
                merged |= {k: {"value": v, "sha256": canonical_digest(v)} for k, v in self.fresh.items()}
                fd, tmp = tempfile.mkstemp(dir=self.path.parent, prefix=".tmp-", suffix=".json")
                with os.fdopen(fd, "w", encoding="utf-8") as fh:
                    json.dump(
                        {"format": FORMAT, "entries": merged}, fh, separators=(",", ":"), allow_nan=False
                    )
                os.replace(tmp, self.path)
                tmp = None
        except (OSError, ValueError):
            return False
        finally:
            if tmp is not None:
                with contextlib.suppress(OSError):
                    os.unlink(tmp)
        self.fresh.clear()
        return True


def cache_for(name: str, enabled: bool = True) -> Cache:
    """The cache file ``name`` in :func:`cache_dir` (an in-memory cache when off)."""
    base = cache_dir() if enabled else None
    return Cache(base / name if base is not None else None)
