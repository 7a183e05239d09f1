"""Sweep directories: whole partition files, a manifest that names the sweep, resumption."""

import csv
import json

import pytest

from overcon_cli.design.sweep import make_spec, partitions, run_partition
from overcon_cli.design.sweep_store import MANIFEST, SweepStore, cell
from overcon_cli.model.errors import OutputError

FORMATS = ["csv", "jsonl", "parquet"]


@pytest.fixture(scope="module")
def spec(cat):
    return make_spec(cat, "bennett-spherical", ["alpha46=-170:170:5", "h=-1:1:3"], samples=60, partition=4)


def _read(path, fmt):
    if fmt == "jsonl":
        return [json.loads(line) for line in path.read_text().splitlines()]
    if fmt == "csv":
        with open(path, newline="") as fh:
            return list(csv.DictReader(fh))
    pq = pytest.importorskip("pyarrow.parquet")
    return pq.read_table(path).to_pylist()


@pytest.mark.parametrize("fmt", FORMATS)
def test_each_partition_file_holds_its_records_in_index_order(tmp_path, spec, fmt):
    store = SweepStore(tmp_path / "d", spec, fmt)
    assert store.open(resume=False) == set()
    for start, stop in partitions(spec):
        part = run_partition(spec, start, stop)
        path = store.write(part)
        rows = _read(path, fmt)
        assert [int(r["index"]) for r in rows] == list(range(start, stop))
        assert list(rows[0]) == list(spec.columns())
        assert store.read_outcomes(start, stop) == [r["outcome"] for r in part.records]
    assert not list((tmp_path / "d").glob(".*"))  # no temporary file left
    man = json.loads((tmp_path / "d" / MANIFEST).read_text())
    assert man["digest"] == spec.digest and man["spec"] == spec.to_record() and man["format"] == fmt
    assert man["points"] == 15 and man["partitions"] == 4


def test_resume_finds_the_finished_partitions_and_removes_stale_temporaries(tmp_path, spec):
    store = SweepStore(tmp_path, spec, "csv")
    store.open(resume=False)
    store.write(run_partition(spec, 4, 8))
    (tmp_path / ".part-08-12.csv.999.tmp").write_text("half a file")
    (tmp_path / "part-00-03.csv").write_text("not one of this spec's ranges")
    assert store.open(resume=True) == {4}
    assert not (tmp_path / ".part-08-12.csv.999.tmp").exists()


def test_a_directory_of_another_sweep_is_refused(tmp_path, spec, cat):
    SweepStore(tmp_path, spec, "csv").open(resume=False)
    other = make_spec(cat, "bennett-spherical", ["alpha46=-170:170:6", "h=-1:1:3"], samples=60, partition=4)
    for s, fmt in ((other, "csv"), (spec, "jsonl")):
        with pytest.raises(OutputError, match="holds another sweep"):
            SweepStore(tmp_path, s, fmt).check(resume=True)
    with pytest.raises(OutputError, match="add --resume"):
        SweepStore(tmp_path, spec, "csv").check(resume=False)


def test_a_directory_with_other_files_is_not_taken(tmp_path, spec):
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(OutputError, match="not a sweep directory"):
        SweepStore(tmp_path, spec, "csv").check(resume=True)
    with pytest.raises(OutputError, match="parent directory does not exist"):
        SweepStore(tmp_path / "a" / "b", spec, "csv").check(resume=False)
    (tmp_path / "x").mkdir()
    (tmp_path / "x" / MANIFEST).write_text("[1, 2]")
    with pytest.raises(OutputError, match="not a sweep manifest"):
        SweepStore(tmp_path / "x", spec, "csv").check(resume=True)


def test_check_writes_nothing(tmp_path, spec):
    SweepStore(tmp_path / "new", spec, "csv").check(resume=False)
    assert not (tmp_path / "new").exists()


def test_cells_are_plain_text():
    assert cell([[1.5, 2.0]]) == "[[1.5,2.0]]"
    assert cell(False) == "false" and cell(3) == "3" and cell("a,b") == "a,b"
