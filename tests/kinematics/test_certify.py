import json
import re

import numpy as np
import pytest

from overcon_cli.kinematics import certify as cert
from overcon_cli.kinematics.geometry import random_axes
from overcon_cli.kinematics.screws import screw_rank
from overcon_cli.model.loop import Loop
from tests.support import witness_oracle as oracle


def shaky_6r(seed):
    """Six random axes all meeting the z-axis: a wrench along z is reciprocal to every screw
    (rank 5 at this pose), but a generic 6R loop is rigid."""
    rng = np.random.default_rng(seed)
    pts = np.zeros((6, 3))
    pts[:, 2] = rng.uniform(-1, 1, 6)
    return pts, rng.normal(size=(6, 3))


def assert_shaky_rejected(c):
    assert c.instantaneous_mobility == 1
    assert c.finite_mobility == 0
    assert not c.certified


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_shaky_loop_instantaneous_one_finite_zero(seed):
    pts, dirs = shaky_6r(seed)
    assert_shaky_rejected(cert.certify(pts, dirs, 1, np.random.default_rng(seed)))
    assert not oracle.check(cert.to_witness(pts, dirs, 1)).ok


def test_taking_instantaneous_for_finite_mobility_would_certify_the_shaky_6r(monkeypatch):
    """The shaky 6R is what stops 'finite mobility := instantaneous mobility': with that rule it is
    no longer rejected."""
    monkeypatch.setattr(cert, "finite_mobility", lambda inst, paths: inst)
    pts, dirs = shaky_6r(0)
    with pytest.raises(AssertionError):
        assert_shaky_rejected(cert.certify(pts, dirs, 1, np.random.default_rng(0)))


def test_generic_7r_moves_and_generic_6r_is_rigid():
    rng = np.random.default_rng(3)
    c7 = cert.certify(rng.normal(size=(7, 3)), rng.normal(size=(7, 3)), 1, rng)
    assert c7.certified and c7.path_rad >= 1
    c6 = cert.certify(rng.normal(size=(6, 3)), rng.normal(size=(6, 3)), 0, rng)
    assert c6.certified and c6.instantaneous_mobility == 0


@pytest.mark.parametrize("seed", [0, 1])
def test_a_flat_parallelogram_at_its_bifurcation_is_not_certified_and_says_why(seed):
    """Instantaneous mobility 2 is not a 2-DoF motion: each path stops at once, with the rank
    change it meets or the corrector pulling it back (which one depends on the direction drawn,
    a floating-point matter; both say the loop does not move that way)."""
    pts = np.zeros((4, 3))
    pts[:, 0] = [0.0, 1.0, 0.5, -0.5]  # four parallel axes in one plane: a flat parallelogram
    c = cert.certify(pts, np.tile([0.0, 0.0, 1.0], (4, 1)), 1, np.random.default_rng(seed))
    assert c.instantaneous_mobility == 2 and c.finite_mobility == 0 and not c.certified
    stops = re.findall(r"path \d stopped at 0 rad: (rank 2 -> 3|no motion that way)", c.reason)
    assert len(stops) == 2, c.reason


@pytest.mark.parametrize("spec", [(("P", 2), ("S", 5)), (("S", 2), ("P", 5)), (("S", 5), ("S", 2))])
def test_two_joint_block_is_locked(spec):
    rng = np.random.default_rng(5)
    loop = Loop.of(*spec)
    pts, dirs = random_axes(loop, rng)
    c = cert.certify(pts, dirs, 2, rng)
    two = next(b for b in loop.blocks if b.size == 2)
    assert set(c.locked_joints) == set(two.joints) and not c.certified
    assert set(oracle.check(cert.to_witness(pts, dirs, 4)).locked) == set(two.joints)


@pytest.mark.parametrize(
    "spec", [(("P", 3), ("S", 3)), (("S", 4), ("S", 5)), (("P", 6), ("P", 3)), (("S", 3), ("P", 6))]
)
def test_blocks_of_3_to_6_move_with_every_joint(spec):
    rng = np.random.default_rng(2)
    loop = Loop.of(*spec)
    pts, dirs = random_axes(loop, rng)
    c = cert.certify(pts, dirs, loop.n - 5, rng)
    assert c.certified and c.locked_joints == () and c.path_rad >= 1.0
    assert len(c.paths) == loop.n - 5


def test_alternating_blocks_drop_the_mobility():
    rng = np.random.default_rng(4)
    pts, dirs = random_axes(Loop.of(("P", 3), ("S", 3), ("P", 3), ("S", 3)), rng)
    assert not cert.certify(pts, dirs, 12 - 5, rng).certified


def test_an_idle_coaxial_pair_is_not_a_mobility():
    """Two consecutive coaxial hinges counter-rotate without moving anything: not a mechanism."""
    rng = np.random.default_rng(8)
    pts, dirs = random_axes(Loop.of(("S", 3), ("S", 3)), rng)
    pts = np.vstack([pts, pts[5]])
    dirs = np.vstack([dirs, dirs[5]])  # joint 7 on joint 6's axis
    c = cert.certify(pts, dirs, 2, rng)
    assert (6, 7) in c.idle_pairs and not c.certified


def test_witness_round_trip_and_moved_witness():
    rng = np.random.default_rng(1)
    pts, dirs = random_axes(Loop.of(("S", 4), ("S", 4)), rng)
    c = cert.certify(pts, dirs, 3, rng)
    w = json.loads(json.dumps(cert.to_witness(pts, dirs, 2)))
    assert w["ee_link"] == [2, 3] and len(w["axes"]) == 8
    p2, d2 = cert.from_witness(w)
    assert np.allclose(p2, pts) and np.allclose(np.linalg.norm(d2, axis=1), 1)
    moved = cert.moved_axes(pts, dirs, np.array(c.paths[0].samples[-1]))
    assert cert.certify(*moved, 3, np.random.default_rng(2)).certified


