"""Every command in every output format: real output and its documented exit code, or a one-line
refusal (exit 2) before any work.

The exit codes are the README's (section "Exit codes", and the module docstring of
:mod:`overcon_cli.cli.app`): 0 done and every check passed, 1 a check did not pass, 2 bad input
(in a batch 2 wins over 1). :data:`EXIT` pins the code of each command of the matrix, whatever the
format; a format a command does not offer is exit 2.
"""

import csv
import io
import json
import xml.etree.ElementTree as ET

import pytest
import yaml

from overcon_cli.cli import cli
from overcon_cli.cli.options import FORMATS
from overcon_cli.design.rrrs_check import synthesize
from overcon_cli.kinematics.rrrs import RRRSParams


@pytest.fixture(scope="module")
def files(tmp_path_factory, cat):
    d = tmp_path_factory.mktemp("params")
    good = d / "good.yaml"
    good.write_text(yaml.safe_dump(synthesize(cat, "new-asymmetric").to_mapping()))
    rigid = d / "rigid.yaml"
    rigid.write_text(
        yaml.safe_dump(RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0, 1.0, 0.4, 0.7).to_mapping())
    )
    bad = d / "bad.yaml"
    bad.write_text("a13: [1\n")
    return str(good), str(rigid), str(bad)


def commands(files):
    good, rigid, bad = files
    return {
        "catalog list": ["catalog", "list"],
        "catalog show": ["catalog", "show", "sg-2"],
        "catalog validate": ["catalog", "validate"],
        "mobility": ["mobility", "--lambda", "5", "--ee-joints", "3"],
        "enumerate": ["enumerate", "--mobility", "2"],
        "show": ["show", "sg4-M2-P3P4-e1"],
        "verify": ["verify", "sg4-M2-P3P4-e1", "sg-3", "--trials", "1"],
        "verify uncertified": ["verify", UNCERTIFIED, "--trials", "1"],
        "check-rrrs mobile": ["check-rrrs", good, "--samples", "72"],
        "check-rrrs rigid": ["check-rrrs", rigid, "--samples", "72"],
        "check-rrrs bad": ["check-rrrs", bad, "--samples", "72"],
        "check-rrrs batch": ["check-rrrs", good, rigid, bad, "--samples", "72"],
        "synth-rrrs": ["synth-rrrs", "new-asymmetric"],
    }


UNCERTIFIED = "sg5-M2-L4P3-e1"
"""A candidate the rule gives and the numerics do not certify (it measures n - 6)."""
EXIT = {
    "catalog list": 0,
    "catalog show": 0,
    "catalog validate": 0,
    "mobility": 0,
    "enumerate": 0,
    "show": 0,
    "verify": 0,  # every loop certified
    "verify uncertified": 1,  # a loop not certified
    "check-rrrs mobile": 0,
    "check-rrrs rigid": 1,  # a linkage not mobile
    "check-rrrs bad": 2,  # a file that is not valid YAML
    "check-rrrs batch": 2,  # mobile, rigid and bad: 2 wins over 1
    "synth-rrrs": 0,
}
"""The documented exit code of each command of the matrix, in every format it offers."""
REFUSED = 2
"""The exit code of a format the command does not offer."""
BATCH = {"verify", "check-rrrs"}
SYNTH_FORMATS = {"table", "json"}


def _allowed(name, fmt):
    if name == "synth-rrrs":
        return fmt in SYNTH_FORMATS
    return fmt not in ("junit", "github") or name.split()[0] in BATCH


def _refused(res, fmt) -> None:
    assert res.exit_code == REFUSED and res.stdout == ""
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and f"--format {fmt} is not available" in lines[0]


def test_the_exit_table_covers_the_matrix_and_every_documented_outcome():
    assert set(EXIT) == set(commands(("g", "r", "b")))
    assert set(EXIT.values()) == {0, 1, 2}


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("name", list(EXIT))
def test_every_command_in_every_format_has_its_exit_code(runner, files, name, fmt):
    args = commands(files)[name]
    res = runner.invoke(cli, ["--format", fmt, *args])
    if not _allowed(name, fmt):
        _refused(res, fmt)
        return
    assert res.exit_code == EXIT[name], res.stderr
    assert "Traceback" not in res.stderr and res.stdout.strip()
    out = res.stdout
    if fmt == "json":
        json.loads(out)
    elif fmt == "jsonl":
        assert all(json.loads(line) for line in out.splitlines())
    elif fmt == "csv":
        rows = list(csv.reader(io.StringIO(out)))
        assert len(rows) >= 2 and len({len(r) for r in rows}) == 1, "CSV must be rectangular"
    elif fmt == "latex":
        assert "\\toprule" in out and "\\bottomrule" in out
    elif fmt == "markdown":
        assert "| --- " in out or "| ---:" in out
    elif fmt == "junit":
        ET.fromstring(out.split("\n", 1)[1])
    elif fmt == "github":
        assert all(line.startswith("::") for line in out.splitlines())


