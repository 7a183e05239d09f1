"""What the atlas shows, gathered from the design layer (no HTML here).

The certified bondings come from one :class:`~overcon_cli.design.certified.CertifiedBondings` (the object
``overcon enumerate`` lists and counts, read from the same on-disk cache), so every count the
site prints is the enumeration's own. Table 9 examples and the six RRRS families of Table 2 come
from the catalog: an example through :func:`~overcon_cli.design.subjects.resolve` (as ``overcon
verify ex-9.N`` builds it), a family as its genuine member (the ``synth-rrrs`` defaults).

The bondings of the index are the enumeration's certified ones, one row each (shown on one
mobility and class, without the examples and families :func:`gather` adds; the slow test
``tests/atlas/test_parts.py`` checks it on a narrowed :func:`gather`):

>>> from overcon_cli.data.catalog import load_catalog
>>> catalog = load_catalog()
>>> certified = certify_all(enumerate_bondings(catalog, [2], ["angular"]), use_cache=False)
>>> rows = index_rows(SiteData(catalog, certified, seed=0))
>>> sum(r.kind == "bonding" for r in rows) == certified.counts()[2]["total"]
True
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from overcon_cli.design.certified import CertifiedBondings, certify_all
from overcon_cli.design.enumeration import enumerate_bondings
from overcon_cli.design.rrrs_families import member_of, synthesize
from overcon_cli.design.subjects import RRRS_SAMPLES, LoopSubject, RRRSSubject, resolve
from overcon_cli.design.table2 import PrintedRow, measure_printed_row
from overcon_cli.design.verification import select_jobs
from overcon_cli.kinematics.rrrs import solve
from overcon_cli.kinematics.rrrs.walk import walk
from overcon_cli.model.errors import OverconError

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog
    from overcon_cli.design.actuation import Actuation
    from overcon_cli.design.enumeration import Bonding
    from overcon_cli.design.table9 import ReadingResult
    from overcon_cli.model.types import ConditionClass

__all__ = [
    "Example",
    "Family",
    "Row",
    "SiteData",
    "actuation",
    "bonding_subject",
    "family_subject",
    "gather",
    "index_rows",
    "page_path",
    "recommended_motors",
]

KINDS = ("bonding", "example", "family")
_DIRS = {"bonding": "bondings", "example": "examples", "family": "families"}


def page_path(kind: str, ident: str) -> str:
    """The page of an entry, relative to the site root (``bondings/<id>.html``).

    >>> page_path("family", "new-symmetric")
    'families/new-symmetric.html'
    """
    return f"{_DIRS[kind]}/{ident}.html"


def files_dir(kind: str, ident: str) -> str:
    """The directory of an entry's drawing and downloads, relative to the site root.

    >>> files_dir("bonding", "sg4-M2-P3P4-e1")
    'bondings/sg4-M2-P3P4-e1'
    """
    return f"{_DIRS[kind]}/{ident}"


@dataclass(frozen=True)
class Example:
    """A Table 9 example: the project's construction (as ``verify`` certifies it) and the readings
    of its printed conditions, each built literally and measured (as ``show`` prints them)."""

    subject: LoopSubject
    readings: tuple[ReadingResult, ...]

    @property
    def verdict(self) -> str:
        """What the print measures, and whether the project has a certified construction."""
        printed = f"as printed: {self.readings[0].measures}" if self.readings else "no reading"
        c = self.subject.certification
        built = f"certified, mobility {self.subject.mobility}" if c.certified else "none"
        return f"{printed}; the project's construction: {built}"


@dataclass(frozen=True)
class Family:
    """An RRRS family of Table 2: its genuine member and what its printed row measures."""

    subject: RRRSSubject
    printed: PrintedRow


@dataclass(frozen=True)
class SiteData:
    """Everything the pages are made from (computed once, then shared by the page workers).

    Parameters
    ----------
    catalog : Catalog
        The catalog in use.
    certified : CertifiedBondings
        Every candidate bonding with its certification (the listed ones are the certified).
    seed : int
        Seed of the witness geometries (and of the readings and printed rows).
    examples : mapping of str to Example
        The Table 9 examples, in catalog order.
    families : mapping of str to Family
        The RRRS families of Table 2, in catalog order.
    """

    catalog: Catalog
    certified: CertifiedBondings
    seed: int
    examples: Mapping[str, Example] = field(default_factory=dict)
    families: Mapping[str, Family] = field(default_factory=dict)

    @property
    def bondings(self) -> list[Bonding]:
        """The certified bondings, in enumeration order."""
        return self.certified.listed()

    @property
    def example_ids(self) -> list[str]:
        """The Table 9 examples, in catalog order."""
        return list(self.examples)

    @property
    def family_ids(self) -> list[str]:
        """The RRRS families of Table 2, in catalog order."""
        return list(self.families)


def gather(
    catalog: Catalog,
    seed: int = 0,
    use_cache: bool = True,
    mobilities: Sequence[int] | None = None,
    classes: Sequence[ConditionClass] | None = None,
) -> SiteData:
    """The certified bondings of every class and mobility (as ``overcon enumerate --conditions all``).

    Parameters
    ----------
    catalog : Catalog
        The catalog.
    seed : int
        Seed of the witness geometries.
    use_cache : bool
        Read and write the certificate cache.
    mobilities, classes : optional
        Narrow the enumeration (tests and docs only; the atlas lists everything).

    Returns
    -------
    SiteData
        The data of the site.
    """
    res = enumerate_bondings(catalog, mobilities, classes)
    cat = certify_all(res, seed=seed, use_cache=use_cache)
    examples = {e.id: _example(catalog, e.id, seed) for e in catalog.example_manipulators}
    families = {
        f.id: Family(family_subject(catalog, f.id), measure_printed_row(catalog, f.id, seed))
        for f in catalog.rrrs_families
    }
    return SiteData(catalog, cat, seed, examples, families)


def bonding_subject(site: SiteData, bonding: Bonding) -> LoopSubject:
    """The bonding as ``overcon export``/``draw`` resolve it, with its cached certification."""
    return site.certified[bonding.id].subject()


def _example(catalog: Catalog, ident: str, seed: int) -> Example:
    """A Table 9 example as ``overcon export ex-9.N`` resolves it, with its readings."""
    subject = resolve(catalog, ident, seed)
    assert isinstance(subject, LoopSubject)
    return Example(subject, select_jobs(catalog, [ident])[0].readings(seed))


def family_subject(catalog: Catalog, ident: str) -> RRRSSubject:
    """The genuine member of an RRRS family (``synth-rrrs ID`` with its defaults), walked along its motion."""
    p = synthesize(catalog, ident)
    c = solve(p, samples=RRRS_SAMPLES)
    path, start, periodic = walk(c)
    fams = member_of(catalog, p) if c.mobile else ()
    return RRRSSubject(ident, f"{ident}.yaml", p, c, path, start, periodic, tuple(fams))


def actuation(subject: LoopSubject, ground: int) -> Actuation | None:
    """The recommended actuation of a ground choice (:meth:`LoopSubject.actuation`, as certified and
    cached), or None for a loop without certified motion.

    The one place the atlas asks for motors; every page and the index show what this returns.
    """
    if not (subject.certified and subject.mobility >= 1):
        return None
    try:
        return subject.actuation(ground)
    except OverconError:
        return None


def recommended_motors(subject: LoopSubject, ground: int) -> tuple[int, ...] | None:
    """The recommended motors of a ground choice (``motor1`` first), or None (see :func:`actuation`)."""
    a = actuation(subject, ground)
    return a.motors if a is not None else None


def motors_text(motors: tuple[int, ...] | None) -> str:
    """``6, 7, 9, 2``, or an en dash when none are stated.

    >>> motors_text((6, 7)), motors_text(None)
    ('6, 7', '–')
    """
    return ", ".join(map(str, motors)) if motors else "–"


@dataclass(frozen=True)
class Row:
    """One row of the index: an entry with the values the filters and the search read."""

    kind: str
    id: str
    href: str
    cls: str
    groups: tuple[str, ...]
    mobility: int | None
    column: str
    notation: str
    ee_dof: str
    ee_full: bool
    relation: str
    motors: str
    verdict: str
    thumb: str

    @property
    def search(self) -> str:
        """The lower-case text the search box matches."""
        parts = [self.id, self.kind, self.cls, *self.groups, self.column, self.notation, self.relation]
        return " ".join(p for p in parts if p).lower()


def _bonding_row(site: SiteData, b: Bonding) -> Row:
    c = site.certified.certifications[b.id]
    s = bonding_subject(site, b)
    g = s.default_ground()
    return Row(
        "bonding",
        b.id,
        page_path("bonding", b.id),
        b.group.cls,
        tuple(gr.id for gr in b.groups),
        b.mobility,
        f"{b.table}{b.group.column}",
        s.notation,
        str(c.ee_dof) if c.ee_dof is not None else "",
        c.ee_dof == b.mobility,
        b.relation.id if b.relation is not None else "",
        motors_text(recommended_motors(s, g) if g is not None else None),
        "certified",
        files_dir("bonding", b.id) + "/drawing.svg",
    )


def _example_row(site: SiteData, ident: str) -> Row:
    ex = site.catalog.example(ident)
    column = site.catalog.group(ex.group).column
    c = site.examples[ident].subject.certification
    return Row(
        "example",
        ident,
        page_path("example", ident),
        ex.cls,
        (ex.group,),
        ex.mobility,
        f"{site.catalog.rule.tables[ex.cls]}{column}",
        ex.notation,
        str(c.ee_dof) if c.ee_dof is not None else "",
        False,
        c.relation or "",
        "–",
        site.examples[ident].verdict,
        files_dir("example", ident) + "/drawing.svg",
    )


def _family_row(site: SiteData, ident: str) -> Row:
    fam = site.catalog.family(ident)
    s = site.families[ident].subject
    return Row(
        "family",
        ident,
        page_path("family", ident),
        "rrrs",
        (),
        1 if s.closure.mobile else 0,
        "",
        fam.notation,
        "",
        False,
        fam.name,
        "–",
        f"member: {s.closure.verdict}; printed row: {site.families[ident].printed.summary}",
        files_dir("family", ident) + "/closure.svg",
    )


def index_rows(site: SiteData) -> list[Row]:
    """Every certified bonding, then the Table 9 examples, then the RRRS families."""
    rows = [_bonding_row(site, b) for b in site.bondings]
    rows += [_example_row(site, e) for e in site.example_ids]
    rows += [_family_row(site, f) for f in site.family_ids]
    return rows
