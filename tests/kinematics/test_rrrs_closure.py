"""The RRRS closure: verdicts, branches, invariances, and every corrected Table 2 statement."""

from __future__ import annotations

import math
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from overcon_cli.data.catalog import load_catalog
from overcon_cli.data.params import params_from_mapping
from overcon_cli.design import rrrs_families as rrrs_check
from overcon_cli.kinematics.rrrs import algebra, branches, chain, closure, params
from overcon_cli.kinematics.rrrs.families import SynthesisError
from tests.support.exact_frames import moved
from tests.support.paper_eq10 import eq10

rc = SimpleNamespace(
    **{k: v for m in (params, algebra, chain, closure) for k, v in vars(m).items() if not k.startswith("__")}
)
RRRSParams, solve = params.RRRSParams, closure.solve
branch_angles, closure_residual = chain.branch_angles, chain.closure_residual
coefficients, overconstraint = algebra.coefficients, algebra.overconstraint
CAT = load_catalog()
FAMILIES = {f.id: f for f in CAT.rrrs_families}
FAMILY_IDS = tuple(FAMILIES)


def synthesize(fid, overrides=None, check=True):
    return rrrs_check.synthesize(CAT, fid, overrides, check=check)


def member_of(p):
    return list(rrrs_check.member_of(CAT, p))


def families_of(c):
    return member_of(c.params) if c.mobile else []


def printed_rows(p):
    return list(rrrs_check.printed_rows(CAT, p))


def settable_keys(fid):
    return dict(FAMILIES[fid].keys)


holds, condition_residuals = rrrs_check.holds, rrrs_check.condition_residuals

D = math.radians
FAST = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
NOT_MOBILE = ("rigid", "unassemblable")


def mk(
    a13: float,
    a24: float,
    a35: float,
    a46: float,
    a57: float,
    a68: float,
    al24: float,
    al46: float,
    R: float,
    h: float,
    phi: float = 17.0,
    name: str = "",
) -> RRRSParams:
    """Linkage from intrinsic parameters; angles in degrees."""
    return RRRSParams(
        a13,
        a24,
        a35,
        a46,
        a57,
        a68,
        D(al24),
        D(al46),
        R * math.cos(D(phi)),
        R * math.sin(D(phi)),
        a13 + h,
        name,
    )


def at_pose(p: RRRSParams, th: float, a35: float, a57: float) -> RRRSParams:
    """``p`` with the S centre moved to where the chain reaches at (th, a35, a57), radians."""
    e3, e4, e5, e6, e7 = eq10(th, p.alpha24, a35, p.alpha46, a57)
    c = p.a24 * e3 + p.a35 * e4 + p.a46 * e5 + p.a57 * e6 + p.a68 * e7
    return replace(p, xc=float(c[0]), yc=float(c[1]), zc=float(c[2]) + p.a13)


def certified(p: RRRSParams, th_deg: float, a35_deg: float, a57_deg: float) -> float:
    return float(closure_residual(p, np.radians([th_deg]), np.radians([a35_deg]), np.radians([a57_deg]))[0])


# linkages named in the report
PRINTED_HARRISBERGER = mk(0.0, 1.0, 0.0, 1.0, 0.6, 1.3, 90, 90, 1.3, 0.6)  # a13 = 0, z = a57
SYM_EQUAL_TWISTS = mk(
    0.3, 1.0, 0.0, 1.0, 0.6, 1.3, 40, 40, 1.3, 0.6
)  # printed symmetric row, alpha46 = alpha24
README = RRRSParams(0.3, 1.0, 0.0, 1.41, 0.6, 1.16, D(40), D(65), 1.42, 0.82, 0.77, "readme")


