"""Shared pieces of the fuzz suite: good documents with their verdicts, and the batch contract.

The contract a ``check-rrrs`` batch must keep whatever its inputs (issue 10):

* no traceback and no escaped exception; exit code 0, 1 or 2 (2 as soon as an input is bad);
* exactly one record per input, in input order, every record with the same keys;
* a good file's verdict is the one it gets alone, whatever surrounds it;
* one stderr line per error record, without control characters, of bounded length.
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from hypothesis import HealthCheck, settings

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design.rrrs_check import display_path, synthesize
from overcon_cli.kinematics.rrrs import RRRSParams
from tests.conftest import examples
from tests.support.waiting import HANG_GUARD_S as WAIT_GUARD_S

SAMPLES = "360"  # enough for the verdicts of the documents below, fast
VERDICTS = {"mobile", "idle", "rigid", "unassemblable"}
CONTROL = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029]")
FUZZ = settings(  # OVERCON_FUZZ_EXAMPLES=500 (or HYPOTHESIS_PROFILE=explore) for a deeper run
    max_examples=examples(int(os.environ.get("OVERCON_FUZZ_EXAMPLES", "20"))),
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
HANG_GUARD_S = WAIT_GUARD_S
"""A subprocess still running after this long has hung (killed, and its test fails); it is no
speed limit: the slowest command of the suite takes a few seconds even on a loaded machine."""
RIGID = RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0, 1.0, 0.4, 0.7, name="generic")


def yaml_quote(text: str) -> str:
    """``text`` as a YAML double-quoted scalar: printable characters as they are, the others as
    ``\\uXXXX`` / ``\\UXXXXXXXX`` escapes (no surrogate pairs, which YAML does not read)."""
    out = []
    for ch in text:
        if ch in '"\\':
            out.append("\\" + ch)
        elif ch.isprintable():
            out.append(ch)
        else:
            out.append(f"\\u{ord(ch):04x}" if ord(ch) < 0x10000 else f"\\U{ord(ch):08x}")
    return '"' + "".join(out) + '"'


def yaml_of(p: RRRSParams) -> str:
    """A params document of ``p`` (plain YAML 1.2: repr floats, a quoted name)."""
    lines = [f"name: {yaml_quote(p.name)}"]
    lines += [f"{k}: {float(v)!r}" for k, v in p.to_mapping("deg").items() if k not in ("name", "angles")]
    lines.append("angles: deg")
    return "\n".join(lines) + "\n"


@lru_cache(maxsize=1)
def good_documents() -> tuple[tuple[str, str], ...]:
    """``(text, verdict alone)`` of a few good files: two mobile families and a rigid linkage;
    each verdict is what ``check-rrrs`` says of the document alone (read from stdin)."""
    from click.testing import CliRunner

    from overcon_cli.cli import cli

    cat = load_catalog()
    out = []
    for p in (synthesize(cat, "new-asymmetric"), synthesize(cat, "bennett-spherical"), RIGID):
        text = yaml_of(p)
        res = CliRunner().invoke(
            cli, ["--format", "json", "check-rrrs", "--samples", SAMPLES, "-"], input=text
        )
        (rec,) = json.loads(res.stdout)
        assert rec["error"] is None, rec["error"]
        out.append((text, rec["verdict"]))
    assert {v for _, v in out} >= {"mobile", "rigid"}
    return tuple(out)


@dataclass
class Outcome:
    """What one run printed, in a form the contract checks read."""

    code: int
    stdout: str
    stderr: str


def check_batch(
    out: Outcome,
    args: list[str],
    expected: dict[int, str],
    fmt: str = "json",
    must_fail: bool = False,
) -> list[dict[str, Any]]:
    """Assert the batch contract for ``args`` (the inputs, in order); ``expected`` maps the index of
    each good input to its verdict alone. Returns the records."""
    assert "Traceback" not in out.stderr, out.stderr[-2000:]
    assert out.code in (0, 1, 2), (out.code, out.stderr[-500:])
    if fmt == "jsonl":
        lines = out.stdout.split("\n")
        assert lines[-1] == "" and all(ln.strip() for ln in lines[:-1])
        recs = [json.loads(line) for line in lines[:-1]]
    else:
        recs = json.loads(out.stdout)
    assert isinstance(recs, list) and len(recs) == len(args), (len(recs), len(args))
    keys = {frozenset(r) for r in recs}
    assert len(keys) == 1, keys
    for i, (arg, rec) in enumerate(zip(args, recs, strict=True)):
        assert rec["file"] == display_path(arg), (i, rec["file"], arg)
        if rec["error"]:
            assert rec["verdict"] is None and "\n" not in rec["error"]
        else:
            assert rec["verdict"] in VERDICTS, rec["verdict"]
        if i in expected:
            assert rec["verdict"] == expected[i], (arg, rec["verdict"], rec["error"])
    errors = sum(bool(r["error"]) for r in recs)
    lines = out.stderr.splitlines()  # any line break counts (NEL, U+2028, ...)
    assert len(lines) == errors, (errors, lines[:5])
    for line in lines:
        assert not CONTROL.search(line) and len(line) <= 1100, line[:200]
    if errors or must_fail:
        assert out.code == 2, out.code
    else:
        mobile = all(r["verdict"] == "mobile" for r in recs)
        assert out.code == (0 if mobile else 1)
    return recs


def overcon_argv() -> list[str]:
    """The command that runs this checkout's ``overcon`` in a new process."""
    return [sys.executable, "-m", "overcon_cli"]


