"""The cheap re-check of a witness (kinematics/witness.py): what it says, and that it says it alike
wherever and at whatever size the loop is."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from overcon_cli.kinematics.certify import ee_dof_per_ground, from_witness, kernel_samples
from overcon_cli.kinematics.se3 import random_rigid
from overcon_cli.kinematics.witness import SECOND_ORDER_TOL, check_witness

Z = np.tile([0.0, 0, 1], (4, 1))


def test_a_shaky_loop_fails_the_second_order_closure():
    """Four parallel axes through collinear points, links 1, 1, 1 and 3: only the flat position
    closes, yet the twists have rank 2 (instantaneous mobility 2)."""
    w = check_witness(np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]), Z)
    assert w.mobility == 2 and w.second_order > 1e3 * SECOND_ORDER_TOL


@pytest.mark.parametrize(
    "pts",
    [
        [[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],  # parallelogram
        [[0.0, 0, 0], [2, 0, 0], [2.5, 1, 0], [0.3, 1.5, 0]],  # a generic four-bar
    ],
)
def test_a_planar_four_bar_closes_to_second_order(pts):
    w = check_witness(np.array(pts), Z)
    assert w.mobility == 1 and w.second_order < SECOND_ORDER_TOL


def test_every_certified_witness_passes_with_what_its_certificate_says(catalogue):
    for b in catalogue.listed():
        c = catalogue.certifications[b.id]
        w = check_witness(*from_witness(c.witness), b.loop.ee_link, [g.ground for g in c.ground_choices])
        assert w.mobility == b.mobility and w.second_order < SECOND_ORDER_TOL, b.id
        for g in c.ground_choices:
            assert (w.ee_dof[g.ground], w.redundant[g.ground]) == (g.ee_dof, g.redundant), (b.id, g.ground)


def test_the_ee_dof_is_that_of_certify_at_the_witness(catalogue):
    for b in catalogue.listed()[::7]:
        pts, dirs = from_witness(catalogue.certifications[b.id].witness)
        want = ee_dof_per_ground(kernel_samples(pts, dirs, [np.zeros(len(pts))]), b.loop.ee_link)
        got = check_witness(pts, dirs, b.loop.ee_link, sorted(want)).ee_dof
        assert got == want, b.id


@pytest.mark.slow
@given(seed=st.integers(0, 2**32 - 1), scale=st.floats(1e-3, 1e3), index=st.integers(0, 144))
def test_the_check_does_not_depend_on_placement_or_size(catalogue, seed, scale, index):
    listed = catalogue.listed()
    b = listed[index % len(listed)]
    c = catalogue.certifications[b.id]
    pts, dirs = from_witness(c.witness)
    m = random_rigid(np.random.default_rng(seed), 10.0)
    moved = (pts @ m[:3, :3].T + m[:3, 3]) * scale, dirs @ m[:3, :3].T
    grounds = [g.ground for g in c.ground_choices]
    a, w = check_witness(pts, dirs, b.loop.ee_link, grounds), check_witness(*moved, b.loop.ee_link, grounds)
    assert (w.mobility, w.ee_dof, w.redundant) == (a.mobility, a.ee_dof, a.redundant)
    assert w.second_order < SECOND_ORDER_TOL
