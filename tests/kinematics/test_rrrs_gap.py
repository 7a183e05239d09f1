"""The closure gap: how far a linkage is from moving, in link lengths, and where."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from overcon_cli.data.catalog import load_catalog
from overcon_cli.data.params import load_params
from overcon_cli.design.rrrs_families import synthesize
from overcon_cli.kinematics.rrrs import solve
from overcon_cli.kinematics.rrrs.closure import rounding_floor
from overcon_cli.kinematics.rrrs.intrinsic import intrinsic

CAT = load_catalog()
FAMILY_IDS = tuple(f.id for f in CAT.rrrs_families)
EXAMPLES = Path(__file__).parents[2] / "examples"
MISSES = [
    ("new-asymmetric", "xc"),
    ("new-asymmetric", "a46"),
    ("waldron-spherical-bennett", "a68"),
    ("harrisberger-sphero-orthogonal", "zc"),
    ("new-symmetric", "a46"),
    ("bennett-plano-spherical", "zc"),
]


@pytest.mark.parametrize("fid", FAMILY_IDS)
def test_a_member_closes_within_rounding_over_its_inputs(fid):
    p = synthesize(CAT, fid)
    c = solve(p, samples=360)
    assert c.mobile and c.closure_gap <= rounding_floor(intrinsic(p))


@pytest.mark.parametrize(("fid", "key"), MISSES)
def test_the_gap_of_a_near_miss_scales_with_the_miss(fid, key):
    p = synthesize(CAT, fid)
    gaps = [
        solve(replace(p, **{key: getattr(p, key) + eps * p.scale}), samples=360).closure_gap
        for eps in (1e-9, 1e-8, 1e-7)
    ]
    assert gaps[0] > 10 * rounding_floor(intrinsic(p))
    assert gaps[1] / gaps[0] == pytest.approx(10, rel=0.02) and gaps[2] / gaps[1] == pytest.approx(
        10, rel=0.02
    )


def test_the_example_rounded_to_8_decimals_is_rigid_4e_9_from_moving():
    """examples/rounded-8.yaml (mobile.yaml to 8 decimals, as the README says): rigid, and 4.4e-9
    link lengths of play would let it make mobile.yaml's full turn; the rounded gaps follow the
    rounding (2 decimals: 0.1)."""
    c = solve(load_params(EXAMPLES / "rounded-8.yaml"))
    assert c.verdict == "rigid" and f"{c.closure_gap:.2g}" == "4.4e-09"
    assert solve(load_params(EXAMPLES / "rigid.yaml")).closure_gap == pytest.approx(0.104, abs=5e-4)
    assert solve(load_params(EXAMPLES / "mobile.yaml")).closure_gap <= 1e-15
