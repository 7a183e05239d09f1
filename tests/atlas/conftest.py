"""The atlas, built once per test session (shared by the xdist workers), and headless Chromium.

The site is built by the command line itself (``overcon atlas -o DIR``) into a directory that
every xdist worker of the session sees; the first worker builds it under a lock, the others wait
and reuse it. Browser tests drive Debian's Chromium through Playwright (``executable_path``);
they are skipped only where no Chromium (or no Playwright) can be found, and CI installs both.
"""

from __future__ import annotations

import contextlib
import json
import os
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from tests.atlas.chromium import chromium_path, launch


@contextlib.contextmanager
def _locked(path: Path) -> Iterator[None]:
    """An exclusive lock between the processes of one session (a lock file made with O_EXCL)."""
    while True:
        try:
            fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
            break
        except FileExistsError:
            time.sleep(0.2)
    try:
        yield
    finally:
        os.close(fd)
        path.unlink()


def _shared_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    base = tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


@pytest.fixture(scope="session")
def atlas_site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The whole atlas of the packaged catalog, seed 0, written by ``overcon atlas -o DIR``."""
    from click.testing import CliRunner

    from overcon_cli.cli import cli

    shared = _shared_dir(tmp_path_factory)
    site, done = shared / "atlas-site", shared / "atlas-site.json"
    with _locked(shared / "atlas-site.lock"):
        if not done.is_file():
            res = CliRunner().invoke(cli, ["atlas", "-o", str(site), "-j", "2", "--format", "json"])
            assert res.exit_code == 0, res.output
            done.write_text(res.stdout, encoding="utf-8")
    return site


@pytest.fixture(scope="session")
def atlas_record(atlas_site: Path) -> dict:
    """What ``overcon atlas --format json`` said about the session's site."""
    return json.loads((atlas_site.parent / "atlas-site.json").read_text(encoding="utf-8"))


@dataclass
class Watched:
    """A browser page with its console errors and failed requests recorded."""

    page: object
    errors: list[str] = field(default_factory=list)
    failed: list[str] = field(default_factory=list)
    requests: list[str] = field(default_factory=list)

    def outside(self, root: str) -> list[str]:
        """Requests to anything but ``root`` (the site's URL) or inline ``data:``."""
        return [u for u in self.requests if not u.startswith((root, "data:"))]

    def goto(self, url: str) -> None:
        self.page.goto(url)
        self.page.wait_for_function("document.documentElement.dataset.ready === '1'", timeout=60_000)


@pytest.fixture(scope="session")
def browser():
    """Headless Chromium (Debian's), or a skip where none can be found."""
    if chromium_path() is None:
        pytest.skip("no Chromium found (apt-get install -y chromium)")
    sync_api = pytest.importorskip("playwright.sync_api")
    with sync_api.sync_playwright() as p:
        b = launch(p)
        yield b
        b.close()


@pytest.fixture
def watched(browser) -> Iterator[Watched]:
    """A fresh page of 1280 x 900 whose console errors and failed requests are recorded."""
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    page = context.new_page()
    w = Watched(page)
    page.on("console", lambda m: w.errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: w.errors.append(str(e)))
    page.on("requestfailed", lambda r: w.failed.append(f"{r.url}: {r.failure}"))
    page.on("request", lambda r: w.requests.append(r.url))
    yield w
    context.close()
