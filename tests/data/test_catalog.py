import json

import pytest

from overcon_cli.cli import cli
from overcon_cli.data.catalog import FILES, load_catalog
from overcon_cli.model.errors import CatalogError


def test_counts_of_each_kind(cat):
    assert len(cat.joint_conditions) == 5
    assert len(cat.angular_conditions) == 4
    assert len(cat.linear_angular_conditions) == 8
    assert len(cat.structural_groups) == 14
    assert len(cat.end_effector_chains) == 6
    assert len(cat.rrrs_families) == 6
    assert len(cat.example_manipulators) == 4


def test_group_invariants(cat):
    for g in cat.structural_groups:
        assert sum(len(b.joints) for b in g.blocks) == 5
        assert {len(b.joints) for b in g.blocks} == {2, 3}
        assert g.source.startswith("Table 5")


def test_chain_invariants(cat):
    assert [c.me for c in cat.end_effector_chains] == [5 + c.sum_f for c in cat.end_effector_chains]
    assert max(c.me for c in cat.end_effector_chains) <= 10


def _edit(path, old, new):
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))


@pytest.mark.parametrize(
    "fname,old,new,needle",
    [
        (
            "structural_groups.yaml",
            "blocks: [{kind: S, joints: [1, 2, 3]}, {kind: S, joints: [4, 5]}]",
            "blocks: [{kind: Q, joints: [1, 2, 3]}, {kind: S, joints: [4, 5]}]",
            "unknown block kind 'Q'",
        ),
        ("structural_groups.yaml", "  - id: sg-2\n", "  - id: sg-1\n", "duplicate id"),
        (
            "structural_groups.yaml",
            '    relations: [sp-equal-height]\n    printed: ["a12 = 0"',
            '    printed: ["a12 = 0"',
            "key 'relations': missing required key",
        ),
        (
            "structural_groups.yaml",
            "    relations: [ss-centre-distance]",
            "    relations: [pp-equal-twist]",
            "not the group's blocks",
        ),
        (
            "structural_groups.yaml",
            "    relations: [ss-centre-distance]",
            "    relations: [s-point-on-bennett-axis4]",
            "linear-angular relation",
        ),
        (
            "relations.yaml",
            "  - id: pp-equal-twist",
            "  - id: pp-no-code",
            "no DH conditions for this relation in the code",
        ),
        ("end_effector_chains.yaml", "sum_f: 2, me: 7", "sum_f: 2, me: 8", "Eq. 34"),
        (
            "structural_groups.yaml",
            "{kind: P, joints: [3, 4, 5]}]\n    relations: [sp-equal-height]",
            "{kind: P, joints: [3, 4, 5, 6]}]\n    relations: [sp-equal-height]",
            "Eq. 30",
        ),
        (
            "rrrs_families.yaml",
            "{expr: a24 = 0, dim: 1}",
            "{expr: a24 = bogus, dim: 1}",
            "unknown name 'bogus'",
        ),
        (
            "published_counts.yaml",
            "kind: published_counts",
            "kind: published_counts\n  bad: [",
            "YAML syntax error",
        ),
    ],
)
def test_broken_catalog_one_line_error(catalog_copy, runner, fname, old, new, needle):
    _edit(catalog_copy / fname, old, new)
    with pytest.raises(CatalogError) as exc:
        load_catalog(catalog_copy)
    assert needle in str(exc.value)
    assert fname in str(exc.value)
    res = runner.invoke(cli, ["--catalog", str(catalog_copy), "catalog", "validate"])
    assert res.exit_code == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in res.output


def test_env_catalog_and_missing_file(catalog_copy, runner):
    (catalog_copy / "rrrs_families.yaml").unlink()
    res = runner.invoke(cli, ["catalog", "validate"], env={"OVERCON_CATALOG": str(catalog_copy)})
    assert res.exit_code == 2 and "rrrs_families.yaml: file not found" in res.stderr


def test_debug_shows_traceback(catalog_copy, runner):
    (catalog_copy / "rrrs_families.yaml").unlink()
    res = runner.invoke(cli, ["--debug", "--catalog", str(catalog_copy), "catalog", "validate"])
    assert isinstance(res.exception, CatalogError)


