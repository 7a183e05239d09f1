"""Ctrl-C (SIGINT to the process group, as a terminal sends it) and SIGTERM stop a sweep with every
partition file that exists whole, no traceback from any worker, nothing left running."""

import csv
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from overcon_cli.design.sweep import make_spec, run_partition
from overcon_cli.design.sweep_store import MANIFEST
from tests.support.waiting import HANG_GUARD_S, wait_until

pytestmark = pytest.mark.slow

FAMILY, VARY = "bennett-spherical", ["alpha46=-170:170:200", "h=-1.2:1.2:100"]
GUARD = HANG_GUARD_S  # seconds: a hang guard, not a speed check


def _session(sid):
    """The live processes of session ``sid`` (zombies excluded)."""
    alive = []
    for d in Path("/proc").iterdir():
        try:
            fields = (d / "stat").read_text().rsplit(")", 1)[1].split() if d.name.isdigit() else []
        except OSError:
            continue
        if fields and int(fields[3]) == sid and fields[0] != "Z":
            alive.append(d.name)
    return alive


def _nothing_left(sid):
    wait_until(lambda: not _session(sid), lambda: f"left running: {_session(sid)}")


def _start(out, workers):
    args = [
        sys.executable,
        "-m",
        "overcon_cli",
        "-q",
        "sweep",
        FAMILY,
        "-o",
        str(out),
        "--partition-size",
        "5",
    ]
    for v in VARY:
        args += ["--vary", v]
    return subprocess.Popen(
        [*args, "--workers", workers],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        start_new_session=True,  # its own process group, as a terminal gives a command
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),  # even from a job ignoring it
    )


@pytest.mark.parametrize(("sig", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
@pytest.mark.parametrize("workers", ["0", "1"])
def test_a_stopped_sweep_keeps_whole_partition_files(tmp_path, cat, sig, code, workers):
    if workers != "0":
        pytest.importorskip("distributed")
    out = tmp_path / "d"
    proc = _start(out, workers)

    def three_written():
        assert proc.poll() is None, proc.communicate()
        return len(list(out.glob("part-*"))) >= 3

    wait_until(three_written, "no partition written", poll_s=0.02)
    if sig == signal.SIGINT:
        os.killpg(proc.pid, sig)  # Ctrl-C reaches the whole group: the workers too
    else:
        proc.send_signal(sig)
    _, err = proc.communicate(timeout=GUARD)
    assert proc.returncode == code, err
    assert b"Traceback" not in err and b"--resume" in err
    assert not list(out.glob(".*")), "a temporary file was left"
    _nothing_left(proc.pid)
    spec = make_spec(cat, FAMILY, VARY, partition=5)
    assert json.loads((out / MANIFEST).read_text())["digest"] == spec.digest
    parts = sorted(out.glob("part-*.csv"))
    assert 3 <= len(parts) < spec.size // 5
    for path in parts[:3]:
        start, stop = (int(x) for x in path.stem.split("-")[1:])
        with open(path, newline="") as fh:
            rows = list(csv.DictReader(fh))
        assert [r["outcome"] for r in rows] == [
            r["outcome"] for r in run_partition(spec, start, stop).records
        ]