def test_ee_dof_is_the_rank_of_the_leg_twists_over_the_kernel():
    """An independent finite-difference rank agrees on every ground link."""
    rng = np.random.default_rng(9)
    loop = Loop.of(("P", 6), ("P", 3), ee_link=1)
    pts, dirs = random_axes(loop, rng)
    per = cert.ee_dof_per_ground(cert.kernel_samples(pts, dirs, [np.zeros(9)]), 1)
    w = cert.to_witness(pts, dirs, 1)
    assert per == oracle.ee_dof_all(oracle.loop_of(w), 1, [np.zeros(9)])
    assert per[4] == 3  # leg (1 9 8 7 6 5) holds 3 joints of each P block: one self-motion


def test_legs_cover_the_loop():
    for n in range(5, 11):
        for ee in range(1, n + 1):
            for g in range(1, n + 1):
                if g != ee:
                    a, b = cert.legs(n, ee, g)
                    assert sorted(a + b) == list(range(1, n + 1))


def test_screw_rank_of_parallel_axes_is_three():
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(5, 3))
    assert screw_rank(pts, np.tile([0.0, 0.0, 1.0], (5, 1))) == 3


def triple_rocker(span=2.97, phi=0.05):
    """A planar 4R whose three unit links span a ground link of ``span`` (< 3): a non-Grashof
    triple rocker, so no joint can turn far (about 0.7 rad at most from this closed pose) and the
    loop's one motion is bounded by design. Axes along z through the quadrilateral's vertices."""
    p2 = np.array([np.cos(phi), np.sin(phi)])
    p4 = np.array([span, 0.0])
    d = float(np.linalg.norm(p4 - p2))
    normal = np.array([p2[1] - p4[1], p4[0] - p2[0]]) / d
    p3 = (p2 + p4) / 2 - np.sqrt(1 - d * d / 4) * normal
    pts = np.array([[0.0, 0, 0], [*p2, 0], [*p3, 0], [*p4, 0]])
    return pts, np.tile([0.0, 0, 1], (4, 1))


def test_a_motion_bounded_by_design_certifies_by_its_arc_length():
    """The bounded-motion rule: a path that ran ``arc_target`` of closed, constant-rank motion with
    no joint at ``target_rad`` ends with success. With ``arc_target`` = 1.5 (< 2, where the closure
    test starts) the path can neither turn 1 rad (the rocker cannot) nor close before the rule
    fires, on any machine; without the rule it would come back to its start (closed, not
    bounded), so this test fails if the rule is removed."""
    from overcon_cli.kinematics.continuation import StepControl

    pts, dirs = triple_rocker()
    c = cert.certify(pts, dirs, 1, np.random.default_rng(0), StepControl(arc_target=1.5))
    assert c.certified, c.reason
    assert c.instantaneous_mobility == c.finite_mobility == 1
    assert c.path_rad < 1.0 and c.to_record()["bounded_paths"] == [1]
    (p,) = c.paths
    assert p.ok and p.bounded and not p.closed


def test_a_bounded_motion_that_comes_back_closes():
    """The same rocker with the default arc target: its whole cycle (about 2.4 rad of joint-space
    arc) is shorter than 10 rad, so the path comes back to its start: closed, certified."""
    pts, dirs = triple_rocker()
    c = cert.certify(pts, dirs, 1, np.random.default_rng(0))
    assert c.certified, c.reason
    assert c.path_rad < 1.0 and all(p.closed and not p.bounded for p in c.paths)


def _rotated_kernels(monkeypatch, angle: float) -> None:
    """Every kernel basis of dimension 2 or more turned by ``angle`` in its first two columns
    (another orthonormal basis of the same space, as another BLAS kernel's SVD may give)."""
    real = cert.rank_and_kernel

    def turned(J):
        r, K = real(J)
        if K.shape[1] >= 2:
            R = np.eye(K.shape[1])
            R[:2, :2] = [[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]]
            K = K @ R
        return r, K

    monkeypatch.setattr(cert, "rank_and_kernel", turned)


@pytest.mark.parametrize("seed", [3, 4])
def test_the_certified_paths_do_not_depend_on_which_kernel_basis_the_svd_gives(monkeypatch, seed):
    """The start directions are drawn in a canonical basis of the kernel, so a machine whose SVD
    returns another basis (another OpenBLAS kernel) follows the same paths; before, path_rad
    differed by up to 0.117 rad between kernels and the recommended motors of 132 of the 145
    certified bondings with them."""
    rng = np.random.default_rng(seed)
    pts, dirs = rng.normal(size=(9, 3)), rng.normal(size=(9, 3))  # a generic 9R: mobility 3
    ref = cert.certify(pts, dirs, 3, np.random.default_rng(seed))
    assert ref.instantaneous_mobility == 3
    _rotated_kernels(monkeypatch, 0.7)
    got = cert.certify(pts, dirs, 3, np.random.default_rng(seed))
    assert got.path_rad == pytest.approx(ref.path_rad, abs=1e-9)
    for p, q in zip(ref.paths, got.paths, strict=True):
        np.testing.assert_allclose(p.samples[-1], q.samples[-1], atol=1e-8)


def test_the_canonical_kernel_is_an_orthonormal_basis_of_the_same_space():
    K = np.linalg.qr(np.random.default_rng(5).normal(size=(9, 3)))[0]
    C = cert.canonical_kernel(K)
    np.testing.assert_allclose(C.T @ C, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(K @ (K.T @ C), C, atol=1e-12)  # in the span of K
