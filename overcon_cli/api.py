"""The Python API: the design procedure of the paper in a few calls (``import overcon_cli as oc``).

Four functions over the layers below (users never import them): :func:`catalogue` (every
candidate bonding of the rule, certified, Section 8), :func:`check_rrrs` (the closure of an RRRS
linkage and its Table 2 families, Section 3), :func:`synth_rrrs` (a member of a Table 2 family)
and :func:`export` (a bonding or a linkage as a graph or a MuJoCo model). Angles enter in degrees
unless ``unit="rad"``; every error is an :class:`~overcon_cli.model.errors.OverconError` naming
the parameter at fault.

>>> import overcon_cli as oc
>>> cat = oc.catalogue()
>>> len(cat.select(mobility=2, conditions="angular")) == len(cat.select(mobility=2, pattern="sg[1-4]-*"))
True
>>> oc.check_rrrs(oc.synth_rrrs("new-asymmetric", alpha46=70, s=0.5)).verdict
'mobile'
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from overcon_cli.model.errors import ParameterError
from overcon_cli.model.types import ANGLE_UNITS, EXPORT_FORMATS, GRAPH_FORMATS, one_of

if TYPE_CHECKING:
    from overcon_cli.design.certified import CertifiedBondings
    from overcon_cli.design.certified_bonding import CertifiedBonding
    from overcon_cli.design.rrrs_check import CheckResult
    from overcon_cli.design.subjects import Subject
    from overcon_cli.model.rrrs import RRRSParams
    from overcon_cli.model.types import AngleUnit, ExportFormat

__all__ = ["catalogue", "check_rrrs", "export", "synth_rrrs"]

PathLike = str | os.PathLike[str]


def _catalog(catalog_dir: PathLike | None) -> Any:
    from overcon_cli.design.supported import load_supported

    return load_supported(catalog_dir)


def catalogue(
    catalog_dir: PathLike | None = None, *, seed: int = 0, trials: int = 1, cache: bool = True
) -> CertifiedBondings:
    """Every candidate bonding of the rule, each certified numerically (results cached on disk).

    Parameters
    ----------
    catalog_dir : path-like, optional
        A catalog directory (default: the packaged catalog of the paper's tables).
    seed, trials : int, keyword-only
        Seed and number of the random witness geometries per loop.
    cache : bool, keyword-only
        Read and write the certificate cache (``$OVERCON_CACHE_DIR`` or ``~/.cache/overcon``).

    Returns
    -------
    CertifiedBondings
        Iterates over the certified bondings; ``select(...)`` filters them, ``cat[id]`` takes any
        candidate (``KeyError`` with the closest ids for an unknown one).

    Raises
    ------
    CatalogError
        For a catalog directory that is invalid or asks for what the code lacks.

    Notes
    -----
    A bonding of mobility M joins an end-effector chain of M joints (Me = lambda + M, Eq. 34;
    M = Me - lambda, Eq. 33) to a 5-joint structural group (Eq. 30) of Table 5; it is certified
    when its witness loop of n = M + 5 joints moves with M degrees of freedom along at least
    1 rad with no locked joint (general constraint one: Eq. 28 with d = 5).

    References
    ----------
    .. [1] "Structural design of parallel manipulators with general constraint one", Mechanism
       and Machine Theory (2010): Eqs. (27)-(34), Section 8, Tables 5-8.

    Examples
    --------
    >>> import overcon_cli as oc
    >>> cat = oc.catalogue()
    >>> cat["sg4-M2-P3P4-e1"].certified, len(cat) == len(cat.select())
    (True, True)
    """
    from overcon_cli.design.certified import certify_all
    from overcon_cli.design.enumeration import enumerate_bondings

    return certify_all(enumerate_bondings(_catalog(catalog_dir)), seed, trials, use_cache=cache)


def _params(params: Mapping[str, Any] | PathLike | RRRSParams, unit: AngleUnit) -> tuple[RRRSParams, str]:
    from overcon_cli.data.params import load_params, params_from_mapping
    from overcon_cli.model.rrrs import RRRSParams

    if isinstance(params, RRRSParams):
        return params, params.name or "<params>"
    if isinstance(params, Mapping):
        return params_from_mapping({"angles": unit, **params}, "<mapping>"), "<mapping>"
    if isinstance(params, (str, os.PathLike)):
        return load_params(os.fspath(params)), os.fspath(params)
    raise TypeError(f"params must be a mapping, a path or RRRSParams, got {type(params).__name__}")


def check_rrrs(
    params: Mapping[str, Any] | PathLike | RRRSParams,
    *,
    unit: AngleUnit = "deg",
    samples: int = 3600,
    catalog_dir: PathLike | None = None,
) -> CheckResult:
    """The closure of an RRRS linkage (mobile, idle, rigid or unassemblable) and its families.

    Parameters
    ----------
    params : mapping, path-like or RRRSParams
        The linkage: a mapping of the keys of a params file (``a13 a24 a35 a46 a57 a68 alpha24
        alpha46 xc yc zc``, optional ``name`` and ``angles``), such as :func:`synth_rrrs` returns,
        or the path of a params file.
    unit : {"deg", "rad"}, keyword-only
        Unit of the twists of a mapping that does not say (its ``angles`` key wins).
    samples : int, keyword-only
        Samples of the input angle alpha13 (the verdict does not depend on it).
    catalog_dir : path-like, optional
        A catalog directory whose Table 2 families name the linkage (default: the packaged one).

    Returns
    -------
    CheckResult
        ``verdict``, ``families`` (only when it moves), ``closure`` (branches, motion,
        assemblies), ``to_record()``.

    Raises
    ------
    InputError
        Naming the key of a malformed mapping or file.

    References
    ----------
    .. [1] "Structural design of parallel manipulators with general constraint one", Mechanism
       and Machine Theory (2010): Eqs. (7)-(26), Table 2.

    Examples
    --------
    >>> import overcon_cli as oc
    >>> r = oc.check_rrrs("examples/mobile.yaml")
    >>> r.verdict, len(repr(r)) < 300
    ('mobile', True)
    """
    from overcon_cli.design.rrrs_check import check_params
    from overcon_cli.design.supported import check_families

    one_of(unit, ANGLE_UNITS, "unit")
    p, label = _params(params, unit)
    return check_params(check_families(_catalog(catalog_dir)), p, label, samples=samples)


def synth_rrrs(
    family: str,
    *,
    unit: AngleUnit = "deg",
    name: str | None = None,
    catalog_dir: PathLike | None = None,
    **keys: float,
) -> dict[str, Any]:
    """A genuinely mobile member of a Table 2 family, as a mapping :func:`check_rrrs` accepts.

    Parameters
    ----------
    family : str
        A family id of the catalog (``bennett-spherical``, ..., ``new-asymmetric``).
    unit : {"deg", "rad"}, keyword-only
        Unit of the angles among ``keys`` and of the twists returned.
    name : str, optional
        The linkage's name (default: the family id).
    catalog_dir : path-like, optional
        A catalog directory (default: the packaged one).
    **keys : float
        Values of the family's settable keys (``catalog show <family>`` lists them); the others
        keep the family's defaults.

    Returns
    -------
    dict
        The keys of a params file, ``angles`` set to ``unit``.

    Raises
    ------
    SynthesisError
        Naming the key: not a key of the family, not finite, out of range, or a placement that
        does not move genuinely.

    References
    ----------
    .. [1] "Structural design of parallel manipulators with general constraint one", Mechanism
       and Machine Theory (2010): Table 2, Eqs. (25)-(26).

    Examples
    --------
    >>> import overcon_cli as oc
    >>> p = oc.synth_rrrs("new-asymmetric", alpha46=70, s=0.5)
    >>> p["angles"], oc.check_rrrs(p).families
    ('deg', ('new-asymmetric',))
    """
    from overcon_cli.design.rrrs_families import synthesize
    from overcon_cli.design.supported import check_families

    one_of(unit, ANGLE_UNITS, "unit")
    p = synthesize(check_families(_catalog(catalog_dir)), family, keys, name, unit=unit)
    return dict(p.to_mapping(unit))


def _subject(thing: CertifiedBonding | Subject | PathLike, catalog_dir: PathLike | None) -> Subject:
    from overcon_cli.design.certified_bonding import CertifiedBonding
    from overcon_cli.design.subjects import LoopSubject, RRRSSubject, resolve

    if isinstance(thing, CertifiedBonding):
        return thing.subject()
    if isinstance(thing, (LoopSubject, RRRSSubject)):
        return thing
    if isinstance(thing, (str, os.PathLike)):
        return resolve(_catalog(catalog_dir), os.fspath(thing))
    raise TypeError(f"what must be a bonding, an id or a params file, got {type(thing).__name__}")


def export(
    what: CertifiedBonding | Subject | PathLike,
    fmt: ExportFormat = "graphml",
    *,
    ground: int | None = None,
    motors: Sequence[int] | None = None,
    catalog_dir: PathLike | None = None,
) -> str:
    """A bonding (or a structural group, an example, an RRRS linkage) as a document.

    Parameters
    ----------
    what : CertifiedBonding, id or path-like
        A bonding of :func:`catalogue`, or an id (bonding, ``sg-N``, ``ex-9.N``), or the path of
        an RRRS params file.
    fmt : {"graphml", "gml", "json", "dot", "mjcf"}
        A graph format (networkx's writers; links are nodes, joints edges) or a MuJoCo model at
        the certified witness configuration.
    ground : int, optional
        The ground link (default: the certified ground choice with the largest ee DoF).
    motors : sequence of int, optional
        The M joints the MJCF model drives, ``motor1`` first (default: the recommended
        admissible set of the ground choice); ``fmt="mjcf"`` only.
    catalog_dir : path-like, optional
        The catalog an id refers to (default: the packaged one).

    Returns
    -------
    str
        The document.

    Raises
    ------
    DomainError
        For an unknown ``fmt`` or an id that names nothing exportable.
    ParameterError
        For a ground link that is not a link of the loop (or is its ee link), or motors that are
        not an admissible actuation set, or motors given for a graph format.
    NotConstructible
        For an MJCF model of a loop without certified geometry.

    Examples
    --------
    >>> import overcon_cli as oc
    >>> oc.export(oc.catalogue()["sg4-M2-P3P4-e1"], "mjcf").startswith("<mujoco")
    True
    """
    from overcon_cli.design.subjects import LoopSubject

    fmt = one_of(fmt, EXPORT_FORMATS, "fmt")
    subject = _subject(what, catalog_dir)
    if fmt == "mjcf":
        from overcon_cli.output.mjcf import subject_mjcf

        return subject_mjcf(subject, ground, motors=motors).xml
    if motors is not None:
        raise ParameterError("motors", ",".join(map(str, motors)), "only a MuJoCo model has motors")
    from overcon_cli.output.graphs import graph_text

    if isinstance(subject, LoopSubject):
        return graph_text(subject.graph(ground), one_of(fmt, GRAPH_FORMATS, "fmt"))
    subject.pick_ground(ground)
    return graph_text(subject.graph(), one_of(fmt, GRAPH_FORMATS, "fmt"))
