"""What a catalog asks of the code: every RRRS family a synthesizer, every relation a construction.

The data layer validates a catalog by itself (:mod:`overcon_cli.data.schema`); whether the
numerics can serve it is a question for this layer, which knows both. Each check runs once per
catalog content, where the part is put to use (:func:`check_relations` by every enumeration,
:func:`check_families` by the RRRS functions of the API, both by ``catalog validate`` and on
loading a catalog directory), and raises the same one-line
:class:`~overcon_cli.model.errors.CatalogError` as a schema violation.

>>> from overcon_cli.data.catalog import load_catalog
>>> check_supported(load_catalog()).rule.lam
5
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from overcon_cli.data.catalog import FILES, load_catalog
from overcon_cli.model.errors import CatalogError, OverconError

if TYPE_CHECKING:
    import os

    from overcon_cli.data.records import Catalog, RRRSFamily

__all__ = ["check_families", "check_relations", "check_supported", "load_supported"]

_CHECKED: set[tuple[str, str]] = set()  # (catalog digest, part) found supported in this process


def _family_problem(fam: RRRSFamily) -> str | None:
    """Why the code cannot serve the family, or None."""
    from overcon_cli.kinematics.rrrs.families import BUILDERS

    if fam.id not in BUILDERS:
        return f"no synthesizer for this family in the code (known: {', '.join(sorted(BUILDERS))})"
    try:
        values = BUILDERS[fam.id](dict(fam.defaults)).symbols()
    except (OverconError, ValueError, ArithmeticError, KeyError) as exc:
        return f"its defaults do not synthesize a linkage ({type(exc).__name__}: {exc})"
    conds = [*fam.published, *fam.derived, *(c for s in fam.idle_if for c in s)]
    for c in conds:
        if not math.isfinite(c.formula.residual(values)):
            return f"condition {c.text[:60]!r} cannot be evaluated at the family's default linkage"
    return None


def _relation_problem(rid: str) -> str | None:
    from overcon_cli.kinematics.relations import BUILDERS

    return (
        None if rid in BUILDERS else "no construction for this relation in the code (kinematics/relations.py)"
    )


def _check(catalog: Catalog, kind: str, problem: Callable[[Any], str | None]) -> Catalog:
    """Raise for the first entry of ``kind`` with a problem (each kind once per catalog digest)."""
    if (catalog.digest, kind) not in _CHECKED:
        for entry in getattr(catalog, kind):
            why = problem(entry)
            if why is not None:
                raise CatalogError(f"{catalog.root}/{FILES[kind]}", entry.id, why)
        _CHECKED.add((catalog.digest, kind))
    return catalog


def check_relations(catalog: Catalog) -> Catalog:
    """Check that every relation has a construction (:data:`overcon_cli.kinematics.relations.BUILDERS`).

    Parameters
    ----------
    catalog : Catalog
        A loaded catalog.

    Returns
    -------
    Catalog
        ``catalog`` itself.

    Raises
    ------
    CatalogError
        Naming the relation the code cannot build.
    """
    return _check(catalog, "relations", lambda r: _relation_problem(r.id))


def check_families(catalog: Catalog) -> Catalog:
    """Check that every RRRS family can be synthesized and its formulas evaluated.

    A family needs a synthesizer (:data:`overcon_cli.kinematics.rrrs.families.BUILDERS`) whose
    default linkage gives every formula of the family a finite value.

    Parameters
    ----------
    catalog : Catalog
        A loaded catalog.

    Returns
    -------
    Catalog
        ``catalog`` itself.

    Raises
    ------
    CatalogError
        Naming the family and what the code lacks.
    """
    return _check(catalog, "rrrs_families", _family_problem)


def check_supported(catalog: Catalog) -> Catalog:
    """:func:`check_relations` and :func:`check_families`: the code can serve every entry.

    Raises
    ------
    CatalogError
        Naming the file, the entry and what the code lacks.
    """
    return check_families(check_relations(catalog))


def load_supported(path: str | os.PathLike[str] | None = None) -> Catalog:
    """:func:`~overcon_cli.data.catalog.load_catalog`; a catalog read from ``path`` is also
    checked by :func:`check_supported` at once.

    The packaged catalog is checked where its parts are used (relations by every enumeration,
    families by the RRRS functions, both by ``catalog validate``), and in full by the test suite,
    so that commands that need neither do not import the solver.

    Parameters
    ----------
    path : path-like, optional
        A catalog directory (default: the packaged one).

    Returns
    -------
    Catalog
        The validated catalog.

    Raises
    ------
    CatalogError
        For a catalog that is invalid or asks for what the code lacks.
    """
    catalog = load_catalog(path)
    return catalog if path is None else check_supported(catalog)
