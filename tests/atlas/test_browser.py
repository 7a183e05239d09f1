"""The atlas in headless Chromium: pages load cleanly, filters count right, the 3-D view plays,
and the site works from file:// and from a static web server; the animate HTML player too."""

from __future__ import annotations

import functools
import hashlib
import http.server
import json
import os
import threading
from pathlib import Path

import pytest

from overcon_cli.cli import cli

pytestmark = pytest.mark.slow

PICTURES = Path(__file__).resolve().parents[2] / "docs" / "pictures"
FEATURED = "sg2-M4-P4S5-e1"  # the README's featured bonding


def _url(path: Path) -> str:
    return path.resolve().as_uri()


@pytest.fixture(scope="module")
def rows(cat):
    from overcon_cli.output.atlas.content import gather, index_rows

    return index_rows(gather(cat))


def _visible(watched, kind: str | None = None) -> list[str]:
    sel = "tr[data-kind]" if kind is None else f"tr[data-kind={kind}]"
    return watched.page.eval_on_selector_all(
        sel, "rs => rs.filter(r => !r.hidden).map(r => r.querySelector('td.id a').textContent)"
    )


def _expected(rows, cls="", m="", group="", column="", full=False, q="") -> list[str]:
    """The filters of the index, applied in Python to the rows the index was made from."""
    return [
        r.id
        for r in rows
        if (not cls or r.cls == cls)
        and (not m or str(r.mobility) == m)
        and (not group or group in r.groups)
        and (not column or r.column == column)
        and (not full or r.ee_full)
        and (not q or q.lower() in r.search)
    ]


def test_the_index_loads_with_no_console_error_and_no_failed_request(atlas_site, watched, rows) -> None:
    watched.goto(_url(atlas_site / "index.html"))
    watched.page.wait_for_load_state("load")
    assert watched.errors == [] and watched.failed == []
    assert watched.outside(_url(atlas_site)) == [] and len(watched.requests) > 3
    assert _visible(watched) == [r.id for r in rows]


def test_filtering_m_3_shows_the_catalogues_count(atlas_site, watched, catalogue) -> None:
    watched.goto(_url(atlas_site / "index.html"))
    watched.page.select_option("select[name=m]", "3")
    shown = _visible(watched, "bonding")
    assert len(shown) == catalogue.counts()[3]["total"]
    assert set(shown) == {b.id for b in catalogue.listed() if b.mobility == 3}
    assert watched.page.text_content("#shown-bonding") == str(len(shown))
    every = _visible(watched)  # the filter bar counts the rows of all sections (examples, families too)
    assert watched.page.text_content("#shown-all") == f"{len(every)} rows shown in all sections"


@pytest.mark.parametrize(
    "settings",
    [
        {"cls": "linear-angular"},
        {"cls": "rrrs"},
        {"m": "4", "full": True},
        {"group": "sg-2"},
        {"column": "8b"},
        {"q": "bennett"},
        {"m": "2", "column": "7a", "q": "p3"},
    ],
    ids=lambda s: "-".join(f"{k}={v}" for k, v in s.items()),
)
def test_each_filter_shows_what_it_says(atlas_site, watched, rows, settings) -> None:
    watched.goto(_url(atlas_site / "index.html"))
    p = watched.page
    for key in ("cls", "m", "group", "column"):
        if key in settings:
            p.select_option(f"select[name={key}]", settings[key])
    if settings.get("full"):
        p.check("input[name=full]")
    if "q" in settings:
        p.fill("input[name=q]", settings["q"])
    expected = _expected(rows, **settings)
    assert expected, settings  # the filter picks something
    assert _visible(watched) == expected
    assert watched.errors == []


def _check_viewer(watched) -> None:
    p = watched.page
    frames = p.evaluate("document.getElementById('scene')._transitionData._frames.length")
    assert frames >= 20 and str(frames) == p.get_attribute("#scene", "data-frames")
    before = p.evaluate("document.getElementById('scene').data[0].x.slice()")
    p.click("#play")
    p.wait_for_function("document.getElementById('scene').dataset.frame !== '0'", timeout=30_000)
    assert p.get_attribute("#play", "data-state") == "playing"
    p.click("#play")
    assert p.get_attribute("#play", "data-state") == "paused"
    assert p.evaluate("document.getElementById('scene').data[0].x") != before  # the drawing moved


