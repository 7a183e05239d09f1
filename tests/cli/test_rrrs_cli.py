"""check-rrrs and synth-rrrs through the command line."""

import json

import pytest
import yaml

from overcon_cli.cli import cli
from overcon_cli.design.rrrs_check import synthesize
from overcon_cli.kinematics.rrrs import RRRSParams

FAMILIES = [
    "bennett-spherical",
    "bennett-plano-spherical",
    "harrisberger-sphero-orthogonal",
    "waldron-spherical-bennett",
    "new-symmetric",
    "new-asymmetric",
]
RIGID = RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0, 1.0, 0.4, 0.7, name="generic")


def _write(tmp_path, name, data):
    f = tmp_path / name
    f.write_text(data if isinstance(data, str) else yaml.safe_dump(data))
    return str(f)


@pytest.fixture
def good(cat, tmp_path):
    return _write(tmp_path, "good.yaml", synthesize(cat, "new-asymmetric").to_mapping())


BAD = [
    ("unknown.yaml", "a13: 0\naplha24: 3\n", "aplha24", "did you mean 'alpha24'"),
    ("nonnum.yaml", {"a24": "one"}, "a24", "must be a number"),
    ("nan.yaml", {"a46": float("nan")}, "a46", "non-finite number"),
    ("neg.yaml", {"a68": -1.0}, "a68", ">= 0"),
    ("unit.yaml", {"angles": "grad"}, "angles", "unknown unit"),
    ("empty.yaml", "", None, "empty"),
    ("list.yaml", "- 1\n- 2\n", None, "expected a mapping"),
    ("syntax.yaml", "a13: [1\n", "a13[1]", "YAML syntax error"),
    ("dup.yaml", "a13: 1\na13: 2\n", "a13", "duplicate key"),
    ("octal.yaml", "a13: 040\n", "a13", "leading zero"),
    ("huge.yaml", {"a24": 1e200}, "a24", "at most 1e+100"),
]


@pytest.mark.parametrize(("name", "data", "key", "reason"), BAD)
def test_bad_input_gets_one_line_and_the_batch_goes_on(cat, tmp_path, runner, good, name, data, key, reason):
    if isinstance(data, dict):
        data = {**synthesize(cat, "new-symmetric").to_mapping(), **data}
    path = _write(tmp_path, name, data)
    res = runner.invoke(cli, ["check-rrrs", path, good, "--format", "json"])
    assert res.exit_code == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and reason in lines[0] and path in lines[0] and "Traceback" not in res.stderr
    if key is not None:
        assert f"{path}: {key}:" in lines[0]
    out = json.loads(res.stdout)
    assert [r["file"] for r in out] == [path, good]
    assert out[0]["error"] and out[0]["verdict"] is None and out[1]["verdict"] == "mobile"
    assert set(out[0]) == set(out[1])  # one schema for good and bad records


def test_exit_codes_and_one_json_shape(tmp_path, runner, good):
    rigid = _write(tmp_path, "rigid.yaml", RIGID.to_mapping())
    one = runner.invoke(cli, ["check-rrrs", good, "--format", "json"])
    assert one.exit_code == 0 and isinstance(json.loads(one.stdout), list)
    d = json.loads(one.stdout)[0]
    assert (
        d["verdict"] == "mobile"
        and d["mobility"] == 1
        and d["full_rotation"]
        and d["families"] == ["new-asymmetric"]
    )
    assert d["run"]["tool"] == "overcon" and d["tol"] > 0
    two = runner.invoke(cli, ["check-rrrs", good, rigid, "--format", "json"])
    out = json.loads(two.stdout)
    assert two.exit_code == 1 and [r["verdict"] for r in out] == ["mobile", "rigid"]
    assert out[1]["assembly_deg"] and out[1]["families"] == []


