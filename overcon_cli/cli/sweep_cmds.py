"""``overcon sweep``: classify a grid of linkages of an RRRS family, on Dask."""

from __future__ import annotations

from typing import Any

import click

from overcon_cli.cli.options import FAMILY, accepts, common, set_option
from overcon_cli.cli.signals import EXIT_TERMINATED, Terminated
from overcon_cli.cli.state import state

__all__ = ["COMMANDS", "sweep"]

PLOT_LIMIT = 10**7  #: points the map can draw (one byte each while the sweep runs)


@click.command("sweep", short_help="Classify a grid of linkages of an RRRS family (Dask).")
@click.argument("family", type=FAMILY)
@click.option(
    "--vary",
    "varies",
    multiple=True,
    required=True,
    metavar="KEY=LO:HI:N",
    help="Vary a settable key over N evenly spaced values from LO to HI (repeatable; angles in degrees).",
)
@set_option("sets", "Fix a settable key (repeatable); the others keep the family's defaults.")
@click.option(
    "-o",
    "--output",
    "out",
    type=click.Path(file_okay=False),
    required=True,
    metavar="DIR",
    help="Directory of the records: manifest.json and one file per partition.",
)
@click.option(
    "--store",
    "store_fmt",
    type=click.Choice(["csv", "jsonl", "parquet"]),
    default="csv",
    show_default=True,
    help="Format of the partition files (parquet needs pyarrow).",
)
@click.option("--resume", is_flag=True, help="Finish a sweep in DIR: skip the partitions it holds.")
@click.option(
    "--samples",
    type=click.IntRange(8, 100_000),
    default=360,
    show_default=True,
    help="Samples of alpha13 per linkage (as in check-rrrs; the verdict does not depend on it).",
)
@click.option(
    "--partition-size",
    "partition",
    type=int,
    default=1000,
    show_default=True,
    help="Linkages per task and per partition file.",
)
@click.option(
    "--workers",
    type=click.IntRange(0, 4096),
    default=None,
    help="Worker processes of the local Dask cluster [default: one per core]; 0: in this process, no Dask.",
)
@click.option(
    "--scheduler",
    default=None,
    metavar="tcp://HOST:PORT",
    help="Run on an existing Dask cluster instead of a local one.",
)
@click.option(
    "--timeout",
    type=click.FloatRange(0.1, 3600.0),
    default=10.0,
    show_default=True,
    help="Seconds to reach the scheduler and find a worker there.",
)
@click.option(
    "--plot",
    "plot_out",
    type=click.Path(dir_okay=False),
    default=None,
    help="Draw the map of outcomes over the varied keys (.png/.svg/.pdf; needs matplotlib).",
)
@common
@accepts("table", "json")
def sweep(
    family: str,
    varies: tuple[str, ...],
    sets: dict[str, tuple[float, str]],
    out: str,
    store_fmt: str,
    resume: bool,
    samples: int,
    partition: int,
    workers: int | None,
    scheduler: str | None,
    timeout: float,
    plot_out: str | None,
) -> None:
    """Synthesize and classify every linkage of FAMILY on a grid of its settable keys.

    Each grid point is the member of FAMILY with those values (a point where the family has no
    member is recorded as no-member, with the reason); the others get the verdict of check-rrrs,
    whether the input hinge turns fully (full-turn) or not (limited), the motion intervals and
    the ranges of hinges 2 and 3. Records are written to DIR one partition file at a time as
    partitions finish; an interrupted sweep keeps them and --resume finishes it. The outcome
    counts go to stdout.

    Exit codes: 0 done; 2 bad input or option, an output that cannot be written, a scheduler
    that cannot be reached (all before any work); 3 some point could not be computed (a bug);
    130 interrupted (Ctrl-C); 143 terminated (SIGTERM): finished partitions are kept.
    """
    from overcon_cli.design.sweep import OUTCOMES, make_spec
    from overcon_cli.design.sweep_engine import check_address, open_engine, run_sweep
    from overcon_cli.design.sweep_store import SweepStore
    from overcon_cli.output.render import progress

    st = state()
    if scheduler is not None and workers is not None:
        raise click.UsageError("--workers is for the local cluster; give it or --scheduler, not both")
    spec = make_spec(
        st.catalog(), family, varies, {k: v for k, (v, _) in sets.items()}, samples, partition=partition
    )
    if scheduler is not None:
        check_address(scheduler)
    codes = _plot_codes(spec, plot_out)
    store = SweepStore(out, spec, store_fmt)
    store.check(resume)
    ctx = click.get_current_context()
    try:  # SIGTERM raises Terminated (cli/signals.py)
        with open_engine(scheduler, workers, timeout) as engine:
            st.log(f"sweep {spec.digest}: {spec.size} linkages, {engine.workers} worker(s) of {engine.where}")
            done = store.open(resume)
            with progress(spec.size, "sweeping") as bar:
                run = run_sweep(spec, store, engine, done, bar.advance, codes)
    except Terminated:
        st.info(f"terminated: the finished partitions are in {out}; --resume finishes the sweep", always=True)
        ctx.exit(EXIT_TERMINATED)
    except KeyboardInterrupt:
        st.info(f"the finished partitions are in {out}; --resume finishes the sweep", always=True)
        raise
    if plot_out is not None and codes is not None:
        from overcon_cli.model.errors import OutputError

        try:
            _view().plot_map(spec, codes, dict(run.counts), plot_out)
        except (OSError, ValueError) as exc:
            why = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
            raise OutputError(f"{plot_out}: cannot write the map: {why}") from None
        st.info(f"wrote {plot_out}")
    st.emit(_view().summary(spec, run))
    if run.counts[OUTCOMES[-1]]:
        st.info(
            f"error: {run.counts['error']} linkages could not be computed (see their reason)", always=True
        )
        ctx.exit(3)


def _view() -> Any:
    from overcon_cli.output import sweep_view

    return sweep_view


def _plot_codes(spec: Any, plot_out: str | None) -> Any:
    """The outcome array the map is drawn from (``None`` without ``--plot``), checked first."""
    if plot_out is None:
        return None
    from overcon_cli.output.export import require_matplotlib

    require_matplotlib()
    why = _view().check_plottable(spec, plot_out, PLOT_LIMIT)
    if why is not None:
        raise click.UsageError(why)
    import numpy as np

    return np.full(spec.size, _view().NO_DATA, dtype=np.uint8)


COMMANDS = [sweep]
