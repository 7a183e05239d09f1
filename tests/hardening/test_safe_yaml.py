"""Tests of safe_yaml: every rule, plus fuzzing (pytest + hypothesis).

Run: ``pytest -q tests/hardening/test_safe_yaml.py -p no:xdist``
"""

from __future__ import annotations

import json
import math
import os
import pickle
import socket
import sys
import threading
import tracemalloc
import unicodedata
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from overcon_cli.data import files
from overcon_cli.data.safe_yaml import (
    StrictCSafeLoader,
    StrictSafeLoader,
    parse_text,
    read_bytes,
    read_document,
)
from overcon_cli.model import errors
from overcon_cli.model.errors import InputError as InputFileError
from overcon_cli.model.errors import escape_for_line, short_repr
from tests.conftest import examples

LOADERS = [pytest.param(False, id="python")]
if StrictCSafeLoader is not None:
    LOADERS.append(pytest.param(True, id="libyaml"))
SLOW_PYTHON_LOADERS = [pytest.param(False, id="python", marks=pytest.mark.slow), *LOADERS[1:]]
"""The loaders, the pure-Python one marked slow (for the fuzz tests it makes slow)."""
FUZZ = settings(
    max_examples=examples(150),
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)

GOOD = """name: new-asymmetric
a13: 0.3
a24: 1.0
a35: 0.0
a46: 1.4099646187620487
a57: 0.6
a68: 1.1195855254401357
alpha24: 40.0
alpha46: 65.0
xc: 1.367086899227061
yc: 0.7892879892743543
zc: 0.6310133756887475
angles: deg
"""
GOOD_DATA = yaml.safe_load(GOOD)
PLAIN = (dict, list, str, int, float, bool, type(None))


def assert_plain(obj: object) -> None:
    """Only dict (str keys) / list / str / int / float / bool / None, checked without recursion."""
    todo = [obj]
    while todo:
        x = todo.pop()
        assert type(x) in PLAIN, type(x)
        if isinstance(x, dict):
            assert all(type(k) is str for k in x)
            todo.extend(x.values())
        elif isinstance(x, list):
            todo.extend(x)


def assert_one_line(msg: str) -> None:
    assert "\n" not in msg and "\r" not in msg
    for ch in msg:
        cat = unicodedata.category(ch)
        assert cat[0] != "C" and cat not in ("Zl", "Zp"), (ch, msg)
    assert len(msg) <= errors.PATH_LIMIT + errors.KEY_LIMIT + errors.REASON_LIMIT + 4
    msg.encode("utf-8")  # no lone surrogates: printable on any UTF-8 stream


def refused(text: str, fast: bool, **kw: Any) -> InputFileError:
    with pytest.raises(InputFileError) as info:
        parse_text(text, "f.yaml", fast=fast, **kw)
    assert_one_line(str(info.value))
    return info.value


def write(path: Path, data: bytes | str) -> Path:
    path.write_bytes(data.encode("utf-8") if isinstance(data, str) else data)
    return path


# ------------------------------------------------------------------------- messages


def test_escape_control_and_newlines() -> None:
    assert escape_for_line("a\nb\rc\td\x00e\x1bf\x7f") == "a\\nb\\rc\\td\\x00e\\x1bf\\x7f"
    assert escape_for_line("\u2028\u2029\x85\u202e\u200b\ufeff") == "\\u2028\\u2029\\x85\\u202e\\u200b\\ufeff"
    assert escape_for_line("\ud800") == "\\ud800"
    assert escape_for_line("ünï 名前 😀 [red]x") == "ünï 名前 😀 [red]x"  # printable text and markup kept


def test_escape_truncates_with_ellipsis() -> None:
    assert escape_for_line("x" * 61) == "x" * 59 + "…"
    assert escape_for_line("x" * 60) == "x" * 60
    assert escape_for_line("\n" * 10, 5) == "\\n\\n…"  # never cut inside an escape
    assert escape_for_line("abc", 1) == "…" and escape_for_line("a", 1) == "a"
    with pytest.raises(ValueError):
        escape_for_line("x", 0)


