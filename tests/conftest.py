import pytest
from click.testing import CliRunner

from overcon_cli.data.catalog import FILES, default_root, load_catalog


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
    for name in FILES.values():
        (dst / name).write_text(root.joinpath(name).read_text(encoding="utf-8"), encoding="utf-8")
    return dst
