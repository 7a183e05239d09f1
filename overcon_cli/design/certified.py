"""Every candidate bonding certified: the aggregate, and the cache of its certificates on disk.

:func:`certify_all` certifies each candidate of an enumeration
(:func:`~overcon_cli.design.certification.certify_bonding`) or reads its certificate from the
cache, and :class:`CertifiedBondings` lists, counts and groups the certified bondings. The cache
is keyed on :func:`engine_digest`, a hash of the sources whose code decides a certificate, and
on the catalog's digest: a change of either starts a new cache file, with no string to bump.

>>> from overcon_cli.data.catalog import load_catalog
>>> from overcon_cli.design.enumeration import enumerate_bondings
>>> res = enumerate_bondings(load_catalog(), [2], ["angular"])
>>> certified = certify_all(res, use_cache=False)
>>> len(certified.listed()) == len(res.bondings), certified.certifications[res.bondings[0].id].certified
(True, True)
"""

from __future__ import annotations

import hashlib
from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from typing import TYPE_CHECKING, Any

from overcon_cli import __version__
from overcon_cli.data.cache import cache_for
from overcon_cli.design.certification import Certification, Shape, certify_bonding
from overcon_cli.design.enumeration import NO_RELATION, Bonding, Enumeration

if TYPE_CHECKING:
    from importlib.abc import Traversable

__all__ = [
    "ENGINE_SOURCES",
    "CertifiedBondings",
    "cache_name",
    "certify_all",
    "engine_digest",
    "source_digest",
]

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
    "design/enumeration.py",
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


@dataclass(frozen=True)
class CertifiedBondings:
    """Candidate bondings with their certifications.

    Parameters
    ----------
    enumeration : Enumeration
        The candidates.
    certifications : mapping of str to Certification
        One per candidate id.
    cache_path : str or None
        The on-disk cache used (None when off).
    cache_hits : int
        Certifications read from the cache; the others were computed.
    cache_written : bool
        False when the cache could not be written (the next run certifies again).
    """

    enumeration: Enumeration = field(repr=False)
    certifications: Mapping[str, Certification] = field(repr=False)
    cache_path: str | None = None
    cache_hits: int = 0
    cache_written: bool = True

    def __repr__(self) -> str:
        ms = self.enumeration.mobilities
        return (
            f"CertifiedBondings(certified={len(self.listed())}, candidates={self.enumeration.total},"
            f" mobilities={ms}, cache_hits={self.cache_hits})"
        )

    def to_record(self) -> dict[str, Any]:
        """Plain-data form: each candidate's record with its certification's.

        Returns
        -------
        dict
            ``certified`` and ``candidates`` (counts), ``mobilities``, ``cache`` (path or None),
            and ``bondings``: per candidate, :meth:`~overcon_cli.design.enumeration.Bonding.to_record`
            with ``certification`` (:meth:`~overcon_cli.design.certification.Certification.to_record`).
        """
        return {
            "certified": len(self.listed()),
            "candidates": self.enumeration.total,
            "mobilities": list(self.enumeration.mobilities),
            "cache": self.cache_path,
            "bondings": [
                {**b.to_record(), "certification": self.certifications[b.id].to_record()}
                for b in self.enumeration.bondings
            ],
        }

    @property
    def cache_unwritable(self) -> bool:
        """The cache is on but could not be written."""
        return self.cache_path is not None and not self.cache_written

    @property
    def cache_note(self) -> str:
        """Where the certifications came from (for ``--verbose``)."""
        fresh = len(self.certifications) - self.cache_hits
        if self.cache_path is None:
            return f"{fresh} certified afresh (cache off)"
        note = f"{self.cache_hits} read from the cache {self.cache_path}, {fresh} certified afresh"
        return note + ("" if self.cache_written else "; cannot write it")

    def listed(self, include_uncertified: bool = False) -> list[Bonding]:
        """The certified bondings (and the rest too, when asked).

        Parameters
        ----------
        include_uncertified : bool
            Also list the candidates that are not certified.

        Returns
        -------
        list of Bonding
            In enumeration order.
        """
        return [
            b for b in self.enumeration.bondings if include_uncertified or self.certifications[b.id].certified
        ]

    def counts(self, include_uncertified: bool = False) -> dict[int, dict[str, int]]:
        """Listed bondings per M and column (``7a`` style labels when both tables are listed).

        Parameters
        ----------
        include_uncertified : bool
            Count the candidates that are not certified too.

        Returns
        -------
        dict of int to dict of str to int
            Per mobility, the count per column and the ``total``.
        """
        shown = self.listed(include_uncertified)
        mixed = len({b.table for b in shown}) > 1
        out: dict[int, dict[str, int]] = {}
        for m in self.enumeration.mobilities:
            row = Counter(
                f"{b.table}{b.group.column}" if mixed else b.group.column for b in shown if b.mobility == m
            )
            out[m] = dict(sorted(row.items())) | {"total": sum(row.values())}
        return out

    def ee_full(self) -> dict[int, dict[str, int]]:
        """Per M: certified bondings, and how many give the end effector its full M DoF.

        Returns
        -------
        dict of int to dict of str to int
            Per mobility, ``certified`` and ``ee_full`` counts.
        """
        out: dict[int, dict[str, int]] = {}
        for m in self.enumeration.mobilities:
            cert = [b for b in self.listed() if b.mobility == m]
            full = sum(1 for b in cert if self.certifications[b.id].ee_dof == m)
            out[m] = {"certified": len(cert), "ee_full": full}
        return out


def certify_all(
    res: Enumeration,
    seed: int = 0,
    trials: int = 1,
    use_cache: bool = True,
    progress: Callable[[], None] | None = None,
    measure_uncovered: bool = False,
) -> CertifiedBondings:
    """Certify every candidate of ``res`` (results cached on disk per catalog and engine).

    ``measure_uncovered`` also builds the candidates no relation covers from their printed
    conditions, to say what mobility they have instead.

    Parameters
    ----------
    res : Enumeration
        The candidates.
    seed, trials : int
        Seed and number of the random geometries (see :func:`certify_loop`).
    use_cache : bool
        Read and write the on-disk cache (:func:`cache_name` of ``res.catalog_digest``).
    progress : callable, optional
        Called after each candidate certified afresh.
    measure_uncovered : bool
        See above.

    Returns
    -------
    CertifiedBondings
        The candidates with their certifications.
    """
    cache = cache_for(cache_name(res.catalog_digest), enabled=use_cache and bool(res.catalog_digest))
    shapes: dict[str, Shape] = {}
    out = {}
    hits = 0
    for b in res.bondings:
        covered = b.loop.junction != NO_RELATION
        key = f"{b.id}|{b.loop.junction}|{seed}|{trials}|{int(measure_uncovered or covered)}"
        hit = cache.get(key)
        if hit is not None:
            try:
                out[b.id] = Certification.from_record(hit)
                hits += 1
                continue
            except (KeyError, TypeError, ValueError, IndexError):
                pass
        c = certify_bonding(b, seed, trials, shapes, measure_uncovered)
        cache.put(key, c.to_record())
        out[b.id] = c
        if progress is not None:
            progress()
    saved = cache.save()
    return CertifiedBondings(res, out, None if cache.path is None else str(cache.path), hits, saved)