class CountingStr(str):
    """A string that counts the characters read through it (iteration) and whole-string scans
    (``isprintable``, ``translate``, ``encode``, ``replace``): the work of a caller, without a clock."""

    def __new__(cls, value: str) -> CountingStr:
        obj = super().__new__(cls, value)
        obj.read = 0
        obj.scans = 0
        return obj

    def __iter__(self):  # type: ignore[override]
        for ch in super().__iter__():
            self.read += 1
            yield ch

    def _scan(name: str):  # type: ignore[misc]
        def method(self, *args: Any, **kw: Any) -> Any:
            self.scans += 1
            return getattr(str, name)(self, *args, **kw)

        return method

    isprintable = _scan("isprintable")
    translate = _scan("translate")
    encode = _scan("encode")
    replace = _scan("replace")


def test_escape_cost_bounded_by_limit() -> None:
    """A 50 MB string is read for at most ``limit + 1`` characters and never scanned whole."""
    big = CountingStr("y" * 50_000_000)
    assert escape_for_line(big, 60) == "y" * 59 + "…"
    assert big.read <= 61 and big.scans == 0, (big.read, big.scans)


@pytest.mark.slow
@given(st.text(alphabet=st.characters(codec=None), max_size=200), st.integers(1, 100))
@settings(max_examples=examples(300))
def test_escape_property(text: str, limit: int) -> None:
    out = escape_for_line(text, limit)
    assert len(out) <= limit
    assert_one_line(out)
    if text.isprintable() and len(text) <= limit:
        assert out == text
    full = escape_for_line(text, 10_000)
    assert escape_for_line(full, 10_000) == full  # idempotent
    if not out.endswith("…") or full.endswith("…"):
        assert full.startswith(out.rstrip("…"))


def test_short_repr() -> None:
    assert short_repr(10**5000).startswith("<integer of about 5001")
    assert short_repr([[1] * 10] * 10) == "a list of 10 items"
    assert short_repr({"a": 1}) == "a mapping of 1 key"
    assert short_repr("x\n" * 100) == "'" + "x\\n" * 19 + "…'"
    assert short_repr(b"\xff\x00") == "\\xff\\x00"
    assert short_repr(1.5) == "1.5" and short_repr(None) == "None" and short_repr(True) == "True"


@pytest.mark.slow
@given(st.text(max_size=300), st.one_of(st.none(), st.text(max_size=300)), st.text(max_size=600))
@settings(max_examples=examples(200))
def test_error_message_is_one_line(path: str, key: str | None, reason: str) -> None:
    err = InputFileError(path, key, reason)
    assert_one_line(str(err))
    assert (err.path, err.key, err.reason) == (path, key, reason)
    again = pickle.loads(pickle.dumps(err))
    assert str(again) == str(err)


def test_error_message_format() -> None:
    assert str(InputFileError("p.yaml", "a13", "must be a number")) == "p.yaml: a13: must be a number"
    assert str(InputFileError("p.yaml", None, "file is empty")) == "p.yaml: file is empty"
    assert str(InputFileError(b"p\xff.yaml", None, "x")) == "p\\udcff.yaml: x"
    assert str(InputFileError(Path("d") / "p.yaml", "k\n", "r")) == "d/p.yaml: k\\n: r"


# ---------------------------------------------------------------------------- files


def test_regular_file(tmp_path: Path) -> None:
    assert read_document(write(tmp_path / "p.yaml", GOOD)) == GOOD_DATA
    assert read_document(str(tmp_path / "p.yaml").encode()) == GOOD_DATA


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda p: p.mkdir(), "a directory"),
        (lambda p: os.mkfifo(p), "a FIFO"),
    ],
)
def test_not_regular(tmp_path: Path, make: Any, words: str) -> None:
    p = tmp_path / "x.yaml"
    make(p)
    result: list[object] = []
    t = threading.Thread(target=lambda: result.append(_catch(read_document, p)), daemon=True)
    t.start()
    t.join(2.0)
    assert not t.is_alive(), "blocked"
    assert isinstance(result[0], InputFileError) and words in str(result[0])


def _catch(fn: Any, *args: Any, **kw: Any) -> object:
    try:
        return fn(*args, **kw)
    except InputFileError as exc:
        return exc


@pytest.mark.parametrize("dev", ["/dev/zero", "/dev/null", "/dev/urandom"])
def test_devices(dev: str) -> None:
    if not os.path.exists(dev):
        pytest.skip(dev)
    with pytest.raises(InputFileError, match="character device"):
        read_document(dev)


