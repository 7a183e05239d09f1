"""Every candidate bonding certified: the aggregate, and the cache of its certificates on disk.

:func:`certify_all` certifies each candidate of an enumeration
(:func:`~overcon_cli.design.certification.certify_bonding`) or reads its certificate from the
cache, and :class:`CertifiedBondings` lists, counts, selects and groups the certified bondings.
The cache file is named by :func:`~overcon_cli.design.engine.cache_name`: a hash of the sources
whose code decides a certificate and of the catalog, so a change of either starts a new one.

>>> from overcon_cli.data.catalog import load_catalog
>>> from overcon_cli.design.enumeration import enumerate_bondings
>>> res = enumerate_bondings(load_catalog(), [2], ["angular"])
>>> certified = certify_all(res, use_cache=False)
>>> len(certified.listed()) == len(res.bondings), certified.certifications[res.bondings[0].id].certified
(True, True)
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

from overcon_cli.data.cache import cache_for
from overcon_cli.data.fields import Invalid
from overcon_cli.design.cached import read_certification
from overcon_cli.design.certification import Certification, Shape, certify_bonding
from overcon_cli.design.certified_bonding import CertifiedBonding, Selection, lookup
from overcon_cli.design.engine import cache_name
from overcon_cli.design.enumeration import NO_RELATION, Bonding, Enumeration
from overcon_cli.model.errors import DomainError, one_line
from overcon_cli.model.html import html_table
from overcon_cli.model.types import CLASSES, one_of

if TYPE_CHECKING:
    from overcon_cli.model.types import ConditionClass

__all__ = ["CertifiedBondings", "certify_all"]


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
    cache_refused : int
        Cached certificates not believed (corrupt, or failing their schema or their witness
        re-check) and certified afresh.
    cache_problem : str or None
        Why the cache file as a whole was not used (unreadable, nested too deeply, ...).
    """

    enumeration: Enumeration = field(repr=False)
    certifications: Mapping[str, Certification] = field(repr=False)
    cache_path: str | None = None
    cache_hits: int = 0
    cache_written: bool = True
    cache_refused: int = 0
    cache_problem: str | None = None

    def __repr__(self) -> str:
        ms = self.enumeration.mobilities
        return (
            f"CertifiedBondings(certified={len(self.listed())}, candidates={self.enumeration.total},"
            f" mobilities={ms}, cache_hits={self.cache_hits})"
        )

    def to_record(self) -> dict[str, Any]:
        """Plain-data form: every candidate with its certification.

        Returns
        -------
        dict
            ``certified`` and ``candidates`` (counts), ``mobilities``, ``cache`` (path or None),
            and ``bondings``: :meth:`~overcon_cli.design.certified_bonding.CertifiedBonding.to_record`
            of every candidate.
        """
        return {
            "certified": len(self.listed()),
            "candidates": self.enumeration.total,
            "mobilities": list(self.enumeration.mobilities),
            "cache": self.cache_path,
            "bondings": [self.item(b).to_record() for b in self.enumeration.bondings],
        }

    def item(self, b: Bonding) -> CertifiedBonding:
        """A candidate with its certification."""
        return CertifiedBonding(b, self.certifications[b.id])

    def __getitem__(self, ident: str) -> CertifiedBonding:
        """Any candidate by id, certified or not; ``KeyError`` with the closest ids."""
        return self.item(lookup({b.id: b for b in self.enumeration.bondings}, ident))

    def __contains__(self, ident: object) -> bool:
        return any(b.id == ident for b in self.enumeration.bondings)

    def __iter__(self) -> Iterator[CertifiedBonding]:
        """The certified bondings, in enumeration order (as ``enumerate`` lists them)."""
        return (self.item(b) for b in self.listed())

    def __len__(self) -> int:
        """Number of certified bondings."""
        return len(self.listed())

    def select(
        self,
        *,
        mobility: int | Sequence[int] | None = None,
        conditions: ConditionClass | Literal["all"] | None = None,
        group: int | str | None = None,
        column: str | None = None,
        ee_full: bool | None = None,
        pattern: str | None = None,
        include_uncertified: bool = False,
    ) -> Selection:
        """The certified bondings that pass every filter given (as ``overcon enumerate`` does;
        its ``--conditions`` is ``angular`` unless given, here every class is).

        Parameters
        ----------
        mobility : int or sequence of int, optional
            Mobilities M (Eq. 33).
        conditions : {"angular", "linear-angular", "all"}, optional
            The class of conditions (Tables 3 and 4).
        group : int or str, optional
            A structural group one of the bonding's groups must be: its number (Table 5) or id.
        column : str, optional
            A column of Tables 7-8 (``a``..``e``).
        ee_full : bool, optional
            True: only bondings whose end effector gets all M DoF for some ground link; False:
            only the others.
        pattern : str, optional
            A shell pattern the id must match (``sg2-*``).
        include_uncertified : bool
            Also the candidates that are not certified.

        Returns
        -------
        Selection
            In enumeration order.

        Raises
        ------
        DomainError
            Naming the parameter for a value outside its domain.
        """
        from overcon_cli.design.verification import matches

        ms = self._mobilities(mobility)
        cls = None if conditions in (None, "all") else one_of(conditions, CLASSES, "conditions")
        number = self._group_number(group)
        picked = [
            b
            for b in self.listed(include_uncertified)
            if (ms is None or b.mobility in ms)
            and (cls is None or b.group.cls == cls)
            and matches(b, number, column, pattern)
            and (ee_full is None or (self.certifications[b.id].ee_dof == b.mobility) == ee_full)
        ]
        return Selection(tuple(self.item(b) for b in picked))

    def _mobilities(self, mobility: int | Sequence[int] | None) -> frozenset[int] | None:
        if mobility is None:
            return None
        ms = frozenset([mobility] if isinstance(mobility, int) else mobility)
        bad = sorted(m for m in ms if m not in self.enumeration.mobilities)
        if bad:
            known = ", ".join(map(str, self.enumeration.mobilities))
            raise DomainError(f"mobility must be one of {known}, got {bad[0]!r}")
        return ms

    def _group_number(self, group: int | str | None) -> int | None:
        if group is None or (isinstance(group, int) and not isinstance(group, bool)):
            return group
        numbers = {g.id: g.number for b in self.enumeration.bondings for g in b.groups}
        if group not in numbers:
            raise DomainError(f"group must be a structural group number or id, got {one_line(group, 40)!r}")
        return numbers[group]

    def _repr_html_(self) -> str:
        counts = self.counts()
        cols = sorted({c for row in counts.values() for c in row if c != "total"})
        rows = [[f"M = {m}", *(row.get(c, 0) for c in cols), row["total"]] for m, row in counts.items()]
        caption = f"{len(self)} certified of {self.enumeration.total} candidate bondings"
        return html_table(rows, ["", *cols, "total"], caption=caption)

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
        if self.cache_problem is not None:
            note += f" (the cache file was not used: {self.cache_problem})"
        if self.cache_refused:
            note += f" ({self.cache_refused} cached certificate(s) failed their check and were recomputed)"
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

    A cached certificate is used only when it passes
    :func:`~overcon_cli.design.cached.read_certification` (its schema, and its witness
    re-checked); any other is certified afresh and replaced in the cache.

    ``measure_uncovered`` also builds the candidates no relation covers from their printed
    conditions, to say what mobility they have instead.

    Parameters
    ----------
    res : Enumeration
        The candidates.
    seed, trials : int
        Seed and number of the random geometries (see :func:`certify_loop`).
    use_cache : bool
        Read and write the on-disk cache (the file
        :func:`~overcon_cli.design.engine.cache_name` of ``res.catalog_digest``).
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
                out[b.id] = read_certification(hit, b, seed=seed, trials=trials)
                hits += 1
                continue
            except Invalid:
                cache.refuse(key)
        c = certify_bonding(b, seed, trials, shapes, measure_uncovered)
        cache.put(key, c.to_record())
        out[b.id] = c
        if progress is not None:
            progress()
    saved = cache.save()
    path = None if cache.path is None else str(cache.path)
    return CertifiedBondings(res, out, path, hits, saved, cache.dropped, cache.problem)
