"""Shared pieces of the hardening tests (issue 20): real subprocesses stopped on an event, hostile
text, and strict readers for every document the tool writes.

A signal is sent when a file (stdout, stderr or another output) first holds given bytes: an
event, never a time, so a loaded machine stops the run at the same point. Time limits here are
hang guards only (:func:`tests.support.waiting.wait_until`).
"""

from __future__ import annotations

import os
import signal
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from hypothesis import strategies as st

from tests.hardening.fuzz_support import overcon_argv
from tests.parallel.test_jobs_cli import _session_alive as session_alive
from tests.support.waiting import wait_until

__all__ = [
    "HOSTILE_NAMES",
    "Stopped",
    "hostile_text",
    "run_stopped",
    "session_alive",
]

HOSTILE_NAMES = (
    'x --><worldbody><geom name="injected" type="sphere" size="1"/></worldbody><!-- ',
    "a -- b",
    "ends with -",
    "ctl \x01\x02\x0b\x0c\x1f\x7f\x85\x9b",
    "nonchar \ufffe \uffff",
    "lone \ud800 \udcff",
    "osc \x1b]0;pwned\x07 clear \x1b[2J\x1b[H",
    "bidi \u202e\u2066 sep \u2028\u2029",
    "$x^$ and $\\frac{$",
    '=HYPERLINK("http://x";"y")',
    "@SUM(1+1)",
    "+1+1",
    "-2+3",
    "<b>&amp;</b> | * _ ` [ ] \\ % # { } ~ ^",
)
"""Names that break a format written without escaping (XML, terminal, CSV, Markdown, LaTeX,
matplotlib), one family of trouble each."""


def hostile_text() -> st.SearchStrategy[str]:
    """Text drawn from the troublesome characters of every format, with ordinary letters."""
    pieces = st.sampled_from(
        [
            *("-", "--", "-->", "<!--", "$", "\\", "<", ">", "&", '"', "'", "=", "@", "+", "\t", "\r", "\n"),
            *("\x00", "\x01", "\x1b", "\x7f", "\x85", "\x9b", "\ud800", "\udfff", "\ufffe", "\uffff"),
            *("\u2028", "\u202e", "a", "Z", "名", "😀", " "),
        ]
    )
    return st.lists(pieces, min_size=1, max_size=12).map("".join)


@dataclass
class Stopped:
    """What a stopped run left: exit code, stdout, stderr, and whether the signal was sent."""

    code: int
    stdout: bytes
    stderr: bytes
    sent: bool


def _holds(path: Path | None, fd: int | None, marker: bytes | None) -> bool:
    if marker is None:  # path is a glob pattern: one file matches
        return path is not None and any(path.parent.glob(path.name))
    if fd is not None:
        return marker in os.pread(fd, 1 << 20, 0)  # pread leaves the child's offset alone
    try:
        return path is not None and marker in path.read_bytes()
    except OSError:
        return False


def run_stopped(
    args: list[str],
    cwd: Path,
    marker: bytes | None,
    sig: int = signal.SIGTERM,
    watch: str | Path = "stdout",
    group: bool = False,
) -> Stopped:
    """Run ``overcon ARGS`` in its own session; send ``sig`` (to the whole process group with
    ``group``, as ``timeout`` does) once ``watch`` (``stdout``, ``stderr`` or a file) holds
    ``marker`` (``None``: once a file matches the glob pattern ``watch``); return what it left after it ended, and assert that nothing of it is left running.
    """
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(
            [*overcon_argv(), *args],
            cwd=cwd,
            stdin=subprocess.DEVNULL,
            stdout=out,
            stderr=err,
            start_new_session=True,
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
        )
        fd = {"stdout": out.fileno(), "stderr": err.fileno()}.get(str(watch))
        path = None if fd is not None else Path(cwd, watch)
        sent = False

        def ended() -> bool:  # the signal goes once the marker is out
            nonlocal sent
            if not sent and _holds(path, fd, marker):
                (os.killpg if group else os.kill)(proc.pid, sig)
                sent = True
            return proc.poll() is not None

        try:
            wait_until(ended, f"{args[:4]}... still running", poll_s=0.02)
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        wait_until(lambda: not session_alive(proc.pid), lambda: f"left running: {session_alive(proc.pid)}")
        out.seek(0)
        err.seek(0)
        return Stopped(proc.returncode, out.read(), err.read(), sent)