def test_socket(tmp_path: Path) -> None:
    path = tmp_path / "s.yaml"
    s = socket.socket(socket.AF_UNIX)
    try:
        s.bind(str(path))
    except OSError:
        pytest.skip("cannot bind a unix socket here")
    finally:
        s.close()
    with pytest.raises(InputFileError, match="a socket"):
        read_document(path)


def test_missing_and_odd_names(tmp_path: Path) -> None:
    with pytest.raises(InputFileError, match="file not found"):
        read_document(tmp_path / "nope.yaml")
    os.symlink(tmp_path / "nope.yaml", tmp_path / "broken.yaml")
    with pytest.raises(InputFileError, match="broken symbolic link"):
        read_document(tmp_path / "broken.yaml")
    os.symlink(tmp_path / "loop2.yaml", tmp_path / "loop1.yaml")
    os.symlink(tmp_path / "loop1.yaml", tmp_path / "loop2.yaml")
    with pytest.raises(InputFileError, match="symbolic links"):
        read_document(tmp_path / "loop1.yaml")
    os.symlink(tmp_path, tmp_path / "dirlink.yaml")
    with pytest.raises(InputFileError, match="directory"):
        read_document(tmp_path / "dirlink.yaml")
    with pytest.raises(InputFileError, match="too long"):
        read_document(tmp_path / ("x" * 300))
    with pytest.raises(InputFileError, match="NUL"):
        read_document(str(tmp_path / "a\x00b"))
    write(tmp_path / "f", "x")
    with pytest.raises(InputFileError, match="not a directory"):
        read_document(tmp_path / "f" / "p.yaml")
    os.symlink(write(tmp_path / "real.yaml", GOOD), tmp_path / "link.yaml")
    assert read_document(tmp_path / "link.yaml") == GOOD_DATA
    (tmp_path / "new\nline [").mkdir()
    odd = tmp_path / "new\nline [" / "b] \x1b[31m.yaml"  # the path holds "[/b]"
    write(odd, "a: [")
    assert_one_line(str(_catch(read_document, odd)))


def test_an_unreadable_file_is_one_line_saying_permission_denied(tmp_path: Path, monkeypatch) -> None:
    p = write(tmp_path / "p.yaml", GOOD)
    p.chmod(0)
    if os.geteuid() == 0:  # root reads everything (CI runs as root): the kernel's refusal simulated
        import errno

        real = os.open

        def refused(path, *args, **kwargs):
            if os.fspath(path) == os.fspath(p):
                raise PermissionError(errno.EACCES, "Permission denied", os.fspath(path))
            return real(path, *args, **kwargs)

        monkeypatch.setattr(os, "open", refused)
    with pytest.raises(InputFileError, match="permission denied"):
        read_document(p)


def test_size_limit(tmp_path: Path) -> None:
    body = "a: 1\n"
    exact = write(tmp_path / "exact.yaml", body + "#" * (1000 - len(body) - 1) + "\n")
    assert read_document(exact, max_bytes=1000) == {"a": 1}
    over = write(tmp_path / "over.yaml", body + "#" * 1000)
    with pytest.raises(InputFileError, match="too large"):
        read_document(over, max_bytes=1000)
    big = tmp_path / "big.yaml"
    with open(big, "wb") as fh:  # sparse 3 GiB: refused by its size, never read
        fh.truncate(3 << 30)
    tracemalloc.start()
    try:
        with pytest.raises(InputFileError, match=r"too large \(3 MiB|too large \(3221225472|too large"):
            read_document(big)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 1 << 20, peak  # refused by its size: not a byte of the 3 GiB was read


def test_reads_at_most_limit_plus_one() -> None:
    fd = os.open("/dev/zero", os.O_RDONLY)
    try:
        assert len(files.read_at_most(fd, 1001)) == 1001
    finally:
        os.close(fd)
    if os.path.exists("/proc/self/status"):  # a regular file whose st_size (0) lies
        with pytest.raises(InputFileError, match="more than 100 bytes"):
            read_bytes("/proc/self/status", max_bytes=100)


