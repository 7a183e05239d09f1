"""Fuzz: hostile params documents and values mixed with good files, through ``check-rrrs``.

Hypothesis builds batches of documents (good files, harmless variants of them that must keep
their verdict, values replaced by hostile scalars, random text and bytes, structural attacks)
under hostile file names, and checks the batch contract of :mod:`tests.hardening.fuzz_support` in JSON,
JSON Lines, table and CSV output (in process, through ``click.testing.CliRunner``).
"""

from __future__ import annotations

import json
import math
import tempfile
from pathlib import Path

from click.testing import CliRunner
from hypothesis import given
from hypothesis import strategies as st

from overcon_cli.cli import cli
from overcon_cli.kinematics.rrrs import NUMERIC_KEYS
from tests.hardening.fuzz_support import (
    FUZZ,
    SAMPLES,
    Outcome,
    check_batch,
    good_documents,
    write_batch,
    yaml_quote,
)

HOSTILE_SCALARS = [
    "1e308",
    "1.0e+308",
    "-1.7976931348623157e308",
    "1e400",
    "-1e-400",
    "1e-300",
    "5e-324",
    ".nan",
    ".inf",
    "-.inf",
    "nan",
    "inf",
    "040",
    "-007",
    "0o17",
    "0x" + "f" * 300,
    "1" + "0" * 400,
    "-" + "9" * 5000,
    "0." + "3" * 5000,
    "1:30",
    "1_000",
    "yes",
    "~",
    "",
    "[]",
    "{}",
    "[0.3]",
    "{v: 0.3}",
    "[" * 25 + "]" * 25,
    "&a 0.3",
    "*a",
    "!!python/object/apply:os.system ['touch PWNED']",
    "!!python/name:os.system",
    "!!binary aGVsbG8=",
    "!!float 1",
    "!!set {a}",
    '"\\0"',
    '"\\ud800"',
    '"\\e[31mred\\e[0m"',
    '"[/bold]"',
    "[red]x",
    "'[/b]'",
    "2001-12-14",
    "true",
    "０.３",
    "١.٠",
    '"0.3"',
    "0.3 # comment",
    "| \n  0.3",
    "'unterminated",
    "__import__('os').system('touch PWNED')",
]
KEYS = [*NUMERIC_KEYS, "name", "angles", "a99", "[/b]", "a1\u200b3", "\u043013", "a13\u00a0", "\x1b[31m"]
NAME_CHARS = st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00")
FILE_CHARS = st.characters(blacklist_categories=("Cs",), blacklist_characters="/\x00")

scalar = st.one_of(
    st.sampled_from(HOSTILE_SCALARS),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**400), 10**400).map(str),
    st.text(max_size=40).map(json.dumps),
    st.text(max_size=20),
)


def _lines(text: str) -> list[str]:
    return text.splitlines()


@st.composite
def replaced_value(draw: st.DrawFn) -> tuple[bytes, str | None]:
    """A good document with one key's value (or a new key) set to a hostile scalar."""
    text, _ = draw(st.sampled_from(good_documents()))
    key, value = draw(st.sampled_from(KEYS)), draw(scalar)
    lines = [ln for ln in _lines(text) if not ln.startswith(f"{key}:")]
    lines.insert(draw(st.integers(0, len(lines))), f"{json.dumps(key)}: {value}")
    return ("\n".join(lines) + "\n").encode("utf-8", "surrogatepass"), None


@st.composite
def harmless_variant(draw: st.DrawFn) -> tuple[bytes, str | None]:
    """A good document written differently; its verdict must not change."""
    text, verdict = draw(st.sampled_from(good_documents()))
    lines = _lines(text)
    kind = draw(
        st.sampled_from(["reorder", "crlf", "bom", "comments", "flow", "quoted", "name", "rad", "no-name"])
    )
    if kind == "reorder":
        lines = draw(st.permutations(lines))
    elif kind == "comments":
        lines = ["# params", "---", *(ln + "  # c" for ln in lines), "..."]
    elif kind == "flow":
        lines = ["{" + ", ".join(lines) + "}"]
    elif kind == "quoted":
        lines = ['"' + ln.replace(": ", '": ', 1) for ln in lines]
    elif kind == "name":
        name = draw(st.text(NAME_CHARS, max_size=200))
        lines = [f"name: {yaml_quote(name)}" if ln.startswith("name:") else ln for ln in lines]
    elif kind == "no-name":
        lines = [ln for ln in lines if not ln.startswith("name:")]
    elif kind == "rad":
        out = []
        for ln in lines:
            key, _, val = ln.partition(": ")
            if key in ("alpha24", "alpha46"):
                ln = f"{key}: {math.radians(float(val))!r}"
            out.append("angles: rad" if key == "angles" else ln)
        lines = out
    body = "\n".join(lines) + "\n"
    if kind == "crlf":
        body = body.replace("\n", "\r\n")
    data = body.encode("utf-8")
    return (b"\xef\xbb\xbf" + data if kind == "bom" else data), verdict


