"""A catalog is refused, in one line, when it asks for what the code lacks (design/supported.py)."""

import pytest

from overcon_cli.cli import cli
from overcon_cli.data.catalog import load_catalog
from overcon_cli.design import supported
from overcon_cli.kinematics import relations
from overcon_cli.model.errors import CatalogError


@pytest.fixture(autouse=True)
def _fresh_memo(monkeypatch):
    monkeypatch.setattr(supported, "_CHECKED", set())


def _edit(path, old, new):
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))


def test_the_packaged_catalog_is_supported_in_full(cat):
    assert supported.check_supported(cat) is cat


def test_a_family_without_a_synthesizer_loads_but_is_not_supported(catalog_copy, runner):
    _edit(catalog_copy / "rrrs_families.yaml", "- id: new-asymmetric", "- id: new-unknown")
    cat = load_catalog(catalog_copy)
    with pytest.raises(CatalogError, match=r"rrrs_families.yaml: entry 'new-unknown': no synthesizer"):
        supported.check_families(cat)
    supported.check_relations(cat)  # the relations are not concerned
    for args in (["catalog", "validate"], ["catalog", "list"]):
        res = runner.invoke(cli, ["--catalog", str(catalog_copy), *args])
        assert res.exit_code == 2 and "no synthesizer" in res.stderr and len(res.stderr.splitlines()) == 1


def test_a_family_whose_defaults_do_not_synthesize_is_not_supported(catalog_copy):
    """bennett-spherical with h = 5 > sqrt(a57^2 + a68^2): its synthesizer cannot place the centre."""
    _edit(catalog_copy / "rrrs_families.yaml", "    h: 0.4\n", "    h: 5.0\n")
    with pytest.raises(CatalogError, match=r"entry 'bennett-spherical': its defaults do not synthesize"):
        supported.check_families(load_catalog(catalog_copy))


def test_a_relation_without_a_construction_is_not_supported(cat, monkeypatch):
    monkeypatch.delitem(relations.BUILDERS, "pp-equal-twist")
    with pytest.raises(CatalogError, match=r"relations.yaml: entry 'pp-equal-twist': no construction"):
        supported.check_relations(cat)


def test_an_enumeration_checks_the_relations(cat, monkeypatch):
    from overcon_cli.design.enumeration import enumerate_bondings

    monkeypatch.delitem(relations.BUILDERS, "pp-equal-twist")
    with pytest.raises(CatalogError, match="no construction"):
        enumerate_bondings(cat, [2])