SWEEP = ["sweep", "new-asymmetric", "--vary", "a13=0.2:0.4:2", "--samples", "90"]
WRITERS = {
    "export": (["export", "sg4-M2-P3P4-e1", "-o", "{d}/x.graphml"], "x.graphml"),
    "synth-rrrs -o": (["synth-rrrs", "new-asymmetric", "-o", "{d}/p.yaml"], "p.yaml"),
    "sweep": (
        [*SWEEP, "-o", "{d}/s", "--workers", "0"],
        "s",
    ),
    "draw": (["draw", "sg4-M2-P3P4-e1", "-o", "{d}/a.png"], "a.png"),
    "animate": (["animate", "sg4-M2-P3P4-e1", "--frames", "4", "-o", "{d}/a.gif"], "a.gif"),
}
"""The commands that write a file or a directory: exit 0 in every format they offer (export, draw
and animate accept every format, whose output goes to stderr only; synth-rrrs -o and sweep offer
table and json), nothing written under a format refused."""


WRITER_CASES = [
    pytest.param(name, fmt, marks=pytest.mark.slow) if name in ("draw", "animate") else (name, fmt)
    for name in WRITERS
    for fmt in FORMATS
]
"""Every writer in every format; a picture or an animation is slow (over 0.5 s)."""


@pytest.mark.parametrize(("name", "fmt"), WRITER_CASES)
def test_every_writer_in_every_format_has_its_exit_code(runner, tmp_path, name, fmt):
    args, written = WRITERS[name]
    res = runner.invoke(cli, ["--format", fmt, *(a.format(d=tmp_path) for a in args)])
    allowed = fmt in SYNTH_FORMATS if name in ("synth-rrrs -o", "sweep") else True
    if not allowed:
        _refused(res, fmt)
        assert not (tmp_path / written).exists()
        return
    assert res.exit_code == 0, res.stderr
    assert "Traceback" not in res.stderr and (tmp_path / written).exists()
    assert res.stdout.strip() if name == "sweep" else res.stdout == ""  # a sweep prints its summary


def test_local_format_overrides_the_global_one(runner):
    res = runner.invoke(cli, ["--format", "table", "mobility", "--lambda", "5", "--format", "json"])
    assert res.exit_code == 0 and json.loads(res.stdout)["d"] == 1


def test_junit_is_valid_and_counts_failures_and_errors(runner, files):
    res = runner.invoke(cli, ["--format", "junit", "check-rrrs", *files, "--samples", "72"])
    assert res.exit_code == 2
    root = ET.fromstring(res.stdout.split("\n", 1)[1])
    suite = root.find("testsuite")
    cases = suite.findall("testcase")
    assert [c.get("name") for c in cases] == list(files)
    assert suite.get("tests") == "3" and suite.get("failures") == "1" and suite.get("errors") == "1"
    assert cases[0].find("failure") is None and cases[1].find("failure") is not None
    assert cases[2].find("error") is not None and "YAML syntax error" in cases[2].find("error").get("message")


def test_github_annotations_name_the_file(runner, files):
    good, rigid, bad = files
    res = runner.invoke(cli, ["--format", "github", "check-rrrs", good, rigid, bad, "--samples", "72"])
    lines = res.stdout.strip().splitlines()
    assert len(lines) == 3  # one per problem, none for the mobile file, then the summary
    assert lines[0].startswith("::error file=") and "rigid" in lines[0]
    assert "bad.yaml" in lines[1]
    assert lines[2] == "::notice title=overcon check-rrrs::1 of 3 passed"


def test_json_is_one_shape_for_one_file_and_many(runner, files):
    good, rigid, bad = files
    one = json.loads(runner.invoke(cli, ["--format", "json", "check-rrrs", good]).stdout)
    many = json.loads(runner.invoke(cli, ["--format", "json", "check-rrrs", good, rigid, bad]).stdout)
    assert isinstance(one, list) and isinstance(many, list) and len(many) == 3
    assert {frozenset(r) for r in one + many} == {frozenset(one[0])}
    assert one[0]["run"]["catalog"] and one[0]["run"]["version"]


def test_json_runs_say_tool_and_catalog(runner, cat):
    d = json.loads(runner.invoke(cli, ["--format", "json", "enumerate", "--mobility", "2"]).stdout)
    assert d["run"] == {"tool": "overcon", "version": d["run"]["version"], "catalog": cat.digest}


def test_a_long_file_name_survives_a_narrow_table(runner, tmp_path, cat, monkeypatch):
    name = "harrisberger-sphero-orthogonal-linkage1.yaml"
    assert len(name) == 44
    (tmp_path / name).write_text(
        yaml.safe_dump(synthesize(cat, "harrisberger-sphero-orthogonal").to_mapping())
    )
    monkeypatch.chdir(tmp_path)
    res = runner.invoke(cli, ["check-rrrs", name, "--samples", "72"], env={"COLUMNS": "80"})
    assert res.exit_code == 0 and name in res.stdout


def test_narrow_tables_never_split_ids_or_numbers(runner):
    res = runner.invoke(cli, ["enumerate", "--mobility", "3"], env={"COLUMNS": "60"})
    assert res.exit_code == 0
    for bid in ("sg4-M3-P3P5-e1", "sg1-M3-S5S3-e1"):
        assert bid in res.stdout
    for line in res.stdout.splitlines():
        if "│" in line and "=" in line:  # a conditions cell breaks only between conditions
            cell = line.split("│")[-2].strip()
            assert not cell.endswith("=") and not cell.startswith("=")
