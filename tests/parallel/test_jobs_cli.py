"""``-j/--jobs`` of ``verify`` and ``check-rrrs``: the same records and messages in the same order,
Ctrl-C (130) and a closed pipe (141) stop every worker, a bad value is exit 2."""

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from overcon_cli.cli import cli
from tests.support.waiting import wait_until

GUARD = 600.0  # seconds: a hang guard, not a speed check


@pytest.mark.slow
def test_verify_with_two_jobs_writes_what_one_job_writes(runner):
    args = ["--format", "jsonl", "verify", "--mobility", "3", "--group", "4"]
    one = runner.invoke(cli, [*args, "-j", "1"])
    two = runner.invoke(cli, [*args, "-j", "2"])
    assert one.exit_code == two.exit_code == 0, two.output
    assert two.stdout == one.stdout and one.stdout.count("\n") >= 3


ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = [str(ROOT / "examples" / n) for n in ("mobile.yaml", "rigid.yaml")]


@pytest.mark.slow
def test_check_rrrs_with_two_jobs_writes_what_one_job_writes(runner, tmp_path):
    (tmp_path / "bad.yaml").write_text("a13: [1\n")
    (tmp_path / "d").mkdir()
    inputs = [
        *EXAMPLES * 20,
        str(tmp_path / "bad.yaml"),
        str(tmp_path / "none.yaml"),
        str(tmp_path / "d"),
        "-",
    ]
    inputs += EXAMPLES * 5
    stdin = (ROOT / "examples" / "mobile.yaml").read_text()
    for fmt in ("jsonl", "csv", "junit"):
        one = runner.invoke(cli, ["--format", fmt, "check-rrrs", "-j", "1", *inputs], input=stdin)
        two = runner.invoke(cli, ["--format", fmt, "check-rrrs", "--jobs", "2", *inputs], input=stdin)
        assert one.exit_code == two.exit_code == 2
        assert two.stdout == one.stdout and two.stderr == one.stderr
    assert one.stderr.count("error:") == 3


def test_a_check_whose_worker_died_is_an_internal_error_of_that_input():
    from overcon_cli.design.parallel import crashed_check
    from overcon_cli.design.rrrs_batch import Task

    r = crashed_check(Task("a.yaml"), "a worker process died (killed)")
    assert r.internal and r.error.startswith("a.yaml: internal error: a worker process died")
    assert "-j 1" in r.error and r.to_record()["error"] == r.error


@pytest.mark.parametrize("value", ["0", "-2", "x", "1.5", ""])
@pytest.mark.parametrize("command", [["verify", "sg-3"], ["check-rrrs", "examples/mobile.yaml"]])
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
    wait_until(lambda: not _session_alive(proc.pid), f"left running after the stop: pid {proc.pid}'s session")


VERIFY_ALL = ["--format", "jsonl", "verify", "--conditions", "all", "--include-uncertified", "-j", "2"]
CHECK_MANY = ["--format", "jsonl", "check-rrrs", "-j", "2", *EXAMPLES * 3000]
BATCHES = pytest.mark.parametrize("batch", [VERIFY_ALL, CHECK_MANY], ids=["verify", "check-rrrs"])


@pytest.mark.slow
@BATCHES
def test_ctrl_c_stops_a_parallel_batch_with_exit_130_and_no_worker_left(batch):
    proc = _start(batch)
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
@BATCHES
def test_a_closed_pipe_stops_a_parallel_batch_with_exit_141_and_no_worker_left(batch):
    proc = _start(batch)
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
