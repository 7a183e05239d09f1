"""What ``verify`` certifies: bondings (all, filtered, or by id), structural groups, Table 9 examples.

>>> from overcon_cli.data.catalog import load_catalog
>>> jobs = select_jobs(load_catalog(), ids=["sg-3", "ex-9.1"])
>>> [(j.id, j.kind, j.expected) for j in jobs]
[('sg-3', 'group', 0), ('ex-9.1', 'example', 2)]
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fnmatch import fnmatchcase
from typing import TYPE_CHECKING, Any

import numpy as np

from overcon_cli.design.certification import Certification, certify_loop
from overcon_cli.design.enumeration import NO_RELATION, Bonding, enumerate_bondings
from overcon_cli.design.table9 import READINGS, ReadingResult, measure_reading
from overcon_cli.kinematics.relations import applies
from overcon_cli.model.conditions import loop_conditions
from overcon_cli.model.errors import DomainError, one_line
from overcon_cli.model.loop import Loop

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog, StructuralGroup
    from overcon_cli.model.types import ConditionClass

__all__ = ["Job", "matches", "select_jobs"]


@dataclass(frozen=True)
class Job:
    """One loop to certify: a bonding, a structural group (M = 0) or a Table 9 example.

    Parameters
    ----------
    id : str
        Id of the bonding, group or example.
    kind : str
        ``bonding``, ``group`` or ``example``.
    cls : str
        Class of conditions (``angular`` or ``linear-angular``).
    loop : Loop
        The loop, its relation as junction.
    expected : int
        The mobility it must have.
    bonding : Bonding, optional
        The bonding, for ``kind == "bonding"``.
    """

    id: str
    kind: str
    cls: str
    loop: Loop
    expected: int
    bonding: Bonding | None = None

    def run(self, seed: int, trials: int, shapes: dict[str, Any] | None = None) -> Certification:
        """Certify the loop on ``trials`` seeded random geometries of its relation.

        Parameters
        ----------
        seed : int
            Seed of the random geometry.
        trials : int
            Number of geometries.
        shapes : dict, optional
            Geometry shared between jobs of one loop shape (see
            :func:`~overcon_cli.design.certification.certify_loop`).

        Returns
        -------
        Certification
            The verdict with its witness geometry and ground choices.
        """
        return certify_loop(
            self.id,
            self.loop,
            self.expected,
            seed,
            trials,
            shapes,
            measure_uncovered=self.kind != "example",  # an example's print is measured by its readings
            structure=self.kind == "group",
        )

    def readings(self, seed: int, draws: int = 3) -> tuple[ReadingResult, ...]:
        """A Table 9 example's readings of its printed conditions, each built and measured.

        Parameters
        ----------
        seed : int
            Seed of the random parameters (each reading draws from its own stream).
        draws : int
            Parameter sets per reading.

        Returns
        -------
        tuple of ReadingResult
            Empty for a bonding or a group.
        """
        if self.kind != "example":
            return ()
        return tuple(
            measure_reading(r, self.loop.n, self.expected, np.random.default_rng([seed, k]), draws)
            for k, r in enumerate(READINGS.get(self.id, ()))
        )

    def construction(self) -> dict[str, Any]:
        """The project's construction of an example: its relation and DH conditions.

        Returns
        -------
        dict
            ``relation`` (None when no relation of the catalog builds the loop) and ``conditions``
            (sufficient DH conditions of that relation; empty without one).
        """
        if self.loop.junction == NO_RELATION:
            return {"relation": None, "conditions": []}
        return {"relation": self.loop.junction, "conditions": loop_conditions(self.loop, "dh")}

    def describe(self) -> dict[str, Any]:
        """What is being certified (merged into the ``verify`` record).

        Returns
        -------
        dict
            ``kind``, ``class`` and the number of ``joints``.

        Examples
        --------
        >>> Job("sg-x", "group", "angular", Loop.of(("P", 3), ("S", 2)), 0).describe()
        {'kind': 'group', 'class': 'angular', 'joints': 5}
        """
        return {"kind": self.kind, "class": self.cls, "joints": self.loop.n}


def matches(b: Bonding, group: int | None, column: str | None, pattern: str | None) -> bool:
    """Whether a bonding passes the ``--group``, ``--column`` and ``--id`` filters.

    Parameters
    ----------
    b : Bonding
        The bonding.
    group : int or None
        A structural group number (Table 5) one of its groups must have.
    column : str or None
        A column of Tables 7-8 (``a``..``d``) one of its groups must have.
    pattern : str or None
        A case-sensitive shell pattern its id must match.

    Returns
    -------
    bool
        True when every given filter passes (None passes).

    Examples
    --------
    >>> from overcon_cli.data.catalog import load_catalog
    >>> b = enumerate_bondings(load_catalog(), [2], ["angular"]).bondings[0]
    >>> b.id, matches(b, 4, None, "sg4-*"), matches(b, None, "b", None)
    ('sg4-M2-P3P4-e1', True, False)
    """
    return (
        (group is None or any(g.number == group for g in b.groups))
        and (column is None or any(g.column == column for g in b.groups))
        and (pattern is None or fnmatchcase(b.id, pattern))
    )


def _group_loop(g: StructuralGroup) -> Loop:
    for r in g.relations:
        loop = Loop(g.blocks, junction=r)
        if applies(r, loop):
            return loop
    return Loop(g.blocks, junction=NO_RELATION)


def select_jobs(
    catalog: Catalog,
    ids: Sequence[str] = (),
    mobilities: Sequence[int] | None = None,
    classes: Sequence[ConditionClass] | None = None,
    group: int | None = None,
    column: str | None = None,
    pattern: str | None = None,
) -> list[Job]:
    """The loops to certify: the named ones, or every candidate bonding passing the filters.

    Parameters
    ----------
    catalog : Catalog
        The loaded catalog.
    ids : sequence of str
        Bonding, structural group or example ids (``9.1`` is ``ex-9.1``); when given, the
        filters below are ignored.
    mobilities : sequence of int, optional
        Mobilities to enumerate (default: all).
    classes : sequence of str, optional
        Classes of conditions to enumerate (default: all).
    group, column, pattern : optional
        Filters of :func:`matches`.

    Returns
    -------
    list of Job
        In the order of ``ids``, or of the enumeration.

    Raises
    ------
    DomainError
        For an id that names no bonding, group or example.
    """
    res = enumerate_bondings(catalog, mobilities if not ids else None, classes if not ids else None)
    by_id = {b.id: b for b in res.bondings}
    if not ids:
        return [
            Job(b.id, "bonding", b.group.cls, b.loop, b.mobility, b)
            for b in res.bondings
            if matches(b, group, column, pattern)
        ]
    jobs = []
    for ident in ids:
        if ident in by_id:
            b = by_id[ident]
            jobs.append(Job(b.id, "bonding", b.group.cls, b.loop, b.mobility, b))
            continue
        eid = ident if ident.startswith("ex-") else f"ex-{ident}"
        try:
            g = catalog.group(ident)
            jobs.append(Job(g.id, "group", g.cls, _group_loop(g), 0))
            continue
        except KeyError:
            pass
        try:
            ex = catalog.example(eid)
        except KeyError:
            raise DomainError(f"no bonding, structural group or example {one_line(ident, 60)!r}") from None
        g = catalog.group(ex.group)
        loop = Loop(ex.blocks, junction=g.relations[0] if g.cls == "angular" else NO_RELATION)
        jobs.append(Job(ex.id, "example", ex.cls, loop, ex.mobility))
    return jobs
