"""The closed vocabularies of the tool as ``typing.Literal`` types, each with its tuple of values.

A verdict, a class of conditions, a notation style, a format: wherever one of these words is
passed, stored or compared, its type is the alias below (mypy checks the spelling) and its values
are the tuple beside it (derived from the alias, never written twice). :func:`one_of` checks a
value at run time and names the parameter in its error.

>>> CLASSES
('angular', 'linear-angular')
>>> one_of("rad", ANGLE_UNITS, "unit")
'rad'
>>> one_of("grad", ANGLE_UNITS, "unit")
Traceback (most recent call last):
...
overcon_cli.model.errors.DomainError: unit must be one of deg, rad, got 'grad'
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal, TypeVar, get_args

from overcon_cli.model.errors import DomainError, short_repr

__all__ = [
    "ANGLE_UNITS",
    "BATCH_FORMATS",
    "CASE_STATUSES",
    "CLASSES",
    "CONFIDENCES",
    "CONVENTIONS",
    "EXPORT_FORMATS",
    "GRAPH_FORMATS",
    "LINK_ROLES",
    "REPORT_FORMATS",
    "STYLES",
    "SUBJECT_KINDS",
    "VERDICTS",
    "AngleUnit",
    "BatchFormat",
    "CaseStatus",
    "ConditionClass",
    "Confidence",
    "Convention",
    "ExportFormat",
    "GraphFormat",
    "LinkRole",
    "ReportFormat",
    "StyleName",
    "SubjectKind",
    "Verdict",
    "one_of",
]

#: The two classes of conditions of lambda = 5 (Table 3 angular, Table 4 linear-angular).
ConditionClass = Literal["angular", "linear-angular"]
#: Typography of notation and conditions.
StyleName = Literal["ascii", "unicode"]
#: How joint conditions are written: sufficient DH conditions, or the paper's Table 5 form.
Convention = Literal["dh", "paper"]
#: What the RRRS closure says about a linkage (Section 3).
Verdict = Literal["mobile", "idle", "rigid", "unassemblable"]
#: Units of an angle handed in or out.
AngleUnit = Literal["deg", "rad"]
#: The role of a link of a loop.
LinkRole = Literal["ee", "ground", "link"]
#: How sure the decoding of a printed catalog entry is (see the paper notes).
Confidence = Literal["high", "medium", "low"]
#: What ``verify`` certifies: a bonding, a structural group, a Table 9 example.
SubjectKind = Literal["bonding", "group", "example"]
#: Graph exchange formats.
GraphFormat = Literal["graphml", "gml", "json", "dot"]
#: Everything ``export`` writes: the graph formats and the MuJoCo model.
ExportFormat = Literal["graphml", "gml", "json", "dot", "mjcf"]
#: Formats of a whole report.
ReportFormat = Literal["table", "json", "jsonl", "csv", "markdown", "latex"]
#: Formats of a batch of checks (a report's formats plus the CI ones).
BatchFormat = Literal["table", "json", "jsonl", "csv", "markdown", "latex", "junit", "github"]
#: Outcome of one case of a batch.
CaseStatus = Literal["pass", "warning", "failure", "error"]

CLASSES: tuple[ConditionClass, ...] = get_args(ConditionClass)
STYLES: tuple[StyleName, ...] = get_args(StyleName)
CONVENTIONS: tuple[Convention, ...] = get_args(Convention)
VERDICTS: tuple[Verdict, ...] = get_args(Verdict)
ANGLE_UNITS: tuple[AngleUnit, ...] = get_args(AngleUnit)
LINK_ROLES: tuple[LinkRole, ...] = get_args(LinkRole)
CONFIDENCES: tuple[Confidence, ...] = get_args(Confidence)
SUBJECT_KINDS: tuple[SubjectKind, ...] = get_args(SubjectKind)
GRAPH_FORMATS: tuple[GraphFormat, ...] = get_args(GraphFormat)
EXPORT_FORMATS: tuple[ExportFormat, ...] = get_args(ExportFormat)
REPORT_FORMATS: tuple[ReportFormat, ...] = get_args(ReportFormat)
BATCH_FORMATS: tuple[BatchFormat, ...] = get_args(BatchFormat)
CASE_STATUSES: tuple[CaseStatus, ...] = get_args(CaseStatus)

W = TypeVar("W", bound=str)


def one_of(value: object, choices: Sequence[W], name: str) -> W:
    """``value`` if it is one of ``choices``, else a :class:`DomainError` naming ``name``.

    Parameters
    ----------
    value : object
        What was passed.
    choices : sequence of str
        The allowed words (one of the tuples of this module).
    name : str
        The parameter's name, for the message (the CLI names its flag itself).

    Returns
    -------
    str
        ``value``, typed as one of ``choices``.

    Raises
    ------
    DomainError
        ``<name> must be one of ..., got ...``.

    Examples
    --------
    >>> one_of("dh", CONVENTIONS, "convention")
    'dh'
    """
    for c in choices:
        if value == c and isinstance(value, str):
            return c
    raise DomainError(f"{name} must be one of {', '.join(choices)}, got {short_repr(value, 40)}")
