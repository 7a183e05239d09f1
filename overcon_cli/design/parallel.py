"""An ordered, bounded map over a pool of worker processes (``-j/--jobs`` of batch commands).

:func:`ordered_map` applies ``fn(context, item)`` to every item of an iterable on ``jobs``
processes and yields the results **in input order** as soon as each is next in line, with at
most a fixed window of items in flight: the input is read lazily and never listed, so a batch of
any length runs in bounded memory. ``context`` (a catalog, a seed) is sent once to each worker,
not with every item. ``jobs == 1`` runs in this process, exactly as a plain loop.

Workers ignore SIGINT: Ctrl-C reaches this process alone, which stops the pool (its workers are
terminated, nothing is left running) and lets the ``KeyboardInterrupt`` through; a consumer that
stops early (a closed pipe) stops the pool the same way. A worker process that dies (killed, out
of memory) does not end the batch: each item that was in flight then gets ``on_crash(item, why)``
and a fresh pool takes the rest.

Workers are forked from a fork server that has numpy and ``fn``'s module loaded (a spawned
interpreter where there is no fork server); as with :mod:`multiprocessing`, a script that calls
:func:`ordered_map` with ``jobs > 1`` needs the ``if __name__ == "__main__":`` guard (the
``overcon`` command has it).

>>> list(ordered_map(_power, 2, range(5), jobs=1))
[0, 1, 4, 9, 16]
"""

from __future__ import annotations

import contextlib
import functools
import os
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from typing import TYPE_CHECKING, Any, TypeVar

if TYPE_CHECKING:
    from overcon_cli.design.certification import Certification
    from overcon_cli.design.rrrs_batch import Task
    from overcon_cli.design.rrrs_check import CheckResult
    from overcon_cli.design.verification import Job

__all__ = [
    "CHUNK",
    "WINDOW_PER_JOB",
    "certify_job",
    "crashed_check",
    "keep_freed_memory",
    "ordered_map",
    "pool_mapper",
    "prestart",
    "resolve_jobs",
    "sigint_ignored",
    "without_samples",
]

T = TypeVar("T")
R = TypeVar("R")
C = TypeVar("C")

CHUNK = 8  #: items per task (one round trip to a worker: each costs this process ~1 ms)
_FIRST_CHUNK = 4  #: the first tasks are smaller (doubling up to CHUNK): a short batch is shared out too
WINDOW_PER_JOB = 4  #: tasks in flight per worker: enough to keep each one busy
_context: Any = None  # the worker's copy of ``context``


def resolve_jobs(value: str | int) -> int:
    """``auto`` -> the cores this process may use; else a positive integer.

    >>> resolve_jobs("3"), resolve_jobs("auto") >= 1
    (3, True)
    """
    if value == "auto":
        try:
            return max(1, len(os.sched_getaffinity(0)))
        except (AttributeError, OSError):
            return os.cpu_count() or 1
    n = int(value)
    if n < 1:
        raise ValueError(f"must be a positive integer or 'auto', got {value!r}")
    return n


@contextlib.contextmanager
def sigint_ignored() -> Iterator[None]:
    """Ignore SIGINT while worker processes are started, so that they start with it ignored.

    A terminal's Ctrl-C goes to the whole process group; a worker that ignores it from its
    first instruction never prints a ``KeyboardInterrupt`` traceback, and this process, which
    alone takes the signal, stops them. (A process started while SIGINT is ignored keeps it
    ignored across ``exec``, and Python then installs no handler of its own.)
    """
    import signal

    try:
        old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    except ValueError:  # not the main thread: nothing to do
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def keep_freed_memory() -> None:
    """Let this process keep the memory it frees for its next arrays (glibc's ``malloc``; elsewhere
    nothing is done).

    A check allocates and frees arrays of a few tens of kB by the hundred; by default glibc gives
    the top of the heap back to the system as soon as 128 kB of it is free, so that nearly every
    new array is fresh pages the kernel has to fault in and zero (a third of the time of a check
    went there). With a trim threshold of 32 MiB (and 4 MiB of padding to each extension) the
    heap stays mapped: the peak memory is the same, it is only not handed back between files.
    """
    try:
        import ctypes

        mallopt = ctypes.CDLL(None).mallopt
    except Exception:  # no C library to ask (Windows), or not glibc's (macOS): leave it be
        return
    m_trim_threshold, m_top_pad = -1, -2
    mallopt(m_trim_threshold, 32 << 20)
    mallopt(m_top_pad, 4 << 20)