def eq26(a24: float, s: float, al24: float, al46: float, a13: float = 0.3, phi: float = 17.0) -> RRRSParams:
    """Eq. (26) as printed, with a57 = s C24 (angles in degrees)."""
    s24, c24, s46, c46 = math.sin(D(al24)), math.cos(D(al24)), math.sin(D(al46)), math.cos(D(al46))
    a57 = s * c24
    a46 = a24 * s46 / s24
    a68 = math.sqrt(a24**2 + a57**2 * math.tan(D(al24)) ** 2)
    return mk(a13, a24, 0.0, a46, a57, a68, al24, al46, a46 * a68 / a24, a57 * c46 / c24, phi)


# ------------------------------------------------------------------------------ derivation


def test_eq10_as_printed_is_the_recurrence() -> None:
    rng = np.random.default_rng(0)
    p = RRRSParams(0, 1, 0, 1, 0, 1, 0.3, 1.1, 1, 0, 0)
    for _ in range(50):
        th, a35, a57 = rng.uniform(-np.pi, np.pi, 3)
        p = replace(p, alpha24=float(rng.uniform(-3, 3)), alpha46=float(rng.uniform(-3, 3)))
        ours = rc.unit_vectors(p, np.array([th]), np.array([a35]), np.array([a57]))
        paper = eq10(th, p.alpha24, a35, p.alpha46, a57)
        for e, f in zip(ours, paper, strict=False):
            assert np.allclose([c[0] for c in e], f, atol=1e-15)


def test_coefficients_vanish_at_every_closure_and_ocr_signs_do_not() -> None:
    """Eq. (24) re-derived: zero at every closed pose; the OCR signs of B, C are not."""
    rng = np.random.default_rng(1)
    worst, ocr_worst = 0.0, 0.0
    for _ in range(200):
        v = rng.uniform(-1, 1, 11)
        p = RRRSParams(
            v[0], v[1], v[2], v[3], v[4], v[5], float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), 0, 0, 0
        )
        th, a35, a57 = rng.uniform(-np.pi, np.pi, 3)
        p = at_pose(p, th, a35, a57)
        k = coefficients(p)
        mag = sum(abs(x) for x in k.values()) * max(1.0, p.R) ** 2 + 1e-300
        worst = max(worst, abs(float(overconstraint(p, th))) / mag)
        al, be = p.xc * math.sin(th) - p.yc * math.cos(th), p.xc * math.cos(th) + p.yc * math.sin(th)
        s24, c24, s46, c46 = (
            math.sin(p.alpha24),
            math.cos(p.alpha24),
            math.sin(p.alpha46),
            math.cos(p.alpha46),
        )
        h = p.h
        r3 = p.R**2 + h**2 + p.a24**2 + p.a35**2 - p.a46**2 - p.a57**2 - p.a68**2 - 2 * p.a35 * h * c24
        r4 = c24 * h - p.a57 * c46 - p.a35
        b_ocr = 8 * p.a46**2 * r4 * s24 + 4 * p.a35 * r3 * s24 * s46**2
        c_ocr = 4 * p.a24 * r3 * s46**2
        f_ocr = k["A"] * al**2 + b_ocr * al + c_ocr * be + k["D"] * al * be + k["E"]
        ocr_worst = max(ocr_worst, abs(f_ocr) / mag)
    assert worst < 1e-13
    assert ocr_worst > 1e-3


# ------------------------------------------------------------------------------ verdict classes


def test_idle_coaxial_hinge3_on_hinge1() -> None:
    c = solve(SYM_EQUAL_TWISTS)
    assert c.verdict == "idle" and not c.mobile
    b = c.branches[0]
    assert b.locked == ("alpha35",) and abs(abs(b.joint_ranges_deg["alpha35"][0]) - 180) < 1e-9
    assert b.joint_ranges_deg["alpha57"][1] - b.joint_ranges_deg["alpha57"][0] > 359
    assert "hinge 3 lies on the axis of hinge 1" in c.reason


def test_idle_coaxial_hinges_1_and_2() -> None:
    p = at_pose(RRRSParams(0.2, 0.0, 0.4, 0.9, 0.3, 1.1, 0.0, D(65), 0, 0, 0), 0.0, 0.0, 0.7)
    c = solve(p)
    assert c.verdict == "idle" and "hinges 1 and 2 are coaxial" in c.reason
    assert c.branches[0].locked == ("alpha57",)