def test_stdin_and_recursive(tmp_path, runner, good):
    text = open(good).read()  # noqa: SIM115
    res = runner.invoke(cli, ["check-rrrs", "-", "--format", "json"], input=text)
    assert res.exit_code == 0 and json.loads(res.stdout)[0]["verdict"] == "mobile"
    assert json.loads(res.stdout)[0]["file"] == "<stdin>"  # the name its errors use
    d = tmp_path / "dir" / "sub"
    d.mkdir(parents=True)
    (d / "a.yaml").write_text(text)
    (d / "b.yml").write_text(yaml.safe_dump(RIGID.to_mapping()))
    (d / "notes.txt").write_text("not params")
    res = runner.invoke(cli, ["check-rrrs", "-r", str(tmp_path / "dir"), "--format", "json"])
    assert res.exit_code == 1 and [r["verdict"] for r in json.loads(res.stdout)] == ["mobile", "rigid"]
    res = runner.invoke(cli, ["check-rrrs", str(tmp_path / "dir"), "--format", "json"])
    assert res.exit_code == 2 and "use --recursive" in res.stderr


def test_trace_csv_written_per_file_and_a_bad_trace_path_keeps_the_verdicts(tmp_path, runner, good):
    t = tmp_path / "t.csv"
    res = runner.invoke(cli, ["check-rrrs", good, "--samples", "36", "--table", str(t)])
    assert res.exit_code == 0 and t.read_text().count("\n") == 1 + 36
    res = runner.invoke(
        cli, ["check-rrrs", good, "--format", "json", "--table", str(tmp_path / "no" / "t.csv")]
    )
    assert res.exit_code == 2 and json.loads(res.stdout)[0]["verdict"] == "mobile"
    assert "cannot write the trace" in res.stderr


@pytest.mark.parametrize("tol", ["nan", "inf", "-1", "0", "1e300"])
def test_tolerance_must_be_finite_and_small(runner, good, tol):
    res = runner.invoke(cli, ["check-rrrs", good, "--tol", tol])
    assert res.exit_code == 2 and "--tol" in res.stderr


def test_plot_without_matplotlib(tmp_path, runner, good, monkeypatch):
    import builtins

    real = builtins.__import__

    def fake(name, *a, **k):
        if name.startswith("matplotlib"):
            raise ImportError(name)
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", fake)
    res = runner.invoke(cli, ["check-rrrs", good, "--plot", str(tmp_path / "p.png")])
    assert res.exit_code == 2 and "pip install 'overcon[plot]'" in res.stderr


@pytest.mark.parametrize("fam", FAMILIES)
def test_synth_writes_only_mobile_linkages_and_they_check(runner, tmp_path, fam):
    out = tmp_path / f"{fam}.yaml"
    assert runner.invoke(cli, ["synth-rrrs", fam, "-o", str(out)]).exit_code == 0
    res = runner.invoke(cli, ["check-rrrs", str(out), "--format", "json"])
    d = json.loads(res.stdout)[0]
    assert res.exit_code == 0 and d["verdict"] == "mobile" and fam in d["families"]


def test_synth_writes_values_as_typed(runner):
    res = runner.invoke(cli, ["synth-rrrs", "new-symmetric", "--set", "alpha24=30"])
    assert res.exit_code == 0 and "alpha24: 30\n" in res.stdout and "29.99" not in res.stdout


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["new-asymmetric", "--set", "alpha24=0"], "singular"),
        (["new-asymmetric", "--set", "a46=2"], "--set a46: not a key of family new-asymmetric"),
        (["new-symmetric", "--set", "alpha46=40"], "idle placement"),
        (["new-asymmetric", "--set", "a24=inf"], "finite"),
        (["new-asymmetric", "--set", "a24"], "KEY=NUMBER"),
        (["nope"], "not a RRRS family of the catalog"),
        (
            [
                "bennett-spherical",
                "--set",
                "a68=0.143",
                "--set",
                "alpha24=32.2",
                "--set",
                "alpha46=76.15",
                "--set",
                "h=0.532",
            ],
            "cannot be placed",
        ),
    ],
)
def test_synth_refuses_with_one_line(runner, args, words):
    res = runner.invoke(cli, ["synth-rrrs", *args])
    assert res.exit_code == 2 and words in res.stderr and len(res.stderr.strip().splitlines()) == 1


