"""Parameter sweeps of an RRRS family: a grid of linkages, each synthesized and classified.

A sweep varies some settable keys of one Table 2 family over evenly spaced values (``--vary
KEY=LO:HI:N``), fixes others (``--set KEY=VALUE``) and leaves the rest at the family's defaults.
Every grid point is built by the family's synthesis (:func:`~overcon_cli.design.rrrs_check.synthesize`
without its mobility check); a point where the family has no member is recorded with the
builder's reason. Every other point is classified exactly as ``check-rrrs`` classifies a file
(:func:`~overcon_cli.design.rrrs_check.check_params`): verdict, whether the input hinge turns
fully, the motion intervals, the ranges of the passive hinges and the families it belongs to.

The grid is never held in memory: a point is its index in ``range(spec.size)`` (row-major, the
first varied key outermost) and a partition is an index range that a worker turns into records
(:func:`run_partition`). The outcome of a point is one of :data:`OUTCOMES`; ``full-turn`` against
``limited`` is the spatial analogue of Grashof's condition: where the input hinge turns fully.

>>> from overcon_cli.data.catalog import load_catalog
>>> spec = make_spec(load_catalog(), "bennett-spherical", ["alpha46=30:150:3"], {"h": 0.4}, samples=90)
>>> spec.size, spec.values(2)
(3, {'alpha46': 150.0})
>>> [r["outcome"] for r in run_partition(spec, 0, 3).records]
['limited', 'full-turn', 'limited']
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from overcon_cli.kinematics import rrrs
from overcon_cli.kinematics.rrrs.branches import circular_hull
from overcon_cli.kinematics.rrrs.families import SynthesisError
from overcon_cli.model.errors import DomainError, one_line

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog
    from overcon_cli.design.rrrs_check import CheckResult

__all__ = [
    "COLUMNS",
    "MAX_POINTS",
    "OUTCOMES",
    "Partition",
    "SweepSpec",
    "SweepSpecError",
    "Vary",
    "classify",
    "make_spec",
    "outcome_of",
    "parse_vary",
    "partitions",
    "run_partition",
]

#: What a grid point is, in the order of the map's legend.
OUTCOMES = ("full-turn", "limited", "idle", "rigid", "unassemblable", "no-member", "error")
MAX_POINTS = 10**8  #: the largest grid (the records of 10^8 points are some 30 GB of CSV)
MAX_PARTITION = 10**6
SCHEMA = 2  #: version of the record layout, part of the spec's hash

#: Columns after the varied keys (``index`` first, then one column per varied key).
COLUMNS = (
    "outcome",
    "verdict",
    "full_rotation",
    "motion",
    "alpha35_range",
    "alpha57_range",
    "assemblies",
    "families",
    "closure_gap",
    "closure_gap_at_deg",
    "reason",
)


class SweepSpecError(DomainError):
    """A sweep cannot be run as asked (unknown family or key, empty range, too many points)."""


@dataclass(frozen=True)
class Vary:
    """``n`` evenly spaced values of ``key`` from ``lo`` to ``hi`` (both included)."""

    key: str
    lo: float
    hi: float
    n: int

    def value(self, j: int) -> float:
        """The ``j``-th value: ``(lo (n - 1 - j) + hi j) / (n - 1)``, so both ends are exact.

        >>> Vary("s", 0.0, 1.0, 3).value(1), Vary("s", 0.0, 0.3, 4).value(3), Vary("h", -2, 2, 41).value(16)
        (0.5, 0.3, -0.4)
        """
        m = self.n - 1
        return (self.lo * (m - j) + self.hi * j) / m

    def text(self) -> str:
        """As given on the command line (``KEY=LO:HI:N``)."""
        return f"{self.key}={self.lo!r}:{self.hi!r}:{self.n}"


def parse_vary(text: str) -> Vary:
    """``KEY=LO:HI:N`` as a :class:`Vary`.

    Raises
    ------
    SweepSpecError
        Not of that form, a bound not finite, ``LO >= HI`` (empty or reversed), ``N < 2``.

    Examples
    --------
    >>> parse_vary("alpha46=30:150:61")
    Vary(key='alpha46', lo=30.0, hi=150.0, n=61)
    >>> parse_vary("s=1:0:5")
    Traceback (most recent call last):
    ...
    overcon_cli.design.sweep.SweepSpecError: --vary s=1:0:5: reversed range (LO 1.0 > HI 0.0)
    """
    shown = one_line(text, 80)
    key, sep, rest = text.partition("=")
    parts = rest.split(":")
    if not sep or not key.strip() or len(parts) != 3:
        raise SweepSpecError(f"--vary {shown}: not KEY=LO:HI:N")
    try:
        lo, hi = float(parts[0]), float(parts[1])
        n = int(parts[2])
    except ValueError:
        raise SweepSpecError(f"--vary {shown}: LO and HI must be numbers and N an integer") from None
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise SweepSpecError(f"--vary {shown}: LO and HI must be finite")
    if lo > hi:
        raise SweepSpecError(f"--vary {shown}: reversed range (LO {lo!r} > HI {hi!r})")
    if lo == hi:
        raise SweepSpecError(f"--vary {shown}: empty range (LO = HI; use --set {key.strip()}={lo!r})")
    if n < 2:
        raise SweepSpecError(f"--vary {shown}: N must be at least 2, got {n}")
    if n > MAX_POINTS:
        raise SweepSpecError(
            f"--vary {shown}: N = {n} is more than the {MAX_POINTS:.0e} points a sweep may have"
        )
    return Vary(key.strip(), lo, hi, n)


@dataclass(frozen=True)
class SweepSpec:
    """Everything that decides a sweep's records; :attr:`digest` names it.

    ``catalog`` travels with the spec to the workers (the records depend on its families);
    its digest, not the object, enters the hash.
    """

    family: str
    varies: tuple[Vary, ...]
    sets: tuple[tuple[str, float], ...]
    samples: int
    tol: float
    partition: int
    catalog_digest: str
    catalog: Catalog | None = field(default=None, repr=False, compare=False)

    @property
    def size(self) -> int:
        """Number of grid points."""
        return math.prod(v.n for v in self.varies)

    @property
    def shape(self) -> tuple[int, ...]:
        """Points along each varied key."""
        return tuple(v.n for v in self.varies)

    @property
    def keys(self) -> tuple[str, ...]:
        """The varied keys, outermost first."""
        return tuple(v.key for v in self.varies)

    def to_record(self) -> dict[str, Any]:
        """The plain-data description written into the manifest (what :attr:`digest` hashes)."""
        return {
            "schema": SCHEMA,
            "family": self.family,
            "vary": [{"key": v.key, "lo": v.lo, "hi": v.hi, "n": v.n} for v in self.varies],
            "set": dict(self.sets),
            "samples": self.samples,
            "tol": self.tol,
            "partition": self.partition,
            "catalog": self.catalog_digest,
        }

    @property
    def digest(self) -> str:
        """SHA-256 of the canonical JSON of :meth:`to_record` (first 16 hex digits)."""
        text = json.dumps(self.to_record(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]

    def values(self, index: int) -> dict[str, float]:
        """The varied keys' values at grid point ``index`` (row-major, first key outermost)."""
        out: dict[str, float] = {}
        for v in reversed(self.varies):
            index, j = divmod(index, v.n)
            out[v.key] = v.value(j)
        return dict(reversed(out.items()))

    def columns(self) -> tuple[str, ...]:
        """Column names of a record: ``index``, the varied keys, then :data:`COLUMNS`."""
        return ("index", *self.keys, *COLUMNS)


