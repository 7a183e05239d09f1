"""``overcon mobility``, ``enumerate`` and ``verify``: the structural design procedure."""

from __future__ import annotations

import click

from overcon_cli.cli import options
from overcon_cli.cli.options import (
    BATCH,
    EXAMPLE,
    GROUP,
    REPORT,
    accepts,
    common,
    conditions_option,
    mobility_option,
)
from overcon_cli.cli.state import state

__all__ = ["COMMANDS", "enumerate_cmd", "mobility_cmd", "verify_cmd"]


def _dofs(_: click.Context, __: click.Parameter, value: str | None) -> list[int] | None:
    if value is None:
        return None
    parts = [x.strip() for x in value.split(",")]
    if not parts or any(not x for x in parts):
        raise click.BadParameter("must be comma-separated integers, e.g. 1,1,1")
    try:
        dofs = [int(x) for x in parts]
    except ValueError:
        raise click.BadParameter("must be comma-separated integers, e.g. 1,1,1") from None
    if any(f < 0 for f in dofs):
        raise click.BadParameter("joint DoFs must be >= 0")
    return dofs


@click.command("mobility")
@click.option(
    "--lambda", "lam", type=click.IntRange(2, 6), required=True, help="Subspace number lambda (2..6)."
)
@click.option(
    "--loops", type=click.IntRange(min=1), default=1, show_default=True, help="Independent loops L."
)
@click.option(
    "--dofs", callback=_dofs, default=None, help="Joint DoFs f_i, comma-separated (adds M, Eq. 28)."
)
@click.option(
    "--ee-joints",
    type=click.IntRange(min=0),
    default=None,
    help="1-DoF joints of the end-effector chain (adds Me and M, Eqs. 33-34).",
)
@common
@accepts(*REPORT)
def mobility_cmd(lam: int, loops: int, dofs: list[int] | None, ee_joints: int | None) -> None:
    """The design procedure of Section 4: d (Eq. 27), j (Eq. 30), M (Eq. 28), Me and M (Eqs. 33-34)."""
    from overcon_cli.model import mobility
    from overcon_cli.output import views

    state().emit(views.design_step(mobility.design(lam, loops, dofs, ee_joints)))


@click.command("enumerate")
@mobility_option
@conditions_option
@options.filters
@click.option(
    "--compare-paper",
    is_flag=True,
    help="Print the comparison with the published counts on stderr; exit 1 when one differs.",
)
@click.option("--ground", is_flag=True, help="Add the distinct ground-link choices with their two legs.")
@common
@accepts(*REPORT)
def enumerate_cmd(
    mob: str,
    conditions: str,
    group_no: str | None,
    column: str | None,
    id_glob: str | None,
    compare_paper: bool,
    ground: bool,
) -> None:
    """List every structural bonding of the catalog's subspace with its joint-axis conditions.

    Exit 0, or 1 with --compare-paper when a computed count differs from the published one.
    """
    from overcon_cli.design.compare import compare_with_paper, published_classes
    from overcon_cli.design.enumeration import enumerate_bondings, select
    from overcon_cli.output import views

    st = state()
    cat = st.catalog()
    classes = options.classes(conditions)
    full = enumerate_bondings(cat, options.mobilities(mob), classes)
    filtered = group_no is not None or column is not None or id_glob is not None
    res = select(full, int(group_no) if group_no else None, column, id_glob) if filtered else full
    comps = compare_with_paper(cat, full)
    grounds = {}
    if ground:
        from overcon_cli.design.legs import ground_choices

        grounds = {b.id: ground_choices(b) for b in res.bondings}
    st.emit(views.enumeration(res, [] if filtered else comps, grounds))
    if compare_paper:
        for line in views.comparison_lines(comps, classes or tuple(cat.rule.tables), published_classes(cat)):
            st.info(line, always=True)
        if any(not c.agrees for c in comps):
            click.get_current_context().exit(1)


@click.command("verify")
@mobility_option
@conditions_option
@click.option(
    "--seed", type=click.IntRange(min=0), default=0, show_default=True, help="Seed of the random geometry."
)
@click.option(
    "--trials", type=click.IntRange(1, 100), default=3, show_default=True, help="Random geometries per loop."
)
@click.option(
    "--example", "example", type=EXAMPLE, default=None, help="Verify a Table 9 manipulator instead."
)
@click.option("--group", "group", type=GROUP, default=None, help="Verify structural group N (M = 0) instead.")
@common
@accepts(*BATCH)
def verify_cmd(
    mob: str, conditions: str, seed: int, trials: int, example: str | None, group: str | None
) -> None:
    """Certify numerically that enumerated bondings have the mobility the rule claims.

    Exit 0 when every requested loop is certified, 1 otherwise.
    """
    from overcon_cli.design.verification import verify_jobs
    from overcon_cli.output import views
    from overcon_cli.output.render import progress

    if example is not None and group is not None:
        raise click.UsageError("--example and --group exclude each other")
    st = state()
    jobs = verify_jobs(st.catalog(), options.mobilities(mob), options.classes(conditions), example, group)
    verdicts = []
    with progress(len(jobs), "verifying") as bar:
        for job in jobs:
            verdicts.append(job.run(seed, trials))
            bar.advance()
    st.emit(views.verification(verdicts, seed, trials))
    if not all(v.certified for v in verdicts):
        click.get_current_context().exit(1)


COMMANDS = [mobility_cmd, enumerate_cmd, verify_cmd]
