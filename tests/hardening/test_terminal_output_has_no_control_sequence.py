"""No text from any source reaches the terminal raw: a catalog (``--catalog DIR``) whose condition
name or join mark holds a terminal title (OSC) or clear-screen sequence is shown escaped by
``show``, ``catalog show``, ``catalog list`` and ``enumerate`` in every format (issue 20, case 9),
as user files already were.
"""

from __future__ import annotations

import re

import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from overcon_cli.cli import cli
from overcon_cli.model.text import terminal_text
from tests.hardening.support import hostile_text

# what a terminal acts on: C0 but newline, DEL, C1, and the Unicode line breaks
RAW_CONTROL = re.compile("[\x00-\x09\x0b-\x1f\x7f-\x9f\u2028\u2029]")
FORMATS = ["table", "json", "jsonl", "csv", "markdown", "latex"]
SHOWN = {  # how the OSC sequence reads in each format
    "table": "\\x1b]0;pwned\\x07",
    "csv": "\\x1b]0;pwned\\x07",
    "markdown": "\\\\x1b\\]0;pwned\\\\x07",
    "latex": "\\textbackslash{}x1b]0;pwned\\textbackslash{}x07",
    "json": "\\u001b]0;pwned\\u0007",
    "jsonl": "\\u001b]0;pwned\\u0007",
}
COMMANDS = {
    "show-bonding": ["show", "sg4-M2-P3P4-e1"],
    "show-entry": ["show", "parallel"],
    "catalog-show": ["catalog", "show", "parallel"],
    "catalog-list": ["catalog", "list"],
    "enumerate": ["enumerate", "--mobility", "2"],
}


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("command", sorted(COMMANDS))
@pytest.mark.slow
def test_catalog_text_is_escaped_in_every_format(runner, hostile_catalog, command, fmt):
    res = runner.invoke(cli, ["--catalog", str(hostile_catalog), "--format", fmt, *COMMANDS[command]])
    if res.exit_code == 2 and "format" in res.stderr:  # a command without a table for it
        pytest.skip(res.stderr.strip())
    assert res.exit_code == 0, res.stderr
    assert not RAW_CONTROL.search(res.stdout), repr(RAW_CONTROL.search(res.stdout))
    assert not RAW_CONTROL.search(res.stderr)
    if (command, fmt) != ("catalog-list", "jsonl"):  # whose lines hold kinds and ids only
        assert SHOWN[fmt] in res.stdout  # the text is there, shown as an escape


@given(hostile_text() | st.text(max_size=40))
@example("\x1b]0;x\x07\x1b[2J\x9b31m\u2028\ud800")
def test_terminal_text_holds_nothing_a_terminal_acts_on(text):
    shown = terminal_text(text)
    assert shown.isprintable() and not RAW_CONTROL.search(shown)
    assert terminal_text(shown) == shown
    assert terminal_text(text, keep="\n").split("\n") == [terminal_text(x) for x in text.split("\n")]


@pytest.mark.parametrize("fmt", ["json", "graphml", "gml", "dot", "mjcf"])
def test_an_export_to_stdout_sends_no_control_sequence(runner, tmp_path, fmt):
    from tests.hardening.fuzz_support import good_documents, yaml_quote

    body = good_documents()[1][0].split("\n", 1)[1]
    path = tmp_path / "p.yaml"
    name = yaml_quote("osc \x1b]0;x\x07 csi \x9b2J del \x7f")
    path.write_text(f"name: {name}\n{body}", encoding="utf-8")
    res = runner.invoke(cli, ["export", str(path), "--to", fmt, "-o", "-"])
    assert res.exit_code == 0, res.stderr
    assert not RAW_CONTROL.search(res.stdout.replace("\t", " ")), repr(RAW_CONTROL.search(res.stdout))