def _check_value(key: str, value: float, where: str) -> None:
    """The limits of ``synth-rrrs --set``: angles within one turn either way, lengths <= 1e12."""
    from overcon_cli.design.rrrs_families import MAX_SETTING_ANGLE_DEG, MAX_SETTING_LENGTH

    angle = key.startswith("alpha") or key == "phi"
    if abs(value) > (MAX_SETTING_ANGLE_DEG if angle else MAX_SETTING_LENGTH):
        limit = (
            f"|angle| <= {MAX_SETTING_ANGLE_DEG:g} degrees"
            if angle
            else f"|length| <= {MAX_SETTING_LENGTH:g}"
        )
        raise SweepSpecError(f"{where}: out of range ({limit})")


def make_spec(
    catalog: Catalog,
    family: str,
    varies: Sequence[str],
    sets: Mapping[str, float] | None = None,
    samples: int = 360,
    tol: float = rrrs.DEFAULT_TOL,
    partition: int = 1000,
) -> SweepSpec:
    """Check a sweep's description against the catalog and build its :class:`SweepSpec`.

    Raises
    ------
    SweepSpecError
        An unknown family or key, a key varied twice or both varied and set, a malformed or
        empty range, a value beyond the limits of ``synth-rrrs``, more than :data:`MAX_POINTS`
        points, a partition size outside 1..10^6. Nothing is computed before these checks.
    """
    ids = [f.id for f in catalog.rrrs_families]
    if family not in ids:
        raise SweepSpecError(
            f"{one_line(family, 60)!r}: not an RRRS family of the catalog ({', '.join(ids)})"
        )
    fam = catalog.family(family)
    vs = tuple(parse_vary(t) for t in varies)
    st = tuple((sets or {}).items())
    if not vs:
        raise SweepSpecError("nothing to sweep: give at least one --vary KEY=LO:HI:N")
    seen: set[str] = set()
    for key, where in [(v.key, f"--vary {v.key}") for v in vs] + [(k, f"--set {k}") for k, _ in st]:
        if key not in fam.keys:
            raise SweepSpecError(
                f"{where}: not settable for {family} (settable: {', '.join(sorted(fam.keys))})"
            )
        if key in seen:
            raise SweepSpecError(f"{where}: {key} is given twice")
        seen.add(key)
    for v in vs:
        _check_value(v.key, v.lo, f"--vary {v.key}")
        _check_value(v.key, v.hi, f"--vary {v.key}")
    for k, x in st:
        if not math.isfinite(x):
            raise SweepSpecError(f"--set {k}: must be a finite number, got {x!r}")
        _check_value(k, x, f"--set {k}")
    if not 1 <= partition <= MAX_PARTITION:
        raise SweepSpecError(f"--partition-size must be in 1..{MAX_PARTITION}, got {partition}")
    spec = SweepSpec(family, vs, st, samples, tol, partition, catalog.digest, catalog)
    if spec.size > MAX_POINTS:
        shape = " x ".join(str(n) for n in spec.shape)
        raise SweepSpecError(f"{shape} = {spec.size} points: more than the {MAX_POINTS:.0e} a sweep may have")
    return spec


