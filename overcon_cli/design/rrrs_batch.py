"""A batch of RRRS checks (``check-rrrs``): inputs in, one result per input out, in input order.

The loop is :func:`check_batch`; one input is :func:`check_one`, a module-level function of
picklable arguments (a :class:`Task` and :class:`CheckSettings`), so that a process pool can run
it (``mapper=pool.imap``). Every input is isolated: a bad file, a failed computation or a bug
becomes that input's error result and the batch goes on; results are produced one at a time, so
memory does not grow with the batch.

>>> from overcon_cli.data.catalog import load_catalog
>>> settings = CheckSettings.of(load_catalog(), samples=360)
>>> [r.error for r in check_batch(["no-such.yaml"], settings)]
['no-such.yaml: file not found']
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from overcon_cli.design import rrrs_check
from overcon_cli.design.rrrs_check import STDIN, CheckResult, problem_result
from overcon_cli.kinematics.rrrs import DEFAULT_TOL

if TYPE_CHECKING:
    from overcon_cli.data.catalog import RRRSFamily
    from overcon_cli.design.rrrs_families import FamilySource

__all__ = [
    "YAML_SUFFIXES",
    "CheckSettings",
    "Tally",
    "Task",
    "check_batch",
    "check_one",
    "expand_inputs",
    "tasks",
]

YAML_SUFFIXES = (".yaml", ".yml")
Mapper = Callable[[Callable[["Task"], CheckResult], Iterable["Task"]], Iterable[CheckResult]]


@dataclass(frozen=True)
class CheckSettings:
    """What every check of a batch shares (picklable).

    Parameters
    ----------
    rrrs_families : tuple of RRRSFamily
        The catalog's Table 2 families.
    samples : int
        Samples of alpha13.
    tol : float
        Certification tolerance of the samples, relative to the link scale.
    """

    rrrs_families: tuple[RRRSFamily, ...]
    samples: int = 3600
    tol: float = DEFAULT_TOL

    @classmethod
    def of(cls, catalog: FamilySource, samples: int = 3600, tol: float = DEFAULT_TOL) -> CheckSettings:
        """The settings of a batch checked against ``catalog``'s families."""
        return cls(tuple(catalog.rrrs_families), samples, tol)


@dataclass(frozen=True)
class Task:
    """One input of a batch.

    Parameters
    ----------
    source : str
        A file name, or ``-`` for standard input.
    problem : str, optional
        Why the input gives nothing to check (a directory without YAML files): an error result.
    text : bytes, optional
        The document read from standard input (``None`` for a file, or stdin that failed).
    """

    source: str
    problem: str | None = None
    text: bytes | None = None


def check_one(task: Task, settings: CheckSettings) -> CheckResult:
    """The result of one input; never raises (but ``KeyboardInterrupt`` and ``SystemExit``).

    Parameters
    ----------
    task : Task
        The input.
    settings : CheckSettings
        Families, samples and tolerance.

    Returns
    -------
    CheckResult
        The check, or the error of this input.
    """
    if task.problem is not None:
        return problem_result(task.source, task.problem)
    if task.source == STDIN and task.text is None:
        return CheckResult(file=STDIN, error="<stdin>: cannot read standard input")
    return rrrs_check.check_input(settings, task.source, settings.samples, settings.tol, task.text)


def tasks(args: Sequence[str], recursive: bool, read_stdin: Callable[[], bytes | None]) -> Iterator[Task]:
    """The inputs of a batch, in order: files, the YAML files of directories, standard input.

    Parameters
    ----------
    args : sequence of str
        File names, directories (with ``recursive``), ``-`` for standard input.
    recursive : bool
        Check the ``*.yaml``/``*.yml`` files under directory arguments.
    read_stdin : callable
        Reads standard input when its turn comes (``None`` when it cannot be read).

    Yields
    ------
    Task
        One per input.
    """
    for source, problem in expand_inputs(args, recursive):
        if problem is None and source == STDIN:
            yield Task(source, text=read_stdin())
        else:
            yield Task(source, problem)


