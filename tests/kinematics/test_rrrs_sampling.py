"""The RRRS closure's sampling and rounding rules pinned: motion from consecutive certified
samples, ranges independent of --samples, the rounding floor of far frames, Bounded arithmetic."""

import math
from fractions import Fraction

import numpy as np
import pytest

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design import rrrs_families as rrrs_check
from overcon_cli.kinematics.numeric import Bounded
from overcon_cli.kinematics.rrrs import U, branches, closure
from overcon_cli.kinematics.rrrs.intrinsic import intrinsic
from tests.support.exact_frames import moved

CAT = load_catalog()
FAMILY_IDS = tuple(f.id for f in CAT.rrrs_families)


def test_fallback_motion_needs_two_consecutive_closed_samples():
    """branches._runs, the motion taken from certified samples when the algebraic closure set does
    not certify everywhere, needs two consecutive closed samples: an isolated one does not count, a
    pair is enough (a third is not required)."""
    n = 16
    theta = closure.sample_grid(n)
    step = 2 * math.pi / n
    mask = np.zeros(n, dtype=bool)
    mask[[2, 5, 6, 9, 10, 11]] = True  # an isolated sample, a pair, a triple
    arcs = branches._runs(mask, theta)
    flat = [x for a in arcs for x in (a.start, a.length)]
    assert flat == pytest.approx([theta[5], step, theta[9], 2 * step])
    wrap = np.zeros(n, dtype=bool)
    wrap[[n - 1, 0]] = True  # a pair across +-180 deg
    assert [x for a in branches._runs(wrap, theta) for x in (a.start, a.length)] == pytest.approx(
        [theta[-1], step]
    )
    lone = np.zeros(n, dtype=bool)
    lone[7] = True
    assert branches._runs(lone, theta) == []


@pytest.mark.parametrize("fid", FAMILY_IDS)
def test_joint_ranges_at_the_fewest_samples_match_a_fine_grid(fid):
    """The fixed interior points make the reported hinge ranges nearly independent of --samples
    (the CLI allows 8): within 2.9 deg of a fine grid; with 2 points instead of CERT_POINTS = 62
    they were >= 28 deg off."""
    p = rrrs_check.synthesize(CAT, fid)
    ref = closure.solve(p, samples=36000)
    for n in (8, 9, 12):
        c = closure.solve(p, samples=n)
        assert c.verdict == ref.verdict == "mobile"
        for b, rb in zip(c.branches, ref.branches, strict=True):
            for k in ("alpha35", "alpha57"):
                w = b.joint_ranges_deg[k][1] - b.joint_ranges_deg[k][0]
                wr = rb.joint_ranges_deg[k][1] - rb.joint_ranges_deg[k][0]
                assert abs(w - wr) <= 5.0, (fid, n, k, w, wr)


@pytest.mark.parametrize("fid", FAMILY_IDS)
def test_a_far_frame_shift_changes_no_tolerance(fid):
    """Moved 1e6 and 1e12 link scales along hinge 1 exactly, a member certifies with the same
    rounding floor (64 u M, M the sum of the frame-free dimensions over the scale) as unmoved."""
    p = moved(rrrs_check.synthesize(CAT, fid))
    c0 = closure.solve(p, samples=360)
    for shift in (1e6, 1e12):
        c = closure.solve(moved(p, shift=repr(shift * p.scale)), samples=360)
        assert c.verdict == c0.verdict == "mobile", c.reason
        assert c.tol_used == c0.tol_used == max(c.tol, 64 * U * intrinsic(p).magnitude())


def test_bounded_arithmetic_covers_its_own_rounding():
    """Bounded's error bound contains the exact rounding error of +, - and *."""
    rng = np.random.default_rng(0)
    rounded = 0
    for _ in range(500):
        a, b = (float(x) for x in rng.uniform(-10, 10, 2))
        for r, exact in (
            (Bounded(a, 0.0) * Bounded(b, 0.0), Fraction(a) * Fraction(b)),
            (Bounded(a, 0.0) + Bounded(b, 0.0), Fraction(a) + Fraction(b)),
            (Bounded(a, 0.0) - Bounded(b, 0.0), Fraction(a) - Fraction(b)),
        ):
            err = abs(exact - Fraction(r.v))
            rounded += err > 0
            assert err <= Fraction(r.e), (a, b, r)
    assert rounded > 100  # the check bites: most results are rounded
