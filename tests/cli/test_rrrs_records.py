"""check-rrrs records pinned field by field: --tol reaches the solver, mobility, the trace CSV,
an internal error in one input (each fails if the field it pins is computed otherwise)."""

import csv
import json
from pathlib import Path

import pytest
import yaml

from overcon_cli.cli import cli
from overcon_cli.design import rrrs_check
from overcon_cli.kinematics.rrrs import RRRSParams

RIGID = RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0, 1.0, 0.4, 0.7, name="generic")


def _write(tmp_path: Path, name: str, p: RRRSParams) -> str:
    f = tmp_path / name
    f.write_text(yaml.safe_dump(p.to_mapping()))
    return str(f)


@pytest.fixture
def good(cat, tmp_path):
    return _write(tmp_path, "good.yaml", rrrs_check.synthesize(cat, "new-asymmetric"))


def test_check_rrrs_tol_reaches_the_solver(runner, good):
    """`check-rrrs --tol` is what the closure is certified against (the record says it, and the
    tolerance used is never below it)."""
    res = runner.invoke(cli, ["check-rrrs", good, "--tol", "1e-6", "--format", "json"])
    assert res.exit_code == 0, res.stderr
    d = json.loads(res.stdout)[0]
    assert d["tol"] == 1e-6
    assert d["tol_used"] >= 1e-6  # max(tol, rounding floor)
    d2 = json.loads(runner.invoke(cli, ["check-rrrs", good, "--format", "json"]).stdout)[0]
    assert d2["tol"] == 1e-12  # the default, for contrast


def test_json_mobility_is_zero_for_a_rigid_linkage(runner, tmp_path, good):
    """The record's mobility is 1 for a mobile linkage and 0 otherwise."""
    rigid = _write(tmp_path, "rigid.yaml", RIGID)
    out = json.loads(runner.invoke(cli, ["check-rrrs", good, rigid, "--format", "json"]).stdout)
    assert [(r["verdict"], r["mobile"], r["mobility"]) for r in out] == [
        ("mobile", True, 1),
        ("rigid", False, 0),
    ]


def test_trace_csv_is_rectangular_and_flags_closed_samples(runner, tmp_path, good):
    """Every trace row has the header's 7 cells; closed is 0/1 and, for a linkage that
    turns fully, every sample of every branch is closed."""
    rigid = _write(tmp_path, "rigid.yaml", RIGID)
    t = tmp_path / "t.csv"
    res = runner.invoke(cli, ["check-rrrs", good, rigid, "--samples", "36", "--table", str(t)])
    assert res.exit_code == 1
    rows = list(csv.DictReader(t.open(newline="")))
    header = t.read_text().splitlines()[0].split(",")
    assert header == ["file", "branch", "alpha13_deg", "alpha35_deg", "alpha57_deg", "residual", "closed"]
    assert all(None not in r and None not in r.values() for r in rows)  # no short or long rows
    mine = [r for r in rows if r["file"] == good]
    assert len(mine) == 36 and {r["closed"] for r in mine} == {"1"}
    assert {r["closed"] for r in rows if r["file"] == rigid} <= {"0", "1"}


def test_an_internal_error_in_one_input_is_exit_3_and_the_batch_goes_on(runner, tmp_path, good, monkeypatch):
    """A bug while checking one file is that file's internal error: exit 3, not 2."""
    bad = _write(tmp_path, "boom.yaml", RIGID)
    real = rrrs_check.check_params

    def flaky(cat, p, file, *a, **k):
        if file == bad:
            raise RuntimeError("boom")
        return real(cat, p, file, *a, **k)

    monkeypatch.setattr(rrrs_check, "check_params", flaky)
    res = runner.invoke(cli, ["check-rrrs", bad, good, "--format", "json"])
    assert res.exit_code == 3
    out = json.loads(res.stdout)
    assert "internal error" in out[0]["error"] and out[1]["verdict"] == "mobile"
