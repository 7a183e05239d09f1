"""The RRRS unit vectors and Eq. (24) against the independent oracle of tests/oracle_unitvec.py."""

import numpy as np
import pytest

from overcon_cli.kinematics.rrrs import RRRSParams, coefficients, solve
from overcon_cli.kinematics.rrrs.chain import unit_vectors
from tests import oracle_unitvec as unitvec
from tests.support import rrrs_oracle


def test_package_unit_vectors_match_the_oracle():
    """The package's one Eq. (10) evaluator against the independent oracle."""
    rng = np.random.default_rng(5)
    th, a35, a57 = rng.uniform(-3, 3, size=(3, 50))
    p = RRRSParams(0.1, 1.0, 0.2, 0.7, 0.3, 1.1, 0.7, -1.2, 0.5, 0.5, 0.5)
    mine = unit_vectors(p, th, a35, a57)
    ref = unitvec.rrrs_unit_vectors(th, p.alpha24, a35, p.alpha46, a57)
    for k, e in zip(range(3, 8), mine, strict=True):
        assert np.allclose(np.stack(e, axis=-1), ref[k], atol=1e-14)


def _assembled_at(theta0, rng):
    """A generic (rigid) linkage built to close at alpha13 = theta0: the S centre is put where
    forward kinematics (the oracle of Eq. 10) takes the chain at random hinge angles."""
    a13, a35, a57 = rng.uniform(-1, 1, 3)
    a24, a46, a68 = rng.uniform(0.3, 2, 3)
    al24, al46, al35, al57 = rng.uniform(-3, 3, 4)
    c = unitvec.closure_point((a13, a24, a35, a46, a57, a68), theta0, al24, al35, al46, al57)
    return RRRSParams(a13, a24, a35, a46, a57, a68, al24, al46, *map(float, c))


def _eq24(c, p, theta):
    al = p.xc * np.sin(theta) - p.yc * np.cos(theta)
    be = p.xc * np.cos(theta) + p.yc * np.sin(theta)
    return c["A"] * al**2 + c["B"] * al + c["C"] * be + c["D"] * al * be + c["E"]


def test_eq24_vanishes_at_an_isolated_assembly_and_the_ocr_signs_do_not():
    """Eq. (24) holds where the loop closes and not elsewhere; B or C with the OCR sign breaks it."""
    rng = np.random.default_rng(21)
    for _ in range(20):
        theta0 = rng.uniform(0, 2 * np.pi)
        p = _assembled_at(theta0, rng)
        c = coefficients(p)
        scale = max(abs(v) for v in c.values())
        assert abs(_eq24(c, p, theta0)) < 1e-10 * scale
        assert abs(_eq24(c, p, theta0 + 0.3)) > 1e-6 * scale
        for key in ("B", "C"):
            if abs(c[key]) > 1e-3 * scale:
                flipped = {**c, key: -c[key]}
                assert abs(_eq24(flipped, p, theta0)) > 1e-8 * scale


def test_the_built_assembly_is_found():
    """solve lists the input the linkage was built to close at (a rigid linkage's assemblies)."""
    rng = np.random.default_rng(4)
    for _ in range(5):
        theta0 = rng.uniform(-np.pi, np.pi)
        c = solve(_assembled_at(theta0, rng))
        assert c.verdict == "rigid"
        assert min(abs((np.degrees(theta0) - a + 180) % 360 - 180) for a in c.assembly_deg) < 1e-6


@pytest.mark.slow
def test_independent_solver_agrees_on_a_small_batch(cat):
    """Multi-start Levenberg-Marquardt on the literal Eq. (10) gives the same verdicts."""
    from overcon_cli.design.rrrs_check import synthesize

    cases = [synthesize(cat, fid) for fid in ("new-asymmetric", "bennett-spherical")]
    rng = np.random.default_rng(7)
    cases.append(_assembled_at(0.4, rng))
    for p in cases:
        mine = solve(p).verdict
        other = rrrs_oracle.classify(p).verdict
        assert mine == other, (p.name, mine, other)
