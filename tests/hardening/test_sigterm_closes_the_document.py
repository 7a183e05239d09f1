"""SIGTERM (what ``timeout``, CI job limits and ``docker stop`` send) stops every batch as Ctrl-C
does: the document is closed and parses, one line on stderr, exit 143 (issue 20, case 2).

The subprocess tests send the signal when the first record is out (an event, see
:func:`tests.hardening.support.run_stopped`), to the process alone and to its whole group (as
``timeout`` does: worker processes get it too), and check that nothing is left running.
"""

from __future__ import annotations

import csv
import io
import json
import os
import signal
import xml.dom.minidom
from pathlib import Path

import pytest

from overcon_cli.cli import cli
from overcon_cli.cli.signals import EXIT_TERMINATED, Terminated
from tests.hardening.fuzz_support import good_documents
from tests.hardening.support import run_stopped

TERMINATED = b"overcon: terminated\n"


def _batch(tmp_path: Path, n: int = 300) -> list[str]:
    good, _ = good_documents()[0]
    names = []
    for i in range(n):
        (tmp_path / f"g{i:03d}.yaml").write_text(good)
        names.append(f"g{i:03d}.yaml")
    return names


def _records(fmt: str, out: bytes) -> int:
    """Parse the document strictly; the number of results it holds."""
    text = out.decode("utf-8")
    if fmt == "json":
        return len(json.loads(text))
    if fmt == "jsonl":
        assert text.endswith("\n")
        return len([json.loads(line) for line in text.splitlines()])
    if fmt == "csv":
        rows = list(csv.reader(io.StringIO(text, newline="")))
        assert rows[0][0] == "file" and all(len(r) == len(rows[0]) for r in rows)
        return len(rows) - 1
    if fmt == "junit":
        doc = xml.dom.minidom.parseString(out)
        cases = doc.getElementsByTagName("testcase")
        assert doc.documentElement.getAttribute("tests") == str(len(cases))
        return len(cases)
    if fmt == "github":
        last = text.splitlines()[-1]
        assert last.startswith("::notice title=overcon check-rrrs::") and last.endswith("passed")
        return int(last.rsplit(" of ", 1)[1].split()[0])
    if fmt == "markdown":
        return sum(line.startswith("| g") for line in text.splitlines())
    if fmt == "latex":
        assert text.rstrip().endswith("\\end{table}")
        return sum(line.startswith("g") and line.endswith("\\\\") for line in text.splitlines())
    assert text.rstrip().endswith("samples") or "└" in text  # table: the bottom rule is written
    return sum(line.startswith("│ g") for line in text.splitlines())


@pytest.mark.slow
@pytest.mark.parametrize("fmt", ["json", "jsonl", "csv", "junit", "github", "table", "markdown", "latex"])
def test_sigterm_mid_check_rrrs_closes_the_document_and_exits_143(tmp_path, fmt):
    names = _batch(tmp_path)
    args = ["--format", fmt, "check-rrrs", "--samples", "20000", "--table", "trace.csv", *names]
    run = run_stopped(args, tmp_path, b"g000.yaml", watch="trace.csv")  # the first file is done
    assert run.sent and run.code == EXIT_TERMINATED, (run.code, run.stderr[-500:])
    assert run.stderr == TERMINATED
    assert 0 < _records(fmt, run.stdout) < len(names)


@pytest.mark.slow
@pytest.mark.parametrize("jobs", ["1", "2"])
def test_sigterm_to_the_process_group_stops_a_parallel_check_with_no_worker_left(tmp_path, jobs):
    names = _batch(tmp_path)
    args = ["--format", "json", "check-rrrs", "-j", jobs, "--samples", "20000", *names]
    run = run_stopped(args, tmp_path, b'"verdict"', group=True)  # as timeout sends it
    assert run.code == EXIT_TERMINATED and run.stderr == TERMINATED, run.stderr[-500:]
    recs = json.loads(run.stdout)
    assert 0 < len(recs) < len(names) and all(r["verdict"] == "mobile" for r in recs)


@pytest.mark.slow
@pytest.mark.parametrize("jobs", ["1", "2"])
def test_sigterm_mid_verify_closes_the_junit_document(tmp_path, jobs):
    args = ["-v", "--format", "junit", "verify", "--conditions", "all", "--include-uncertified", "-j", jobs]
    run = run_stopped(args, tmp_path, b": certified", watch="stderr", group=True)
    assert run.code == EXIT_TERMINATED, run.stderr[-500:]
    assert run.stderr.endswith(TERMINATED) and run.stderr.count(b"terminated") == 1
    doc = xml.dom.minidom.parseString(run.stdout)
    assert doc.getElementsByTagName("testcase")


@pytest.mark.slow
@pytest.mark.parametrize("workers", ["0", "1"])
def test_sigterm_to_the_process_group_stops_a_sweep_with_one_line(tmp_path, workers):
    if workers != "0":
        pytest.importorskip("distributed")
    args = ["-q", "sweep", "bennett-spherical", "-o", "d", "--partition-size", "5", "--workers", workers]
    args += ["--vary", "alpha46=-170:170:200", "--vary", "h=-1.2:1.2:100"]
    run = run_stopped(args, tmp_path, None, watch="d/part-*", group=True)  # a partition is written
    assert run.code == EXIT_TERMINATED, run.stderr[-500:]
    (line,) = run.stderr.decode().splitlines()
    assert line.startswith("overcon: terminated: the finished partitions are in d")


def test_a_sigterm_in_a_command_is_exit_143_one_line_and_a_closed_document(runner, monkeypatch, tmp_path):
    from overcon_cli.design import rrrs_check

    real = rrrs_check.check_input
    calls = []

    def second_is_terminated(*a, **k):
        calls.append(1)
        if len(calls) == 2:
            os.kill(os.getpid(), signal.SIGTERM)  # the handler the command group installed
        return real(*a, **k)

    good, _ = good_documents()[0]  # before the patch: computed afresh, it runs check-rrrs too
    monkeypatch.setattr(rrrs_check, "check_input", second_is_terminated)
    paths = []
    for i in range(3):
        (tmp_path / f"p{i}.yaml").write_text(good)
        paths.append(str(tmp_path / f"p{i}.yaml"))
    res = runner.invoke(cli, ["--format", "json", "check-rrrs", "--samples", "360", *paths])
    assert res.exit_code == EXIT_TERMINATED and res.stderr == TERMINATED.decode()
    assert len(json.loads(res.stdout)) == 1
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL  # put back after the run


def test_terminated_is_an_interrupt_so_every_cleanup_of_ctrl_c_runs():
    assert issubclass(Terminated, KeyboardInterrupt) and not issubclass(Terminated, Exception)


def test_exit_143_is_documented_in_the_help_and_the_readme(runner):
    res = runner.invoke(cli, ["--help"])
    assert res.exit_code == 0 and "143 terminated (SIGTERM)" in " ".join(res.stdout.split())
    readme = Path(__file__).parents[2].joinpath("README.md").read_text(encoding="utf-8")
    assert "| 143 |" in readme
