"""Options shared by several commands, each defined once (in the style of pip-tools).

Choices that are facts of the catalog (mobilities, structural groups, examples, families) are
checked against the catalog in use when the option is converted, not fixed in the code.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, TypeVar

import click

from overcon_cli.cli.state import state

if TYPE_CHECKING:
    from overcon_cli.model.types import ConditionClass

__all__ = [
    "FORMATS",
    "CatalogChoice",
    "catalog_option",
    "classes",
    "common",
    "complete_files",
    "complete_ids",
    "complete_ids_or_files",
    "conditions_option",
    "jobs_option",
    "mobilities",
    "mobility_option",
    "motors_option",
    "output_file",
    "seed_option",
    "set_option",
]

F = TypeVar("F", bound=Callable[..., Any])

FORMATS = ("table", "json", "jsonl", "csv", "markdown", "latex", "junit", "github")
REPORT = ("table", "json", "jsonl", "csv", "markdown", "latex")
BATCH = (*REPORT, "junit", "github")


def _set(attr: str) -> Callable[[click.Context, click.Parameter, Any], None]:
    def callback(ctx: click.Context, _: click.Parameter, value: Any) -> None:
        if value is not None and value is not False and value != 0:
            setattr(state(ctx), attr, value)

    return callback


def _catalog_path(ctx: click.Context, _: click.Parameter, value: str | None) -> None:
    if value is not None:
        state(ctx).catalog_path = value


def common(f: F) -> F:
    """``--format``, ``--debug``, ``--quiet``, ``--verbose``: accepted before or after a command."""
    decorators = [
        click.option(
            "--format",
            "fmt",
            type=click.Choice(FORMATS),
            default=None,
            expose_value=False,
            callback=_set("fmt"),
            help="Output format; results go to stdout.",
            is_eager=True,
        ),
        click.option(
            "--debug",
            is_flag=True,
            default=False,
            expose_value=False,
            callback=_set("debug"),
            help="Show a traceback on errors.",
            is_eager=True,
        ),
        click.option(
            "-q",
            "--quiet",
            is_flag=True,
            default=False,
            expose_value=False,
            callback=_set("quiet"),
            help="No progress or log lines on stderr.",
            is_eager=True,
        ),
        click.option(
            "-v",
            "--verbose",
            count=True,
            expose_value=False,
            callback=_set("verbose"),
            help="More log lines on stderr.",
            is_eager=True,
        ),
    ]
    for d in reversed(decorators):
        f = d(f)
    return f


def accepts(*formats: str) -> Callable[[F], F]:
    """Refuse, before any work, an output format the command cannot write."""

    def deco(f: F) -> F:
        @functools.wraps(f)
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            ctx = click.get_current_context()
            fmt = state(ctx).fmt
            if fmt not in formats:
                raise click.UsageError(
                    f"--format {fmt} is not available for '{ctx.command_path}' "
                    f"(choose from {', '.join(formats)})",
                    ctx,
                )
            return f(*args, **kwargs)

        return wrapper  # type: ignore[return-value]

    return deco


catalog_option = click.option(
    "--catalog",
    "catalog_path",
    type=click.Path(file_okay=False),
    envvar="OVERCON_CATALOG",
    default=None,
    expose_value=False,
    callback=_catalog_path,
    is_eager=True,
    help="Catalog directory to use instead of the packaged one [env: OVERCON_CATALOG].",
)


class CatalogChoice(click.ParamType):  # type: ignore[type-arg]
    """A value that must name something the catalog in use has (checked at conversion)."""

    def __init__(self, what: str, values: Callable[[Any], Sequence[str]], extra: Sequence[str] = ()) -> None:
        self.name, self.what, self._values, self.extra = what, what, values, tuple(extra)

    def choices(self, ctx: click.Context | None) -> list[str]:
        cat = state(ctx).catalog() if ctx is not None else _packaged()
        return [*self._values(cat), *self.extra]

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> str:
        text = str(value)
        known = self.choices(ctx)
        if text not in known:
            self.fail(
                f"{text!r} is not a {self.what} of the catalog (choose from {', '.join(known)})", param, ctx
            )
        return text

    def shell_complete(self, ctx: click.Context, param: click.Parameter, incomplete: str) -> list[Any]:
        from click.shell_completion import CompletionItem

        return [CompletionItem(c) for c in self.choices(ctx) if c.startswith(incomplete)]


def _packaged() -> Any:
    from overcon_cli.data.catalog import load_catalog

    return load_catalog()


MOBILITY = CatalogChoice("mobility", lambda cat: [str(m) for m in cat.mobilities()], extra=("all",))
GROUP = CatalogChoice("structural group number", lambda cat: [str(g.number) for g in cat.structural_groups])
EXAMPLE = CatalogChoice(
    "Table 9 example",
    lambda cat: [e.number for e in cat.example_manipulators] + [e.id for e in cat.example_manipulators],
)
FAMILY = CatalogChoice("RRRS family", lambda cat: [f.id for f in cat.rrrs_families])
COLUMN = CatalogChoice("table column", lambda cat: sorted({g.column for g in cat.structural_groups}))
CLASS_CHOICES = ("angular", "linear-angular", "all")

mobility_option = click.option(
    "--mobility",
    "mob",
    type=MOBILITY,
    default="all",
    show_default=True,
    metavar="M|all",
    help="Manipulator mobility M (Eq. 33) to list; the catalog's end-effector chains give the choices.",
)
conditions_option = click.option(
    "--conditions",
    type=click.Choice(CLASS_CHOICES),
    default="angular",
    show_default=True,
    help="Angular (Table 7) or linear-angular (Table 8) bondings, or all.",
)


def filters(f: F) -> F:
    """``--group N``, ``--column X``, ``--id GLOB``: narrow a listing of bondings."""
    f = click.option(
        "--id", "id_glob", default=None, metavar="GLOB", help="Only bondings whose id matches GLOB."
    )(f)
    f = click.option(
        "--column", "column", type=COLUMN, default=None, help="Only bondings of this table column."
    )(f)
    return click.option(
        "--group", "group_no", type=GROUP, default=None, help="Only bondings of structural group N."
    )(f)


def seed_option(help_text: str = "Seed of the witness geometry of a bonding.") -> Callable[[F], F]:
    """``--seed``: the seed of the random (witness) geometry, 0 .. 2**32 - 1."""
    return click.option(
        "--seed", type=click.IntRange(0, 2**32 - 1), default=0, show_default=True, help=help_text
    )


def _motors(_: click.Context, __: click.Parameter, value: str | None) -> tuple[int, ...] | None:
    if value is None:
        return None
    parts = [x.strip() for x in value.split(",")]
    try:
        joints = tuple(int(x) for x in parts)
    except ValueError:
        raise click.BadParameter(f"{value!r}: must be comma-separated joint numbers, e.g. 6,7,9,2") from None
    return joints


motors_option = click.option(
    "--motors",
    callback=_motors,
    default=None,
    metavar="J,J,...",
    help="The M motor joints, motor1 first (default: the recommended set of the ground choice); "
    "refused unless holding them leaves the loop rigid.",
)


def output_file(help_text: str, allow_dash: bool = False) -> Callable[[F], F]:
    """``-o/--output FILE`` (required), passed as ``out``; never a directory."""
    return click.option(
        "-o",
        "--output",
        "out",
        type=click.Path(dir_okay=False, allow_dash=allow_dash),
        required=True,
        help=help_text,
    )


def _key_numbers(
    _: click.Context, __: click.Parameter, values: tuple[str, ...]
) -> dict[str, tuple[float, str]]:
    """``KEY=NUMBER`` pairs: the number and the text as typed (written back as typed)."""
    import math

    out = {}
    for item in values:
        key, sep, val = item.partition("=")
        try:
            if not sep or not key.strip():
                raise ValueError
            x = float(val)
        except ValueError:
            raise click.BadParameter(f"{item[:60]!r} is not KEY=NUMBER") from None
        if not math.isfinite(x):
            raise click.BadParameter(f"{key.strip()}: must be a finite number, got {val.strip()!r}")
        out[key.strip()] = (x, val.strip())
    return out


def set_option(dest: str, help_text: str) -> Callable[[F], F]:
    """``--set KEY=VALUE`` (repeatable) into ``dest``: ``{key: (number, text as typed)}``."""
    return click.option(
        "--set", dest, multiple=True, callback=_key_numbers, metavar="KEY=VALUE", help=help_text
    )


def _jobs(_: click.Context, __: click.Parameter, value: str) -> int:
    from overcon_cli.design.parallel import resolve_jobs

    try:
        return resolve_jobs(value)
    except ValueError:
        raise click.BadParameter(f"must be a positive integer or 'auto', got {value!r}") from None


jobs_option = click.option(
    "-j",
    "--jobs",
    "n_jobs",
    default="1",
    show_default=True,
    metavar="N|auto",
    callback=_jobs,
    help="Worker processes (auto: one per core); records still come in input order.",
)

no_cache_option = click.option(
    "--no-cache", is_flag=True, help="Recompute every certificate instead of reading the on-disk cache."
)


def mobilities(value: str) -> list[int] | None:
    """``all`` -> None (every mobility), else the one mobility."""
    return None if value == "all" else [int(value)]


def classes(value: str) -> tuple[ConditionClass, ...] | None:
    """``all`` -> None (every class), else the one class."""
    from overcon_cli.model.types import CLASSES, one_of

    return None if value == "all" else (one_of(value, CLASSES, "class"),)


def complete_ids(ctx: click.Context, param: click.Parameter, incomplete: str) -> list[Any]:
    """Shell completion of bonding and catalog ids (``show``, ``verify``, ``draw``, ...)."""
    from click.shell_completion import CompletionItem

    from overcon_cli.data.catalog import load_catalog
    from overcon_cli.design.lookup import all_ids

    return [CompletionItem(i) for i in all_ids(load_catalog()) if i.startswith(incomplete)]


def complete_ids_or_files(ctx: click.Context, param: click.Parameter, incomplete: str) -> list[Any]:
    """Ids as :func:`complete_ids`, and the shell's own file completion (a params file)."""
    from click.shell_completion import CompletionItem

    return [*complete_ids(ctx, param, incomplete), CompletionItem(incomplete, type="file")]


def complete_files(ctx: click.Context, param: click.Parameter, incomplete: str) -> list[Any]:
    """The shell's own file completion (``check-rrrs FILE...``)."""
    from click.shell_completion import CompletionItem

    return [CompletionItem(incomplete, type="file")]
