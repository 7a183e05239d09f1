"""The certified catalogue: every candidate bonding certified, with its certificates cached on disk.

:func:`build_catalogue` certifies each candidate of an enumeration
(:func:`~overcon_cli.design.certification.certify_bonding`) or reads its certificate from the cache,
and the :class:`Catalogue` lists, counts and groups the certified bondings.

>>> from overcon_cli.data.catalog import load_catalog
>>> from overcon_cli.design.enumeration import enumerate_bondings
>>> res = enumerate_bondings(load_catalog(), [2], ["angular"])
>>> cat = build_catalogue(res, use_cache=False)
>>> len(cat.listed()), cat.certifications[res.bondings[0].id].certified
(12, True)
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from overcon_cli import __version__
from overcon_cli.data.cache import cache_for
from overcon_cli.design.certification import ENGINE, Certification, _Shape, certify_bonding
from overcon_cli.design.enumeration import NO_RELATION, Bonding, Enumeration

__all__ = ["Catalogue", "build_catalogue"]


@dataclass(frozen=True)
class Catalogue:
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

    enumeration: Enumeration
    certifications: Mapping[str, Certification]
    cache_path: str | None = None
    cache_hits: int = 0
    cache_written: bool = True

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


def build_catalogue(
    res: Enumeration,
    seed: int = 0,
    trials: int = 1,
    use_cache: bool = True,
    digest: str = "",
    progress: Callable[[], None] | None = None,
    measure_uncovered: bool = False,
) -> Catalogue:
    """Certify every candidate of ``res`` (results cached on disk per catalog and version).

    ``measure_uncovered`` also builds the candidates no relation covers from their printed
    conditions, to say what mobility they have instead.

    Parameters
    ----------
    res : Enumeration
        The candidates.
    seed, trials : int
        Seed and number of the random geometries (see :func:`certify_loop`).
    use_cache : bool
        Read and write the on-disk cache (only with a ``digest``).
    digest : str
        Digest of the catalog, part of the cache's name.
    progress : callable, optional
        Called after each candidate certified afresh.
    measure_uncovered : bool
        See above.

    Returns
    -------
    Catalogue
        The candidates with their certifications.
    """
    cache = cache_for(
        f"catalogue-{__version__}-{ENGINE}-{digest or 'x'}.json", enabled=use_cache and bool(digest)
    )
    shapes: dict[str, _Shape] = {}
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
    return Catalogue(res, out, None if cache.path is None else str(cache.path), hits, saved)
