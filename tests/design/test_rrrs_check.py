"""Family membership (design/rrrs_families.py): genuine-motion families only, idle parts excluded."""

import math

from overcon_cli.design import rrrs_families
from overcon_cli.kinematics.rrrs import RRRSParams, closure

D = math.radians


def _eq26(a24, s, al24, al46, a13=0.3, phi=17.0):
    s24, c24, s46, c46 = math.sin(D(al24)), math.cos(D(al24)), math.sin(D(al46)), math.cos(D(al46))
    a57 = s * c24
    a46 = a24 * s46 / s24
    a68 = math.sqrt(a24**2 + a57**2 * math.tan(D(al24)) ** 2)
    R, h = a46 * a68 / a24, a57 * c46 / c24
    return RRRSParams(
        a13, a24, 0.0, a46, a57, a68, D(al24), D(al46), R * math.cos(D(phi)), R * math.sin(D(phi)), a13 + h
    )


def test_membership_excludes_the_idle_sub_families(cat):
    """member_of names genuine-motion families only. Eq. (26) at alpha46 = alpha24
    meets new-asymmetric's derived conditions and its idle_if set; it is idle and in no family."""
    idle = _eq26(1.0, 0.8, 40, 40)
    fam = cat.family("new-asymmetric")
    assert rrrs_families.holds(fam.derived, idle)  # on the family's variety ...
    assert any(rrrs_families.holds(s, idle) for s in fam.idle_if)  # ... in its idle part
    assert closure.solve(idle, samples=360).verdict == "idle"
    assert rrrs_families.member_of(cat, idle) == ()
    assert "new-asymmetric" in rrrs_families.member_of(cat, _eq26(1.0, 0.8, 40, 65))
