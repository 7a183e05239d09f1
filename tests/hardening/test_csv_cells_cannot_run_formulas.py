"""A CSV cell never runs as a spreadsheet formula (issue 20, case 10): a text cell that starts
with ``=``, ``+``, ``-``, ``@``, tab or carriage return gets a leading ``'``; numbers (``-1.5``,
``1.20e-15``, ``-179.500000``) and a lone ``-`` stay as they are. Every CSV the tool writes:
``--format csv`` of reports and batches, the ``check-rrrs --table`` trace, the sweep's partitions.
"""

from __future__ import annotations

import csv
import io
import re
from pathlib import Path

from hypothesis import example, given
from hypothesis import strategies as st

from overcon_cli.cli import cli
from overcon_cli.model.text import csv_cell
from tests.hardening.fuzz_support import good_documents, yaml_quote

TRIGGERS = ("=", "+", "-", "@", "\t", "\r")
NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
FORMULAS = ['=HYPERLINK("http://x";"y")', "@SUM(1+1)", "+1+1", "-2+3", "=1+1"]


def _could_run(cell: str) -> bool:
    """Whether a spreadsheet would take ``cell`` for a formula."""
    return cell.startswith(TRIGGERS) and cell != "-" and not NUMBER.fullmatch(cell)


def _rows(text: str) -> list[list[str]]:
    rows = list(csv.reader(io.StringIO(text, newline="")))
    assert rows and all(len(r) == len(rows[0]) for r in rows)
    return rows


def _hostile_files(tmp_path: Path) -> list[str]:
    body = good_documents()[0][0].split("\n", 1)[1]
    paths = []
    for i, name in enumerate(FORMULAS):
        path = tmp_path / (f"{name.replace('/', '_')}.yaml" if i % 2 else f"f{i}.yaml")
        path.write_text(f"name: {yaml_quote(name)}\n{body}", encoding="utf-8")
        paths.append(str(path.name))
    return paths


def test_a_check_rrrs_csv_has_no_cell_that_runs(runner, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    files = _hostile_files(tmp_path)
    res = runner.invoke(
        cli, ["--format", "csv", "check-rrrs", "--samples", "360", "--table", "t.csv", "--", *files]
    )
    assert res.exit_code == 0, res.stderr
    rows = _rows(res.stdout)
    assert not [c for r in rows for c in r if _could_run(c)]
    names = [r[1] for r in rows[1:]]
    assert names == ["'" + n for n in FORMULAS]  # guarded, otherwise as written
    assert all(float(r[3]) >= 0 for r in rows[1:])  # the residuals stay numbers
    trace = _rows(Path("t.csv").read_text(encoding="utf-8"))
    assert not [c for r in trace for c in r if _could_run(c)]
    assert {r[0] for r in trace[1:]} >= {"'-2+3.yaml", "'@SUM(1+1).yaml"}
    assert any(float(r[2]) < 0 for r in trace[1:])  # negative angles are numbers, unguarded


def test_a_catalog_listing_as_csv_has_no_cell_that_runs(runner, hostile_catalog):
    res = runner.invoke(cli, ["--catalog", str(hostile_catalog), "--format", "csv", "catalog", "list"])
    assert res.exit_code == 0, res.stderr
    rows = _rows(res.stdout)
    assert not [c for r in rows for c in r if _could_run(c)]
    assert ["angular_conditions", "ang-1", '\'=HYPERLINK("http://x")', "Table 3.1"] in rows


def test_an_enumeration_as_csv_keeps_its_numbers(runner):
    res = runner.invoke(cli, ["--format", "csv", "enumerate", "--mobility", "2"])
    rows = _rows(res.stdout)
    assert res.exit_code == 0 and not [c for r in rows for c in r if _could_run(c)]
    assert {r[rows[0].index("ee_dof")] for r in rows[1:]} <= {"1", "2"}


@given(st.text(max_size=20) | st.sampled_from(FORMULAS) | st.floats(allow_nan=False).map(repr))
@example("-1.5")
@example("-")
@example("\t=1")
def test_a_guarded_cell_cannot_run_and_is_the_text_after_its_quote(text):
    guarded = csv_cell(text)
    assert not _could_run(guarded)
    assert guarded in (text, "'" + text)
    assert csv_cell(guarded) == guarded
    if NUMBER.fullmatch(text):
        assert guarded == text
