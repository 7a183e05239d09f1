"""Shared fixtures, the hypothesis profiles and the xdist default of the suite.

Hypothesis profiles (``HYPOTHESIS_PROFILE``):

* ``ci`` (the default): derandomized, so every run draws the same examples on every machine;
  no deadline (a loaded machine must not turn a slow example into a failure) and no example
  database (nothing a previous run found changes what this one runs);
* ``explore``: random, 50 times as many examples as a test asks for, and the example database
  on, for long local hunts (``HYPOTHESIS_PROFILE=explore pytest tests/hardening -p no:xdist``). A
  counterexample found that way is pinned with ``@example`` in its test.
"""

import os

import pytest
from click.testing import CliRunner
from hypothesis import HealthCheck, settings

from overcon_cli.data.catalog import FILES, default_root, load_catalog

PROFILE = os.environ.get("HYPOTHESIS_PROFILE", "ci")
"""The hypothesis profile of this run (``ci`` or ``explore``)."""
EXPLORE_FACTOR = 50
"""How many times more examples the ``explore`` profile draws than a test asks for."""

settings.register_profile(
    "ci",
    derandomize=True,
    deadline=None,
    database=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile(
    "explore",
    derandomize=False,
    deadline=None,
    max_examples=100 * EXPLORE_FACTOR,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile(PROFILE)


def examples(n: int) -> int:
    """``n`` examples in CI, :data:`EXPLORE_FACTOR` times more under the ``explore`` profile.

    A test's own ``settings(max_examples=examples(n))`` keeps its CI budget and still grows when
    exploring (a bare ``max_examples=n`` would cap the explore profile too).
    """
    return n * EXPLORE_FACTOR if PROFILE == "explore" else n


@pytest.fixture(scope="session")
def cat():
    return load_catalog()


@pytest.fixture(scope="session")
def catalogue(cat):
    """Every candidate of the rule, certified once for the session."""
    from overcon_cli.design.certified import certify_all
    from overcon_cli.design.enumeration import enumerate_bondings

    return certify_all(enumerate_bondings(cat))


@pytest.fixture
def runner():
    return CliRunner()


@pytest.fixture
def catalog_copy(tmp_path):
    """A writable copy of the packaged catalog."""
    root = default_root()
    dst = tmp_path / "catalog"
    dst.mkdir()
    for name in FILES.values():
        (dst / name).write_text(root.joinpath(name).read_text(encoding="utf-8"), encoding="utf-8")
    return dst


@pytest.hookimpl(tryfirst=True)
def pytest_cmdline_main(config):
    """Use both cores when pytest-xdist is installed (the test extra has it) and -n was not given.

    ``-n 0`` or ``-p no:xdist`` runs serially; a worker never spawns workers of its own.
    """
    if os.environ.get("PYTEST_XDIST_WORKER") or not config.pluginmanager.hasplugin("xdist"):
        return
    wanted = getattr(config.option, "numprocesses", None) is None and not config.option.collectonly
    if wanted and (os.cpu_count() or 1) >= 2 and not getattr(config.option, "usepdb", False):
        config.option.numprocesses = min(os.cpu_count() or 1, 4)
        config.option.dist = "load"
