"""``--format latex`` of hostile text compiles and shows the text: a params name or catalog text
holding ``\\input{...}``, ``$``, ``%``, ``&``, ``#``, braces or control characters can neither run
a command, leave math mode, comment out the rest of a line nor break the table (the escaping of
:mod:`overcon_cli.model.text`, item 3 of issue 20)."""

from __future__ import annotations

import shutil
import subprocess

import pytest

from overcon_cli.cli import cli
from overcon_cli.output.latex import latex_conditions, latex_notation
from tests.hardening.fuzz_support import good_documents, yaml_quote
from tests.hardening.support import HOSTILE_NAMES

INJECTION = "\\input{no-such-file-overcon} }{ $ % & # _ ^ ~ \\\\ \\x"


def _latex(runner, args):
    res = runner.invoke(cli, ["--format", "latex", *args])
    assert res.exit_code in (0, 1), res.stderr
    return res.stdout


def _documents(runner, tmp_path, hostile_catalog):
    body = good_documents()[0][0].split("\n", 1)[1]
    files = []
    for i, name in enumerate([INJECTION, *[n for n in HOSTILE_NAMES if "\ud800" not in n]]):
        path = tmp_path / f"n{i}.yaml"
        path.write_text(f"name: {yaml_quote(name)}\n{body}", encoding="utf-8")
        files.append(str(path))
    cat = ["--catalog", str(hostile_catalog)]
    return [
        _latex(runner, ["check-rrrs", "--samples", "360", *files]),
        _latex(runner, [*cat, "enumerate", "--mobility", "2"]),
        _latex(runner, [*cat, "show", "sg4-M2-P3P4-e1"]),
        _latex(runner, [*cat, "catalog", "list"]),
    ]


def test_no_hostile_text_reaches_latex_as_a_command(runner, tmp_path, hostile_catalog):
    text = "\n".join(_documents(runner, tmp_path, hostile_catalog))
    assert "\\input{" not in text and "\\textbackslash{}input\\{no-such-file-overcon\\}" in text
    assert "\x1b" not in text and "\x07" not in text


def test_math_mode_text_of_a_catalog_stays_in_math_mode():
    assert latex_conditions("a12 = 0$\\input{x}") == "$a_{12} = 0\\$\\backslash{}input\\{x\\}$"
    assert latex_notation("(1 $ \\x)") == "$(1 \\$ \\backslash{}x)$"
    assert latex_notation("\\x%") == "\\textbackslash{}x\\%"


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="no TeX engine installed")
def test_latex_of_hostile_text_compiles(runner, tmp_path, hostile_catalog):
    body = "\n".join(
        d.replace("\\end{table}", "\\end{table}\\clearpage")
        for d in _documents(runner, tmp_path, hostile_catalog)
    )
    doc = "\\documentclass{article}\n\\usepackage[T1]{fontenc}\n\\usepackage[utf8]{inputenc}\n"
    doc += "\\usepackage{booktabs,tabularx,array}\n\\begin{document}\n" + body + "\n\\end{document}\n"
    (tmp_path / "t.tex").write_text(doc, encoding="utf-8")
    run = subprocess.run(
        ["pdflatex", "-no-shell-escape", "-interaction=nonstopmode", "-halt-on-error", "t.tex"],
        cwd=tmp_path,
        capture_output=True,
        timeout=600,
        check=False,
    )
    log = (tmp_path / "t.log").read_text(encoding="latin-1")
    assert run.returncode == 0, log[-3000:]  # a raw \input{no-such-file-overcon} halts it
