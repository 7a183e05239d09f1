import numpy as np
import pytest

from overcon_cli.kinematics import relations
from overcon_cli.kinematics.certify import certify, to_witness
from overcon_cli.kinematics.se3 import unit
from overcon_cli.model.errors import NotConstructible
from overcon_cli.model.loop import Loop
from tests.support import witness_oracle as oracle

WORKING = [
    ("s-point-on-bennett-axis4", ("L", 3), ("S", 4)),
    ("s-point-on-bennett-axis4", ("S", 6), ("L", 3)),
    ("p-parallel-bennett-axis4", ("L", 3), ("P", 5)),
    ("p-parallel-bennett-axis4", ("P", 4), ("L", 3)),
    ("s-point-on-symmetry-plane", ("L", 3), ("S", 5)),
    ("s-point-on-symmetry-plane", ("S", 4), ("T", 3)),
    ("p-parallel-symmetry-plane", ("L", 3), ("P", 4)),
    ("double-bennett-shared-axis", ("L", 3), ("L", 4)),
    ("double-bennett-shared-axis", ("L", 4), ("L", 3)),
]


@pytest.mark.parametrize(("rel", "a", "b"), WORKING)
def test_relation_gives_n_minus_5(rel, a, b):
    loop = Loop.of(a, b)
    rng = np.random.default_rng(11)
    pts, dirs = relations.build(loop, rel, rng)
    c = certify(pts, dirs, loop.n - 5, rng)
    assert c.certified, c.reason
    assert c.path_rad >= 1.0 and c.locked_joints == () and c.idle_pairs == ()


@pytest.mark.parametrize(("rel", "a", "b"), WORKING[:1] + WORKING[4:5] + WORKING[7:8])
@pytest.mark.slow
def test_the_independent_checker_agrees(rel, a, b):
    loop = Loop.of(a, b)
    rng = np.random.default_rng(12)
    pts, dirs = relations.build(loop, rel, rng)
    assert oracle.check(to_witness(pts, dirs, 1)).ok


def _off(rng, v):
    return 0.05 * unit(np.cross(v, rng.normal(size=3)))


def test_s_point_off_the_fourth_bennett_axis_loses_a_dof():
    """The S point moved 0.05 off the Bennett axis: n - 6, and the L3 joints lock."""
    loop = Loop.of(("L", 3), ("S", 4))
    rng = np.random.default_rng(13)
    pts, dirs = relations.build(loop, "s-point-on-bennett-axis4", rng)
    pts = pts.copy()
    pts[3:] += _off(rng, dirs[3])
    c = certify(pts, dirs, loop.n - 5, rng)
    assert not c.certified and c.finite_mobility == loop.n - 6


def test_p_axes_tilted_from_the_bennett_axis_lose_a_dof():
    loop = Loop.of(("L", 3), ("P", 4))
    rng = np.random.default_rng(14)
    pts, dirs = relations.build(loop, "p-parallel-bennett-axis4", rng)
    u = dirs[3]
    tilted = unit(u + _off(rng, u))
    dirs = dirs.copy()
    dirs[3:] = np.sign(dirs[3:] @ u)[:, None] * tilted
    c = certify(pts, dirs, loop.n - 5, rng)
    assert not c.certified and c.instantaneous_mobility == loop.n - 6


@pytest.mark.parametrize(
    ("a", "b"), [(("L", 4), ("S", 3)), (("L", 5), ("P", 3)), (("T", 4), ("S", 4)), (("L", 4), ("L", 4))]
)
def test_grown_linear_angular_block_measures_n_minus_6(a, b):
    """An L or T block of 4+ joints built from its printed conditions has mobility n - 6."""
    loop = Loop.of(a, b)
    for seed in range(2):
        rng = np.random.default_rng(seed)
        pts, dirs = relations.build(loop, "printed", rng)
        c = certify(pts, dirs, loop.n - 5, rng)
        assert not c.certified and c.finite_mobility == loop.n - 6


@pytest.mark.parametrize(
    ("rel", "a", "b"),
    [
        ("s-point-on-bennett-axis4", ("L", 4), ("S", 3)),
        ("p-parallel-bennett-axis4", ("L", 3), ("S", 4)),
        ("double-bennett-shared-axis", ("L", 3), ("L", 5)),
        ("sp-equal-height", ("S", 2), ("P", 5)),
    ],
)
def test_a_relation_refuses_blocks_it_cannot_build(rel, a, b):
    loop = Loop.of(a, b)
    assert not relations.applies(rel, loop)
    with pytest.raises(NotConstructible):
        relations.build(loop, rel, np.random.default_rng(0))
