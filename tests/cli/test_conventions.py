"""Command-line conventions: help, options anywhere, refusals, exit codes, show, filters."""

import fnmatch
import json
import re

import pytest

from overcon_cli.cli import cli


def test_no_arguments_prints_the_help(runner):
    res = runner.invoke(cli, [])
    assert res.exit_code == 0 and "Usage: overcon" in res.stdout and res.stderr == ""


def test_help_documents_every_exit_code(runner):
    out = " ".join(runner.invoke(cli, ["--help"]).stdout.split())
    assert all(re.search(rf"\b{c} [a-z]", out) for c in ("0", "1", "2", "3", "130"))


@pytest.mark.parametrize(
    "args",
    [
        ["enumerate", "--debug", "--mobility", "9"],
        ["--debug", "enumerate", "--mobility", "9"],
        ["check-rrrs", "--debug"],
        ["verify", "--debug", "--trials", "0"],
    ],
)
def test_usage_errors_are_one_line_even_with_debug(runner, args):
    res = runner.invoke(cli, args)
    assert res.exit_code == 2 and "Traceback" not in res.stderr
    assert res.exception is None or isinstance(res.exception, SystemExit)
    assert len(res.stderr.strip().splitlines()) == 1


def test_quiet_and_verbose_work_after_the_command(runner, tmp_path):
    out = tmp_path / "p.yaml"
    res = runner.invoke(cli, ["synth-rrrs", "new-asymmetric", "-o", str(out), "--quiet"])
    assert res.exit_code == 0 and res.stderr == ""
    res = runner.invoke(cli, ["synth-rrrs", "new-asymmetric", "-o", str(out), "-v"])
    assert res.exit_code == 0 and "wrote" in res.stderr


@pytest.mark.parametrize("dofs", [",,,", "1,,1", "a", "1,-1"])
def test_bad_dof_lists_are_refused(runner, dofs):
    res = runner.invoke(cli, ["mobility", "--lambda", "5", "--dofs", dofs])
    assert res.exit_code == 2 and len(res.stderr.strip().splitlines()) == 1


def test_verify_ids_exclude_the_listing_filters(runner):
    res = runner.invoke(cli, ["verify", "sg-3", "--group", "2"])
    assert res.exit_code == 2 and "exclude" in res.stderr


def test_catalog_choices_come_from_the_catalog(runner):
    res = runner.invoke(cli, ["enumerate", "--mobility", "7"])
    assert (
        res.exit_code == 2
        and "not a mobility of the catalog" in res.stderr
        and "2, 3, 4, 5, all" in res.stderr
    )


@pytest.mark.slow
def test_enumerate_filters_select_the_matching_bondings_of_the_whole_listing(runner):
    def ids(*flags: str) -> tuple[int, list[str], dict]:
        d = json.loads(runner.invoke(cli, ["enumerate", *flags, "--format", "json"]).stdout)
        return d["total"], [b["id"] for b in d["bondings"]], d

    every = json.loads(runner.invoke(cli, ["enumerate", "--format", "json"]).stdout)["bondings"]
    for flags, keep in (
        (["--group", "4"], lambda b: b["group"] == "sg-4"),
        (["--column", "b", "--mobility", "3"], lambda b: b["column"] == "b" and b["mobility"] == 3),
        (["--id", "sg1-M2-*"], lambda b: fnmatch.fnmatchcase(b["id"], "sg1-M2-*")),
    ):
        total, got, d = ids(*flags)
        expected = [b["id"] for b in every if keep(b)]
        assert got == expected and total == len(expected) > 0, flags
        assert d["paper"] == []  # a filtered listing is not compared with the published counts


def test_enumerate_json_carries_certification_and_ee_dof(runner, cat):
    d = json.loads(
        runner.invoke(cli, ["enumerate", "--mobility", "4", "--format", "json", "--ground"]).stdout
    )
    b = d["bondings"][0]
    assert b["certified"] is True and b["reason"] is None and isinstance(b["ee_dof"], int)
    assert all("ee_dof" in g and "leg_redundant" in g for g in b["ground_choices"])
    m4 = [r for r in d["bondings"] if r["mobility"] == 4]
    assert d["ee_full"]["4"] == {"bondings": len(m4), "ee_full": sum(r["ee_dof"] == 4 for r in m4)}
    assert len(m4) == next(r.count for r in cat.published_counts if r.table == 7 and r.mobility == 4)