def test_idle_s_centre_on_hinge1_axis() -> None:
    """R = 0: the S centre on the axis of hinge 1; the loop only turns about it."""
    p = RRRSParams(0.2, 0.0, 0.0, 0.9, 0.3, 1.1, D(40), D(65), 0, 0, 0)
    _e3, e4, e5, e6, e7 = eq10(0.0, p.alpha24, 0.4, p.alpha46, 0.7)
    rest = p.a46 * e5 + p.a57 * e6 + p.a68 * e7
    a35 = -rest[1] / e4[1]  # makes the y of the reach 0 at alpha13 = 0
    a24 = -(rest[0] + a35 * e4[0])  # and its x
    p = at_pose(replace(p, a24=float(a24), a35=float(a35)), 0.0, 0.4, 0.7)
    assert p.R < 1e-15
    c = solve(replace(p, xc=0.0, yc=0.0))
    assert c.verdict == "idle" and "R = 0" in c.reason
    assert set(c.branches[0].locked) == {"alpha35", "alpha57"}


def test_idle_s_centre_on_hinge3_axis_at_an_assembly() -> None:
    p = at_pose(RRRSParams(0.1, 1.0, 0.2, 0.8, 0.5, 0.0, D(40), D(65), 0, 0, 0), 0.3, 0.4, 0.0)
    c = solve(p)
    assert c.case == "a68=0" and c.verdict == "idle" and "hinge 3 spins idly" in c.reason
    assert any(abs(x - math.degrees(0.3)) < 1e-6 for x in c.assembly_deg)


def test_rigid_lists_certified_assemblies() -> None:
    """The README example: rigid, closes at alpha13 = -112.22 (= 247.78) and 58.44 deg."""
    c = solve(README)
    assert c.verdict == "rigid" and not c.motion
    assert np.allclose(c.assembly_deg, [-112.2241, 58.4438], atol=1e-3)
    assert all(certified(README, *a) <= c.tol_used for a in c.assemblies)
    assert c.max_residual > 0.1 and c.min_residual < 1e-3  # a 10 % miss, visible


def test_rigid_random_assembly_is_found() -> None:
    rng = np.random.default_rng(5)
    for _ in range(10):
        v = rng.uniform(-1, 1, 8)
        p = RRRSParams(
            v[0],
            abs(v[1]) + 0.2,
            v[2],
            abs(v[3]) + 0.2,
            v[4],
            abs(v[5]) + 0.2,
            float(v[6]) * 3,
            float(v[7]) * 3,
            0,
            0,
            0,
        )
        th = float(rng.uniform(-3, 3))
        p = at_pose(p, th, float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)))
        c = solve(p, samples=360)
        assert c.verdict == "rigid"
        assert any(abs((x - math.degrees(th) + 180) % 360 - 180) < 1e-6 for x in c.assembly_deg)


def test_unassemblable() -> None:
    c = solve(replace(README, xc=14.2))
    assert c.verdict == "unassemblable" and not c.assembly_deg and c.min_residual > 0.1


# ------------------------------------------------------------------------------ branches


def test_branch_switching_at_folds() -> None:
    """Bennett spherical moving on intervals: the two branches meet at the ends and pass into each other."""
    p = RRRSParams(0, 0, 0, 0, 0.5, 1.0, 1.0, 0.7, 1.0, 0.0, 0.5)
    c = solve(p, samples=720)
    assert c.verdict == "mobile" and len(c.branches) == 2 and not c.full_rotation
    ends = sorted({round(e, 9) for m in c.motion for e in m if abs(abs(e) - 180) > 1e-9})
    assert np.allclose(sorted(c.branch_points_deg), ends, atol=1e-9)
    st_ = rc.structure(p)
    for bp in c.branch_points_deg:
        x0 = branch_angles(p, np.radians([bp]), 0, st_)
        x1 = branch_angles(p, np.radians([bp]), 1, st_)
        assert abs(float(x0[0][0] - x1[0][0])) < 1e-6 and abs(float(x0[1][0] - x1[1][0])) < 1e-6
        for d in (-1e-3, 1e-3):  # closes on one side only
            th = np.radians([bp + d])
            ok = [float(closure_residual(p, th, *branch_angles(p, th, k, st_))[0]) < 1e-12 for k in (0, 1)]
            assert ok[0] == ok[1]