class _Runner:
    """``check_one`` with the settings bound (picklable, unlike a lambda)."""

    def __init__(self, settings: CheckSettings) -> None:
        self.settings = settings

    def __call__(self, task: Task) -> CheckResult:
        return check_one(task, self.settings)


def check_batch(
    args: Sequence[str],
    settings: CheckSettings,
    *,
    recursive: bool = False,
    read_stdin: Callable[[], bytes | None] = lambda: None,
    mapper: Mapper = map,
) -> Iterator[CheckResult]:
    """Check every input of ``args``, yielding one result per input in input order.

    Parameters
    ----------
    args : sequence of str
        As for :func:`tasks`.
    settings : CheckSettings
        Families, samples and tolerance.
    recursive : bool
        Check the YAML files under directory arguments.
    read_stdin : callable
        Reads standard input for ``-``.
    mapper : callable
        ``mapper(function, tasks)`` yielding results in order: ``map`` (default), or a process
        pool's ``imap``.

    Yields
    ------
    CheckResult
        One per input, as soon as it is done.
    """
    yield from mapper(_Runner(settings), tasks(args, recursive, read_stdin))


@dataclass
class Tally:
    """What a batch found, for its exit code: 0 all mobile, 1 some not, 2 bad input, 3 a bug.

    Examples
    --------
    >>> t = Tally()
    >>> t.add(CheckResult(file="a.yaml", error="a.yaml: file not found"))
    >>> t.code()
    2
    """

    not_mobile: bool = False
    bad: bool = False
    internal: bool = False

    def add(self, r: CheckResult) -> None:
        """Count one result."""
        if r.error:
            if r.internal:
                self.internal = True
            else:
                self.bad = True
        elif not r.mobile:
            self.not_mobile = True

    def code(self) -> int:
        """The exit code: 3 over 2 over 1 over 0."""
        if self.internal:
            return 3
        if self.bad:
            return 2
        return 1 if self.not_mobile else 0


def _yaml_files(top: str, unreadable: list[OSError]) -> Iterator[str]:
    """The YAML files under ``top`` in ``os.walk``'s order with sorted names (a directory's
    files, then its subdirectories, each in turn), on a stack of this walk's own: a tree of any
    depth is walked whole (``os.walk`` recurses, and stops at Python's recursion limit).
    Symbolic links to directories are not followed; a directory that cannot be read is added to
    ``unreadable`` and the walk goes on.
    """
    stack = [top]
    while stack:
        root = stack.pop()
        try:
            with os.scandir(root) as it:
                entries = list(it)
        except OSError as exc:
            unreadable.append(exc)
            continue
        subdirs = []
        for e in sorted(entries, key=lambda e: e.name):
            try:
                is_dir = e.is_dir()
            except OSError:
                is_dir = False
            if is_dir:
                if not e.is_symlink():
                    subdirs.append(e.path)
            elif e.name.endswith(YAML_SUFFIXES):
                yield str(Path(root) / e.name)
        stack.extend(reversed(subdirs))


def expand_inputs(args: Sequence[str], recursive: bool) -> Iterator[tuple[str, str | None]]:
    """The inputs of ``check-rrrs`` as ``(source, problem)``: each argument, ``-`` for stdin, a
    directory's YAML files with ``recursive`` (sorted, symbolic links to directories not
    followed). ``problem`` is None, or why a directory gave no file to check: a directory
    without YAML files, or one that cannot be read, is an input error, never silently nothing.

    Examples
    --------
    >>> list(expand_inputs(["a.yaml", "-"], recursive=False))
    [('a.yaml', None), ('-', None)]
    """
    for arg in args:
        if not (recursive and arg != STDIN and os.path.isdir(arg)):
            yield arg, None
            continue
        found = 0
        unreadable: list[OSError] = []
        for path in _yaml_files(arg, unreadable):
            found += 1
            yield path, None
        for err in unreadable:
            where = str(err.filename) if err.filename is not None else arg
            yield where, f"cannot read the directory ({err.strerror or err})"
        if not found and not unreadable:
            yield arg, f"no {' or '.join('*' + x for x in YAML_SUFFIXES)} file in this directory"