def test_catalog_list_json(runner):
    res = runner.invoke(cli, ["catalog", "list", "--format", "json"])
    assert res.exit_code == 0
    data = json.loads(res.stdout)
    assert data.pop("run")["tool"] == "overcon"
    sizes = {k: len(v) for k, v in data.items()}
    assert sizes == {
        "bonding_rule": 1,
        "joint_conditions": 5,
        "relations": 8,
        "angular_conditions": 4,
        "linear_angular_conditions": 8,
        "structural_groups": 14,
        "end_effector_chains": 6,
        "rrrs_families": 6,
        "example_manipulators": 4,
        "published_counts": 5,
    }
    assert all("id" in e for v in data.values() for e in v)


def test_catalog_show_and_validate(runner):
    res = runner.invoke(cli, ["--format", "json", "catalog", "show", "sg-12"])
    assert res.exit_code == 0 and json.loads(res.stdout)["source"] == "Table 5.12"
    res = runner.invoke(cli, ["catalog", "show", "nope"])
    assert res.exit_code == 2 and "no catalog entry 'nope'" in res.stderr
    res = runner.invoke(cli, ["catalog", "validate"])
    assert res.exit_code == 0 and "valid" in res.stdout
    res = runner.invoke(cli, ["catalog", "list"])
    assert res.exit_code == 0 and "structural_groups (14)" in res.stdout


def test_installed_package_ships_the_catalog(tmp_path):
    """From outside the source tree, the installed package finds every catalog file inside itself."""
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "OVERCON_CATALOG")}
    code = (
        "from importlib import resources; from overcon_cli.data.catalog import FILES, load_catalog; "
        "root = resources.files('overcon_cli.catalog_data'); "
        "print(sum(root.joinpath(f).is_file() for f in FILES.values()), len(load_catalog().structural_groups))"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True)
    if "No module named 'overcon_cli'" in out.stderr:
        pytest.skip("overcon is not installed in this interpreter (run from a source tree only)")
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == [str(len(FILES)), "14"]


def test_an_unknown_key_is_refused_not_ignored(catalog_copy):
    """The spec of each kind lists every key its entries may hold: a misspelt one is an error."""
    _edit(catalog_copy / "end_effector_chains.yaml", "sum_f: 2, me: 7", "sum_f: 2, me: 7, mee: 7")
    with pytest.raises(CatalogError, match=r"end_effector_chains.yaml: entry 'ee-3': key 'mee': unknown key"):
        load_catalog(catalog_copy)


def test_an_unknown_top_level_key_is_refused(catalog_copy):
    _edit(catalog_copy / "relations.yaml", "kind: relations\n", "kind: relations\nentriez: []\n")
    with pytest.raises(CatalogError, match=r"relations.yaml: key 'entriez': unknown key"):
        load_catalog(catalog_copy)


def test_a_confidence_outside_its_vocabulary_is_refused(catalog_copy):
    _edit(catalog_copy / "structural_groups.yaml", "confidence: high", "confidence: sure")
    with pytest.raises(CatalogError, match=r"key 'confidence': must be one of high, medium, low"):
        load_catalog(catalog_copy)


def test_every_record_gives_back_the_keys_of_its_entry(cat):
    """Each spec maps its file's keys to record attributes; ``to_record`` maps them back."""
    records = {"bonding_rule": [cat.rule]} | {k: getattr(cat, k) for k in FILES if k != "bonding_rule"}
    for kind, entries in cat.raw.items():
        for raw, record in zip(entries, records[kind], strict=True):
            assert set(raw) - {"also_blocks"} <= set(record.to_record()), (kind, raw["id"])
            assert record.id == raw["id"]


def test_the_catalog_and_its_records_have_short_reprs(cat):
    assert len(repr(cat)) < 300
    records = [cat.rule, *(e for k in FILES if k != "bonding_rule" for e in getattr(cat, k))]
    assert max(len(repr(r)) for r in records) < 300


def test_the_catalog_record_is_plain_data(cat):
    rec = cat.to_record()
    assert json.loads(json.dumps(rec)) == rec
    assert [len(rec[k]) for k in FILES] == [len(v) for v in cat.raw.values()]
