"""``--format latex`` tables fit the text width: structurally (tabularx of \\linewidth, wide columns
wrap) always, and compiled with pdflatex where a TeX engine is installed (no overfull line)."""

import re
import shutil
import subprocess

import pytest

from overcon_cli.cli import cli

COMMANDS = [
    ["enumerate", "--conditions", "all"],
    ["enumerate", "--mobility", "3", "--ground"],
    ["verify", "ex-9.2", "ex-9.4"],
    ["show", "sg2-M4-P4S5-e1"],
    ["show", "ex-9.4"],
    ["check-rrrs", "examples/mobile.yaml", "examples/rigid.yaml"],
    ["catalog", "list"],
]


WORST_PT = 1.0
"""No line may stick out by more than this (before the fix whole tables ran 440 pt off the page)."""


def _latex(runner, args):
    res = runner.invoke(cli, ["--format", "latex", *args])
    assert res.exit_code in (0, 1), res.output
    return res.stdout


@pytest.mark.parametrize(
    "args",
    [pytest.param(a, marks=pytest.mark.slow) if a[0] == "verify" else a for a in COMMANDS],
    ids=lambda a: "-".join(a[:2]),
)
def test_every_latex_table_is_as_wide_as_the_text_and_wraps_its_wide_columns(runner, args, monkeypatch):
    monkeypatch.chdir(__file__.rsplit("/tests/", 1)[0])
    text = _latex(runner, args)
    assert "\\usepackage{booktabs,tabularx,array}" in text
    tables = re.findall(r"\\begin\{tabularx\}\{\\linewidth\}\{(.*)\}\n", text)
    assert tables and text.count("\\begin{table}") == len(tables)
    assert "\\begin{tabular}{" not in text  # no natural-width table that can run off the page
    for spec in tables:
        assert "X" in spec


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="no TeX engine installed")
def test_latex_tables_compile_without_an_overfull_line(runner, tmp_path, monkeypatch):
    monkeypatch.chdir(__file__.rsplit("/tests/", 1)[0])
    body = "\n".join(_latex(runner, a).replace("\\end{table}", "\\end{table}\\clearpage") for a in COMMANDS)
    doc = "\\documentclass{article}\n\\usepackage[T1]{fontenc}\n\\usepackage{booktabs,tabularx,array}\n"
    doc += "\\begin{document}\n" + body + "\n\\end{document}\n"
    (tmp_path / "t.tex").write_text(doc, encoding="utf-8")
    run = subprocess.run(
        ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "t.tex"],
        cwd=tmp_path,
        capture_output=True,
        timeout=600,
        check=False,
    )
    log = (tmp_path / "t.log").read_text(encoding="latin-1")
    assert run.returncode == 0, log[-3000:]
    over = re.findall(r"Overfull \\hbox \((\d+\.\d+)pt too wide\)", log)
    print("widest overfull line:", max(map(float, over), default=0.0), "pt;", len(over), "lines")
    assert not [w for w in over if float(w) > WORST_PT], over
