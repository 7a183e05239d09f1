"""Standard error closed (``2>&-``, cron, supervisors), full (``2>/dev/full``) or a pipe nobody
reads never changes what goes to stdout nor the exit code (issue 20, case 1: check-rrrs,
enumerate and verify exited 3 and printed ``[]``)."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from overcon_cli.output.render import is_terminal
from tests.hardening.fuzz_support import HANG_GUARD_S, good_documents, overcon_argv

COMMANDS = {
    "check-rrrs": ["-v", "--format", "json", "check-rrrs", "--samples", "360", "good.yaml", "missing.yaml"],
    "check-rrrs-table": ["-v", "check-rrrs", "--samples", "360", "good.yaml"],
    "enumerate": ["-v", "--format", "json", "enumerate", "--mobility", "2"],
    "verify": ["-v", "--format", "junit", "verify", "sg-3", "--trials", "1"],
    "bad-option": ["enumerate", "--mobility", "9"],
}


def _run(args: list[str], cwd: Path, stderr: str) -> tuple[int, bytes]:
    """``overcon ARGS`` with stderr ``pipe`` (read), ``closed``, ``full`` or ``unread`` (a pipe
    whose reader is gone)."""
    kw: dict[str, object] = {}
    r = w = None
    if stderr == "pipe":
        kw["stderr"] = subprocess.PIPE
    elif stderr == "closed":
        kw["preexec_fn"] = lambda: os.close(2)
    elif stderr == "full":
        kw["stderr"] = open(os.devnull if not os.path.exists("/dev/full") else "/dev/full", "wb")  # noqa: SIM115
    else:
        r, w = os.pipe()
        os.close(r)
        kw["stderr"] = w
    try:
        p = subprocess.run(
            [*overcon_argv(), *args], cwd=cwd, stdout=subprocess.PIPE, timeout=HANG_GUARD_S, check=False, **kw
        )
    finally:
        if w is not None:
            os.close(w)
        handle = kw.get("stderr")
        if hasattr(handle, "close"):
            handle.close()  # type: ignore[union-attr]
    return p.returncode, p.stdout


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    d = tmp_path_factory.mktemp("stderr")
    d.joinpath("good.yaml").write_text(good_documents()[0][0])
    return d


@pytest.mark.slow
@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_a_closed_full_or_unread_stderr_changes_neither_stdout_nor_the_exit_code(workdir, command):
    args = COMMANDS[command]
    code, out = _run(args, workdir, "pipe")
    assert code in (0, 1, 2) and (out or command == "bad-option")
    for kind in ("closed", "full", "unread"):
        assert _run(args, workdir, kind) == (code, out), kind


def test_a_closed_stream_is_no_terminal():
    import io

    closed = io.StringIO()
    closed.close()
    assert not is_terminal(None) and not is_terminal(closed) and not is_terminal(object())


def test_stderr_written_through_the_cli_never_raises(runner, monkeypatch):
    """In process: a stderr whose every write fails (a full disk) is dropped, the run goes on."""
    import sys

    from overcon_cli.cli import cli

    class Full:
        encoding, errors = "utf-8", "strict"

        def write(self, text):
            if not isinstance(text, str):
                raise TypeError
            raise OSError(28, "No space left on device")

        def flush(self):
            raise OSError(28, "No space left on device")

        def isatty(self):
            return False

    res = runner.invoke(cli, ["--format", "json", "mobility", "--lambda", "5"])
    before = (res.exit_code, res.stdout)
    seen = {}

    def run_with_full_stderr():
        real = sys.stderr
        sys.stderr = Full()
        try:
            cli.main(["-v", "--format", "json", "mobility", "--lambda", "5"])
        except SystemExit as exc:
            seen["code"] = exc.code
        finally:
            sys.stderr = real

    with runner.isolation() as streams:
        out = streams[0]
        run_with_full_stderr()
        seen["stdout"] = out.getvalue().decode()
    assert (seen["code"], seen["stdout"]) == before
