"""``overcon check-rrrs`` and ``synth-rrrs``: RRRS linkages of Section 3."""

from __future__ import annotations

import click

from overcon_cli.cli.options import BATCH, FAMILY, accepts, common
from overcon_cli.cli.state import state

__all__ = ["COMMANDS", "check_rrrs", "synth_rrrs"]


@click.command("check-rrrs")
@click.argument("files", nargs=-1, required=True)
@click.option(
    "--samples",
    type=click.IntRange(8, 10_000_000),
    default=3600,
    show_default=True,
    help="Samples of alpha13 over 360 degrees.",
)
@click.option(
    "--tol",
    type=click.FloatRange(min=0, min_open=True, max=1e-2),
    default=1e-9,
    show_default=True,
    help="Closure tolerance relative to the link scale.",
)
@click.option(
    "--table",
    "table_out",
    type=click.Path(dir_okay=False),
    default=None,
    help="Write the per-sample trace as CSV.",
)
@click.option(
    "--plot",
    "plot_out",
    type=click.Path(dir_okay=False),
    default=None,
    help="Plot residual and joint angles (needs matplotlib).",
)
@common
@accepts(*BATCH)
def check_rrrs(
    files: tuple[str, ...], samples: int, tol: float, table_out: str | None, plot_out: str | None
) -> None:
    """Numeric loop closure of RRRS linkages: mobile or not, motion range, family (Eqs. 7-26).

    Exit 0 when every file is mobile, 1 when some file is not mobile, 2 when some file could not be
    read (each bad file gets one line on stderr; the others are still checked).
    """
    from overcon_cli.design.rrrs_check import check_file
    from overcon_cli.output import views

    if plot_out:
        from overcon_cli.output.export import require_matplotlib

        require_matplotlib()
    st = state()
    cat = st.catalog()
    results = []
    for path in files:
        r = check_file(cat, path, samples, tol)
        if r.error:
            click.echo(f"overcon: error: {r.error}", err=True)
        results.append(r)
    closures = [(r.file, r.closure) for r in results if r.closure is not None]
    if table_out:
        from overcon_cli.output.export import trace_csv

        trace_csv(closures, table_out)
    if plot_out:
        from overcon_cli.output.export import plot_closures

        plot_closures(closures, plot_out)
    st.emit(views.check_rrrs(results, samples, tol))
    ctx = click.get_current_context()
    if any(r.error for r in results):
        ctx.exit(2)
    if not all(r.mobile for r in results):
        ctx.exit(1)


def _setting(_: click.Context, __: click.Parameter, values: tuple[str, ...]) -> dict[str, float]:
    out = {}
    for item in values:
        key, sep, val = item.partition("=")
        try:
            if not sep:
                raise ValueError
            out[key.strip()] = float(val)
        except ValueError:
            raise click.BadParameter(f"'{item}' is not KEY=NUMBER") from None
    return out


@click.command("synth-rrrs")
@click.argument("family", type=FAMILY)
@click.option(
    "--set", "settings", multiple=True, callback=_setting, help="KEY=VALUE (angles in degrees), repeatable."
)
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False),
    default=None,
    help="Write params.yaml here (default stdout).",
)
@click.option("--name", default=None, help="Name written into the file.")
@common
@accepts(*("table", "json"))
def synth_rrrs(family: str, settings: dict[str, float], output: str | None, name: str | None) -> None:
    """Write RRRS parameters that satisfy a Table 2 family's conditions (Eq. 26 for new-asymmetric)."""
    import yaml

    from overcon_cli.kinematics.families import synthesize
    from overcon_cli.model.errors import OutputError

    p = synthesize(family, settings, name)
    text = yaml.safe_dump(p.to_mapping("deg"), sort_keys=False)
    if output:
        try:
            with open(output, "w", encoding="utf-8") as fh:
                fh.write(text)
        except OSError as exc:
            raise OutputError(f"{output}: cannot write: {exc.strerror}") from None
        state().info(f"wrote {output}")
    else:
        click.echo(text, nl=False)


COMMANDS = [check_rrrs, synth_rrrs]