@pytest.mark.slow
@pytest.mark.regression_snapshot
def test_linear_angular_listing_and_uncertified_reasons(runner):
    """Regression snapshot: 53 is the count the rule gave when this test was written (Table 8 is not
    in the copy, so no published figure checks it); a change here must be explained."""
    d = json.loads(
        runner.invoke(cli, ["enumerate", "--conditions", "linear-angular", "--format", "json"]).stdout
    )
    assert d["total"] == 53 and all(b["certified"] and b["relation"] for b in d["bondings"])
    full = json.loads(
        runner.invoke(
            cli,
            [
                "enumerate",
                "--conditions",
                "linear-angular",
                "--mobility",
                "2",
                "--include-uncertified",
                "--format",
                "json",
            ],
        ).stdout
    )
    bad = [b for b in full["bondings"] if not b["certified"]]
    assert bad and all("n - 6" in b["reason"] for b in bad if "L4" in b["id"])


@pytest.mark.slow
def test_compare_paper_on_stderr_in_every_format(runner):
    res = runner.invoke(cli, ["enumerate", "--compare-paper", "--format", "json"])
    assert res.exit_code == 0 and "Table 7 M = 3: computed 20, published 20 (agrees)" in res.stderr
    json.loads(res.stdout)
    res = runner.invoke(
        cli, ["enumerate", "--compare-paper", "--conditions", "linear-angular", "--format", "csv"]
    )
    assert res.exit_code == 0 and "no published table" in res.stderr


@pytest.mark.slow
def test_compare_paper_exit_1_when_a_count_differs(runner, catalog_copy):
    p = catalog_copy / "published_counts.yaml"
    p.write_text(p.read_text().replace("mobility: 3, count: 20", "mobility: 3, count: 21"))
    res = runner.invoke(cli, ["--catalog", str(catalog_copy), "enumerate", "--compare-paper"])
    assert res.exit_code == 1 and "computed 20, published 21 (DIFFERS)" in res.stderr


@pytest.mark.slow
def test_show_a_bonding_and_a_catalog_entry(runner):
    d = json.loads(runner.invoke(cli, ["show", "sg7-M2-L3S4-e1-b", "--format", "json"]).stdout)
    assert d["relation"] == "s-point-on-bennett-axis4" and d["certification"]["certified"] is True
    assert len(d["certification"]["witness"]["axes"]) == 7 and d["groups"] == ["sg-7", "sg-12", "sg-14"]
    d = json.loads(runner.invoke(cli, ["show", "ex-9.3", "--format", "json"]).stdout)
    assert d["kind"] == "example_manipulators" and d["source"].startswith("Table 9.3")
    res = runner.invoke(cli, ["show", "sg4-M2-P3P4-e9"])
    assert res.exit_code == 2 and "did you mean" in res.stderr
    table = runner.invoke(cli, ["show", "sg7-M2-L3S4-e1-b"], env={"COLUMNS": "200"}).stdout
    assert re.search(r"witness seed\s+│ 0 \(1 geometry tried\)", table)  # what `animate --seed` takes


def test_verify_records_carry_a_witness(runner):
    res = runner.invoke(cli, ["verify", "sg2-M3-P4S4-e1", "--format", "json", "--trials", "1"])
    rec = json.loads(res.stdout)[0]
    assert res.exit_code == 0 and rec["certified"] and rec["path_rad"] >= 1
    assert len(rec["witness"]["axes"]) == 8 and all(len(a) == 6 for a in rec["witness"]["axes"])
    assert rec["witness"]["ee_link"] == [1, 2] and rec["error"] is None


def test_verify_reports_the_paper_examples_it_cannot_reproduce(runner):
    res = runner.invoke(cli, ["verify", "ex-9.1", "ex-9.3", "--format", "json", "--trials", "1"])
    recs = json.loads(res.stdout)
    assert res.exit_code == 1 and recs[0]["certified"] and not recs[1]["certified"]


def test_ctrl_c_exits_130_with_one_line(runner, monkeypatch, tmp_path):
    from overcon_cli.design import rrrs_check

    def interrupted(*a, **k):
        raise KeyboardInterrupt

    monkeypatch.setattr(rrrs_check, "check_input", interrupted)
    f = tmp_path / "p.yaml"
    f.write_text("a13: 0\n")
    res = runner.invoke(cli, ["--format", "json", "check-rrrs", str(f)])
    assert res.exit_code == 130 and res.stderr.strip() == "overcon: interrupted"
    assert json.loads(res.stdout) == []  # the JSON document is closed even so


def test_an_internal_error_is_exit_3_one_line(runner, monkeypatch):
    from overcon_cli.design import enumeration

    def broken(*a, **k):
        raise RuntimeError("boom")

    monkeypatch.setattr(enumeration, "enumerate_bondings", broken)
    res = runner.invoke(cli, ["enumerate"])
    assert res.exit_code == 3 and "internal error: RuntimeError: boom" in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1
    res = runner.invoke(cli, ["--debug", "enumerate"])
    assert isinstance(res.exception, RuntimeError)