@dataclass
class Run:
    """A finished subprocess: exit code, output, wall time and peak RSS (MiB, from VmHWM)."""

    code: int
    stdout: bytes
    stderr: bytes
    seconds: float
    peak_mb: float


def _hwm_mb(pid: int) -> float:
    try:
        with open(f"/proc/{pid}/status", "rb") as fh:
            for line in fh:
                if line.startswith(b"VmHWM:"):
                    return int(line.split()[1]) / 1024.0
    except (OSError, ValueError, IndexError):
        pass
    return 0.0


def _default_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def run_watched(
    argv: list[str | bytes],
    cwd: str | os.PathLike[str] | None = None,
    timeout: float = HANG_GUARD_S,
    interrupt_on: bytes | None = None,
    env: dict[str, str] | None = None,
) -> Run:
    """Run ``argv`` with output to temporary files, polling its peak RSS (the child's own
    ``VmHWM``: a fork's copy of this process does not count).

    ``timeout`` is a hang guard only (the child is killed and the test fails after it); no test
    asserts on ``seconds``. With ``interrupt_on`` the child gets SIGINT as soon as its stdout
    holds those bytes (an event, not a time, so a loaded machine interrupts at the same point).
    """
    import tempfile

    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        # a background job (CI, nohup) may ignore SIGINT; the child gets the default back so that
        # Ctrl-C reaches Python as KeyboardInterrupt
        p = subprocess.Popen(
            argv,
            cwd=cwd,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=out,
            stderr=err,
            preexec_fn=_default_sigint if interrupt_on is not None else None,
        )
        peak, sent = 0.0, False
        done = threading.Event()
        while p.poll() is None:
            peak = max(peak, _hwm_mb(p.pid))
            elapsed = time.perf_counter() - start
            # pread leaves the offset the child writes at alone
            if interrupt_on is not None and not sent and interrupt_on in os.pread(out.fileno(), 1 << 16, 0):
                p.send_signal(signal.SIGINT)
                sent = True
            if elapsed > timeout:
                p.kill()
                p.wait()
                raise AssertionError(f"{argv[:4]}... still running after {timeout} s (peak {peak:.0f} MiB)")
            done.wait(0.02)
        seconds = time.perf_counter() - start
        out.seek(0)
        err.seek(0)
        return Run(p.returncode, out.read(), err.read(), seconds, peak)


def write_batch(root: Path, docs: list[tuple[str, bytes]]) -> list[str]:
    """Write ``(name, content)`` files under ``root``; return their paths (as arguments)."""
    paths = []
    for name, data in docs:
        path = root / name
        path.write_bytes(data)
        paths.append(str(path))
    return paths
