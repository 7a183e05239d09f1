"""Fixtures for every test the suite collects, the package's doctests included (``tests/`` and
``overcon_cli/``): the certificate cache of one session."""

import os

import pytest


@pytest.fixture(scope="session", autouse=True)
def _private_cache(tmp_path_factory):
    """Certificates are cached in a directory of this test session only (never a stale one)."""
    old = os.environ.get("OVERCON_CACHE_DIR")
    os.environ["OVERCON_CACHE_DIR"] = str(tmp_path_factory.mktemp("overcon-cache"))
    yield
    if old is None:
        os.environ.pop("OVERCON_CACHE_DIR", None)
    else:
        os.environ["OVERCON_CACHE_DIR"] = old
