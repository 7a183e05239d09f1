"""``-j/--jobs`` of ``verify`` (and ``check-rrrs``): the same records in the same order, Ctrl-C
(130) and a closed pipe (141) stop every worker, a bad value is exit 2."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from overcon_cli.cli import cli

GUARD = 600.0  # seconds: a hang guard, not a speed check


@pytest.mark.slow
def test_verify_with_two_jobs_writes_what_one_job_writes(runner):
    args = ["--format", "jsonl", "verify", "--mobility", "3", "--group", "4"]
    one = runner.invoke(cli, [*args, "-j", "1"])
    two = runner.invoke(cli, [*args, "-j", "2"])
    assert one.exit_code == two.exit_code == 0, two.output
    assert two.stdout == one.stdout and one.stdout.count("\n") >= 3


@pytest.mark.parametrize("value", ["0", "-2", "x", "1.5", ""])
@pytest.mark.parametrize("command", [["verify", "sg-3"]])
def test_a_bad_jobs_value_is_one_line_and_exit_2(runner, command, value):
    r = runner.invoke(cli, [*command, "-j", value])
    assert r.exit_code == 2
    assert len(r.stderr.strip().splitlines()) == 1 and "--jobs" in r.stderr


def _session_alive(sid):
    alive = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                fields = (d / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[3]) == sid and fields[0] != "Z":
                alive.append(int(d.name))
    return alive


def _start(args, **kw):
    cmd = [sys.executable, "-m", "overcon_cli", *args]
    return subprocess.Popen(
        cmd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        start_new_session=True,  # its own process group, as a terminal gives a command
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),  # even from a job ignoring it
        **kw,
    )


def _nothing_left(proc):
    deadline = time.monotonic() + 60
    while _session_alive(proc.pid):
        assert time.monotonic() < deadline, f"left running: {_session_alive(proc.pid)}"
        time.sleep(0.1)


VERIFY_ALL = ["--format", "jsonl", "verify", "--conditions", "all", "--include-uncertified", "-j", "2"]


@pytest.mark.slow
def test_ctrl_c_stops_a_parallel_verify_with_exit_130_and_no_worker_left():
    proc = _start(VERIFY_ALL)
    assert proc.stdout.readline()  # it has started and written a record
    os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C reaches the whole group: the workers too
    try:
        _, err = proc.communicate(timeout=GUARD)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 130
    assert b"Traceback" not in err
    _nothing_left(proc)


@pytest.mark.slow
def test_a_closed_pipe_stops_a_parallel_verify_with_exit_141_and_no_worker_left():
    proc = _start(VERIFY_ALL)
    assert proc.stdout.readline()
    proc.stdout.close()
    try:
        _, err = proc.communicate(timeout=GUARD)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 141, err
    assert b"Traceback" not in err
    _nothing_left(proc)
