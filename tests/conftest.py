import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from overcon_cli.catalog import default_root, load_catalog


@pytest.fixture(scope="session")
def cat():
    return load_catalog()


@pytest.fixture
def runner():
    return CliRunner()


@pytest.fixture
def catalog_copy(tmp_path):
    """A writable copy of the packaged catalog."""
    root = default_root()
    dst = tmp_path / "catalog"
    dst.mkdir()
    for item in root.iterdir():
        if item.name.endswith(".yaml"):
            (dst / item.name).write_text(item.read_text(encoding="utf-8"), encoding="utf-8")
    return dst
