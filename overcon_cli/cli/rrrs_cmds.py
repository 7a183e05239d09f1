"""``overcon check-rrrs`` and ``synth-rrrs``: RRRS linkages of Section 3."""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING

import click

from overcon_cli.cli import options
from overcon_cli.cli.options import BATCH, FAMILY, accepts, common, set_option
from overcon_cli.cli.state import state

if TYPE_CHECKING:
    from overcon_cli.design.rrrs_check import CheckResult
    from overcon_cli.output.batch import BatchWriter

STDIN = "-"
PLOT_LIMIT = 50  #: files drawn by ``check-rrrs --plot`` (one figure row each)
#: files a worker of ``check-rrrs -j N`` gets at a time: a file takes a few ms and every round trip
#: costs the parent about 1 ms (with 8, the parent took a sixth of a core on 2 cores)
FILES_PER_TASK = 32

__all__ = ["COMMANDS", "check_rrrs", "synth_rrrs"]


def _finite_tol(_: click.Context, __: click.Parameter, value: float) -> float:
    import math

    if not math.isfinite(value) or not 0 < value <= 1e-3:
        raise click.BadParameter(f"must be a finite number in (0, 1e-3], got {value!r}")
    return value


@click.command("check-rrrs", short_help="Loop closure of RRRS linkages: verdict, motion, family.")
@click.argument("files", nargs=-1, required=True, shell_complete=options.complete_files)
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
    help=(
        "Certification tolerance of the samples, relative to the link scale, in (0, 1e-3]: a sample of "
        "the motion is marked closed when its residual is at most this (or the rounding floor). It never "
        "changes the verdict."
    ),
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
    help="Plot joint angles and residual per file, at most 50 files (needs matplotlib).",
)
@options.jobs_option
@common
@accepts(*BATCH)
def check_rrrs(
    files: tuple[str, ...],
    recursive: bool,
    samples: int,
    tol: float,
    table_out: str | None,
    plot_out: str | None,
    n_jobs: int,
) -> None:
    """Numeric loop closure of RRRS linkages: mobile or not, motion range, family (Eqs. 7-26).

    FILES are params.yaml files, '-' for one document on stdin, or directories with --recursive.
    Only regular files of at most 1 MiB are read (a directory, FIFO or device is that input's
    error). Each result is written as soon as it is done, one record per input in input order;
    a bad file gets one line on stderr and an error record, and the others are still checked.

    Exit codes: 0 every file is mobile; 1 some file is not mobile; 2 some file could not be read
    or an output could not be written; 3 internal error; 130 interrupted (Ctrl-C); 141 output
    cut short (broken pipe).
    """
    from overcon_cli.design.parallel import prestart

    prestart(n_jobs, ("overcon_cli.design.rrrs_batch",))  # the workers' server starts beside this set-up
    from overcon_cli.design.parallel import crashed_check, keep_freed_memory, pool_mapper, without_samples
    from overcon_cli.design.rrrs_batch import CheckSettings, check_batch
    from overcon_cli.output import views
    from overcon_cli.output.render import progress

    st = state()
    if files.count(STDIN) > 1:
        raise click.UsageError("'-' (stdin) can be given once")
    settings = CheckSettings.of(st.catalog(), samples, tol)
    keep_freed_memory()  # the checks run in this process with -j 1
    if plot_out:
        from overcon_cli.output.export import require_matplotlib

        require_matplotlib()
    sink = _Sink(views.check_writer(st.fmt, sys.stdout, samples, tol, st.run_info()), table_out, plot_out)
    try:
        with progress(None, "checking") as bar:
            slim = None if table_out or plot_out else without_samples  # what the workers send back
            mapper = pool_mapper(n_jobs, crashed_check, slim, chunk=FILES_PER_TASK)
            for r in check_batch(files, settings, recursive=recursive, read_stdin=_read_stdin, mapper=mapper):
                sink.add(r)
                bar.advance()
    finally:
        sink.close()
    sink.plot()
    click.get_current_context().exit(sink.tally.code())


