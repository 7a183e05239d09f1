"""``overcon mobility``, ``enumerate`` and ``verify``: the structural design procedure."""

from __future__ import annotations

import sys

import click

from overcon_cli.cli import options
from overcon_cli.cli.options import (
    BATCH,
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
    if any(f < 1 for f in dofs):
        raise click.BadParameter("joint DoFs must be >= 1")
    return dofs


@click.command("mobility", short_help="Mobility of a design: d, j, M, Me (Eqs. 27-34).")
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


@click.command("enumerate", short_help="Every certified bonding, with its joint-axis conditions.")
@mobility_option
@conditions_option
@options.filters
@click.option(
    "--include-uncertified",
    is_flag=True,
    help="Also list the candidates the numerics do not certify, with why.",
)
@click.option(
    "--compare-paper",
    is_flag=True,
    help="Print the comparison with the published counts on stderr; exit 1 when one differs.",
)
@click.option("--ground", is_flag=True, help="Add the distinct ground links: legs, leg self-motion, ee DoF.")
@options.no_cache_option
@common
@accepts(*REPORT)
def enumerate_cmd(
    mob: str,
    conditions: str,
    group_no: str | None,
    column: str | None,
    id_glob: str | None,
    include_uncertified: bool,
    compare_paper: bool,
    ground: bool,
    no_cache: bool,
) -> None:
    """List every certified structural bonding with its joint-axis conditions and end-effector DoF.

    Candidates come from the bonding rule; each is built under its between-block relation and
    certified numerically (mobility n - 5 along >= 1 rad, no locked joint). Exit 0, or 1 with
    --compare-paper when a computed count differs from the published one.
    """
    from overcon_cli.design.certified import certify_all
    from overcon_cli.design.compare import compare_with_paper, published_classes
    from overcon_cli.design.enumeration import enumerate_bondings
    from overcon_cli.design.verification import matches
    from overcon_cli.output import views
    from overcon_cli.output.render import progress

    st = state()
    cat = st.catalog()
    classes = options.classes(conditions)
    full = enumerate_bondings(cat, options.mobilities(mob), classes)
    with progress(full.total, "certifying") as bar:
        catalogue = certify_all(
            full,
            use_cache=not no_cache,
            progress=bar.advance,
            measure_uncovered=include_uncertified,
        )
    st.log(f"rule: {full.candidates} candidates, {full.total} distinct; {catalogue.cache_note}")
    if catalogue.cache_unwritable:
        st.info(f"certificates not cached (cannot write {catalogue.cache_path})")
    gno = int(group_no) if group_no else None
    listed = [b for b in catalogue.listed(include_uncertified) if matches(b, gno, column, id_glob)]
    filtered = gno is not None or column is not None or id_glob is not None
    comps = compare_with_paper(cat, catalogue.listed(), full.mobilities)
    st.emit(views.enumeration(catalogue, listed, [] if filtered else comps, ground, include_uncertified))
    if not listed:
        st.info("no bonding matches these options")
    if compare_paper:
        for line in views.comparison_lines(comps, classes or tuple(cat.rule.tables), published_classes(cat)):
            st.info(line, always=True)
        for m, e in catalogue.ee_full().items():
            st.info(
                f"M = {m}: the end effector gets its full M DoF in {e['ee_full']} of {e['certified']} "
                "certified bondings (for some ground link)",
                always=True,
            )
        if any(not c.agrees for c in comps):
            click.get_current_context().exit(1)


@click.command("verify", short_help="Certify that bondings move as claimed, with a witness.")
@click.argument("ids", nargs=-1, shell_complete=options.complete_ids)
@mobility_option
@conditions_option
@options.filters
@options.seed_option("Seed of the random geometry.")
@click.option(
    "--trials", type=click.IntRange(1, 50), default=3, show_default=True, help="Random geometries per loop."
)
@click.option(
    "--include-uncertified",
    is_flag=True,
    help="Also check the candidates no relation covers (built from their printed conditions).",
)
@options.jobs_option
@common
@accepts(*BATCH)
def verify_cmd(
    ids: tuple[str, ...],
    mob: str,
    conditions: str,
    group_no: str | None,
    column: str | None,
    id_glob: str | None,
    seed: int,
    trials: int,
    include_uncertified: bool,
    n_jobs: int,
) -> None:
    """Certify numerically that bondings move as claimed, with a witness geometry for each.

    IDS are bonding ids (sg4-M2-P3P4-e1), structural groups (sg-3, M = 0) or Table 9 examples
    (ex-9.1); without IDS every candidate of the listing options. Exit 0 when every loop is
    certified, 1 otherwise.
    """
    from overcon_cli.design.enumeration import NO_RELATION
    from overcon_cli.design.parallel import certify_job, ordered_map
    from overcon_cli.design.verification import select_jobs
    from overcon_cli.output import views
    from overcon_cli.output.render import progress

    if ids and (group_no or column or id_glob or mob != "all"):
        raise click.UsageError("IDS exclude --mobility, --group, --column and --id")
    st = state()
    cat = st.catalog()
    gno = int(group_no) if group_no else None
    jobs = select_jobs(cat, ids, options.mobilities(mob), options.classes(conditions), gno, column, id_glob)
    if not ids and not include_uncertified:
        jobs = [j for j in jobs if j.loop.junction != NO_RELATION]
    if not jobs:
        raise click.UsageError("nothing to verify: no bonding matches these options")
    writer = views.verification_writer(st.fmt, sys.stdout, seed, trials, st.run_info())
    ok = True
    shapes: dict[str, object] = {}
    try:
        with progress(len(jobs), "verifying") as bar:
            st.log(f"verifying {len(jobs)} loop(s), seed {seed}, {trials} geometries each")
            for job, c in zip(
                jobs, ordered_map(certify_job, (seed, trials, shapes), jobs, n_jobs), strict=True
            ):
                st.log(f"{job.id}: {'certified' if c.certified else 'not certified'}")
                ok &= c.certified
                views.add_verdict(writer, job, c, job.readings(seed))
                bar.advance()
    finally:
        writer.close()
    if not ok:
        click.get_current_context().exit(1)


COMMANDS = [mobility_cmd, enumerate_cmd, verify_cmd]
