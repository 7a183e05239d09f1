"""Where Chromium is and how it is started headless (shared by the browser tests and the benchmark).

Debian's ``chromium`` package (``apt-get install -y chromium``; ``.ci/run`` installs it) is driven
through Playwright with ``executable_path``: ``playwright install`` downloads nothing here.
"""

from __future__ import annotations

import shutil
from pathlib import Path

NAMES = ("chromium", "chromium-browser", "google-chrome", "chrome")
ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-default-apps",
]


def chromium_path() -> str | None:
    """Debian's Chromium (or another Chrome on PATH), else None."""
    for name in NAMES:
        found = shutil.which(name)
        if found:
            return found
    return "/usr/bin/chromium" if Path("/usr/bin/chromium").is_file() else None


def launch(playwright):
    """Headless Chromium from a started ``sync_playwright()``; None where no Chromium is found."""
    exe = chromium_path()
    return None if exe is None else playwright.chromium.launch(executable_path=exe, args=ARGS)