def test_swapped_for_fifo_between_stat_and_open(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    fifo = tmp_path / "late.yaml"
    os.mkfifo(fifo)
    real_stat = os.stat
    regular = real_stat(write(tmp_path / "r.yaml", GOOD))

    def lying_stat(p: Any, *a: Any, **kw: Any) -> Any:
        return regular if os.fspath(p) == str(fifo) else real_stat(p, *a, **kw)

    monkeypatch.setattr(os, "stat", lying_stat)  # the os module safe_yaml uses
    result: list[object] = []
    t = threading.Thread(target=lambda: result.append(_catch(read_bytes, fifo)), daemon=True)
    t.start()
    t.join(2.0)
    assert not t.is_alive(), "open() blocked on a FIFO"
    assert isinstance(result[0], InputFileError) and "FIFO" in str(result[0])


# ----------------------------------------------------------------------------- text


@pytest.mark.parametrize(
    "data, words",
    [
        (b"a: 1\nname: x\x00y\n", "NUL byte at offset 12 (line 2)"),
        (b"a: \xff\n", "not valid UTF-8: byte(s) ff at offset 3"),
        (b"a: \xc0\xaf\n", "not valid UTF-8"),  # overlong '/'
        (b"a: \xed\xa0\x80\n", "not valid UTF-8"),  # encoded surrogate
        (b"a: \xe2\x82", "not valid UTF-8"),  # truncated sequence
        ("a: 1\n".encode("utf-16"), "UTF-16"),
        ("a: 1\n".encode("utf-16-le"), "NUL byte"),
        ("a: 1\n".encode("utf-32"), "UTF-32"),
    ],
)
def test_bad_bytes(tmp_path: Path, data: bytes, words: str) -> None:
    with pytest.raises(InputFileError) as info:
        read_document(write(tmp_path / "b.yaml", data))
    assert words in str(info.value)
    assert_one_line(str(info.value))


def test_bom_crlf_cr(tmp_path: Path) -> None:
    assert read_document(write(tmp_path / "bom.yaml", "\ufeff" + GOOD)) == GOOD_DATA
    assert read_document(write(tmp_path / "crlf.yaml", GOOD.replace("\n", "\r\n"))) == GOOD_DATA
    assert read_document(write(tmp_path / "cr.yaml", GOOD.replace("\n", "\r"))) == GOOD_DATA


@pytest.mark.parametrize("fast", LOADERS)
def test_nul_and_surrogates_in_text(fast: bool) -> None:
    assert "NUL character at line 2" in str(refused("a: 1\nb: \x00", fast))
    assert "lone surrogate U+D800" in str(refused("a: \ud800", fast))
    assert "NUL" in str(refused('a: "x\\0y"', fast))  # through an escape
    assert "NUL" in str(refused('a: "x\\x00y"', fast))
    refused('a: "\\ud800"', fast)  # a lone surrogate escape: libyaml calls it a syntax error
    assert "unacceptable" in str(refused("a: \x07", fast))
    assert parse_text('a: "\\e[31m\\t"', "f", fast=fast) == {"a": "\x1b[31m\t"}  # kept; escaped in messages


# ----------------------------------------------------------------------------- YAML


@pytest.mark.parametrize("fast", LOADERS)
def test_good_document(fast: bool) -> None:
    assert parse_text(GOOD, "p.yaml", fast=fast) == GOOD_DATA
    assert parse_text("", "e", fast=fast) is None
    assert parse_text("# only a comment\n", "e", fast=fast) is None
    assert parse_text("---\n...\n", "e", fast=fast) is None
    assert parse_text("%YAML 1.1\n---\na: 1\n", "e", fast=fast) == {"a": 1}


@pytest.mark.parametrize("fast", LOADERS)
def test_anchors_and_aliases(fast: bool) -> None:
    assert "anchors (&x)" in str(refused("a: &x 1\nb: 2\n", fast))
    assert "aliases (*x)" in str(refused("b: *x\n", fast))
    bomb = ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    for i in range(1, 10):
        prev, cur = chr(ord("a") + i - 1), chr(ord("a") + i)
        bomb.append(f"{cur}: &{cur} [" + ",".join([f"*{prev}"] * 9) + "]")
    tracemalloc.start()
    try:
        err = refused("\n".join(bomb) + "\nname: *j\n", fast)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert len(str(err)) < 200
    assert peak < 4 << 20, peak  # never expanded (9**10 strings would not fit in memory)


@pytest.mark.parametrize("fast", LOADERS)
def test_duplicate_keys(fast: bool) -> None:
    assert (
        str(refused("a13: 1\na24: 2\na13: 3\n", fast))
        == "f.yaml: a13: duplicate key (first at line 1, again at line 3)"
    )
    assert "a.b: duplicate key" in str(refused("a: {b: 1, c: 2, b: 3}\n", fast))
    assert "[1].k: duplicate key" in str(refused("- {k: 1}\n- {k: 1, k: 2}\n", fast))
    assert "duplicate" in str(refused("\"a\": 1\n'a': 2\n", fast))  # same key, different quoting
    assert parse_text("- {k: 1}\n- {k: 2}\n", "f", fast=fast) == [{"k": 1}, {"k": 2}]
    assert parse_text("a: {k: 1}\nb: {k: 1}\n", "f", fast=fast) == {"a": {"k": 1}, "b": {"k": 1}}


def _nest(depth: int) -> str:
    return "a: " + "[" * (depth - 1) + "1" + "]" * (depth - 1)


@pytest.mark.parametrize("fast", LOADERS)
def test_depth(fast: bool) -> None:
    obj = parse_text(_nest(20), "f", fast=fast)
    for _ in range(20 - 1):
        assert isinstance(obj, (dict, list))
        obj = obj["a"] if isinstance(obj, dict) else obj[0]
    assert "nested deeper than 20 levels" in str(refused(_nest(21), fast))
    assert parse_text("a: [[1]]", "f", fast=fast, max_depth=3) == {"a": [[1]]}
    refused("a: [[[1]]]", fast, max_depth=3)


@pytest.mark.parametrize("fast", LOADERS)
@pytest.mark.parametrize(
    "shape",
    [
        "a13: " + "[" * 100_000 + "]" * 100_000,
        "a13: " + "{a: " * 100_000 + "1" + "}" * 100_000,
        "a13:\n  " + "- " * 100_000 + "x\n",
        "".join(" " * i + f"k{i}:\n" for i in range(200)) + " " * 200 + "v: 1\n",
        "[" * 1_000_000,
    ],
)
def test_deep_nesting_never_recurses(fast: bool, shape: str) -> None:
    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(200)  # a recursive composer would fail at once
    try:
        err = refused(shape, fast)
    finally:
        sys.setrecursionlimit(limit)
    assert "nest" in str(err) or "depth" in str(err)


@pytest.mark.parametrize("fast", LOADERS)
def test_node_limit(fast: bool) -> None:
    assert "more than 10 values" in str(refused("[" + ",".join(["0"] * 10) + "]", fast, max_nodes=10))
    assert parse_text("[" + ",".join(["0"] * 9) + "]", "f", fast=fast, max_nodes=10) == [0] * 9
    if fast:  # the default limit (the pure-Python parser would take ~3 s to get there)
        assert "more than 100000 values" in str(refused("[" + "0," * 100_000 + "0]", fast))


@pytest.mark.parametrize("fast", LOADERS)
@pytest.mark.parametrize(
    "text, got",
    [
        ("1: x", "got 1"),
        ("null: x", "got None"),
        ("~: x", "got None"),
        ("true: x", "got True"),
        ("1.5: x", "got 1.5"),
        ("? [a]\n: b", "got a list"),
        ("? {a: 1}\n: b", "got a mapping"),
        ("{[a]: b}", "got a list"),
        ("a: {1: x}", "got 1"),
    ],
)
def test_non_string_keys(fast: bool, text: str, got: str) -> None:
    err = refused(text, fast)
    assert "mapping keys must be strings" in str(err) and got in str(err)


@pytest.mark.parametrize("fast", LOADERS)
def test_quoted_keys_are_strings(fast: bool) -> None:
    assert parse_text("\"1\": x\n'null': y\n", "f", fast=fast) == {"1": "x", "null": "y"}


@pytest.mark.parametrize("fast", LOADERS)
@pytest.mark.parametrize(
    "tag",
    [
        "!!python/object/apply:os.system",
        "!!python/name:os.system",
        "!!binary",
        "!!timestamp",
        "!!set",
        "!!omap",
        "!!int",
        "!!float",
        "!!bool",
        "!!null",
        "!custom",
        "!<tag:evil,2000:x>",
    ],
)
def test_tags_refused(fast: bool, tag: str, tmp_path: Path) -> None:
    marker = tmp_path / "PWNED"
    err = refused(f'a: {tag} ["touch {marker}"]\n', fast)
    assert "is not allowed" in str(err)
    assert not marker.exists()


@pytest.mark.parametrize("fast", LOADERS)
def test_allowed_tags(fast: bool) -> None:
    assert parse_text("a: !!str 040\nb: ! 1:30\nc: !!seq [1]\nd: !!map {x: 1}\n", "f", fast=fast) == {
        "a": "040",
        "b": "1:30",
        "c": [1],
        "d": {"x": 1},
    }


@pytest.mark.parametrize("fast", LOADERS)
def test_one_document(fast: bool) -> None:
    assert "more than one YAML document" in str(refused("a: 1\n---\nb: 2\n", fast))
    assert "more than one YAML document" in str(refused("a: 1\n...\n---\na: 1\n", fast))


NUMBERS = [
    # YAML 1.2 core integers
    ("0", 0),
    ("-0", 0),
    ("+5", 5),
    ("12", 12),
    ("-3", -3),
    ("0o40", 32),
    ("0x1F", 31),
    ("0xff", 255),
    ("1" + "0" * 300, 10**300),
    (str(int(sys.float_info.max)), int(sys.float_info.max)),
    # floats, with or without a dot
    ("1e308", 1e308),
    ("1E5", 1e5),
    ("1e+5", 1e5),
    (".5", 0.5),
    ("-2.", -2.0),
    ("+.5", 0.5),
    ("2.", 2.0),
    ("1.e5", 1e5),
    ("6.02e23", 6.02e23),
    ("-1.5e-3", -1.5e-3),
    ("1e-200", 1e-200),
    ("1e-320", 1e-320),
    ("0e-400", 0.0),
    ("0.0", 0.0),
    ("-0.0", -0.0),
    ("00.5", 0.5),
    ("1.7976931348623157e308", sys.float_info.max),
    # not numbers: strings, exactly as written
    ("1:30", "1:30"),
    ("1_000", "1_000"),
    ("0b101", "0b101"),
    ("yes", "yes"),
    ("no", "no"),
    ("on", "on"),
    ("off", "off"),
    ("y", "y"),
    ("nan", "nan"),
    ("inf", "inf"),
    ("1e", "1e"),
    ("e5", "e5"),
    ("1.2.3", "1.2.3"),
    ("2001-12-14", "2001-12-14"),
    ("１２", "１２"),
    ("١٢٣", "١٢٣"),
    ("0x", "0x"),
    ("0o8", "0o8"),
    ("+", "+"),
    ("-x", "-x"),
    (".", "."),
    ("1 000", "1 000"),
    ("tRUE", "tRUE"),
    ("0X1F", "0X1F"),
    ("0O17", "0O17"),
    # null and booleans
    ("", None),
    ("~", None),
    ("null", None),
    ("Null", None),
    ("NULL", None),
    ("true", True),
    ("True", True),
    ("TRUE", True),
    ("false", False),
    ("False", False),
    ("FALSE", False),
]


@pytest.mark.parametrize("fast", LOADERS)
@pytest.mark.parametrize("text, value", NUMBERS)
def test_plain_scalars(fast: bool, text: str, value: object) -> None:
    got = parse_text(f"a: {text}\n", "f", fast=fast)["a"]  # type: ignore[index]
    assert got == value and type(got) is type(value), (got, value)
    if isinstance(value, float) and value == 0.0:
        assert str(got) == str(value)  # sign of zero kept


@pytest.mark.parametrize("fast", LOADERS)
@pytest.mark.parametrize(
    "text, words",
    [
        ("040", "ambiguous number '040'"),
        ("-040", "ambiguous"),
        ("+007", "ambiguous"),
        ("00", "ambiguous"),
        ("1" + "0" * 400, "integer out of range (401 digits"),
        ("-1" + "0" * 400, "integer out of range"),
        ("1" + "0" * 5000, "integer out of range (5001 digits"),
        ("2" + "0" * 308, "integer out of range"),
        ("0x" + "f" * 300, "integer out of range"),
        ("0o" + "7" * 2000, "integer out of range"),
        ("1e400", "overflows to infinity"),
        ("-1e400", "overflows"),
        ("1.8e308", "overflows"),
        ("1e-400", "underflows to 0"),
        ("-2.5e-400", "underflows"),
        ("0." + "0" * 400 + "1", "underflows"),
        (".inf", "non-finite"),
        ("-.inf", "non-finite"),
        ("+.INF", "non-finite"),
        (".nan", "non-finite"),
        (".NaN", "non-finite"),
    ],
)
def test_refused_numbers(fast: bool, text: str, words: str) -> None:
    err = refused(f"a: {text}\n", fast)
    assert words in str(err), str(err)
    assert str(err).startswith("f.yaml: a: ") and "(line 1, column 4)" in str(err)


@pytest.mark.parametrize("fast", LOADERS)
def test_nonfinite_opt_in(fast: bool) -> None:
    got = parse_text("a: .inf\nb: -.Inf\nc: .nan\n", "f", fast=fast, allow_nonfinite=True)
    assert got["a"] == float("inf") and got["b"] == float("-inf") and math.isnan(got["c"])  # type: ignore[index]


@pytest.mark.parametrize("fast", LOADERS)
def test_quoted_and_block_scalars_stay_strings(fast: bool) -> None:
    assert parse_text("a: '040'\nb: \"1e308\"\nc: |\n  12\nd: >\n  true\n", "f", fast=fast) == {
        "a": "040",
        "b": "1e308",
        "c": "12\n",
        "d": "true\n",
    }


def test_yaml_load_with_the_loader_class() -> None:
    assert yaml.load(GOOD, Loader=StrictSafeLoader) == GOOD_DATA
    with pytest.raises(InputFileError, match="<string>: a: duplicate"):
        yaml.load("a: 1\na: 2\n", Loader=StrictSafeLoader)
    with pytest.raises(TypeError):
        StrictSafeLoader("a: 1").get_single_node()


@pytest.mark.parametrize("fast", LOADERS)
def test_no_pyyaml_composer_resolver_or_constructor(fast: bool, monkeypatch: pytest.MonkeyPatch) -> None:
    """Only parser events are used: nothing a document names is resolved, constructed or called."""

    def boom(*a: Any, **kw: Any) -> Any:
        raise AssertionError("PyYAML machinery beyond the parser was used")

    for cls, name in [
        (yaml.constructor.BaseConstructor, "construct_object"),
        (yaml.constructor.BaseConstructor, "construct_document"),
        (yaml.composer.Composer, "compose_node"),
        (yaml.resolver.BaseResolver, "resolve"),
    ]:
        monkeypatch.setattr(cls, name, boom)
    assert parse_text(GOOD + "list: [1, {a: b}]\n", "f", fast=fast) == {**GOOD_DATA, "list": [1, {"a": "b"}]}


def test_huge_labels_are_cheap() -> None:
    """Each label is read for at most its limit + 1 characters and never scanned whole."""
    labels = [CountingStr(c * k) for c, k in (("p", 50_000_000), ("k", 10_000_000), ("r", 10_000_000))]
    err = InputFileError(*labels)
    assert len(str(err)) < 500
    limits = (errors.PATH_LIMIT, errors.KEY_LIMIT, errors.REASON_LIMIT)
    work = [(x.read, x.scans) for x in labels]
    assert all(r <= k + 1 and n == 0 for (r, n), k in zip(work, limits, strict=True)), work


def test_loaders_agree_on_good_params() -> None:
    if StrictCSafeLoader is None:
        pytest.skip("no libyaml")
    for doc in (
        GOOD,
        GOOD.replace("\n", "\r\n"),
        "\ufeff" + GOOD,
        "{" + GOOD.strip().replace("\n", ", ") + "}",
    ):
        assert parse_text(doc, "f", fast=True) == parse_text(doc, "f", fast=False) == GOOD_DATA


# ------------------------------------------------------------------------------ fuzz

_TEXT = st.text(
    alphabet=st.characters(
        blacklist_categories=("Cs", "Cc", "Cf", "Co", "Cn", "Zl", "Zp"), blacklist_characters="\x85\ufeff"
    )
    | st.sampled_from("\n\t\x01\x1b"),
    max_size=12,
)
_JSON = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(-(2**63), 2**63)
    | _TEXT
    | st.floats(allow_nan=False, allow_infinity=False, width=64),
    lambda kids: st.lists(kids, max_size=4) | st.dictionaries(_TEXT, kids, max_size=4),
    max_leaves=12,
)


