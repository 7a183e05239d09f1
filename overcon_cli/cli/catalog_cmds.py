"""``overcon catalog list | show ID | validate``: the paper's tables as validated data."""

from __future__ import annotations

import click

from overcon_cli.cli.options import REPORT, accepts, common
from overcon_cli.cli.state import state

__all__ = ["COMMANDS", "catalog_group"]


@click.group("catalog")
@common
def catalog_group() -> None:
    """Inspect and validate the catalog of the paper's tables."""


@catalog_group.command("list")
@common
@accepts(*REPORT)
def catalog_list() -> None:
    """List every catalog entry by kind."""
    from overcon_cli.output import views

    st = state()
    st.emit(views.catalog_list(st.catalog()))


@catalog_group.command("show")
@click.argument("entry_id")
@common
@accepts(*REPORT)
def catalog_show(entry_id: str) -> None:
    """Show one catalog entry by its id."""
    from overcon_cli.output import views

    st = state()
    found = st.catalog().by_id().get(entry_id)
    if found is None:
        raise click.BadParameter(f"no catalog entry {entry_id!r}", param_hint="ID")
    st.emit(views.catalog_entry(*found))


@catalog_group.command("validate")
@common
@accepts(*REPORT)
def catalog_validate() -> None:
    """Load and check the catalog; exit 0 when valid, 2 with the first problem otherwise."""
    from overcon_cli.output import views

    st = state()
    st.emit(views.catalog_validation(st.catalog()))


COMMANDS = [catalog_group]
