"""Actuation: which M joints to drive, checked independently and against closed-form geometry."""

from __future__ import annotations

import numpy as np
import pytest

from overcon_cli.design.actuation import analyse, drive_order
from overcon_cli.kinematics.motion import axes_at
from overcon_cli.kinematics.se3 import random_rigid
from overcon_cli.kinematics.strokes import stroke
from tests.support import actuation_oracle as oracle

# a planar 4R: joints 1..4 at these points, axes along z
FOUR_BAR = np.array([[0.0, 0, 0], [2, 0, 0], [2.5, 1, 0], [0, 1, 0]])
Z = np.tile([0.0, 0, 1], (4, 1))


@pytest.mark.slow
def test_the_recommended_motors_of_every_ground_choice_hold_the_loop_by_an_independent_rank(catalogue):
    checked = 0
    for b in catalogue.listed():
        rec = catalogue.certifications[b.id].to_record()
        assert oracle.check(rec, b.mobility) == [], b.id
        checked += len(rec["ground_choices"])
    assert checked > len(catalogue.listed())  # several ground choices per bonding


def test_a_set_is_admissible_exactly_when_the_independent_rank_says_so(cat):
    from overcon_cli.design.subjects import resolve

    s = resolve(cat, "sg2-M4-P4S5-e1")
    an = s.certification.actuation
    axes = s.certification.witness["axes"]
    assert {x.motors for x in an.sets} == set(oracle.admissible_sets(axes, 4))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_sigma_is_the_same_whichever_frame_and_unit_the_witness_is_given_in(cat, seed):
    from overcon_cli.design.subjects import resolve

    s = resolve(cat, "sg1-M3-S3S5-e1")
    pts, dirs = s.geometry()
    paths = s.certification.actuation.paths
    a = analyse(pts, dirs, paths, 3)
    m = random_rigid(np.random.default_rng(seed), 5.0)
    scale = 10.0 ** (seed - 1)
    b = analyse(scale * (pts @ m[:3, :3].T + m[:3, 3]), dirs @ m[:3, :3].T, paths, 3)
    assert [x.motors for x in a.sets] == [x.motors for x in b.sets]
    np.testing.assert_allclose([x.min_sigma for x in a.sets], [x.min_sigma for x in b.sets], atol=1e-9)
    ra, rb = a.recommend(2), b.recommend(2)
    assert ra.motors == rb.motors and abs(ra.min_sigma - rb.min_sigma) < 1e-9


def test_a_motor_stroke_ends_at_the_dead_point_of_a_four_bar():
    # joint 2's interior angle is extreme where joints 1, 4, 3 fold onto one line: the diagonal
    # |13| = |43| - |14| = 1.5 (law of cosines), from 116.57 deg at the witness to 47.87 deg
    a, b = 2.0, float(np.hypot(0.5, 1.0))
    start = np.arccos(-1.0 / (a * b))
    dead = np.arccos((a * a + b * b - 1.5**2) / (2 * a * b))
    ends = [stroke(FOUR_BAR, Z, 2, (), r, rank=3, floor=0.0) for r in (-3.0, 3.0)]
    short = min(ends, key=lambda s: abs(s.limit))
    assert not short.reached and "turns back" in short.stop
    assert abs(abs(short.limit) - (start - dead)) < 0.02  # within a continuation step
    assert max(ends, key=lambda s: abs(s.limit)).reached  # the other way it turns 3 rad


def test_the_singular_point_on_a_path_is_where_the_passive_joints_line_up():
    # drive joint 1 of the four-bar; the set {2} is singular where joints 1, 3, 4 are collinear
    path = [stroke(FOUR_BAR, Z, 1, (), r, rank=3, floor=0.0).path for r in (-3.0, 3.0)]
    an = analyse(FOUR_BAR, Z, path, mobility=1, rank=3)
    act = an.actuation((2,), 4)
    assert act.singular_at and act.min_sigma < 1e-5
    for p in act.singular_at:
        q, _ = axes_at(FOUR_BAR, Z, np.array(p.theta), 4)
        u, v = q[2] - q[0], q[3] - q[0]
        assert abs(u[0] * v[1] - u[1] * v[0]) < 1e-4 * np.linalg.norm(u) * np.linalg.norm(v)


def test_motors_are_numbered_ground_joints_first():
    assert drive_order((2, 4, 6, 7), 6, 9) == (7, 6, 2, 4)
    assert drive_order((1, 3), 9, 9) == (1, 3)
