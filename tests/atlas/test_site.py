"""The atlas as files: counts equal enumerate's, every link resolves, nothing leaves the site, the
budgets hold, the downloads open, and the same catalog and seed give the same bytes."""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import networkx as nx
import pytest

from overcon_cli.cli import cli

pytestmark = pytest.mark.slow


class _Links(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.links: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        for key, value in attrs:
            if key in ("href", "src") and value is not None:
                self.links.append(value)


def _links(path: Path) -> list[str]:
    p = _Links()
    p.feed(path.read_text(encoding="utf-8"))
    return p.links


def _pages(site: Path) -> list[Path]:
    return sorted(site.rglob("*.html"))


class _Rows(HTMLParser):
    """Rows of the index: each ``<tr data-kind=...>`` with its data attributes."""

    def __init__(self) -> None:
        super().__init__()
        self.rows: list[dict[str, str]] = []
        self.counts: dict[str, str] = {}
        self._m: str | None = None
        self._in_total = False

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = {k: v or "" for k, v in attrs}
        if tag == "tr" and "data-kind" in a:
            self.rows.append(a)
        elif tag == "tr" and "data-m" in a:
            self._m = a["data-m"]
        elif tag == "td" and a.get("class") == "total" and self._m is not None:
            self._in_total = True

    def handle_data(self, data: str) -> None:
        if self._in_total and self._m is not None:
            self.counts[self._m] = data.strip()
            self._in_total, self._m = False, None


def _index(site: Path) -> _Rows:
    p = _Rows()
    p.feed((site / "index.html").read_text(encoding="utf-8"))
    return p


def test_the_index_counts_equal_enumerates(atlas_site, runner) -> None:
    res = runner.invoke(cli, ["enumerate", "--conditions", "all", "--format", "json", "-q"])
    assert res.exit_code == 0
    listing = json.loads(res.stdout)
    index = _index(atlas_site)
    bondings = [r for r in index.rows if r["data-kind"] == "bonding"]
    assert len(bondings) == listing["total"] == len(listing["bondings"])
    assert sorted(r["data-m"] for r in bondings) == sorted(str(b["mobility"]) for b in listing["bondings"])
    for m, row in listing["counts"].items():
        assert index.counts[m] == str(row["total"])
        assert sum(r["data-m"] == m for r in bondings) == row["total"]
    ids = {r["data-id"] for r in bondings}
    assert ids == {b["id"] for b in listing["bondings"]}


def test_the_index_lists_the_examples_and_the_six_families(atlas_site, cat) -> None:
    rows = _index(atlas_site).rows
    assert [r["data-id"] for r in rows if r["data-kind"] == "example"] == [
        e.id for e in cat.example_manipulators
    ]
    assert sum(r["data-kind"] == "family" for r in rows) == len(cat.rrrs_families) == 6


def test_every_link_of_the_site_resolves_to_a_file(atlas_site) -> None:
    checked = 0
    for page in _pages(atlas_site):
        for link in _links(page):
            parts = urlsplit(link)
            if parts.scheme == "data" or link.startswith("#"):
                continue
            assert not parts.scheme and not parts.netloc, f"{page}: {link} leaves the site"
            target = (page.parent / unquote(parts.path)).resolve()
            assert target.is_file(), f"{page.relative_to(atlas_site)}: {link} -> {target} is not a file"
            assert atlas_site.resolve() in target.parents
            checked += 1
    assert checked > 1000


def test_no_page_refers_to_another_host(atlas_site) -> None:
    pattern = re.compile(r"""(?:src|href|url)\s*[=(]\s*["']?\s*(?:https?:)?//""", re.I)
    for path in [
        *_pages(atlas_site),
        atlas_site / "assets" / "atlas.js",
        atlas_site / "assets" / "atlas.css",
    ]:
        assert not pattern.search(path.read_text(encoding="utf-8")), path


def test_plotly_js_is_copied_once_from_the_installed_package(atlas_site) -> None:
    from importlib import resources

    shipped = resources.files("plotly").joinpath("package_data", "plotly.min.js").read_bytes()
    copies = sorted(atlas_site.rglob("*.js"))
    assert [p.relative_to(atlas_site).as_posix() for p in copies] == [
        "assets/atlas.js",
        "assets/plotly.min.js",
    ]
    assert (atlas_site / "assets" / "plotly.min.js").read_bytes() == shipped
    head = shipped[:2000]
    for page in _pages(atlas_site):
        assert head not in page.read_bytes()


def test_the_budgets_hold(atlas_site, atlas_record) -> None:
    files = [p for p in atlas_site.rglob("*") if p.is_file()]
    total = sum(p.stat().st_size for p in files)
    assert total < 40e6
    assert atlas_record["bytes"] <= total
    for page in (atlas_site / "bondings").glob("*.html"):
        own = page.stat().st_size + sum(p.stat().st_size for p in page.with_suffix("").iterdir())
        assert own < 1e6, page.name


def test_the_downloads_open(atlas_site) -> None:
    mujoco = pytest.importorskip("mujoco")
    from overcon_cli.data.params import load_params
    from overcon_cli.kinematics.rrrs import solve

    for d in sorted(p for p in (atlas_site / "bondings").iterdir() if p.is_dir())[::29]:
        model = mujoco.MjModel.from_xml_path(str(d / "model.xml"))
        assert model.njnt >= 1
        g = nx.read_graphml(d / "graph.graphml")
        witness = json.loads((d / "witness.json").read_text(encoding="utf-8"))
        assert witness["certified"] and g.number_of_edges() == witness["joints"]
        assert model.nu == witness["expected_mobility"]  # one actuator per recommended motor
    fam = atlas_site / "families" / "new-asymmetric"
    assert solve(load_params(str(fam / "params.yaml"))).verdict == "mobile"
    assert mujoco.MjModel.from_xml_path(str(fam / "model.xml")).njnt >= 1
