"""Which code decides a certificate: the digest of its sources, and the cache file it names.

A cached certificate is only as good as the code that computed it, so the cache is keyed on a
hash of the bytes of :data:`ENGINE_SOURCES` (read once per process from the installed package,
about 2 ms) and of the catalog; nothing is kept by hand.

>>> len(engine_digest()), cache_name("abc") != cache_name("abd")
(16, True)
"""

from __future__ import annotations

import hashlib
from functools import lru_cache
from importlib import resources
from typing import TYPE_CHECKING

from overcon_cli import __version__

if TYPE_CHECKING:
    from importlib.abc import Traversable

__all__ = ["ENGINE_SOURCES", "cache_name", "engine_digest", "source_digest"]

#: The modules whose code decides a certificate (paths in the package): a change of any of them
#: changes :func:`engine_digest` and so the cache file.
ENGINE_SOURCES: tuple[str, ...] = (
    "model/loop.py",
    "kinematics/se3.py",
    "kinematics/geometry.py",
    "kinematics/bennett.py",
    "kinematics/relations.py",
    "kinematics/screws.py",
    "kinematics/continuation.py",
    "kinematics/motion.py",
    "kinematics/certify.py",
    "kinematics/passive.py",
    "design/enumeration.py",
    "design/actuation.py",
    "design/certification.py",
)


def source_digest(root: Traversable, paths: tuple[str, ...]) -> str:
    """A hash of the bytes of ``paths`` under ``root`` (a missing file hashes as missing).

    Parameters
    ----------
    root : Traversable
        The package directory.
    paths : tuple of str
        Relative paths of the files.

    Returns
    -------
    str
        16 hexadecimal digits.

    Examples
    --------
    >>> root = resources.files("overcon_cli")
    >>> source_digest(root, ENGINE_SOURCES) == source_digest(root, ENGINE_SOURCES[:-1])
    False
    """
    sha = hashlib.sha256()
    for rel in paths:
        node = root
        for part in rel.split("/"):
            node = node.joinpath(part)
        sha.update(rel.encode() + b"\0" + (node.read_bytes() if node.is_file() else b"<missing>") + b"\0")
    return sha.hexdigest()[:16]


@lru_cache(maxsize=1)
def engine_digest() -> str:
    """The hash of :data:`ENGINE_SOURCES` of this installation (computed once per process).

    Returns
    -------
    str
        16 hexadecimal digits.
    """
    return source_digest(resources.files("overcon_cli"), ENGINE_SOURCES)


def cache_name(catalog_digest: str) -> str:
    """The cache file of the certificates of one catalog by this engine.

    Parameters
    ----------
    catalog_digest : str
        :attr:`~overcon_cli.data.records.Catalog.digest`.

    Returns
    -------
    str
        ``certificates-<version>-<hash of engine and catalog>.json``.

    Examples
    --------
    >>> cache_name("abc") != cache_name("abd")
    True
    """
    key = hashlib.sha256(f"{engine_digest()}|{catalog_digest}".encode()).hexdigest()[:16]
    return f"certificates-{__version__}-{key}.json"
