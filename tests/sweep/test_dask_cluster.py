"""A sweep on a Dask scheduler and worker started as separate processes gives the local records.

The scheduler and the worker are real ``dask`` processes on 127.0.0.1 (free ports), torn down by
the fixture's finaliser. Start-up waits are generous guards against a hang, not speed checks.
"""

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from overcon_cli.cli import cli

pytest.importorskip("distributed")

pytestmark = pytest.mark.slow

GRID = ["bennett-spherical", "--vary", "alpha46=-170:170:9", "--vary", "h=-1.2:1.2:7", "--samples", "90"]
START_UP = 120.0  # seconds: a hang guard on a loaded machine


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _dask(*args):
    exe = Path(sys.executable).with_name("dask")
    if not exe.exists():
        pytest.skip("no dask command beside this Python")
    return subprocess.Popen(
        [str(exe), *args],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )


def _stop(proc):
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(30)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(30)


@pytest.fixture(scope="module")
def scheduler():
    """``tcp://127.0.0.1:PORT`` of a scheduler with one worker of one thread (stopped afterwards)."""
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    procs = []
    try:
        procs.append(_dask("scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"))
        procs.append(
            _dask(
                "worker",
                address,
                "--nworkers",
                "1",
                "--nthreads",
                "1",
                "--no-dashboard",
                "--host",
                "127.0.0.1",
            )
        )
        _wait_for_worker(address, procs)
        yield address
    finally:
        for p in reversed(procs):
            _stop(p)


def _wait_for_worker(address, procs):
    from distributed import Client

    deadline = time.monotonic() + START_UP
    while True:
        assert all(p.poll() is None for p in procs), "a dask process exited at start-up"
        try:
            with Client(address, timeout=5) as c:
                c.wait_for_workers(1, timeout=max(1.0, deadline - time.monotonic()))
            return
        except (OSError, TimeoutError):
            if time.monotonic() > deadline:
                raise
            time.sleep(0.5)


def _records(d):
    return {p.name: p.read_bytes() for p in sorted(d.glob("part-*"))}


def test_a_sweep_on_a_scheduler_gives_exactly_the_local_records(runner, tmp_path, scheduler):
    here = runner.invoke(
        cli, ["sweep", *GRID, "-o", str(tmp_path / "here"), "--workers", "0", "--partition-size", "10"]
    )
    assert here.exit_code == 0, here.output
    there = runner.invoke(
        cli,
        [
            "sweep",
            *GRID,
            "-o",
            str(tmp_path / "there"),
            "--scheduler",
            scheduler,
            "--partition-size",
            "10",
            "--timeout",
            "60",
            "--format",
            "json",
        ],
    )
    assert there.exit_code == 0, there.output
    assert json.loads(there.stdout)["where"] == f"Dask scheduler {scheduler}"
    assert _records(tmp_path / "there") == _records(tmp_path / "here")
    assert len(_records(tmp_path / "here")) == 7


def test_the_default_local_cluster_gives_the_same_records(runner, tmp_path):
    here = runner.invoke(cli, ["sweep", *GRID, "-o", str(tmp_path / "here"), "--workers", "0"])
    local = runner.invoke(cli, ["sweep", *GRID, "-o", str(tmp_path / "local"), "--format", "json"])
    assert here.exit_code == 0 and local.exit_code == 0, local.output
    assert json.loads(local.stdout)["where"] == "a local Dask cluster"
    assert _records(tmp_path / "local") == _records(tmp_path / "here")