class _Sink:
    """Where the results of ``check-rrrs`` go: the report, the --table trace, the --plot figure."""

    def __init__(self, writer: BatchWriter, table_out: str | None, plot_out: str | None) -> None:
        from overcon_cli.design.rrrs_batch import Tally
        from overcon_cli.output import views

        self.writer, self.plot_out = writer, plot_out
        self.trace = views.TraceFile(table_out) if table_out else None
        self.plots: list[tuple[str, object]] = []
        self.plotted = 0
        self.tally = Tally()

    def _error(self, text: str, internal: bool = False) -> None:
        state().info(f"error: {text}", always=True)
        if internal:
            self.tally.internal = True
        else:
            self.tally.bad = True

    def add(self, r: CheckResult) -> None:
        """Write one result everywhere it goes; count it."""
        from overcon_cli.design.rrrs_check import display_path
        from overcon_cli.output import views

        st = state()
        self.tally.add(r)
        if r.error:
            st.info(f"error: {r.error}", always=True)
            if st.debug and r.trace:
                click.echo(r.trace.rstrip("\n"), err=True)
        try:
            views.add_check(self.writer, r)
        except (OSError, KeyboardInterrupt):
            raise
        except Exception as exc:  # a bug in rendering one record: keep the batch
            r = _unwritable(r, exc)
            self._error(r.error or "", internal=True)
            views.add_check(self.writer, r)
        if (
            self.trace is not None
            and r.closure is not None
            and not self.trace.write(display_path(r.file), r.closure)
        ):
            self._error(self.trace.error)
        if self.plot_out and r.closure is not None:
            self.plotted += 1
            if self.plotted <= PLOT_LIMIT:  # one figure row per file: keep it (and memory) bounded
                self.plots.append((display_path(r.file), views.small_trace(r.closure)))

    def close(self) -> None:
        """Close the report and the trace."""
        self.writer.close()
        if self.trace is not None:
            self.trace.close()

    def plot(self) -> None:
        """Draw the --plot figure of the files checked (at most PLOT_LIMIT)."""
        if not self.plot_out:
            return
        from overcon_cli.model.errors import OverconError
        from overcon_cli.output.plots import plot_rrrs

        if self.plotted > PLOT_LIMIT:
            state().info(
                f"{self.plot_out}: the plot shows the first {PLOT_LIMIT} of the {self.plotted} files checked"
            )
        try:
            plot_rrrs(self.plots, self.plot_out, title="RRRS loop closure")
        except (OverconError, OSError, ValueError) as exc:
            why = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
            self._error(f"{self.plot_out}: cannot write the plot: {why}")


def _read_stdin() -> bytes | None:
    """Standard input as bytes, at most 1 MiB + 1 (``None`` when it cannot be read)."""
    from overcon_cli.data.safe_yaml import MAX_BYTES

    try:
        stream = getattr(sys.stdin, "buffer", None)
        if stream is not None:
            data: bytes = stream.read(MAX_BYTES + 1)
            return data
        text = sys.stdin.read(MAX_BYTES + 1) if sys.stdin is not None else ""
        return text.encode("utf-8", "surrogateescape")
    except (OSError, ValueError, UnicodeError):
        return None


def _unwritable(r: CheckResult, exc: Exception) -> CheckResult:
    """The error record that replaces a result whose record could not be rendered."""
    from dataclasses import replace

    from overcon_cli.model.errors import one_line

    why = (
        f"{one_line(r.file, 160)}: internal error writing the result ({type(exc).__name__}); please report it"
    )
    return replace(
        r, params=None, closure=None, families=(), table2_rows=(), error=one_line(why, 1000), internal=True
    )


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


@click.command("synth-rrrs", cls=_FamilyHelp, short_help="Write a mobile RRRS linkage of a Table 2 family.")
@click.argument("family", type=FAMILY)
@set_option("settings", "Set a key of the family (see below; angles in degrees), repeatable.")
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
    from overcon_cli.design.rrrs_families import synthesize
    from overcon_cli.kinematics.rrrs.families import SynthesisError
    from overcon_cli.model.errors import OutputError
    from overcon_cli.output.formats import dumps_json, params_yaml

    st = state()
    try:
        p = synthesize(st.catalog(), family, {k: v for k, (v, _) in settings.items()}, name, unit="deg")
    except SynthesisError as exc:
        if exc.key is None:
            raise
        raise SynthesisError(f"--set {exc}", key=exc.key) from None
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
