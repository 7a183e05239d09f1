"""SIGTERM stops a run as Ctrl-C does: the document is closed, one line, exit 143.

``timeout``, CI job limits, ``docker stop`` and supervisors send SIGTERM. While a command runs
(:func:`sigterm_raises`, installed once by the command group), SIGTERM raises :class:`Terminated`
in the main thread. It is a :class:`KeyboardInterrupt`, so every ``finally`` that closes a
document on Ctrl-C closes it on SIGTERM, and code that lets an interrupt through (the batch
loops, the process pool of ``-j``, the Dask sweep) lets this one through too; the command line
then says ``terminated`` and exits with :data:`EXIT_TERMINATED`.

Only the first SIGTERM raises: the ones after it are ignored while the run closes its document
(``timeout`` sends the signal to the process and then to its whole process group, so a process
can get it twice). Worker processes keep the default action (they end), and the run stops what
is left of them as it does on Ctrl-C.

>>> issubclass(Terminated, KeyboardInterrupt), EXIT_TERMINATED
(True, 143)
"""

from __future__ import annotations

import contextlib
import signal
from collections.abc import Iterator
from typing import Any

__all__ = ["EXIT_TERMINATED", "Terminated", "sigterm_raises"]

EXIT_TERMINATED = 128 + signal.SIGTERM  #: what a shell reports for a process SIGTERM stopped


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised in the main thread so that the run stops as on Ctrl-C."""


def _raise_once(signum: int, frame: Any) -> None:
    signal.signal(signal.SIGTERM, signal.SIG_IGN)  # the document is being closed: no second stop
    raise Terminated


@contextlib.contextmanager
def sigterm_raises() -> Iterator[None]:
    """While the block runs, SIGTERM raises :class:`Terminated` (once); the previous handler is
    restored afterwards. Outside the main thread (where handlers cannot be set) nothing changes.
    """
    try:
        old = signal.signal(signal.SIGTERM, _raise_once)
    except ValueError:  # not the main thread
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)
