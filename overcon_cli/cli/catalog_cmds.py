"""``overcon catalog list | show ID | validate``: the paper's tables as validated data."""

from __future__ import annotations

import click

from overcon_cli.cli import options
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
@click.argument("entry_id", shell_complete=options.complete_ids)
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
    from overcon_cli.design.supported import check_supported
    from overcon_cli.output import views

    st = state()
    st.emit(views.catalog_validation(check_supported(st.catalog())))


@click.command("show", short_help="Show a bonding or any catalog entry by its id.")
@click.argument("ident", metavar="ID", shell_complete=options.complete_ids)
@options.seed_option()
@common
@accepts(*REPORT)
def show(ident: str, seed: int) -> None:
    """Show a bonding (conditions, relation, ground choices, ee DoF, witness) or any catalog entry."""
    from overcon_cli.design.certification import certify_bonding
    from overcon_cli.design.lookup import find
    from overcon_cli.output import views

    st = state()
    found = find(st.catalog(), ident)
    if found.bonding is not None:
        st.emit(views.bonding_detail(found.bonding, certify_bonding(found.bonding, seed)))
    elif found.kind == "example_manipulators":
        from overcon_cli.design.verification import select_jobs

        assert found.entry is not None
        (job,) = select_jobs(st.catalog(), [found.id])
        c = job.run(seed, 1)
        st.emit(views.example_detail(found.entry, job.readings(seed), job.construction(), c))
    else:
        assert found.entry is not None
        st.emit(views.catalog_entry(found.kind, found.entry))


COMMANDS = [catalog_group, show]