def _power(context: int, x: int) -> int:
    return int(x**context)


def _init(context: Any) -> None:
    """Worker start-up: keep ``context``; leave Ctrl-C to the parent."""
    import signal

    global _context
    _context = context
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    keep_freed_memory()


def _run_chunk(fn: Callable[[Any, Any], Any], items: list[Any]) -> list[Any]:
    return [fn(_context, x) for x in items]


def _chunks(items: Iterable[T], size: int) -> Iterator[list[T]]:
    """Lists of ``size`` items, the first ones shorter (:data:`_FIRST_CHUNK`, doubling).

    >>> [len(c) for c in _chunks(range(100), 32)], [len(c) for c in _chunks(range(20), 8)]
    ([4, 8, 16, 32, 32, 8], [4, 8, 8])
    """
    n = min(size, _FIRST_CHUNK)
    chunk: list[T] = []
    for x in items:
        chunk.append(x)
        if len(chunk) == n:
            yield chunk
            chunk = []
            n = min(size, 2 * n)
    if chunk:
        yield chunk


def _context_of(modules: tuple[str, ...]) -> Any:
    """The start method's context, with the fork server running (it has ``modules`` loaded)."""
    import multiprocessing

    method = "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"
    ctx = multiprocessing.get_context(method)
    if method == "forkserver":
        from multiprocessing import forkserver

        ctx.set_forkserver_preload(["numpy", *modules])  # only the first start reads it
        with sigint_ignored():  # the server, and so every worker forked from it, ignores Ctrl-C
            forkserver.ensure_running()
    return ctx


def prestart(jobs: int, modules: tuple[str, ...]) -> None:
    """Start the fork server now (``jobs > 1``), so that it loads ``modules`` while this process
    gets ready: its start-up (a new interpreter importing numpy and the work) runs beside the
    caller's own instead of after it."""
    if jobs > 1:
        _context_of(modules)


def _pool(jobs: int, context: Any, modules: tuple[str, ...]) -> Any:
    from concurrent.futures import ProcessPoolExecutor

    ctx = _context_of(modules)
    return ProcessPoolExecutor(max_workers=jobs, mp_context=ctx, initializer=_init, initargs=(context,))


def _stop(pool: Any) -> None:
    """Stop ``pool`` now: cancel what has not started, terminate the workers."""
    procs = list(getattr(pool, "_processes", {}).values())
    results = getattr(pool, "_result_queue", None)  # shutdown() forgets it
    pool.shutdown(wait=False, cancel_futures=True)
    for p in procs:
        if p.is_alive():
            p.terminate()
    for p in procs:
        p.join(5)
    # A worker killed while it sent a result (SIGTERM to the process group, as ``timeout``
    # sends it) leaves the pool's manager thread reading the rest of that message forever, and
    # the interpreter joins that thread at exit: with this process's copy of the pipe's write
    # end closed too, no writer is left and the read ends.
    writer = getattr(results, "_writer", None)
    if writer is not None and not any(p.is_alive() for p in procs):
        with contextlib.suppress(OSError):
            writer.close()


def _flip(on_crash: Callable[[T, str], R], why: str, item: T) -> R:
    return on_crash(item, why)


def _salvage(flying: deque[tuple[list[T], Any]], lost: Callable[[T], R]) -> list[R]:
    """The results of the chunks in flight when the pool broke, in order: those that finished
    keep theirs, the others get ``lost(item)``; ``flying`` is emptied."""
    out: list[R] = []
    while flying:
        batch, fut = flying.popleft()
        done = fut is not None and fut.done() and not fut.cancelled() and fut.exception() is None
        out.extend(fut.result() if done else [lost(x) for x in batch])
    return out