def test_branch_switching_at_tangency_separates_idle_and_genuine_curves() -> None:
    """alpha46 = alpha24, R = a68, h = a57: one of the two curves is the coaxial idle one.

    The C57 >= 0 and C57 <= 0 roots cross where C57 = 0 touches; only a branch that swaps there is
    analytic, and then one branch has alpha35 = 180 throughout.
    """
    c = solve(mk(0, 0, 0, 0, 0.6, 1.3, 40, 40, 1.3, 0.6))
    assert c.verdict == "mobile" and len(c.branch_points_deg) == 2
    genuine = [b.genuine for b in c.branches]
    assert sorted(genuine) == [False, True]
    idle = c.branches[genuine.index(False)]
    assert idle.locked == ("alpha35",) and "swaps" in idle.label


@given(st.integers(0, 10_000))
@FAST
def test_full_rotation_consistent(seed: int) -> None:
    rng = np.random.default_rng(seed)
    fid = FAMILY_IDS[seed % len(FAMILY_IDS)]
    p = synthesize(fid, {"phi": float(rng.uniform(-180, 180))}, check=False)
    c = solve(p, samples=360)
    for b in c.branches:
        assert b.full_rotation == (b.motion == ((-180.0, 180.0),))
    assert c.full_rotation == (c.motion == ((-180.0, 180.0),))


# ------------------------------------------------------------------------------ families


def _random_overrides(fid: str, rng: np.random.Generator) -> dict[str, float]:
    ov: dict[str, float] = {"phi": float(rng.uniform(-180, 180)), "a13": float(rng.uniform(-2, 2))}
    if fid == "bennett-spherical":
        ov.update(
            a57=float(rng.uniform(-1, 1)),
            a68=float(rng.uniform(0.3, 2)),
            alpha24=float(rng.uniform(15, 165)),
            alpha46=float(rng.uniform(15, 165)),
        )
        ov["h"] = float(rng.uniform(-0.9, 0.9)) * math.hypot(ov["a57"], ov["a68"])
    elif fid == "bennett-plano-spherical":
        ov.update(
            a24=float(rng.uniform(0.3, 1.5)),
            a46=float(rng.uniform(0.5, 2)),
            a68=float(rng.uniform(0.5, 2)),
            R=float(rng.uniform(0.5, 2)),
            a35=float(rng.uniform(-1, 1)),
            a57=float(rng.uniform(-1, 1)),
            alpha24=float(rng.choice([0.0, 180.0])),
            alpha46=float(rng.choice([0.0, 180.0])),
        )
    elif fid == "harrisberger-sphero-orthogonal":
        ov.update(
            a24=float(rng.uniform(0.3, 2)),
            a57=float(rng.uniform(0.2, 1)) * float(rng.choice([-1, 1])),
            a68=float(rng.uniform(0.3, 2)),
            alpha46=float(rng.choice([90.0, -90.0])),
        )
    elif fid in ("waldron-spherical-bennett", "new-asymmetric"):
        ov.update(
            a24=float(rng.uniform(0.3, 2)),
            alpha24=float(rng.uniform(15, 165)),
            alpha46=float(rng.uniform(15, 165)) * float(rng.choice([-1, 1])),
        )
        if fid == "new-asymmetric":
            ov["s"] = float(rng.uniform(-1.5, 1.5))
    else:
        a = float(rng.uniform(15, 165))
        ov.update(
            a24=float(rng.uniform(0.3, 2)),
            a57=float(rng.uniform(-1, 1)),
            a68=float(rng.uniform(0.3, 2)),
            alpha24=a,
            alpha46=float(rng.choice([180.0 - a, -a])),
        )
    return ov