def test_synth_help_lists_the_settable_keys(runner):
    res = runner.invoke(cli, ["synth-rrrs", "--help"])
    assert res.exit_code == 0 and "new-asymmetric:" in res.stdout and "position of the S centre" in res.stdout


def test_a_directory_with_nothing_to_check_is_an_input_error(tmp_path, runner, good):
    """``-r`` on a directory without YAML files: one error record and exit 2, not an empty
    batch that exits 0 as if every file were mobile."""
    (tmp_path / "empty").mkdir()
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "g.yaml").write_text(open(good).read())  # noqa: SIM115
    args = ["--format", "json", "check-rrrs", "-r", str(tmp_path / "full"), str(tmp_path / "empty")]
    res = runner.invoke(cli, args)
    recs = json.loads(res.stdout)
    assert res.exit_code == 2 and [r["verdict"] for r in recs] == ["mobile", None]
    assert recs[1]["error"].endswith("empty: no *.yaml or *.yml file in this directory")
    assert res.stderr.count("\n") == 1 and "no *.yaml" in res.stderr


def test_debug_shows_the_traceback_of_a_bad_file_and_keeps_the_batch(tmp_path, runner, good):
    bad = tmp_path / "bad.yaml"
    bad.write_text("a13: [1\n")
    plain = runner.invoke(cli, ["check-rrrs", str(bad), good])
    debug = runner.invoke(cli, ["--debug", "check-rrrs", str(bad), good])
    assert plain.exit_code == debug.exit_code == 2
    assert "Traceback" not in plain.stderr and plain.stderr.count("\n") == 1
    assert "Traceback (most recent call last)" in debug.stderr and "mobile" in debug.stdout


def test_the_closure_gap_is_in_every_record_and_in_the_table_when_not_mobile(runner, tmp_path, good):
    rigid = _write(tmp_path, "rigid.yaml", RIGID.to_mapping())
    res = runner.invoke(cli, ["check-rrrs", good, rigid, "--format", "json"])
    assert res.exit_code == 1
    mobile, stuck = json.loads(res.stdout)
    assert mobile["closure_gap"] < 1e-14 and stuck["closure_gap"] > 1e-3
    assert isinstance(stuck["closure_gap_at_deg"], float)
    table = runner.invoke(cli, ["--format", "csv", "check-rrrs", good, rigid])
    assert table.exit_code == 1
    rows = table.stdout.splitlines()
    assert f"closure gap {stuck['closure_gap']:.3g} of the link scale at alpha13 =" in rows[2]
    assert "closure gap" not in rows[1]


def test_a13_and_zc_far_from_the_linkage_are_read_and_checked(runner, tmp_path, cat):
    """No limit on a13, zc relative to the link scale: the Waldron member (h = 0) at 1530250."""
    m = synthesize(cat, "waldron-spherical-bennett", {"a13": 0.0}).to_mapping()
    m.update(a13=1530250.0, zc=1530250.0)
    res = runner.invoke(cli, ["check-rrrs", _write(tmp_path, "far.yaml", m), "--format", "json"])
    assert res.exit_code == 0 and json.loads(res.stdout)[0]["verdict"] == "mobile"


@pytest.mark.parametrize("fid", FAMILIES)
@pytest.mark.parametrize("a13", ["1e6", "-123456.7", "1e12"])
def test_synth_then_check_is_mobile_however_far_the_frame(runner, tmp_path, fid, a13):
    """synth-rrrs writes the decimals it checked: the file is the member, at any a13."""
    out = str(tmp_path / "p.yaml")
    made = runner.invoke(cli, ["synth-rrrs", fid, "--set", f"a13={a13}", "-o", out])
    assert made.exit_code == 0, made.stderr
    res = runner.invoke(cli, ["check-rrrs", out, "--format", "json"])
    rec = json.loads(res.stdout)[0]
    assert res.exit_code == 0 and fid in rec["families"], rec["reason"]


def test_tol_help_says_it_never_changes_the_verdict(runner):
    res = runner.invoke(cli, ["check-rrrs", "--help"])
    assert res.exit_code == 0 and "never changes the verdict" in " ".join(res.stdout.split())
