"""A ``--catalog`` directory's files are read as params files are: regular files only (issue 20,
case 11: a catalog file that was a FIFO made every command wait forever). A FIFO, a device or a
directory in place of a catalog file is refused before it is opened: exit 2, one line naming the
file and what it is, no traceback. Each run is a subprocess with a hang guard (a FIFO would
block a test run in process for good)."""

from __future__ import annotations

import os
import shutil

import pytest

from overcon_cli.data.catalog import FILES, default_root
from tests.hardening.fuzz_support import overcon_argv, run_watched

COMMANDS = [
    ["catalog", "validate"],
    ["enumerate", "--mobility", "2"],
    pytest.param(["show", "sg-3"], marks=pytest.mark.slow),
    pytest.param(["--format", "json", "check-rrrs", "EXAMPLE"], marks=pytest.mark.slow),
]
KINDS = {
    "fifo": "not a regular file (a FIFO (named pipe))",
    "device": "not a regular file (a character device)",
    "directory": "not a regular file (a directory)",
}


def _catalog(tmp_path, kind: str, name: str = "relations.yaml"):
    root = default_root()
    dst = tmp_path / "cat"
    dst.mkdir()
    for f in FILES.values():
        if f != name:
            (dst / f).write_text(root.joinpath(f).read_text(encoding="utf-8"), encoding="utf-8")
    if kind == "fifo":
        os.mkfifo(dst / name)
    elif kind == "device":
        (dst / name).symlink_to(os.devnull)
    else:
        (dst / name).mkdir()
    return dst


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs FIFOs")
@pytest.mark.parametrize("kind", sorted(KINDS))
@pytest.mark.parametrize("command", COMMANDS, ids=lambda c: c[0] if c[0] != "--format" else c[2])
def test_a_catalog_file_that_is_no_regular_file_is_one_line_and_exit_2(tmp_path, kind, command):
    cat = _catalog(tmp_path, kind)
    example = str(shutil.copy("examples/mobile.yaml", tmp_path / "mobile.yaml"))
    args = [a if a != "EXAMPLE" else example for a in command]
    run = run_watched([*overcon_argv(), "--catalog", str(cat), *args], cwd=tmp_path)
    assert run.code == 2, run.stderr
    assert run.stderr.decode() == f"overcon: error: {cat}/relations.yaml: {KINDS[kind]}\n"
    assert run.stdout == b""
