"""``overcon check-rrrs`` and ``synth-rrrs``: RRRS linkages of Section 3."""

from __future__ import annotations

import sys

import click

from overcon_cli.cli.options import BATCH, FAMILY, accepts, common
from overcon_cli.cli.state import state

__all__ = ["COMMANDS", "check_rrrs", "synth_rrrs"]


def _finite_tol(_: click.Context, __: click.Parameter, value: float) -> float:
    import math

    if not math.isfinite(value) or not 0 < value <= 1e-3:
        raise click.BadParameter(f"must be a finite number in (0, 1e-3], got {value!r}")
    return value


@click.command("check-rrrs")
@click.argument("files", nargs=-1, required=True)
@click.option(
    "-r", "--recursive", is_flag=True, help="Check every *.yaml / *.yml file under a directory argument."
)
@click.option(
    "--samples",
    type=click.IntRange(8, 1_000_000),
    default=3600,
    show_default=True,
    help="Samples of alpha13 over 360 degrees (at most 1 000 000).",
)
@click.option(
    "--tol",
    type=float,
    default=1e-12,
    show_default=True,
    callback=_finite_tol,
    help="Closure tolerance relative to the link scale, in (0, 1e-3] (the rounding floor applies below it).",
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
    help="Plot joint angles and residual per file (needs matplotlib).",
)
@common
@accepts(*BATCH)
def check_rrrs(
    files: tuple[str, ...],
    recursive: bool,
    samples: int,
    tol: float,
    table_out: str | None,
    plot_out: str | None,
) -> None:
    """Numeric loop closure of RRRS linkages: mobile or not, motion range, family (Eqs. 7-26).

    FILES are params.yaml files, '-' for one document on stdin, or directories with --recursive.
    Each result is written as soon as it is done; a bad file gets one line on stderr and an error
    record, and the others are still checked. Exit 0 when every file is mobile, 1 when some file
    is not mobile, 2 when some file could not be read or an output could not be written, 3 on an
    internal error.
    """
    from overcon_cli.design.rrrs_check import STDIN, check_input, expand_inputs
    from overcon_cli.output import views
    from overcon_cli.output.render import progress

    st = state()
    cat = st.catalog()
    if plot_out:
        from overcon_cli.output.export import require_matplotlib

        require_matplotlib()
    trace = views.TraceFile(table_out) if table_out else None
    plots: list[tuple[str, object]] = []
    writer = views.check_writer(st.fmt, sys.stdout, samples, tol, st.run_info())
    status = {"failed": False, "bad": False, "internal": False}
    stdin_used = False
    try:
        with progress(None, "checking") as bar:
            for source in expand_inputs(files, recursive):
                text = None
                if source == STDIN:
                    if stdin_used:
                        raise click.UsageError("'-' (stdin) can be given once")
                    stdin_used, text = True, sys.stdin.read(1 << 20)
                r = check_input(cat, source, samples, tol, text)
                if r.error:
                    status["internal" if r.internal else "bad"] = True
                    st.info(f"error: {r.error}", always=True)
                elif not r.mobile:
                    status["failed"] = True
                views.add_check(writer, r)
                if trace is not None and r.closure is not None and not trace.write(r.file, r.closure):
                    st.info(f"error: {trace.error}", always=True)
                    status["bad"] = True
                if plot_out and r.closure is not None:
                    plots.append((r.file, views.small_trace(r.closure)))
                bar.advance()
    finally:
        writer.close()
        if trace is not None:
            trace.close()
    if plot_out:
        from overcon_cli.model.errors import OverconError
        from overcon_cli.output.plots import plot_rrrs

        try:
            plot_rrrs(plots, plot_out, title="RRRS loop closure")
        except (OverconError, OSError, ValueError) as exc:
            st.info(f"error: {plot_out}: cannot write the plot: {exc}", always=True)
            status["bad"] = True
    ctx = click.get_current_context()
    if status["internal"]:
        ctx.exit(3)
    if status["bad"]:
        ctx.exit(2)
    if status["failed"]:
        ctx.exit(1)


def _setting(_: click.Context, __: click.Parameter, values: tuple[str, ...]) -> dict[str, tuple[float, str]]:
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


class _FamilyHelp(click.Command):
    """``synth-rrrs --help`` lists each family's settable keys (read from the packaged catalog)."""

    def format_epilog(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        from overcon_cli.data.catalog import load_catalog

        try:
            fams = load_catalog().rrrs_families
        except Exception:
            return
        with formatter.section("Settable keys (--set KEY=VALUE, angles in degrees)"):
            for f in fams:
                formatter.write_text(f"{f.id}:")
                with formatter.indentation():
                    formatter.write_dl([(k, v) for k, v in f.keys.items()])


@click.command("synth-rrrs", cls=_FamilyHelp)
@click.argument("family", type=FAMILY)
@click.option(
    "--set",
    "settings",
    multiple=True,
    callback=_setting,
    metavar="KEY=VALUE",
    help="Set a key of the family (see below; angles in degrees), repeatable.",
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
def synth_rrrs(
    family: str, settings: dict[str, tuple[float, str]], output: str | None, name: str | None
) -> None:
    """Write a genuinely mobile RRRS linkage of a Table 2 family (checked before it is written).

    The conditions are the catalog's, re-derived from Eq. (25); the linkage is solved and refused
    (exit 2) unless its verdict is mobile.
    """
    from overcon_cli.design.rrrs_check import synthesize
    from overcon_cli.model.errors import OutputError
    from overcon_cli.output.formats import dumps_json, params_yaml

    st = state()
    p = synthesize(st.catalog(), family, {k: v for k, (v, _) in settings.items()}, name)
    typed = {k: t for k, (_, t) in settings.items()}
    text = dumps_json(p.to_mapping("deg")) + "\n" if st.fmt == "json" else params_yaml(p, typed)
    if output:
        try:
            with open(output, "w", encoding="utf-8") as fh:
                fh.write(text)
        except OSError as exc:
            raise OutputError(f"{output}: cannot write: {exc.strerror or exc}") from None
        st.info(f"wrote {output}")
    else:
        click.echo(text, nl=False)


COMMANDS = [check_rrrs, synth_rrrs]
