"""Running a sweep's partitions: in this process, on a local Dask cluster, or on an existing one.

The engines take the partitions as a lazy iterator of index ranges and give back the finished
:class:`~overcon_cli.design.sweep.Partition` objects as they complete (not in order), keeping at
most a fixed window of tasks in flight, so the memory of the driver does not grow with the grid.
Dask (``pip install 'overcon[sweep]'``) is imported only here, and only when a Dask engine is
opened.
"""

from __future__ import annotations

import contextlib
import os
import re
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Any

from overcon_cli.design.sweep import OUTCOMES, SweepSpecError, partitions, run_partition
from overcon_cli.model.errors import DependencyError, escape_for_line

if TYPE_CHECKING:
    from overcon_cli.design.sweep import Partition, SweepSpec
    from overcon_cli.design.sweep_store import SweepStore

__all__ = ["DaskEngine", "InProcess", "SweepRun", "check_address", "cores", "open_engine", "run_sweep"]

_ADDRESS = re.compile(r"(tcp|tls)://(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.-]+):([0-9]{1,5})")
WINDOW_PER_THREAD = 3  #: tasks in flight per worker thread (enough to keep every core busy)


def cores() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def check_address(address: str) -> str:
    """``address`` when it is ``tcp://HOST:PORT`` (or ``tls://``) with a port in 1..65535.

    >>> check_address("tcp://127.0.0.1:8786")
    'tcp://127.0.0.1:8786'
    >>> check_address("127.0.0.1:8786")
    Traceback (most recent call last):
    ...
    overcon_cli.design.sweep.SweepSpecError: --scheduler '127.0.0.1:8786': not tcp://HOST:PORT
    """
    m = _ADDRESS.fullmatch(address)
    if m is None or not 0 < int(m.group(3)) < 65536:
        raise SweepSpecError(f"--scheduler {escape_for_line(repr(address), 120)}: not tcp://HOST:PORT")
    return address


class InProcess:
    """Every partition in this process, one after the other (``--workers 0``; no Dask)."""

    workers = 1
    where = "this process"

    def stream(self, spec: SweepSpec, ranges: Iterable[tuple[int, int]]) -> Iterator[Partition]:
        """The partitions of ``ranges``, each computed when asked for."""
        for start, stop in ranges:
            yield run_partition(spec, start, stop)

    def close(self) -> None:
        """Nothing to release."""


class DaskEngine:
    """Partitions as tasks of a Dask cluster, streamed back with ``as_completed``.

    Parameters
    ----------
    client : distributed.Client
        Connected to the scheduler.
    cluster : distributed.LocalCluster, optional
        The in-process cluster the engine started (closed with the engine).
    """

    def __init__(self, client: Any, cluster: Any = None) -> None:
        self.client, self.cluster = client, cluster
        self.workers = max(1, sum(client.nthreads().values()))
        self.where = (
            "a local Dask cluster" if cluster is not None else f"Dask scheduler {client.scheduler.address}"
        )

    def stream(self, spec: SweepSpec, ranges: Iterable[tuple[int, int]]) -> Iterator[Partition]:
        """Submit ``ranges`` a window at a time; yield each partition as it completes."""
        shared = self.client.scatter(spec, broadcast=True, hash=False)
        todo = iter(ranges)
        pending: set[Any] = set()

        def submit() -> Any:
            nxt = next(todo, None)
            if nxt is None:
                return None
            key = f"overcon-sweep-{spec.digest}-{nxt[0]}"
            fut = self.client.submit(run_partition, shared, nxt[0], nxt[1], key=key, pure=False)
            pending.add(fut)
            return fut

        try:
            first = [f for f in (submit() for _ in range(WINDOW_PER_THREAD * self.workers)) if f is not None]
            flying: Any = _distributed().as_completed(first, loop=self.client.loop)
            for fut in flying:
                part: Partition = fut.result()
                pending.discard(fut)
                fut.release()
                nxt = submit()
                if nxt is not None:
                    flying.add(nxt)
                yield part
        finally:
            if pending:
                with contextlib.suppress(Exception):
                    self.client.cancel(list(pending))
            with contextlib.suppress(Exception):
                shared.release()

    def close(self) -> None:
        """Disconnect; stop the local cluster if this engine started it."""
        with contextlib.suppress(Exception):
            self.client.close(timeout=10)
        if self.cluster is not None:
            with contextlib.suppress(Exception):
                self.cluster.close(timeout=10)


def _connect(distributed: Any, address: str, timeout: float) -> Any:
    """A client of the scheduler at ``address`` that has at least one worker."""
    try:
        client = distributed.Client(address, timeout=timeout, set_as_default=False)
    except (OSError, TimeoutError) as exc:
        why = escape_for_line(str(exc) or type(exc).__name__, 200)
        raise SweepSpecError(f"--scheduler {address}: cannot reach the Dask scheduler ({why})") from None
    try:
        client.wait_for_workers(1, timeout=timeout)
    except (OSError, TimeoutError):
        client.close()
        raise SweepSpecError(
            f"--scheduler {address}: the scheduler has no worker (waited {timeout:g} s)"
        ) from None
    why = _foreign_workers(client)
    if why:
        client.close()
        raise SweepSpecError(f"--scheduler {address}: {why}")
    return client


def overcon_version() -> str:
    """The version of overcon this process runs (asked of every worker before a sweep)."""
    from overcon_cli import __version__

    return __version__


def _foreign_workers(client: Any) -> str:
    """Why the workers cannot run this sweep ('' when each runs this version of overcon)."""
    mine = overcon_version()
    try:
        theirs = client.run(overcon_version)
    except Exception as exc:  # the workers cannot even import overcon
        return f"the workers cannot run overcon ({type(exc).__name__}: {escape_for_line(str(exc), 120)})"
    other = {w: v for w, v in theirs.items() if v != mine}
    if other:
        w, v = next(iter(other.items()))
        return f"worker {w} runs overcon {v}, this is {mine}: the records would not be comparable"
    return ""


