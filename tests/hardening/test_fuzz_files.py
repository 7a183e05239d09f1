"""Fuzz: file kinds (directories, FIFOs, devices, symbolic links, huge, deep, alias-bomb, NUL,
odd-unicode files, markup and control characters in names) mixed with good files.

Hypothesis picks and orders the kinds (in process, through ``CliRunner``); the whole zoo also
runs in a real ``overcon`` process in each output format, and a real Ctrl-C is sent to one.
"""

from __future__ import annotations

import json
import os
import socket
import subprocess
from pathlib import Path

import pytest
from click.testing import CliRunner
from hypothesis import given
from hypothesis import strategies as st

from overcon_cli.cli import cli
from overcon_cli.design.rrrs_check import display_path
from tests.hardening.fuzz_support import (
    CONTROL,
    FUZZ,
    HANG_GUARD_S,
    SAMPLES,
    Outcome,
    check_batch,
    good_documents,
    overcon_argv,
    run_watched,
)


def _bomb() -> str:
    items = ['&l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    items += [f"&l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]" for i in range(1, 10)]
    return "[" + ", ".join(items) + "]"


@pytest.fixture(scope="module")
def zoo(tmp_path_factory: pytest.TempPathFactory) -> dict[str, tuple[str, str | None]]:
    """Every kind of input: name -> (argument, verdict alone or None for an input that must fail)."""
    root = tmp_path_factory.mktemp("zoo")
    goods = good_documents()
    good, verdict = goods[0]
    rigid, rigid_verdict = goods[2]
    kinds: dict[str, tuple[str, str | None]] = {}

    def put(kind: str, name: str | bytes, data: bytes, v: str | None) -> None:
        path = os.path.join(os.fsencode(root), name if isinstance(name, bytes) else os.fsencode(name))
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as fh:
            fh.write(data)
        kinds[kind] = (os.fsdecode(path), v)

    put("good", "good.yaml", good.encode(), verdict)
    put("rigid", "rigid.yaml", rigid.encode(), rigid_verdict)
    put("markup-name", "[red]x[/b]y.yaml", good.encode(), verdict)  # a directory "[red]x["
    put("newline-name", "new\nline.yaml", good.encode(), verdict)
    put("esc-name", "\x1b[31mansi\x07.yaml", good.encode(), verdict)
    put("bidi-name", "\u202eevil\u200b名前😀.yaml", good.encode(), verdict)
    put("non-utf8-name", b"bad\xff\xfe.yaml", good.encode(), verdict)
    put("bom", "bom.yaml", b"\xef\xbb\xbf" + good.encode(), verdict)
    put("huge", "huge.yaml", good.encode() + b"#" + b"p" * (2 << 20) + b"\n", None)
    put("just-over", "over.yaml", good.encode() + b"#" * ((1 << 20) + 1 - len(good)), None)
    put("deep", "deep.yaml", b"a13: " + b"[" * 100_000 + b"]" * 100_000 + b"\n", None)
    put("deep-block", "deep_block.yaml", b"a13:\n  " + b"- " * 100_000 + b"1\n", None)
    put("bomb", "bomb.yaml", good.replace("a13: ", "a13: " + _bomb() + " #").encode(), None)
    put("nul", "nul.yaml", good.encode() + b"\x00", None)
    put("utf16", "utf16.yaml", good.encode("utf-16"), None)
    put("invalid-utf8", "latin1.yaml", good.encode() + b"# caf\xe9\n", None)
    put("huge-int", "int.yaml", good.replace("a13: ", "a13: 1" + "0" * 5000 + " #").encode(), None)
    put("odd-unicode-key", "key.yaml", good.replace("a13:", "a1\u200b3:").encode(), None)
    put("empty", "empty.yaml", b"", None)
    sparse = root / "sparse.yaml"
    with open(sparse, "wb") as fh:
        fh.truncate(1 << 30)  # 1 GiB of zeros, no disk used
    kinds["sparse-1gib"] = (str(sparse), None)
    (root / "dir.yaml").mkdir()
    kinds["directory"] = (str(root / "dir.yaml"), None)
    os.mkfifo(root / "fifo.yaml")
    kinds["fifo"] = (str(root / "fifo.yaml"), None)
    sock = socket.socket(socket.AF_UNIX)
    sock.bind(str(root / "socket.yaml"))
    sock.close()
    kinds["socket"] = (str(root / "socket.yaml"), None)
    for kind, target in (
        ("link-good", "good.yaml"),
        ("link-dir", "dir.yaml"),
        ("link-zero", "/dev/zero"),
        ("link-fifo", "fifo.yaml"),
        ("link-dangling", "missing.yaml"),
    ):
        os.symlink(target, root / f"{kind}.yaml")
        kinds[kind] = (str(root / f"{kind}.yaml"), verdict if kind == "link-good" else None)
    os.symlink("loop_b.yaml", root / "loop_a.yaml")
    os.symlink("loop_a.yaml", root / "loop_b.yaml")
    kinds["link-loop"] = (str(root / "loop_a.yaml"), None)
    kinds["dev-zero"] = ("/dev/zero", None)
    kinds["dev-null"] = ("/dev/null", None)
    kinds["missing"] = (str(root / "missing.yaml"), None)
    kinds["not-a-dir"] = (str(root / "good.yaml" / "child.yaml"), None)
    kinds["name-too-long"] = (str(root / ("n" * 300 + ".yaml")), None)
    kinds["empty-arg"] = ("", None)
    return kinds


def _expected(zoo: dict[str, tuple[str, str | None]], picks: list[str]) -> tuple[list[str], dict[int, str]]:
    args, expected = [], {}
    for k in ["good", *picks, "rigid"]:
        arg, verdict = zoo[k]
        if verdict is not None:
            expected[len(args)] = verdict
        args.append(arg)
    return args, expected


KINDS = [
    "good", "rigid", "markup-name", "newline-name", "esc-name", "bidi-name", "non-utf8-name", "bom",
    "huge", "just-over", "deep", "deep-block", "bomb", "nul", "utf16", "invalid-utf8", "huge-int",
    "odd-unicode-key", "empty", "sparse-1gib", "directory", "fifo", "socket", "link-good", "link-dir",
    "link-zero", "link-fifo", "link-dangling", "link-loop", "dev-zero", "dev-null", "missing",
    "not-a-dir", "name-too-long", "empty-arg",
]  # fmt: skip


@pytest.mark.slow
@FUZZ
@given(st.lists(st.sampled_from(KINDS), min_size=1, max_size=8), st.sampled_from(["json", "jsonl"]))
def test_any_mix_of_file_kinds_keeps_the_contract(zoo, picks, fmt):
    args, expected = _expected(zoo, picks)
    res = CliRunner().invoke(cli, ["--format", fmt, "check-rrrs", "--samples", SAMPLES, *args])
    assert res.exception is None or isinstance(res.exception, SystemExit), repr(res.exception)
    must_fail = any(zoo[k][1] is None for k in picks)
    check_batch(Outcome(res.exit_code, res.stdout, res.stderr), args, expected, fmt, must_fail)


@pytest.mark.slow
def test_every_kind_in_a_real_process(zoo, tmp_path):
    """The whole zoo, between good files, in a real process: JSON, JSON Lines, table."""
    args, expected = _expected(zoo, [k for k in KINDS if k not in ("good", "rigid")])
    argv = [*overcon_argv(), "check-rrrs", "--samples", SAMPLES, *(os.fsencode(a) for a in args)]
    for fmt in ("json", "jsonl"):
        run = run_watched([argv[0], *argv[1:3], "--format", fmt, *argv[3:]], cwd=tmp_path)
        assert run.peak_mb < 1024, run.peak_mb
        out = Outcome(run.code, run.stdout.decode("utf-8"), run.stderr.decode("utf-8"))  # strict UTF-8
        recs = check_batch(out, args, expected, fmt, must_fail=True)
        assert [r["file"] for r in recs] == [display_path(a) for a in args]
    run = run_watched(argv, cwd=tmp_path)
    table = run.stdout.decode("utf-8")
    assert run.code == 2 and b"Traceback" not in run.stderr
    assert "[red]x[/b]y.yaml" in table and "\x1b" not in table and "\x07" not in table
    assert all(not CONTROL.search(line) for line in run.stderr.decode("utf-8").splitlines())


def test_a_real_ctrl_c_is_one_line_and_exit_130(tmp_path):
    good, _ = good_documents()[0]
    paths = []
    for i in range(300):
        path = tmp_path / f"g{i:03d}.yaml"
        path.write_text(good)
        paths.append(str(path))
    argv = [*overcon_argv(), "--format", "json", "check-rrrs", "--samples", "20000", *paths]
    run = run_watched(argv, cwd=tmp_path, interrupt_on=b'"verdict"')  # after the first record
    assert run.code == 130, run.code
    assert run.stderr.decode().strip() == "overcon: interrupted"
    recs = json.loads(run.stdout)  # the document is closed: the verdicts so far are kept
    assert 0 < len(recs) < len(paths) and all(r["verdict"] == "mobile" for r in recs)


@pytest.mark.parametrize("fmt", ["json", "table"])
@pytest.mark.slow
def test_a_stdout_that_cannot_encode_the_names_keeps_every_record(zoo, tmp_path, fmt):
    """``PYTHONIOENCODING=ascii``: non-ASCII names are escaped, never a lost record or exit 3."""
    args, expected = _expected(zoo, ["bidi-name", "esc-name", "markup-name", "directory"])
    env = {**os.environ, "PYTHONIOENCODING": "ascii"}
    argv = [*overcon_argv(), "--format", fmt, "check-rrrs", "--samples", SAMPLES, *args]
    run = run_watched(argv, cwd=tmp_path, env=env)
    assert run.code == 2 and b"Traceback" not in run.stderr and len(run.stderr.splitlines()) == 1
    run.stdout.decode("ascii")
    if fmt == "json":
        check_batch(Outcome(run.code, run.stdout.decode(), run.stderr.decode()), args, expected, fmt, True)


@pytest.mark.parametrize(
    "args",
    [
        ["enumerate"],
        ["--format", "csv", "enumerate"],
        ["--format", "jsonl", "check-rrrs", "EXAMPLE"],
        ["check-rrrs", "EXAMPLE"],
        ["catalog", "list"],
    ],
)
@pytest.mark.slow
def test_a_closed_pipe_is_quiet_and_exits_141(args):
    """``overcon ... | head`` where the reader has gone: no message, exit 141 (128 + SIGPIPE),
    never 1 (which says a check failed) as click and rich would have it."""
    example = str(Path(__file__).parents[2] / "examples" / "mobile.yaml")
    r, w = os.pipe()
    os.close(r)  # the reader is gone before the first write
    try:
        argv = [*overcon_argv(), *(example if a == "EXAMPLE" else a for a in args)]
        p = subprocess.run(argv, stdout=w, stderr=subprocess.PIPE, timeout=HANG_GUARD_S, check=False)
    finally:
        os.close(w)
    assert p.returncode == 141 and p.stderr == b"", (p.returncode, p.stderr[-300:])


@pytest.mark.slow
def test_a_reader_that_leaves_mid_document_gives_141():
    """``overcon enumerate --format json | head -c 10``: the document (250 kB) is larger than the
    pipe, the reader leaves after 10 bytes. A partial write must not pass for success (exit 0)."""
    argv = [*overcon_argv(), "--format", "json", "enumerate", "--conditions", "all"]
    p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert p.stdout is not None and p.stderr is not None
    head = p.stdout.read(10)
    p.stdout.close()
    err = p.stderr.read()
    assert p.wait(timeout=HANG_GUARD_S) == 141 and err == b"" and head == b'{\n  "bondi'
