"""Every command in every output format: real output, or a one-line refusal before any work."""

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
        "check-rrrs": ["check-rrrs", good, rigid, bad, "--samples", "72"],
        "synth-rrrs": ["synth-rrrs", "new-asymmetric"],
    }


BATCH = {"verify", "check-rrrs"}
SYNTH_FORMATS = {"table", "json"}


def _allowed(name, fmt):
    if name == "synth-rrrs":
        return fmt in SYNTH_FORMATS
    return fmt not in ("junit", "github") or name in BATCH


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize(
    "name",
    [
        "catalog list",
        "catalog show",
        "catalog validate",
        "mobility",
        "enumerate",
        "show",
        "verify",
        "check-rrrs",
        "synth-rrrs",
    ],
)
def test_every_command_in_every_format(runner, files, name, fmt):
    args = commands(files)[name]
    res = runner.invoke(cli, ["--format", fmt, *args])
    if not _allowed(name, fmt):
        assert res.exit_code == 2 and res.stdout == ""
        lines = res.stderr.strip().splitlines()
        assert len(lines) == 1 and f"--format {fmt} is not available" in lines[0]
        return
    assert res.exit_code in (0, 1, 2), res.stderr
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
