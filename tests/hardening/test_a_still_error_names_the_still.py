"""``animate --still PATH`` that cannot be written names PATH, not the animation (issue 20, case
13): a full disk (``/dev/full`` behind a ``.png`` name) fails without naming a file, and the error
was put on the animation file."""

from __future__ import annotations

import os

import pytest

from overcon_cli.cli import cli

pytestmark = pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")


@pytest.mark.parametrize("target", ["examples/mobile.yaml", "sg4-M2-P3P4-e1"])
def test_a_still_on_a_full_disk_is_named_in_the_one_line(runner, tmp_path, target):
    pytest.importorskip("matplotlib")
    still = tmp_path / "still.png"
    still.symlink_to("/dev/full")
    anim = tmp_path / "anim.gif"
    res = runner.invoke(cli, ["animate", target, "-o", str(anim), "--frames", "2", "--still", str(still)])
    assert res.exit_code == 2
    assert res.stderr == f"overcon: error: {still}: cannot write: No space left on device\n"


def test_an_animation_on_a_full_disk_is_named_in_the_one_line(runner, tmp_path):
    pytest.importorskip("matplotlib")
    anim = tmp_path / "anim.gif"
    anim.symlink_to("/dev/full")
    res = runner.invoke(cli, ["animate", "examples/mobile.yaml", "-o", str(anim), "--frames", "2"])
    assert (
        res.exit_code == 2
        and res.stderr == f"overcon: error: {anim}: cannot write: No space left on device\n"
    )