def _bomb(levels: int) -> str:
    items = ['&l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    items += [f"&l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]" for i in range(1, levels + 1)]
    return "[" + ", ".join(items) + "]"


@st.composite
def structural(draw: st.DrawFn) -> tuple[bytes, str | None]:
    """Attacks on the reader: depth, aliases, duplicates, size, encodings, several documents."""
    text, _ = draw(st.sampled_from(good_documents()))
    kind = draw(
        st.sampled_from(
            [
                "deep",
                "deep-map",
                "deep-block",
                "bomb",
                "dup",
                "multi",
                "list",
                "keys",
                "nul",
                "utf16",
                "latin1",
            ]
        )
    )
    n = draw(st.integers(19, 20_000))
    if kind == "deep":
        body = "a13: " + "[" * n + "]" * n + "\n" + text
    elif kind == "deep-map":
        body = "a13: " + "{a: " * n + "1" + "}" * n + "\n" + text
    elif kind == "deep-block":
        body = "a13:\n  " + "- " * min(n, 3000) + "1\n"
    elif kind == "bomb":
        body = text.replace("a13: ", "a13: " + _bomb(draw(st.integers(1, 9))) + " #", 1)
    elif kind == "dup":
        line = draw(st.sampled_from(_lines(text)))
        body = text + line + "\n"
    elif kind == "multi":
        body = text + "---\n" + text
    elif kind == "list":
        body = text.replace("a13: ", "a13: [" + "0, " * n + "0] #", 1)
    elif kind == "keys":
        body = text + "".join(f"k{i}: {i}\n" for i in range(n))
    elif kind == "nul":
        k = draw(st.integers(0, len(text)))
        return (text[:k] + "\x00" + text[k:]).encode(), None
    elif kind == "utf16":
        return text.encode(draw(st.sampled_from(["utf-16", "utf-16-le", "utf-32"]))), None
    else:
        return text.replace("name: ", "name: caf\u00e9 ", 1).encode("latin-1"), None
    return body.encode(), None


document = st.one_of(
    harmless_variant(),
    replaced_value(),
    structural(),
    st.text(max_size=300).map(lambda t: (t.encode("utf-8"), None)),
    st.binary(max_size=300).map(lambda b: (b, None)),
)
file_name = st.text(FILE_CHARS, max_size=12)


def _batch(
    docs: list[tuple[bytes, str | None]], names: list[str]
) -> tuple[list[tuple[str, bytes]], dict[int, str]]:
    """Good files around and between the fuzzed ones; the expected verdict of every good one."""
    goods = good_documents()
    files: list[tuple[str, bytes]] = []
    expected: dict[int, str] = {}
    for i, (data, verdict) in enumerate(docs):
        text, v = goods[i % len(goods)]
        expected[len(files)] = v
        files.append((f"{i:02d}-good.yaml", text.encode()))
        if verdict is not None:
            expected[len(files)] = verdict
        files.append((f"{i:02d}-{names[i % len(names)]}.yaml", data))
    expected[len(files)] = goods[0][1]
    files.append(("zz-good.yaml", goods[0][0].encode()))
    return files, expected


def _invoke(fmt: str, paths: list[str]) -> Outcome:
    res = CliRunner().invoke(cli, ["--format", fmt, "check-rrrs", "--samples", SAMPLES, *paths])
    assert res.exception is None or isinstance(res.exception, SystemExit), repr(res.exception)
    return Outcome(res.exit_code, res.stdout, res.stderr)


@FUZZ
@given(
    st.lists(document, min_size=1, max_size=4),
    st.lists(file_name, min_size=1, max_size=4),
    st.sampled_from(["json", "jsonl"]),
)
def test_a_batch_of_hostile_documents_keeps_the_contract(docs, names, fmt):
    with tempfile.TemporaryDirectory() as tmp:
        files, expected = _batch(docs, names)
        paths = write_batch(Path(tmp), files)
        check_batch(_invoke(fmt, paths), paths, expected, fmt)


@FUZZ
@given(
    st.lists(document, min_size=1, max_size=3),
    st.lists(file_name, min_size=1, max_size=3),
    st.sampled_from(["table", "csv"]),
)
def test_table_and_csv_never_pass_raw_control_characters(docs, names, fmt):
    with tempfile.TemporaryDirectory() as tmp:
        files, _ = _batch(docs, names)
        paths = write_batch(Path(tmp), files)
        out = _invoke(fmt, paths)
        assert out.code in (0, 1, 2) and "Traceback" not in out.stderr
        assert not any(ch in out.stdout for ch in "\x1b\x00\r\x07\x08"), repr(out.stdout[:300])
        if fmt == "csv":
            import csv
            import io

            rows = list(csv.reader(io.StringIO(out.stdout)))
            assert len(rows) == 1 + len(paths)
        errors = out.stderr.splitlines()
        assert all("\x1b" not in line for line in errors)


@FUZZ
@given(harmless_variant())
def test_stdin_is_read_like_a_file(doc):
    data, verdict = doc
    res = CliRunner().invoke(cli, ["--format", "json", "check-rrrs", "--samples", SAMPLES, "-"], input=data)
    (rec,) = json.loads(res.stdout)
    assert rec["verdict"] == verdict and res.exit_code in (0, 1)


def test_stdin_over_the_size_limit_is_refused():
    text, _ = good_documents()[0]
    big = text + "#" + "p" * (1 << 20) + "\n"
    res = CliRunner().invoke(cli, ["--format", "json", "check-rrrs", "-"], input=big)
    (rec,) = json.loads(res.stdout)
    assert res.exit_code == 2 and "too large" in rec["error"] and len(res.stderr.splitlines()) == 1
