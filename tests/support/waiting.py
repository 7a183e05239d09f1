"""Waiting in a test for something a subprocess does: a hang guard, never a speed limit.

A test that starts a process and waits for an event (a file written, a process gone) polls with
:func:`wait_until`. It fails only when nothing happened for :data:`HANG_GUARD_S`, which no
command of the suite comes near even on a loaded machine: it tells a hang from slowness, it does
not time anything.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TypeVar

import pytest

__all__ = ["HANG_GUARD_S", "wait_until"]

HANG_GUARD_S = 600.0
"""A wait still unfinished after this long has hung (its test fails); no speed limit."""

T = TypeVar("T")


def wait_until(
    done: Callable[[], T],
    what: str | Callable[[], str],
    guard_s: float = HANG_GUARD_S,
    poll_s: float = 0.05,
) -> T:
    """The first truthy value of ``done()``, polled every ``poll_s``; the test fails, saying
    ``what`` (a callable is called for it then), only after ``guard_s`` without one."""
    stop = time.monotonic() + guard_s
    while True:
        got = done()
        if got:
            return got
        if time.monotonic() > stop:
            said = what() if callable(what) else what
            pytest.fail(f"hang guard ({guard_s:g} s): {said}", pytrace=False)
        time.sleep(poll_s)
