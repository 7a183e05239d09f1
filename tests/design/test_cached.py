"""A cache that cannot lie (issue 20): what ``enumerate`` prints never depends on what the cache holds.

Every test compares a run on a tampered (or broken, or shared) cache with the same run on a
fresh one: the listing must be the same, character for character, and ``-v`` says once what
was not believed.
"""

import copy
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from overcon_cli.cli import cli
from overcon_cli.data import cache as cache_mod
from overcon_cli.data.cache import FORMAT, Cache, canonical_digest
from tests.conftest import examples

ARGS = ["enumerate", "--mobility", "2", "--conditions", "all", "--ground", "--format", "json"]


def _run(runner, cache_dir, *extra, args=ARGS):
    res = runner.invoke(cli, [*extra, *args], env={"OVERCON_CACHE_DIR": str(cache_dir)})
    assert res.exception is None or isinstance(res.exception, SystemExit), repr(res.exception)
    return res


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The listing on a fresh cache, and the cache file that run wrote."""
    from click.testing import CliRunner

    d = tmp_path_factory.mktemp("cache")
    res = _run(CliRunner(), d)
    assert res.exit_code == 0
    (path,) = d.glob("certificates-*.json")
    return res.stdout, path.name, json.loads(path.read_text())


def _listing(d: dict) -> str:
    return json.dumps({k: v for k, v in d.items() if k != "run"}, sort_keys=True)


def _same(a: str, b: str) -> bool:
    return _listing(json.loads(a)) == _listing(json.loads(b))


def _write(tmp_path, name, doc) -> Path:
    path = tmp_path / name
    path.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    return path


# ----------------------------------------------------------------------------- mutations


def _leaves(value, path=()):
    """Every path to a value inside a record (containers included)."""
    yield path
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _leaves(v, (*path, i))


def _mutants(v):
    """Values a hand edit, a bug or a hostile file could put in place of ``v``."""
    out = [None, "<script>alert(1)</script>", "false", "true", 99, -1, 0.5, [], {}, [[[[]]]]]
    if isinstance(v, bool):
        out += [not v, int(v), str(v).lower()]
    elif isinstance(v, int):
        out += [v + 1, v - 1, float(v), str(v), True]
    elif isinstance(v, float):
        out += [v * 2 + 1, -v, int(v), str(v)]
    elif isinstance(v, str):
        out += [v + "x", "", v.upper()]
    elif isinstance(v, list) and v:
        out += [v[:-1], [*v, v[0]], v[::-1]]
    elif isinstance(v, dict) and v:
        out += [dict(list(v.items())[1:]), {**v, "extra": 1}]
    return [m for m in out if m != v or type(m) is not type(v)]


def _set(record, path, value):
    node = record
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value


@st.composite
def mutation(draw, doc):
    entries = doc["entries"]
    key = draw(st.sampled_from(sorted(entries)))
    record = entries[key]["value"]
    path = draw(st.sampled_from([p for p in _leaves(record) if p]))
    node = record
    for p in path:
        node = node[p]
    return key, path, draw(st.sampled_from(_mutants(node)))


def _mutated(doc, key, path, value, *, reseal):
    doc = copy.deepcopy(doc)
    entry = doc["entries"][key]
    _set(entry["value"], path, value)
    if reseal:
        entry["sha256"] = canonical_digest(entry["value"])
    return doc


# ----------------------------------------------------------------------------- properties

MUTATION = settings(
    max_examples=examples(25),
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)


@pytest.mark.slow
@MUTATION
@given(data=st.data())
def test_no_single_field_mutation_of_the_cache_changes_what_enumerate_prints(
    reference, runner, tmp_path_factory, data
):
    """A mutation of one value of one entry (its digest left as it was) is dropped and recomputed."""
    out, name, doc = reference
    key, path, value = data.draw(mutation(doc))
    d = tmp_path_factory.mktemp("tampered")
    _write(d, name, _mutated(doc, key, path, value, reseal=False))
    res = _run(runner, d)
    assert res.exit_code == 0 and _same(res.stdout, out), (key, path, value)


# fields whose claims the witness and the bonding decide (the other numbers of a certificate,
# path_rad, max_residual and bounded_paths, and the actuation along the paths, are what was
# measured along the paths: only the digest keeps them)
RECHECKED = {
    "id", "relation", "certified", "reason", "expected_mobility", "instantaneous_mobility",
    "finite_mobility", "locked_joints", "idle_pairs", "ee_dof", "ground_choices", "witness", "seed",
    "trials",
}  # fmt: skip
MEASURED = {"actuation", "ee_singular_at"}


@pytest.mark.slow
@MUTATION
@given(data=st.data())
def test_a_resealed_mutation_of_a_claim_is_refused_by_the_schema_or_the_witness(
    reference, runner, tmp_path_factory, data
):
    """Even with its digest recomputed, a changed claim does not pass: schema, bonding, witness."""
    out, name, doc = reference
    key, path, value = data.draw(
        mutation(doc).filter(lambda m: m[1][0] in RECHECKED and not MEASURED & set(m[1]))
    )
    d = tmp_path_factory.mktemp("resealed")
    _write(d, name, _mutated(doc, key, path, value, reseal=True))
    res = _run(runner, d)
    assert res.exit_code == 0 and _same(res.stdout, out), (key, path, value)


# ------------------------------------------- tampered entries, resealed (the cases listed in issue 20)


def _first(doc, certified):
    return next(k for k, e in doc["entries"].items() if e["value"]["certified"] is certified)


@pytest.mark.parametrize(
    ("case", "certified", "path", "value"),
    [
        ("string false on an uncertified candidate", False, ("certified",), "false"),
        ("true on an uncertified candidate", False, ("certified",), True),
        ("false on a certified bonding", True, ("certified",), False),
        ("ee_dof 99", True, ("ee_dof",), 99),
        ("markup in a reason", False, ("reason",), "<script>x</script>"),
        ("a ground choice's ee DoF", True, ("ground_choices", 0, "ee_dof"), 0),
        ("a witness axis turned", True, ("witness", "axes", 0), lambda row: [*row[:3], 0.6, 0.8, 0.0]),
        ("a witness axis not unit", True, ("witness", "axes", 0, 3), lambda x: x + 0.5),
        # found by the resealed property (explore profile): 2.0 == 2 in Python, not in the listing
        ("a leg's joint as a float", True, ("ground_choices", 0, "legs", 0, 0), float),
        ("an ee joint as a float", True, ("witness", "ee_link", 0), float),
    ],
)
@pytest.mark.slow
def test_a_tampered_cache_entry_with_a_valid_seal_is_not_believed_and_is_replaced(
    reference, runner, tmp_path, case, certified, path, value
):
    out, name, doc = reference
    key = _first(doc, certified)
    if callable(value):
        node = doc["entries"][key]["value"]
        for p in path:
            node = node[p]
        value = value(node)
    _write(tmp_path, name, _mutated(doc, key, path, value, reseal=True))
    res = _run(runner, tmp_path, "-v")
    assert res.exit_code == 0 and _same(res.stdout, out), case
    notes = [line for line in res.stderr.splitlines() if "failed their check" in line]
    assert len(notes) == 1 and "1 cached certificate(s) failed their check" in notes[0]
    again = _run(runner, tmp_path, "-v")  # the entry was replaced: the next run believes the cache
    assert "failed their check" not in again.stderr and ", 0 certified afresh" in again.stderr


@pytest.mark.slow
def test_every_certified_flag_flipped_changes_nothing(reference, runner, tmp_path):
    out, name, doc = reference
    doc = copy.deepcopy(doc)
    for e in doc["entries"].values():
        e["value"]["certified"] = not e["value"]["certified"]
        e["sha256"] = canonical_digest(e["value"])
    _write(tmp_path, name, doc)
    res = _run(runner, tmp_path)
    assert res.exit_code == 0 and _same(res.stdout, out)
    cmp = _run(runner, tmp_path, args=["enumerate", "--conditions", "angular", "--compare-paper", "-q"])
    assert cmp.exit_code == 0


def test_a_symlink_to_a_tampered_copy_is_not_believed(reference, runner, tmp_path):
    out, name, doc = reference
    target = _write(
        tmp_path, "elsewhere.json", _mutated(doc, _first(doc, False), ("certified",), True, reseal=True)
    )
    (tmp_path / name).symlink_to(target)
    res = _run(runner, tmp_path, "-v")
    assert res.exit_code == 0 and _same(res.stdout, out)
    assert "1 cached certificate(s) failed their check" in res.stderr


@pytest.mark.slow
@pytest.mark.parametrize("depth", [1000, 100_000])
def test_a_deeply_nested_cache_file_is_said_once_and_replaced(reference, runner, tmp_path, depth):
    out, name, _ = reference
    _write(tmp_path, name, "[" * depth + "]" * depth)
    res = _run(runner, tmp_path, "-v")
    assert res.exit_code == 0 and _same(res.stdout, out)
    assert sum("the cache file was not used" in line for line in res.stderr.splitlines()) == 1
    assert json.loads((tmp_path / name).read_text())["format"] == FORMAT  # rewritten, usable again


@pytest.mark.parametrize(
    "content",
    [
        "",
        "not json",
        '{"format": "other", "entries": {}}',
        "[]",
        '{"format": "' + FORMAT + '", "entries": []}',
        "\udcff",
    ],
    ids=["empty", "text", "other-format", "list", "entries-list", "undecodable"],
)
@pytest.mark.slow
def test_an_unusable_cache_file_is_recomputed(reference, runner, tmp_path, content):
    out, name, _ = reference
    path = tmp_path / name
    path.write_bytes(content.encode("utf-8", "surrogateescape"))
    res = _run(runner, tmp_path, "-v")
    assert res.exit_code == 0 and _same(res.stdout, out)
    assert "the cache file was not used" in res.stderr


@pytest.mark.slow
def test_a_fifo_in_place_of_the_cache_file_does_not_hang(reference, tmp_path):
    out, name, _ = reference
    os.mkfifo(tmp_path / name)
    run = subprocess.run(
        [sys.executable, "-m", "overcon_cli", "-v", *ARGS],
        env={**os.environ, "OVERCON_CACHE_DIR": str(tmp_path)},
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0 and _same(run.stdout, out)
    assert "the cache file was not used" in run.stderr


# ----------------------------------------------------------------------------- writing


@pytest.mark.parametrize(
    "failure", [OSError("disk full"), TypeError("not serialisable"), KeyboardInterrupt()]
)
def test_a_failed_write_leaves_no_temporary_file(tmp_path, monkeypatch, failure):
    c = Cache(tmp_path / "c.json")
    c.put("k", {"v": 1})

    def broken(*args, **kwargs):
        raise failure

    monkeypatch.setattr(cache_mod.json, "dump", broken)
    if isinstance(failure, OSError):
        assert c.save() is False
    else:
        with pytest.raises(type(failure)):
            c.save()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.json.lock"]


def test_a_failed_replace_leaves_no_temporary_file(tmp_path, monkeypatch):
    c = Cache(tmp_path / "c.json")
    c.put("k", {"v": 1})
    monkeypatch.setattr(cache_mod.os, "replace", lambda a, b: (_ for _ in ()).throw(OSError("read-only")))
    assert c.save() is False
    assert not list(tmp_path.glob(".tmp-*"))


def test_a_run_that_certifies_a_subset_adds_to_the_file(tmp_path):
    a, b = Cache(tmp_path / "c.json"), Cache(tmp_path / "c.json")  # both read the file before either writes
    a.put("m2", {"v": 2})
    b.put("m3", {"v": 3})
    assert a.save() and b.save()
    c = Cache(tmp_path / "c.json")
    assert (c.get("m2"), c.get("m3")) == ({"v": 2}, {"v": 3})


def test_an_entry_whose_digest_does_not_match_is_dropped(tmp_path):
    path = tmp_path / "c.json"
    path.write_text(json.dumps({"format": FORMAT, "entries": {"k": {"value": {"v": 1}, "sha256": "0" * 64}}}))
    c = Cache(path)
    assert c.get("k") is None and c.dropped == 1


@pytest.mark.slow
def test_two_concurrent_processes_keep_each_others_entries(reference, tmp_path):
    """Two runs on one cache directory at once, each certifying its own mobility: the file holds both."""
    env = {**os.environ, "OVERCON_CACHE_DIR": str(tmp_path)}
    argv = [sys.executable, "-m", "overcon_cli", "-q", "enumerate", "--conditions", "all", "--format", "json"]
    runs = [subprocess.Popen([*argv, "--mobility", m], env=env, stdout=subprocess.PIPE) for m in ("2", "3")]
    outs = [json.loads(p.communicate(timeout=300)[0]) for p in runs]
    assert all(p.returncode == 0 for p in runs)
    (path,) = tmp_path.glob("certificates-*.json")
    entries = json.loads(path.read_text())["entries"]
    listed = {b["id"] for o in outs for b in o["bondings"]}
    cached = {k.split("|")[0] for k, e in entries.items() if e["value"]["certified"]}
    assert listed <= cached
    for m in ("2", "3"):
        again = subprocess.run(
            [*argv[:3], "-v", *argv[4:], "--mobility", m], env=env, capture_output=True, text=True
        )
        assert again.returncode == 0 and ", 0 certified afresh" in again.stderr, again.stderr