def ordered_map(
    fn: Callable[[C, T], R],
    context: C,
    items: Iterable[T],
    jobs: int,
    on_crash: Callable[[T, str], R] | None = None,
    chunk: int = CHUNK,
    preload: tuple[str, ...] = (),
) -> Iterator[R]:
    """``fn(context, item)`` for every item, in input order, on ``jobs`` worker processes.

    Parameters
    ----------
    fn : callable
        A module-level function (it is sent to the workers by name); it should not raise for an
        item (an exception ends the map, as in a plain loop).
    context : object
        Sent once to each worker (picklable).
    items : iterable
        Read lazily, at most ``jobs * WINDOW_PER_JOB * chunk`` items ahead of the consumer.
    jobs : int
        Worker processes; 1 runs in this process.
    on_crash : callable, optional
        The result of an item whose worker died; without it a dead worker ends the map
        (``concurrent.futures.process.BrokenProcessPool``).
    chunk : int
        Items per task.
    preload : tuple of str
        Modules the work needs beyond ``fn``'s: the fork server imports them once, so that no
        worker has to.
    """
    if jobs <= 1:
        for x in items:
            yield fn(context, x)
        return
    from concurrent.futures.process import BrokenProcessPool

    todo = _chunks(items, chunk)
    window = jobs * WINDOW_PER_JOB
    pool = _pool(jobs, context, (fn.__module__, *preload))
    flying: deque[tuple[list[T], Any]] = deque()
    try:
        while True:
            try:
                while len(flying) < window and (nxt := next(todo, None)) is not None:
                    flying.append((nxt, None))  # listed first: a submit that fails loses it too
                    flying[-1] = (nxt, pool.submit(_run_chunk, fn, nxt))
                if not flying:
                    return
                results = flying[0][1].result()
                flying.popleft()
            except BrokenProcessPool as exc:
                if on_crash is None:
                    raise
                why = f"a worker process died ({exc})"
                results = _salvage(flying, functools.partial(_flip, on_crash, why))
                _stop(pool)
                pool = _pool(jobs, context, (fn.__module__, *preload))
            yield from results
    finally:
        _stop(pool)


def certify_job(context: tuple[int, int, dict[str, Any]], job: Job) -> Certification:
    """``verify``'s work for one job: ``context`` is (seed, trials, shapes), the shapes cache
    shared by the jobs one process certifies (each worker fills its own copy)."""
    seed, trials, shapes = context
    return job.run(seed, trials, shapes)


def _call(fn: Callable[[T], R], item: T) -> R:
    return fn(item)


def _call_then(fns: tuple[Callable[[T], R], Callable[[R], R]], item: T) -> R:
    return fns[1](fns[0](item))


def pool_mapper(
    jobs: int,
    on_crash: Callable[[Any, str], Any] | None = None,
    reduce: Callable[[Any], Any] | None = None,
    chunk: int = CHUNK,
) -> Callable[[Callable[[T], R], Iterable[T]], Iterator[R]]:
    """A ``mapper(function, items)`` shaped like ``map`` that runs on ``jobs`` worker processes
    (:func:`ordered_map`, ``function`` sent once to each worker): results in input order.

    ``reduce``, applied to each result in the worker before it is sent back (``jobs > 1`` only),
    drops what the caller does not need, so less crosses between processes. ``chunk`` items go
    to a worker at a time (more for many cheap items: each round trip costs this process).

    >>> list(pool_mapper(1)(abs, [-1, 2, -3]))
    [1, 2, 3]
    """

    def mapper(fn: Callable[[T], R], items: Iterable[T]) -> Iterator[R]:
        preload = (getattr(fn, "__module__", None) or type(fn).__module__,)  # also a callable object's
        if reduce is None or jobs <= 1:
            return ordered_map(_call, fn, items, jobs, on_crash, chunk, preload)
        return ordered_map(_call_then, (fn, reduce), items, jobs, on_crash, chunk, preload)

    return mapper


def without_samples(r: CheckResult) -> CheckResult:
    """``r`` without the per-sample arrays of its closure (only ``--table`` and ``--plot`` draw
    them; the records come from the summaries), about 40 times smaller to send back.

    >>> from overcon_cli.data.catalog import load_catalog
    >>> from overcon_cli.design.rrrs_batch import CheckSettings, Task, check_one
    >>> r = check_one(Task("examples/mobile.yaml"), CheckSettings.of(load_catalog(), samples=360))
    >>> without_samples(r).to_record() == r.to_record(), len(without_samples(r).closure.alpha13)
    (True, 0)
    """
    import dataclasses

    import numpy as np

    c = r.closure
    if c is None:
        return r
    none, never = np.empty(0), np.empty(0, dtype=bool)
    branches = tuple(
        dataclasses.replace(b, alpha35=none, alpha57=none, residual=none, closed=never) for b in c.branches
    )
    return dataclasses.replace(r, closure=dataclasses.replace(c, alpha13=none, branches=branches))


def crashed_check(task: Task, why: str) -> CheckResult:
    """The ``check-rrrs`` result of an input whose worker process died while it was in flight."""
    from overcon_cli.design.rrrs_check import CheckResult, display_path
    from overcon_cli.model.errors import one_line

    text = f"{one_line(display_path(task.source), 160)}: internal error: {why}; rerun with -j 1"
    return CheckResult(file=task.source, error=one_line(text, 1000), internal=True)
