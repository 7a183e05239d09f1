"""``overcon sweep`` through click: records, summary, map, resumption and bad input (exit 2)."""

import json
import socket

import pytest

from overcon_cli.cli import cli

GRID = ["bennett-spherical", "--vary", "alpha46=-170:170:7", "--vary", "h=-1.2:1.2:5", "--samples", "60"]


def _sweep(runner, out, *extra):
    return runner.invoke(cli, ["sweep", *GRID, "-o", str(out), "--workers", "0", *extra])


def _records(d):
    return {p.name: p.read_bytes() for p in sorted(d.glob("part-*"))}


def test_a_sweep_writes_its_partitions_and_prints_the_counts(runner, tmp_path):
    r = _sweep(runner, tmp_path / "d", "--partition-size", "10", "--format", "json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["points"] == 35 and doc["written"] == 4 and doc["skipped"] == 0
    assert sum(doc["counts"].values()) == 35
    rows = [ln for p in sorted((tmp_path / "d").glob("part-*.csv")) for ln in p.read_text().splitlines()[1:]]
    assert len(rows) == 35
    assert doc["counts"]["full-turn"] == sum(",full-turn," in ln for ln in rows)


def test_the_table_names_every_outcome(runner, tmp_path):
    r = _sweep(runner, tmp_path / "d")
    assert r.exit_code == 0, r.output
    for word in ("full-turn", "limited", "no-member", "35 linkages"):
        assert word in r.stdout


def test_resume_computes_only_the_missing_partitions_and_gives_the_same_records(runner, tmp_path):
    assert _sweep(runner, tmp_path / "a", "--partition-size", "10").exit_code == 0
    whole = _records(tmp_path / "a")
    victim = sorted((tmp_path / "a").glob("part-*"))[1]
    victim.unlink()
    r = _sweep(runner, tmp_path / "a", "--partition-size", "10", "--resume", "--format", "json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert (doc["written"], doc["skipped"], doc["computed"]) == (1, 3, 10)
    assert _records(tmp_path / "a") == whole
    assert sum(doc["counts"].values()) == 35


def test_a_second_run_into_the_same_directory_needs_resume(runner, tmp_path):
    assert _sweep(runner, tmp_path / "a").exit_code == 0
    r = _sweep(runner, tmp_path / "a")
    assert r.exit_code == 2 and "--resume" in r.stderr
    r = runner.invoke(cli, ["sweep", *GRID[:-2], "--samples", "90", "-o", str(tmp_path / "a"), "--resume"])
    assert r.exit_code == 2 and "holds another sweep" in r.stderr


@pytest.mark.parametrize("store", ["jsonl", "parquet"])
def test_other_stores_hold_the_same_outcomes(runner, tmp_path, store):
    if store == "parquet":
        pytest.importorskip("pyarrow")
    assert _sweep(runner, tmp_path / "csv", "--format", "json").exit_code == 0
    r = _sweep(runner, tmp_path / store, "--store", store, "--format", "json")
    assert r.exit_code == 0, r.output
    assert (
        json.loads(r.stdout)["counts"]
        == json.loads(_sweep(runner, tmp_path / "c2", "--format", "json").stdout)["counts"]
    )
    assert list((tmp_path / store).glob(f"part-*.{store}"))


@pytest.mark.slow
def test_the_map_is_drawn(runner, tmp_path):
    pytest.importorskip("matplotlib")
    png = tmp_path / "map.png"
    r = _sweep(runner, tmp_path / "d", "--plot", str(png))
    assert r.exit_code == 0, r.output
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    three = [*GRID[:5], "--vary", "a57=0.2:0.8:2", "--samples", "30"]
    r = runner.invoke(cli, ["sweep", *three, "-o", str(tmp_path / "e"), "--workers", "0", "--plot", str(png)])
    assert r.exit_code == 0, r.output


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize(
    ("args", "why"),
    [
        (["no-such-family", "--vary", "s=0:1:3"], "not a RRRS family"),
        (["new-asymmetric", "--vary", "zz=0:1:3"], "not settable"),
        (["new-asymmetric", "--vary", "s=0:1:3", "--set", "zz=1"], "not settable"),
        (["new-asymmetric", "--vary", "s=1:1:3"], "empty range"),
        (["new-asymmetric", "--vary", "s=2:1:3"], "reversed range"),
        (["new-asymmetric", "--vary", "s=0:1:0"], "at least 2"),
        (["new-asymmetric", "--vary", "s=0:1:-3"], "at least 2"),
        (["new-asymmetric", "--vary", "s=0:1:100000", "--vary", "alpha46=1:9:100000"], "more than"),
        (["new-asymmetric", "--vary", "s=0:1:3", "--partition-size", "0"], "partition-size"),
        (["new-asymmetric", "--vary", "s=0:1:3", "--scheduler", "localhost"], "not tcp://HOST:PORT"),
        (["new-asymmetric", "--vary", "s=0:1:3", "--scheduler", "tcp://h:1", "--workers", "2"], "not both"),
        (["new-asymmetric", "--vary", "s=0:1:3", "--plot", "m.gif"], "unsupported picture format"),
        (
            [
                "new-asymmetric",
                "--vary",
                "s=0:1:2",
                "--vary",
                "a24=1:2:2",
                "--vary",
                "alpha24=10:20:2",
                "--vary",
                "alpha46=50:60:2",
                "--plot",
                "m.png",
            ],
            "one to three varied keys",
        ),
        (["new-asymmetric", "--vary", "s=0:1:3", "--format", "csv"], "not available"),
    ],
)
def test_bad_input_is_one_line_and_exit_2_before_any_work(runner, tmp_path, args, why):
    out = tmp_path / "d"
    r = runner.invoke(cli, ["sweep", *args, "-o", str(out)])
    assert r.exit_code == 2, r.output
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and why in lines[0] and "Traceback" not in r.stderr
    assert not out.exists()


@pytest.mark.slow
def test_an_unreachable_scheduler_is_exit_2_before_any_work(runner, tmp_path):
    pytest.importorskip("distributed")
    out = tmp_path / "d"
    addr = f"tcp://127.0.0.1:{_free_port()}"
    r = runner.invoke(cli, ["sweep", *GRID, "-o", str(out), "--scheduler", addr, "--timeout", "2"])
    assert r.exit_code == 2, r.output
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "cannot reach the Dask scheduler" in lines[0]
    assert not out.exists()


def test_a_missing_output_parent_is_exit_2(runner, tmp_path):
    r = _sweep(runner, tmp_path / "no" / "such")
    assert r.exit_code == 2 and "parent directory does not exist" in r.stderr