@pytest.mark.parametrize("ident", [FEATURED, "first", "last"])
def test_a_bonding_page_loads_and_its_motion_plays(atlas_site, watched, rows, ident) -> None:
    bondings = [r for r in rows if r.kind == "bonding"]
    row = {"first": bondings[0], "last": bondings[-1]}.get(ident) or next(
        r for r in bondings if r.id == ident
    )
    watched.goto(_url(atlas_site / row.href))
    watched.page.wait_for_load_state("load")
    assert watched.page.text_content("h1").strip().endswith(row.id)
    assert f"overcon verify {row.id}" in watched.page.text_content("ul.commands")
    _check_viewer(watched)
    assert watched.errors == [] and watched.failed == []
    assert watched.outside(_url(atlas_site)) == []


@pytest.mark.parametrize("kind", ["family", "example"])
def test_an_rrrs_family_and_an_example_page_load(atlas_site, watched, rows, kind) -> None:
    row = next(r for r in rows if r.kind == kind)
    watched.goto(_url(atlas_site / row.href))
    watched.page.wait_for_load_state("load")
    _check_viewer(watched)
    assert watched.errors == [] and watched.failed == []


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args: object) -> None:
        pass


def test_the_site_works_from_a_static_web_server(atlas_site, watched) -> None:
    handler = functools.partial(_Quiet, directory=str(atlas_site))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    bad: list[str] = []
    watched.page.on("response", lambda r: bad.append(f"{r.status} {r.url}") if r.status >= 400 else None)
    try:
        base = f"http://127.0.0.1:{server.server_address[1]}/"
        watched.goto(base + "index.html")
        link = watched.page.locator(f"td.id a[href='bondings/{FEATURED}.html']")
        link.scroll_into_view_if_needed()
        watched.page.wait_for_load_state("networkidle")  # the thumbnails in view load before we leave
        link.click()
        watched.page.wait_for_function("document.documentElement.dataset.ready === '1'", timeout=60_000)
        watched.page.wait_for_load_state("load")
        assert watched.page.url == base + f"bondings/{FEATURED}.html"
    finally:
        server.shutdown()
        server.server_close()
    assert bad == [] and watched.errors == [] and watched.failed == []
    assert watched.outside(base) == []


def _not_blank(path: Path) -> None:
    from PIL import Image

    with Image.open(path) as im:
        lo, hi = im.convert("L").getextrema()
    assert hi - lo > 100, path


def test_screenshots_of_the_index_and_a_bonding_page(atlas_site, watched, tmp_path) -> None:
    """The README's pictures; written to docs/pictures/ (and recorded in its pictures.json) with
    OVERCON_ATLAS_PICTURES=1."""
    shots = {  # name: page, height of the picture, the M filter
        "atlas_index.png": (_url(atlas_site / "index.html"), 1100, "3"),
        "atlas_bonding.png": (_url(atlas_site / "bondings" / f"{FEATURED}.html"), 1420, None),
    }
    keep = os.environ.get("OVERCON_ATLAS_PICTURES") == "1"
    for name, (url, height, m) in shots.items():
        watched.page.set_viewport_size({"width": 1280, "height": height})
        watched.goto(url)
        watched.page.wait_for_load_state("load")
        if m is not None:
            watched.page.select_option("select[name=m]", m)
        else:  # a few frames into the motion
            for _ in range(6):
                watched.page.click("#step-fwd")
        watched.page.wait_for_timeout(500)
        out = (PICTURES if keep else tmp_path) / name
        watched.page.screenshot(path=str(out))
        _not_blank(out)
    if keep:  # docs/pictures/pictures.json records every README picture's SHA-256
        manifest_path = PICTURES / "pictures.json"
        manifest = json.loads(manifest_path.read_text(encoding="utf-8"))
        for name in shots:
            manifest[name] = {"sha256": hashlib.sha256((PICTURES / name).read_bytes()).hexdigest()}
        text = json.dumps(dict(sorted(manifest.items())), indent=2, ensure_ascii=False) + "\n"
        manifest_path.write_text(text, encoding="utf-8")
    assert watched.errors == []


def test_the_animate_page_autoplays_and_its_buttons_render(runner, watched, tmp_path) -> None:
    out = tmp_path / "motion.html"
    res = runner.invoke(cli, ["animate", FEATURED, "-o", str(out), "--frames", "6", "--autoplay"])
    assert res.exit_code == 0, res.output
    watched.page.goto(_url(out))
    p = watched.page
    boxes = p.eval_on_selector_all(
        ".anim-buttons button svg", "s => s.map(e => e.getBoundingClientRect().width)"
    )
    assert len(boxes) == 9 and min(boxes) > 0
    p.evaluate("window.firstFrame = document.querySelector('.animation img').src")
    p.wait_for_function("document.querySelector('.animation img').src !== window.firstFrame", timeout=30_000)
    assert watched.errors == [] and watched.failed == []
