"""Held-out linkages in the style of issue 19, moved exactly far away, against two solvers.

Each linkage (a Table 2 family member, or one a little off it) is decided unmoved by two
independent solvers that share no code with the package: multi-start Levenberg-Marquardt with
continuation (``tests/support/rrrs_oracle.py``) and a brute-force search of the smallest residual
of Eq. (8) at every input (``tests/support/rrrs_gap_oracle.py``). ``check-rrrs`` must give their
verdict (and, when rigid, as many assemblies, and the same closure gap) for every copy shifted
along hinge 1 by up to 1e15 link lengths, turned about hinge 1 and scaled by 1e-4 and 1e4, all
exactly on the file's digits.
"""

from __future__ import annotations

import math
from dataclasses import replace
from fractions import Fraction

import pytest

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design.rrrs_families import member_of, synthesize
from overcon_cli.kinematics.rrrs import solve
from tests.support import rrrs_gap_oracle, rrrs_oracle
from tests.support.exact_frames import moved, turn_deg

CAT = load_catalog()
SHIFTS = ("1e4", "3e4", "1e5", "9e5", "1530250", "1e9", "1e15")
MOVES = [(s, ("1", "0"), "1") for s in SHIFTS] + [
    ("9e5", ("0.6", "0.8"), "1e-4"),
    ("1e7", ("-0.8", "0.6"), "1e4"),
]


def _off(fid: str, key: str, eps: float):
    p = synthesize(CAT, fid)
    return moved(replace(p, **{key: getattr(p, key) + eps * p.scale}))


HELD_OUT = {
    "plano-spherical, h 1.99e-10 off": lambda: _off("bennett-plano-spherical", "zc", 1.99e-10),
    "harrisberger, zc 1e-10 off": lambda: _off("harrisberger-sphero-orthogonal", "zc", 1e-10),
    "eq26, xc 1e-7 off": lambda: _off("new-asymmetric", "xc", 1e-7),
    "waldron, a46 1e-10 off": lambda: _off("waldron-spherical-bennett", "a46", 1e-10),
    "eq26 member": lambda: moved(synthesize(CAT, "new-asymmetric")),
    "bennett-spherical member": lambda: moved(synthesize(CAT, "bennett-spherical")),
}


@pytest.mark.slow
@pytest.mark.parametrize("name", list(HELD_OUT))
def test_held_out_linkages_keep_the_verdict_of_two_solvers_when_moved(name):
    p = HELD_OUT[name]()
    lm = rrrs_oracle.classify(p).verdict
    brute = rrrs_gap_oracle.verdict(p)
    assert lm == brute.verdict, (lm, brute)
    ref = solve(p, samples=720)
    assert ref.verdict == lm, ref.reason
    if lm == "rigid":
        assert len(ref.assembly_deg) == len(brute.assembly_deg)
    for shift, turn, scale in MOVES:
        q = moved(p, shift=shift, turn=turn, scale=scale)
        c = solve(q, samples=720)
        assert c.verdict == lm, (shift, turn, scale, c.reason)
        assert len(c.assembly_deg) == len(ref.assembly_deg), (shift, turn, scale)
        assert all(
            min(abs((x - y - turn_deg(turn) + 180) % 360 - 180) for y in ref.assembly_deg) < 1e-7
            for x in c.assembly_deg
        )
        assert c.closure_gap == pytest.approx(ref.closure_gap, rel=1e-9, abs=1e-15)
        assert (member_of(CAT, q) if c.mobile else ()) == (member_of(CAT, p) if ref.mobile else ())


@pytest.mark.slow
@pytest.mark.parametrize(
    "name", ["harrisberger, zc 1e-10 off", "eq26, xc 1e-7 off", "waldron, a46 1e-10 off", "eq26 member"]
)
def test_the_closure_gap_is_the_brute_force_one(name):
    """Over a whole turn (one closed-form branch), the largest smallest residual of Eq. (8)."""
    p = HELD_OUT[name]()
    gap, _ = rrrs_gap_oracle.gap(p)
    c = solve(p)
    if c.mobile:
        assert c.closure_gap < 1e-14 and gap < 1e-14
    else:
        assert c.closure_gap == pytest.approx(gap, rel=1e-5)


def test_seed_474_is_unassemblable_by_exact_arithmetic():
    """The bennett-spherical member of seed 474 (h = 3.8e-5) with zc 1e-9 off: in exact rational
    arithmetic on its numbers r3 = R^2 + h^2 - a57^2 - a68^2 is 7.6e-14 (2 h 1e-9), not 0, so P = r3 is
    never 0 and the loop closes nowhere; the float solvers cannot see a 3.6e-14 residual, the
    exact algebra can."""
    from tests.kinematics.test_rrrs_closure import _member
    from tests.kinematics.test_rrrs_closure import _off as off

    p = off(_member("bennett-spherical", 474), "zc", -1e-9)
    f = {k: Fraction(getattr(p, k)) for k in ("a13", "a57", "a68", "xc", "yc", "zc")}
    r3 = f["xc"] ** 2 + f["yc"] ** 2 + (f["zc"] - f["a13"]) ** 2 - f["a57"] ** 2 - f["a68"] ** 2
    h = float(f["zc"] - f["a13"])
    assert float(r3) == pytest.approx(-2 * h * 1e-9 * p.scale, rel=0.01)
    c = solve(p, samples=360)
    reach = math.hypot(p.a57, p.a68)  # |T| - |W| = r3 / (|T| + |W|): the miss of the distance
    assert c.verdict == "unassemblable"
    assert c.closure_gap == pytest.approx(abs(float(r3)) / (2 * reach) / p.scale, rel=0.05)
