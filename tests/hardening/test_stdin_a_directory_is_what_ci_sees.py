"""``overcon check-rrrs - < somedir``: Python itself refuses to start when its standard input is a
directory, before any code of overcon runs (issue 20, case 14). No tool written in Python can
turn that into its own message; what CI sees is pinned here and in the README ("Bad input and
limits"): exit 1, nothing on stdout, the interpreter's "<stdin> is a directory" on stderr."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

from tests.hardening.fuzz_support import HANG_GUARD_S, overcon_argv

README = Path(__file__).parents[2] / "README.md"


def test_stdin_a_directory_stops_the_interpreter_before_overcon(tmp_path):
    fd = os.open(tmp_path, os.O_RDONLY)
    try:
        p = subprocess.run(
            [*overcon_argv(), "--format", "json", "check-rrrs", "-"],
            stdin=fd,
            capture_output=True,
            timeout=HANG_GUARD_S,
            check=False,
        )
    finally:
        os.close(fd)
    assert p.returncode == 1 and p.stdout == b""
    assert b"<stdin> is a directory, cannot continue" in p.stderr
    readme = " ".join(README.read_text(encoding="utf-8").split())
    assert "<stdin> is a directory, cannot continue" in readme