def _member(fid: str, seed: int) -> RRRSParams:
    rng = np.random.default_rng(seed)
    for _ in range(100):
        try:
            return synthesize(fid, _random_overrides(fid, rng), check=False)
        except SynthesisError:
            continue
    raise AssertionError(fid)


# keys that break a derived condition of each family to first order
BREAKING = {
    "bennett-spherical": ("a24", "a46", "a57", "zc"),
    "bennett-plano-spherical": ("alpha24", "alpha46", "zc"),
    "harrisberger-sphero-orthogonal": ("alpha24", "a46", "a68", "zc"),
    "waldron-spherical-bennett": ("alpha46", "a68", "zc", "xc"),
    "new-symmetric": ("alpha46", "a46", "xc"),
    "new-asymmetric": ("alpha24", "a46", "a68", "zc"),
}


def _off(p: RRRSParams, key: str, eps: float) -> RRRSParams:
    return replace(p, **{key: getattr(p, key) + (eps if key.startswith("alpha") else eps * p.scale)})


@pytest.mark.parametrize("fid", FAMILY_IDS)
@given(seed=st.integers(0, 10_000))
@FAST
@pytest.mark.slow
def test_family_members_move_genuinely_and_perturbations_do_not(fid: str, seed: int) -> None:
    p = _member(fid, seed)
    c = solve(p, samples=360)
    assert c.verdict == "mobile", c.reason
    assert fid in families_of(c)
    assert any(b.genuine for b in c.branches)
    key = BREAKING[fid][seed % len(BREAKING[fid])]
    q = _off(p, key, 1e-6)
    cq = solve(q, samples=360)
    assert cq.verdict in NOT_MOBILE, (key, cq.reason)
    assert families_of(cq) == [] and fid not in member_of(q)


