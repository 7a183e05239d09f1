import json

import numpy as np
import pytest

from overcon_cli.cli import cli
from overcon_cli.kinematics.certify import measure, verify_loop
from overcon_cli.kinematics.geometry import random_axes
from overcon_cli.kinematics.screws import screw_rank
from overcon_cli.model.loop import Loop

_loop = Loop.of
verify_blocks = verify_loop


@pytest.mark.parametrize("a,b", [("P", "S"), ("S", "S"), ("P", "P"), ("S", "P")])
def test_two_block_is_locked(a, b):
    rng = np.random.default_rng(3)
    pts, dirs = random_axes(_loop((a, 5), (b, 2)), rng)
    m = measure(pts, dirs, rng)
    assert set(m.locked) == {6, 7}


@pytest.mark.parametrize(
    "a,b,sa,sb", [("P", "S", 3, 3), ("S", "S", 4, 5), ("P", "P", 6, 3), ("S", "P", 3, 6)]
)
def test_blocks_3_to_6_move_fully(a, b, sa, sb):
    v = verify_blocks("x", _loop((a, sa), (b, sb)), expected=sa + sb - 5, trials=2)
    assert v.certified and v.locked_joints == ()


def test_alternating_blocks_drop_mobility():
    blocks = _loop(("P", 3), ("S", 3), ("P", 3), ("S", 3))
    v = verify_blocks("alt", blocks, expected=12 - 5, trials=2)
    assert not v.certified and v.instantaneous_mobility < 7


def test_independent_screw_rank_from_printed_conditions(cat):
    """Build loops from the printed joint conditions of Table 9.2 directly and count screws."""
    rng = np.random.default_rng(7)
    centre, u = rng.normal(size=3), np.array([0.0, 0.0, 1.0])
    dirs = [d / np.linalg.norm(d) for d in rng.normal(size=(4, 3))] + [u] * 5  # a12=a23=a34=0, alpha56..89=0
    pts = [centre] * 4 + list(rng.normal(size=(5, 3)))
    assert screw_rank(np.array(pts), np.array(dirs)) == 5  # 9 joints - 5 = M = 4


def test_cli_verify(runner):
    res = runner.invoke(cli, ["verify", "--mobility", "2", "--format", "json"])
    d = json.loads(res.stdout)
    assert res.exit_code == 0 and len(d) == 12 and all(x["certified"] for x in d)
    assert {
        "id",
        "expected_mobility",
        "instantaneous_mobility",
        "finite_mobility",
        "max_residual",
        "locked_joints",
        "certified",
    } <= set(d[0])
    assert runner.invoke(cli, ["verify", "--example", "9.2"]).exit_code == 0
    res = runner.invoke(cli, ["verify", "--group", "3", "--format", "json"])
    assert res.exit_code == 0 and json.loads(res.stdout)[0]["finite_mobility"] == 0
    res = runner.invoke(cli, ["verify", "--group", "13", "--format", "json"])
    assert res.exit_code == 1 and json.loads(res.stdout)[0]["constructible"] is False
    assert runner.invoke(cli, ["verify", "--example", "9.9"]).exit_code == 2


def _shaky_6r(rng):
    """Six random axes all meeting the z-axis: the screws have rank 5 at this pose (a wrench
    along z is reciprocal to every one), but a generic 6R loop is rigid."""
    zs = rng.uniform(-1, 1, size=6)
    pts = np.stack([np.zeros(6), np.zeros(6), zs], axis=1)
    dirs = rng.normal(size=(6, 3))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    return pts, dirs


def test_shaky_loop_instantaneous_one_finite_zero():
    """A loop that is only infinitesimally mobile must not be called mobile."""
    rng = np.random.default_rng(11)
    pts, dirs = _shaky_6r(rng)
    m = measure(pts, dirs, rng)
    assert m.instantaneous == 1
    assert m.finite == 0


def test_verify_loop_uses_finite_mobility(monkeypatch):
    """verify_loop certifies on the finite mobility: a geometry that is only shaky fails."""
    from overcon_cli.kinematics import certify

    rng = np.random.default_rng(12)
    shaky = _shaky_6r(rng)
    monkeypatch.setattr(certify, "random_axes", lambda loop, rng: shaky)
    v = certify.verify_loop("shaky", Loop.of(("S", 3), ("S", 3)), expected=1, trials=1)
    assert v.instantaneous_mobility == 1 and v.finite_mobility == 0 and not v.certified