def _depth(obj: object) -> int:
    best, todo = 0, [(obj, 0)]
    while todo:
        x, d = todo.pop()
        if isinstance(x, (list, dict)):
            d += 1
            best = max(best, d)
            todo.extend((v, d) for v in (x.values() if isinstance(x, dict) else x))
    return best


@pytest.mark.parametrize("fast", SLOW_PYTHON_LOADERS)
@given(data=_JSON)
@FUZZ
@pytest.mark.slow
def test_json_documents_round_trip(fast: bool, data: object) -> None:
    """JSON is YAML 1.2: any JSON text (within the limits) reads back as the same value."""
    assume(_depth(data) <= 20)
    for text in (json.dumps(data, ensure_ascii=False), json.dumps(data, ensure_ascii=False, indent=1)):
        got = parse_text(text, "j.json", fast=fast)
        assert got == data
        assert_plain(got)


TOKENS = [
    "[",
    "]",
    "{",
    "}",
    ":",
    ": ",
    "-",
    "- ",
    ",",
    "?",
    "? ",
    " ",
    "  ",
    "\n",
    "\r\n",
    "\t",
    "#",
    "'",
    '"',
    "\\",
    "|",
    ">",
    "&a ",
    "*a",
    "&b",
    "*b ",
    "!",
    "!!",
    "!!str ",
    "!!python/object/apply:os.system ",
    "!<x> ",
    "%YAML 1.1\n",
    "%TAG ! tag:x,1:\n",
    "---\n",
    "...\n",
    "a13",
    "name",
    "alpha24",
    "040",
    "1:30",
    "1e308",
    "1_000",
    ".inf",
    "1e400",
    "0x1F",
    "1" + "0" * 400,
    "~",
    "null",
    "true",
    "yes",
    "0.3",
    "-2.",
    ".5",
    "\x00",
    "\ufeff",
    "\u2028",
    "\x85",
    "\ud800",
    "\x1b[31m",
    "[/b]",
    "[red]x",
    "é",
    "名",
    "😀",
    "\\0",
    "\\ud800",
    "\\x85",
    "<<",
    "=",
]
_DOCS = st.lists(st.sampled_from(TOKENS), max_size=40).map("".join)