def partitions(spec: SweepSpec) -> Iterator[tuple[int, int]]:
    """The index ranges ``(start, stop)`` of the partitions, in order (generated, not stored).

    >>> from overcon_cli.data.catalog import load_catalog
    >>> list(partitions(make_spec(load_catalog(), "new-asymmetric", ["s=0:1:5"], partition=2)))
    [(0, 2), (2, 4), (4, 5)]
    """
    for start in range(0, spec.size, spec.partition):
        yield start, min(start + spec.partition, spec.size)


def outcome_of(r: CheckResult) -> str:
    """The map's outcome of a checked linkage (``error`` when the check itself failed)."""
    c = r.closure
    if c is None:
        return "error"
    if c.mobile:
        return "full-turn" if c.full_rotation else "limited"
    return c.verdict


def _hinge_range(c: rrrs.Closure, hinge: str) -> list[float] | None:
    """The shortest arc holding ``hinge``'s angles over the motion of every moving branch."""
    ranges = [
        tuple(b.joint_ranges_deg[hinge]) for b in c.branches if b.motion and hinge in b.joint_ranges_deg
    ]
    if not ranges:
        return None
    return circular_hull([(float(lo), float(hi)) for lo, hi in ranges])


def classify(spec: SweepSpec, index: int) -> dict[str, Any]:
    """The record of grid point ``index``: the varied values, then :data:`COLUMNS`.

    A point the family's synthesis refuses is ``no-member`` with the builder's reason; a
    failure of the check is ``error`` with its one-line reason. Never raises for a point.
    """
    from overcon_cli.design.rrrs_check import check_params, finite_data, synthesize

    assert spec.catalog is not None, "a spec made by make_spec carries its catalog"
    vals = spec.values(index)
    rec = _blank(spec, index)
    try:
        p = synthesize(spec.catalog, spec.family, {**dict(spec.sets), **vals}, check=False)
    except SynthesisError as exc:
        rec.update(outcome="no-member", reason=one_line(str(exc), 300))
        return rec
    r = check_params(spec.catalog, p, f"{spec.family}[{index}]", spec.samples, spec.tol)
    c = r.closure
    rec["outcome"] = outcome_of(r)
    if c is None:
        rec["reason"] = one_line(r.error or "cannot compute", 300)
        return rec
    rec.update(
        verdict=c.verdict,
        full_rotation=c.full_rotation,
        motion=[list(m) for m in c.motion],
        alpha35_range=_hinge_range(c, "alpha35"),
        alpha57_range=_hinge_range(c, "alpha57"),
        assemblies=len(c.assemblies),
        families=list(r.families),
        reason=one_line(c.reason, 300),
        # how far the loop is from closing over its inputs (issue 19): None until the closure reports it
        closure_gap=getattr(c, "closure_gap", None),
        closure_gap_at_deg=getattr(c, "closure_gap_at_deg", None),
    )
    out: dict[str, Any] = finite_data(rec)
    return out


@dataclass(frozen=True)
class Partition:
    """The records of grid points ``start .. stop - 1``, in index order."""

    start: int
    stop: int
    records: tuple[Mapping[str, Any], ...] = field(repr=False)

    def counts(self) -> dict[str, int]:
        """Points per outcome."""
        out = dict.fromkeys(OUTCOMES, 0)
        for r in self.records:
            out[r["outcome"]] += 1
        return out

    def __repr__(self) -> str:
        return f"Partition({self.start}..{self.stop})"


def run_partition(spec: SweepSpec, start: int, stop: int) -> Partition:
    """Classify grid points ``start .. stop - 1`` (what one task does on a worker)."""
    import warnings

    import numpy as np

    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        recs = tuple(_isolated(spec, i) for i in range(start, stop))
    return Partition(start, stop, recs)


def _isolated(spec: SweepSpec, index: int) -> dict[str, Any]:
    """:func:`classify`, with a bug of the tool at one point recorded as that point's error."""
    try:
        return classify(spec, index)
    except (KeyboardInterrupt, SystemExit):
        raise
    except Exception as exc:
        rec = _blank(spec, index)
        why = f"internal error ({type(exc).__name__}: {one_line(str(exc), 200)}); please report it"
        rec.update(outcome="error", reason=why)
        return rec


def _blank(spec: SweepSpec, index: int) -> dict[str, Any]:
    """The record of a point before it is classified (no motion, no family)."""
    rec: dict[str, Any] = {"index": index, **spec.values(index), **dict.fromkeys(COLUMNS)}
    rec.update(full_rotation=False, motion=[], assemblies=0, families=[])
    return rec