def test_shell_completion_of_ids(runner):
    env = {"_OVERCON_COMPLETE": "bash_complete", "COMP_WORDS": "overcon show sg13-M2", "COMP_CWORD": "2"}
    res = runner.invoke(cli, [], env=env, prog_name="overcon")
    assert "sg13-M2-L3L4-e1-bb" in res.stdout
    env = {"_OVERCON_COMPLETE": "bash_complete", "COMP_WORDS": "overcon synth-rrrs new-", "COMP_CWORD": "2"}
    assert "new-asymmetric" in runner.invoke(cli, [], env=env, prog_name="overcon").stdout


@pytest.mark.parametrize(
    "words",
    [
        "verify sg-1 sg4-M2-P3",
        "draw sg4-M2-P3",
        "export sg4-M2-P3",
        "animate sg4-M2-P3",
        "catalog show sg4-M2-P3",
    ],
)
def test_every_id_argument_completes(runner, words):
    words = f"overcon {words}"
    env = {
        "_OVERCON_COMPLETE": "bash_complete",
        "COMP_WORDS": words,
        "COMP_CWORD": str(len(words.split()) - 1),
    }
    out = runner.invoke(cli, [], env=env, prog_name="overcon").stdout
    assert "plain,sg4-M2-P3P4-e1" in out.splitlines()
    assert ("file,sg4-M2-P3" in out.splitlines()) == (words.split()[1] in ("export", "animate"))


def test_check_rrrs_completes_file_names(runner):
    env = {
        "_OVERCON_COMPLETE": "bash_complete",
        "COMP_WORDS": "overcon check-rrrs examples/mob",
        "COMP_CWORD": "2",
    }
    assert runner.invoke(cli, [], env=env, prog_name="overcon").stdout.splitlines() == ["file,examples/mob"]


@pytest.mark.slow
def test_an_empty_selection_is_said_not_passed(runner):
    """``verify`` with nothing to verify cannot pass (exit 2); ``enumerate`` says it listed none."""
    res = runner.invoke(cli, ["verify", "--id", "zzz*"])
    assert res.exit_code == 2 and "nothing to verify" in res.stderr and res.stdout == ""
    res = runner.invoke(cli, ["enumerate", "--conditions", "angular", "--group", "7"])
    assert res.exit_code == 0 and "no bonding matches these options" in res.stderr
    assert "0 listed" in res.stdout
    res = runner.invoke(cli, ["-q", "enumerate", "--conditions", "angular", "--group", "7"])
    assert res.exit_code == 0 and res.stderr == ""


def test_verbose_says_where_the_certificates_come_from(runner, tmp_path, monkeypatch):
    monkeypatch.setenv("OVERCON_CACHE_DIR", str(tmp_path / "cache"))
    first = runner.invoke(cli, ["-v", "enumerate", "--mobility", "2"])
    second = runner.invoke(cli, ["enumerate", "-v", "--mobility", "2"])
    assert first.exit_code == second.exit_code == 0
    assert "0 read from the cache" in first.stderr and "catalog " in first.stderr
    assert "0 certified afresh" in second.stderr
    quiet = runner.invoke(cli, ["-q", "-v", "enumerate", "--mobility", "2"])
    assert quiet.stderr == ""
    plain = runner.invoke(cli, ["verify", "sg-3"])
    assert "verifying" not in plain.stderr
    assert "sg-3: certified" in runner.invoke(cli, ["verify", "-v", "sg-3"]).stderr


def test_a_cache_that_cannot_be_written_is_said_once(runner, tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    monkeypatch.setenv("OVERCON_CACHE_DIR", str(blocker / "sub"))
    res = runner.invoke(cli, ["enumerate", "--mobility", "2"])
    assert res.exit_code == 0 and res.stderr.count("certificates not cached") == 1
    assert runner.invoke(cli, ["-q", "enumerate", "--mobility", "2"]).stderr == ""


def test_mobility_says_why_eq28_and_eq33_differ(runner):
    """--dofs 1,1,1,1,1,1 --ee-joints 5 shows M (Eq. 28) = 1 and M (Eq. 33) = 5: a remark says
    which chain each describes, computed (the bonded loop of 10 joints has Eq. 28 mobility 5)."""
    args = ["mobility", "--lambda", "5", "--dofs", "1,1,1,1,1,1", "--ee-joints", "5"]
    res = runner.invoke(cli, args)
    assert res.exit_code == 0
    assert "a loop of 10 joints, whose Eq. 28 mobility is (d - 6) L + 10 = 5" in " ".join(res.stdout.split())
    rec = json.loads(runner.invoke(cli, ["--format", "json", *args]).stdout)
    assert rec["mobility"] == 1 and rec["bonding_mobility"] == 5 and "different chains" in rec["remark"]
    alone = json.loads(
        runner.invoke(cli, ["--format", "json", "mobility", "--lambda", "5", "--dofs", "1,1,1,1,1"]).stdout
    )
    assert "remark" not in alone