def _check_outcome(fn: Any, *args: Any, **kw: Any) -> None:
    try:
        obj = fn(*args, **kw)
    except InputFileError as exc:
        assert_one_line(str(exc))
    else:
        assert_plain(obj)
        if isinstance(obj, float):
            assert math.isfinite(obj)


@pytest.mark.parametrize("fast", LOADERS)
@given(doc=_DOCS)
@FUZZ
def test_fuzz_yamlish_documents(fast: bool, doc: str) -> None:
    _check_outcome(parse_text, doc, "fuzz\n.yaml", fast=fast)


@pytest.mark.slow
@given(data=st.binary(max_size=400) | _DOCS.map(lambda s: s.encode("utf-8", "surrogatepass")))
@FUZZ
def test_fuzz_bytes_through_a_file(tmp_path_factory: pytest.TempPathFactory, data: bytes) -> None:
    path = tmp_path_factory.getbasetemp() / "fuzz.yaml"
    path.write_bytes(data)
    _check_outcome(read_document, path)
    _check_outcome(read_document, path, fast=False)


@st.composite
def _mutated_good(draw: st.DrawFn) -> str:
    text = GOOD
    for _ in range(draw(st.integers(1, 6))):
        i = draw(st.integers(0, len(text)))
        op = draw(st.sampled_from(["insert", "delete", "replace"]))
        piece = draw(st.sampled_from(TOKENS) | st.text(max_size=3))
        if op == "insert":
            text = text[:i] + piece + text[i:]
        elif op == "delete":
            text = text[:i] + text[i + draw(st.integers(1, 20)) :]
        else:
            text = text[:i] + piece + text[i + 1 :]
    return text


@pytest.mark.parametrize("fast", SLOW_PYTHON_LOADERS)
@given(doc=_mutated_good())
@FUZZ
def test_fuzz_mutated_params(fast: bool, doc: str) -> None:
    _check_outcome(parse_text, doc, "m.yaml", fast=fast)
