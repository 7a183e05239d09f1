"""Fixtures of the hardening tests: a catalog whose text is hostile (and still valid)."""

from __future__ import annotations

import pytest

from overcon_cli.data.catalog import FILES, default_root


@pytest.fixture(scope="session")
def hostile_catalog(tmp_path_factory):
    """A copy of the packaged catalog whose condition name and block join mark hold a terminal
    title sequence (OSC), a clear-screen sequence, a C1 control and XML's forbidden characters,
    and whose first angular condition is named as a spreadsheet formula: it still validates,
    and its text reaches every listing and export."""
    root = default_root()
    dst = tmp_path_factory.mktemp("hostile-catalog")
    for name in FILES.values():
        text = root.joinpath(name).read_text(encoding="utf-8")
        if name == "joint_conditions.yaml":
            text = text.replace(
                "name: Parallel axes", 'name: "Parallel \\e]0;pwned\\a\\e[2J\\e[H axes \\x9b\\ufffe"'
            )
            text = text.replace('  join: "-"', '  join: "\\e]0;pwned\\a-\\x01"')
        if name == "angular_conditions.yaml":
            text = text.replace(
                "name: Two spheres with constant distance", "name: '=HYPERLINK(\"http://x\")'"
            )
        (dst / name).write_text(text, encoding="utf-8")
    return dst
