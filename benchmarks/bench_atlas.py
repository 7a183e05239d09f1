"""Benchmark: the atlas (``overcon atlas``) built from a warm certificate cache, its sizes, and how
fast its index becomes interactive in headless Chromium.

Budgets (issue 22): the whole site in < 120 s on 2 cores from a warm cache, < 40 MB in all, each
bonding page < 1 MB plus the shared assets, the index interactive in < 1 s in headless Chromium.
Printed, with the whole site built on ``--jobs`` workers and on one in the same run (their ratio)
and the CPU time of the one-worker build, which does not depend on what else the machine runs.

Run: ``python benchmarks/bench_atlas.py [--jobs 2] [--out DIR]``
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

from overcon_cli.data.catalog import load_catalog
from overcon_cli.output.atlas import build_site, gather

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.atlas.chromium import launch


def _sizes(root: Path) -> tuple[int, str, int]:
    total = sum(p.stat().st_size for p in root.rglob("*") if p.is_file())
    worst, worst_size = "", 0
    for page in (root / "bondings").glob("*.html"):
        own = page.stat().st_size + sum(p.stat().st_size for p in page.with_suffix("").iterdir())
        if own > worst_size:
            worst, worst_size = page.stem, own
    return total, worst, worst_size


def _interactive(index: Path, runs: int = 5) -> list[float] | None:
    """Milliseconds from navigation to the index's filters wired (``data-ready-ms``), per run."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        return None
    out = []
    with sync_playwright() as p:
        browser = launch(p)
        if browser is None:
            return None
        for _ in range(runs):
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            page.goto(index.resolve().as_uri())
            page.wait_for_function("document.documentElement.dataset.ready === '1'")
            out.append(float(page.get_attribute("html", "data-ready-ms") or "nan"))
            page.close()
        browser.close()
    return out


def _build(site, out: Path, jobs: int) -> tuple[object, float, float]:
    """Build the site; wall seconds, and CPU seconds of this process (all of it when ``jobs == 1``)."""
    cpu, t = time.process_time(), time.perf_counter()
    res = build_site(site, out, jobs=jobs)
    return res, time.perf_counter() - t, time.process_time() - cpu


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=None, help="keep the site here (default: a temporary directory)")
    args = ap.parse_args()
    cat = load_catalog()
    with tempfile.TemporaryDirectory() as tmp:
        os.environ.setdefault("OVERCON_CACHE_DIR", str(Path(tmp) / "cache"))
        t = time.perf_counter()
        gather(cat)  # fills the certificate cache
        cold = time.perf_counter() - t
        t = time.perf_counter()
        site = gather(cat)
        warm = time.perf_counter() - t
        out = Path(args.out) if args.out else Path(tmp) / "site"
        load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
        res, whole, _ = _build(site, out, args.jobs)
        _, serial, cpu = _build(site, Path(tmp) / "serial", 1)
        total, worst, worst_size = _sizes(out)
        plotly = (out / "assets" / "plotly.min.js").stat().st_size
        ready = _interactive(out / "index.html")
    pages = sum(res.pages.values())
    print(
        f"gather (certificates, Table 9 readings, Table 2 rows): {cold:.1f} s cold cache, {warm:.1f} s warm"
    )
    print(
        f"whole site from a warm cache: {whole:.1f} s on {args.jobs} workers, {serial:.1f} s on 1 "
        f"(ratio {serial / whole:.2f}); {pages} pages {res.pages}, {len(res.files)} files; load average "
        f"{load:.1f} at the start (budget < 120 s on 2 cores)"
    )
    print(
        f"  CPU of the 1-worker build: {cpu:.1f} s ({cpu / pages:.2f} s a page): "
        f"{cpu / args.jobs:.1f} s of wall time on {args.jobs} idle cores"
    )
    print(
        f"size: {total / 1e6:.1f} MB in all (budget < 40 MB), plotly.js {plotly / 1e6:.1f} MB once in assets/"
    )
    print(f"  largest bonding page with its files: {worst} {worst_size / 1e3:.0f} kB (budget < 1000 kB)")
    if ready is None:
        print("index interactive: not measured (no Chromium or no Playwright)")
    else:
        print(
            f"index interactive in headless Chromium: median {statistics.median(ready):.0f} ms, "
            f"max {max(ready):.0f} ms over {len(ready)} loads (budget < 1000 ms)"
        )


if __name__ == "__main__":
    main()
