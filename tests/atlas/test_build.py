"""Building the atlas: fixed bytes, a previous atlas replaced, a page for every entry."""

from __future__ import annotations

from pathlib import Path

import pytest

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def site_data(cat):
    from overcon_cli.output.atlas import gather

    return gather(cat)


def _pick(site_data) -> set[str]:
    """One bonding of each class, an example and a family."""
    first = {}
    for b in site_data.bondings:
        first.setdefault(b.group.cls, b.id)
    return {*first.values(), site_data.example_ids[0], site_data.family_ids[0]}


def _tree(root: Path) -> dict[str, bytes]:
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_the_same_catalog_and_seed_give_the_same_bytes(site_data, tmp_path) -> None:
    from overcon_cli.output.atlas import build_site

    ids = _pick(site_data)

    def pick(row) -> bool:
        return row.id in ids

    one = build_site(site_data, tmp_path / "one", jobs=1, only=pick)
    two = build_site(site_data, tmp_path / "two", jobs=2, only=pick)
    assert one.pages == two.pages and sum(one.pages.values()) == len(ids) == 4
    a, b = _tree(tmp_path / "one"), _tree(tmp_path / "two")
    assert a.keys() == b.keys()
    assert [k for k in a if a[k] != b[k]] == []
    build_site(site_data, tmp_path / "one", jobs=1, only=pick)  # a previous atlas is replaced
    assert _tree(tmp_path / "one") == a


def test_atlas_writes_a_page_for_every_entry(atlas_site, atlas_record, cat, catalogue) -> None:
    assert atlas_record["pages"] == {
        "bonding": len(catalogue.listed()),
        "example": len(cat.example_manipulators),
        "family": len(cat.rrrs_families),
    }
    for kind, d in (("bonding", "bondings"), ("example", "examples"), ("family", "families")):
        assert len(list((atlas_site / d).glob("*.html"))) == atlas_record["pages"][kind]
    for name in (
        "index.html",
        "assets/plotly.min.js",
        "assets/atlas.js",
        "assets/atlas.css",
        ".overcon-atlas",
    ):
        assert (atlas_site / name).is_file(), name