class _HeldLogs:
    """A filter on the handlers of Dask's ``distributed`` logger that holds the records back."""

    def __init__(self) -> None:
        self.records: list[Any] = []

    def filter(self, record: Any) -> bool:
        self.records.append(record)
        return False


@contextlib.contextmanager
def held_dask_logs() -> Iterator[None]:
    """Dask's log records of this process, held while the block runs and shown when it ends.

    When the block is interrupted (Ctrl-C, or SIGTERM as :class:`KeyboardInterrupt`) they are
    dropped: the same signal stops the worker processes, and the scheduler's report that a worker
    it lost held data is then expected, not news; the run says why it stopped in one line.
    """
    import logging

    handlers = list(logging.getLogger("distributed").handlers)
    held = _HeldLogs()
    for handler in handlers:
        handler.addFilter(held)
    interrupted = False
    try:
        yield
    except KeyboardInterrupt:
        interrupted = True
        raise
    finally:
        for handler in handlers:
            handler.removeFilter(held)
        if not interrupted:
            for record in held.records:
                for handler in handlers:
                    if record.levelno >= handler.level:
                        handler.handle(record)


def _distributed() -> Any:
    try:
        import distributed
    except ImportError:
        raise DependencyError("overcon sweep needs Dask: pip install 'overcon[sweep]'") from None
    return distributed


@contextlib.contextmanager
def open_engine(
    scheduler: str | None, workers: int | None, timeout: float = 10.0
) -> Iterator[InProcess | DaskEngine]:
    """The engine of a sweep: ``workers == 0`` this process; ``scheduler`` an existing Dask
    cluster; else a local cluster of ``workers`` processes (default one per core).

    Raises
    ------
    SweepSpecError
        The scheduler cannot be reached within ``timeout`` seconds.
    DependencyError
        Dask is needed and not installed.
    """
    if workers == 0 and scheduler is None:
        yield InProcess()
        return
    distributed = _distributed()
    with held_dask_logs():
        yield from _dask_engine(distributed, scheduler, workers, timeout)


def _dask_engine(
    distributed: Any, scheduler: str | None, workers: int | None, timeout: float
) -> Iterator[DaskEngine]:
    """A Dask engine (see :func:`open_engine`), closed when the generator ends."""
    import logging

    cluster = None
    if scheduler is not None:
        client = _connect(distributed, check_address(scheduler), timeout)
    else:
        from overcon_cli.design.parallel import sigint_ignored

        with sigint_ignored():  # its worker processes leave Ctrl-C to this one
            cluster = distributed.LocalCluster(
                n_workers=workers or cores(),
                threads_per_worker=1,
                processes=True,
                host="127.0.0.1",
                dashboard_address="127.0.0.1:0",  # its HTTP server on a free port, never 8787 taken
                worker_dashboard_address=None,
                silence_logs=logging.ERROR,
            )
        client = distributed.Client(cluster, set_as_default=False)
    engine = DaskEngine(client, cluster)
    try:
        yield engine
    finally:
        engine.close()


@dataclass(frozen=True)
class SweepRun:
    """What a finished sweep did: outcome counts over the whole grid, and this run's share."""

    digest: str
    points: int
    counts: Mapping[str, int]
    written: int  #: partitions computed and written by this run
    skipped: int  #: partitions found finished (``--resume``)
    computed: int  #: points classified by this run
    seconds: float
    workers: int
    where: str
    directory: str

    @property
    def rate(self) -> float:
        """Linkages classified per second by this run."""
        return self.computed / self.seconds if self.seconds > 0 else 0.0

    def to_record(self) -> dict[str, Any]:
        """Plain data (the JSON summary of ``overcon sweep``)."""
        return {**asdict(self), "counts": dict(self.counts), "linkages_per_s": self.rate}

    def __repr__(self) -> str:
        return f"SweepRun({self.digest}: {self.points} points, {self.written} partitions written)"


def run_sweep(
    spec: SweepSpec,
    store: SweepStore,
    engine: InProcess | DaskEngine,
    done: set[int],
    advance: Callable[[int], None] = lambda n: None,
    codes: Any = None,
) -> SweepRun:
    """Run every partition of ``spec`` not in ``done`` on ``engine``, writing each to ``store`` as
    it completes; count the outcomes of all (the skipped ones read back from their files).

    ``codes``, when given, is an array of ``spec.size`` small integers that receives each point's
    outcome as its index in :data:`~overcon_cli.design.sweep.OUTCOMES` (for the map).
    """
    import time

    t0 = time.perf_counter()
    counts = dict.fromkeys(OUTCOMES, 0)
    code = {o: i for i, o in enumerate(OUTCOMES)}
    for start, stop in partitions(spec):
        if start in done:
            outs = store.read_outcomes(start, stop)
            for o in outs:
                counts[o] += 1
            if codes is not None:
                codes[start:stop] = [code[o] for o in outs]
            advance(stop - start)
    written = computed = 0
    for part in engine.stream(spec, (r for r in partitions(spec) if r[0] not in done)):
        store.write(part)
        written += 1
        computed += part.stop - part.start
        for r in part.records:
            counts[r["outcome"]] += 1
        if codes is not None:
            codes[part.start : part.stop] = [code[r["outcome"]] for r in part.records]
        advance(part.stop - part.start)
    seconds = time.perf_counter() - t0
    return SweepRun(
        spec.digest,
        spec.size,
        counts,
        written,
        len(done),
        computed,
        seconds,
        engine.workers,
        engine.where,
        str(store.root),
    )