@pytest.mark.parametrize("fid", FAMILY_IDS)
@given(seed=st.integers(0, 10_000), sign=st.sampled_from([-1.0, 1.0]))
@FAST
@example(seed=474, sign=-1.0)  # bennett-spherical, h = 3.8e-5: the 1e-9 miss changes r3 by 7.6e-14 only
@pytest.mark.slow
def test_random_near_misses_1e9_are_not_mobile(fid: str, seed: int, sign: float) -> None:
    p = _member(fid, seed)
    key = BREAKING[fid][(seed // 7) % len(BREAKING[fid])]
    c = solve(_off(p, key, sign * 1e-9), samples=360)
    assert c.verdict in NOT_MOBILE, (key, c.reason)


@pytest.mark.parametrize("fid", FAMILY_IDS)
def test_near_misses_are_not_mobile(fid: str) -> None:
    p = synthesize(fid)
    for key in BREAKING[fid]:
        for eps in (1e-9, -1e-9):
            c = solve(_off(p, key, eps), samples=720)
            assert c.verdict in NOT_MOBILE, (key, eps, c.reason)


@pytest.mark.slow
@pytest.mark.parametrize("fid", FAMILY_IDS)
@given(
    k=st.integers(-6, 6),
    s=st.floats(-1000, 1000),
    samples=st.sampled_from([360, 3600, 36000]),
    seed=st.integers(0, 1000),
    which=st.sampled_from(["member", "perturbed", "idle"]),
)
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
def test_invariance_exact_scale_and_shift_units_samples(
    fid: str, k: int, s: float, samples: int, seed: int, which: str
) -> None:
    """Scaled by 10**k and shifted along hinge 1 exactly (on the file's digits), at any number of
    samples: the same verdict, families and assemblies; written in degrees or radians: the same
    verdict and families."""
    p = _member(fid, seed)
    if which == "perturbed":
        p = _off(p, BREAKING[fid][0], 1e-6)
    elif which == "idle":
        p = SYM_EQUAL_TWISTS if seed % 2 else PRINTED_HARRISBERGER
    p = moved(p)
    ref = solve(p, samples=360)
    fam = families_of(ref)
    q = moved(p, shift=repr(s * p.scale), scale=f"1e{k}")
    c = solve(q, samples=samples)
    assert c.verdict == ref.verdict, (ref.reason, c.reason)
    assert families_of(c) == fam
    assert c.assembly_deg == ref.assembly_deg and c.closure_gap == ref.closure_gap
    u = params_from_mapping(p.to_mapping("deg" if seed % 2 else "rad"), "q.yaml")
    cu = solve(u, samples=samples)
    assert cu.verdict == ref.verdict and families_of(cu) == fam


def test_scale_is_intrinsic() -> None:
    p = synthesize("new-asymmetric")
    assert math.isclose(p.shifted(1e3).scale, p.scale, rel_tol=1e-12)
    assert math.isclose(p.turned(1.0).scale, p.scale, rel_tol=1e-12)
    assert math.isclose(p.scaled(1e-6).scale, 1e-6 * p.scale, rel_tol=1e-12)


@pytest.mark.parametrize("t", [1e-7, 1e-8, 1e-9, 1e-10, 1e-11])
@pytest.mark.parametrize("fid", ["new-asymmetric", "new-symmetric", "waldron-spherical-bennett"])
def test_ill_conditioned_exact_members_are_mobile(fid: str, t: float) -> None:
    p = synthesize(fid, {"a24": t}, check=False)
    c = solve(p, samples=3600)
    assert c.verdict == "mobile" and c.full_rotation, c.reason
    assert c.max_residual < 1e-13
    assert fid in families_of(c)


# ------------------------------------------------------------------------------ the rule "every hinge varies"


IDLE_CASES = (
    SYM_EQUAL_TWISTS,
    PRINTED_HARRISBERGER,
    eq26(1.0, 0.8, 40, 40),
    mk(0.3, 1.0, 0, 1.0, 0.6, 1.3, 40, 220, 1.3, -0.6),
)


def _check_idle_cases() -> None:
    for p in IDLE_CASES:
        c = solve(p, samples=360)
        assert c.verdict == "idle", c.reason
        assert families_of(c) == []


def test_idle_cases_are_idle() -> None:
    _check_idle_cases()


def test_without_the_every_hinge_must_move_rule_the_idle_cases_would_be_called_mobile(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Dropping the rule (no hinge is ever locked) turns the idle cases mobile: the idle check fails, so
    it is the rule, not the sampling, that keeps them idle."""
    monkeypatch.setattr(branches, "locked_hinges", lambda *args: ())
    with pytest.raises(AssertionError):
        _check_idle_cases()


# ------------------------------------------------------------------------------ Table 2 statements


def test_printed_harrisberger_idle_and_its_genuine_placement() -> None:
    assert printed_rows(PRINTED_HARRISBERGER) == ["harrisberger-sphero-orthogonal"]
    assert solve(PRINTED_HARRISBERGER).verdict == "idle"
    for al46, h in ((90, -0.6), (-90, 0.6)):
        c = solve(mk(0.0, 1.0, 0, 1.0, 0.6, 1.3, 90, al46, 1.3, h))
        assert c.verdict == "mobile"
        assert "harrisberger-sphero-orthogonal" in families_of(c)
    assert solve(mk(0.0, 1.0, 0, 1.0, 0.0, 1.3, 90, 90, 1.3, 0.0)).verdict == "idle"  # a57 = 0


def test_symmetric_placements() -> None:
    a = 40
    assert solve(mk(0.3, 1, 0, 1, 0.6, 1.3, a, 180 - a, 1.3, -0.6)).verdict == "mobile"
    assert solve(mk(0.3, 1, 0, 1, 0.6, 1.3, a, -a, 1.3, 0.6)).verdict == "mobile"  # printed h = a57
    assert solve(mk(0.3, 1, 0, 1, 0.6, 1.3, a, a, 1.3, 0.6)).verdict == "idle"
    assert solve(mk(0.3, 1, 0, 1, 0.6, 1.3, a, 180 - a, 1.3, 0.6)).verdict in NOT_MOBILE
    for a68 in (0.5, 1.3, 3.0):  # any a68
        assert solve(mk(0.3, 1, 0, 1, 0.6, a68, a, 180 - a, a68, -0.6)).verdict == "mobile"


def test_eq26_idle_only_at_equal_twists() -> None:
    assert solve(eq26(1.0, 0.8, 40, 40)).verdict == "idle"
    for d in (-1.0, 1.0, 25.0):
        assert solve(eq26(1.0, 0.8, 40, 40 + d)).verdict == "mobile"


def test_waldron_needs_r3() -> None:
    a24, b, a, a68 = 1.0, 65.0, 40.0, 1.3
    a46 = a24 * math.sin(D(b)) / math.sin(D(a))
    printed = mk(0.0, a24, 0, a46, 0.0, a68, a, b, a46 * a68 / a24, 0.0)
    assert "waldron-spherical-bennett" in printed_rows(printed)
    assert solve(printed).verdict in NOT_MOBILE
    assert (
        solve(replace(printed, a68=a24, xc=a46 * math.cos(D(17)), yc=a46 * math.sin(D(17)))).verdict
        == "mobile"
    )


def test_eq26_puts_the_s_centre_on_the_fourth_bennett_axis() -> None:
    """Build the fourth axis of the Bennett linkage on hinges 1-3 in the last link; it stays fixed."""
    s, al24, al46, a24 = 0.8, D(40), D(65), 1.0
    p = eq26(a24, s, 40, 65)
    gamma = math.atan2(-s * math.sin(al24), a24)  # e7 = cos(g) n + sin(g) (e6 x n), n the Bennett normal
    th = np.radians(np.linspace(-180, 180, 37))
    a35, a57 = branch_angles(p, th)
    lines = []
    for i in range(th.size):
        e3, _e4, e5, e6, e7 = (
            np.array([c[0] for c in e])
            for e in rc.unit_vectors(p, th[i : i + 1], a35[i : i + 1], a57[i : i + 1])
        )
        n = math.cos(gamma) * e7 - math.sin(gamma) * np.cross(e6, e7)
        foot = p.a24 * e3 + p.a46 * e5 + np.array([0, 0, p.a13]) + a24 * n
        d = math.cos(al24) * e6 - math.sin(al24) * np.cross(e6, n)
        S = np.array([p.xc, p.yc, p.zc])
        assert np.linalg.norm(np.cross(S - foot, d)) < 1e-12  # the S centre is on the line
        lines.append((d * np.sign(d[2] or 1.0), np.cross(foot, d) * np.sign(d[2] or 1.0)))  # Pluecker
    assert all(
        np.allclose(ln[0], lines[0][0], atol=1e-12) and np.allclose(ln[1], lines[0][1], atol=1e-12)
        for ln in lines
    )
    d0 = lines[0][0]
    assert math.isclose(abs(d0[2]), abs(math.cos(al46)), abs_tol=1e-12)  # twist alpha46 to hinge 1


def test_printed_bennett_rows_move() -> None:
    bs = mk(0.0, 0, 0, 0, 0.6, 1.3, 40, 65, 1.3, 0.6)
    assert printed_rows(bs)[0] == "bennett-spherical" and solve(bs).verdict == "mobile"
    ps = mk(0.1, 1.0, 0.2, 1.5, 0.3, 1.2, 0, 0, 1.4, 0.5)
    assert "bennett-plano-spherical" in printed_rows(ps) and solve(ps).verdict == "mobile"


def test_family_conditions_are_scale_free() -> None:
    for fid, fam in FAMILIES.items():
        p = synthesize(fid)
        r1 = condition_residuals(fam.derived, p)
        r2 = condition_residuals(fam.derived, p.scaled(1e4))
        assert max(r1) < 1e-12 and max(r2) < 1e-12
        assert holds(fam.derived, moved(p, shift="1e3")) and holds(fam.derived, moved(p, shift="1e9"))


# ------------------------------------------------------------------------------ synthesis and arguments


@pytest.mark.parametrize("fid", FAMILY_IDS)
def test_synth_default_mobile_and_keys_documented(fid: str) -> None:
    p = synthesize(fid)
    c = solve(p)
    assert c.verdict == "mobile" and fid in families_of(c)  # mobile, and a member of its family
    keys = settable_keys(fid)
    assert "phi" in keys and all(isinstance(v, str) and v for v in keys.values())


@pytest.mark.parametrize(
    "fid, over, words",
    [
        ("bennett-spherical", {"a68": 0.143, "alpha24": 32.2, "alpha46": 76.15, "h": 0.532}, "h^2"),
        ("new-asymmetric", {"a24": math.inf}, "finite"),
        ("new-asymmetric", {"a24": math.nan}, "finite"),
        ("new-asymmetric", {"alpha46": 40.0}, "idle"),
        ("waldron-spherical-bennett", {"alpha46": 220.0}, "idle"),
        ("new-symmetric", {"alpha46": 40.0}, "idle"),
        ("new-symmetric", {"h": 0.2}, "h: not a key of family new-symmetric"),
        ("harrisberger-sphero-orthogonal", {"a57": 0.0}, "idle"),
        ("bennett-plano-spherical", {"alpha24": 30.0}, "0 or 180"),
        ("bennett-plano-spherical", {"R": 10.0}, "cannot move"),
        ("new-asymmetric", {"alpha24": 1e9}, "out of range"),
    ],
)
def test_synth_refusals(fid: str, over: dict[str, float], words: str) -> None:
    with pytest.raises(ValueError) as exc:
        synthesize(fid, over)
    assert words in str(exc.value) and "\n" not in str(exc.value)


@pytest.mark.parametrize("tol", [0.0, -1e-9, math.inf, math.nan])
def test_tol_must_be_finite_positive(tol: float) -> None:
    with pytest.raises(ValueError):
        solve(README, tol=tol)


def test_params_refuse_non_finite() -> None:
    with pytest.raises(ValueError):
        replace(README, a24=math.inf)


@pytest.mark.parametrize("samples", [360, 360_000])
def test_printed_harrisberger_stays_idle_at_any_resolution(samples) -> None:
    """Rounding wanders the locked hinge by 1e-12 rad at 360 000 samples: still idle, not mobile
    (the synth-rrrs default moved to the printed placement z = +a57, S centre at azimuth 30 deg)."""
    c = solve(replace(PRINTED_HARRISBERGER, xc=1.3 * math.cos(D(30)), yc=0.65), samples=samples)
    assert c.verdict == "idle"
    assert all("alpha35" in b.locked for b in c.branches)


def test_family_overlaps_of_the_defaults() -> None:
    """Two defaults belong to a second family: Harrisberger's (alpha24 = alpha46 = 90, h = -a57) is
    a new-symmetric member (alpha46 = 180 - alpha24), Waldron's (S centre at the foot of the fourth
    Bennett axis) an Eq. (26) new-asymmetric one; the others belong to their own family only."""
    got = {fid: set(families_of(solve(synthesize(fid)))) for fid in FAMILY_IDS}
    assert got["harrisberger-sphero-orthogonal"] == {"harrisberger-sphero-orthogonal", "new-symmetric"}
    assert got["waldron-spherical-bennett"] == {"waldron-spherical-bennett", "new-asymmetric"}
    others = set(FAMILY_IDS) - {"harrisberger-sphero-orthogonal", "waldron-spherical-bennett"}
    assert all(got[f] == {f} for f in others), got
