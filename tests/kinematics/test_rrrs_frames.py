"""Verdicts that no choice of frame can change (issue 19).

A linkage file moved exactly (its decimal text: ``a13`` and ``zc`` shifted by the same amount,
the S centre turned about hinge 1 by a rotation with exact decimal cosine and sine, every length
multiplied by a decimal) describes the same linkage: verdict, families, intervals of motion and
assemblies are the same, the inputs turned with the S centre. Shifts and scalings change nothing
at all (the closure is computed from the exact frame-free dimensions); turns move alpha13 only.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design.rrrs_families import member_of, synthesize
from overcon_cli.kinematics.rrrs import RRRSParams, solve
from tests.conftest import examples
from tests.support.exact_frames import TURNS, moved, turn_deg
from tests.support.paper_eq10 import eq10

CAT = load_catalog()
FAMILY_IDS = tuple(f.id for f in CAT.rrrs_families)
SHIFTS = ("0", "1e4", "3e4", "1e5", "9e5", "1530250", "1e7", "123456789.125", "1e15", "-4.4e8")
SCALES = ("1", "1e-4", "0.001", "2.5", "10", "1e4")
D = math.radians


def _circ(a: float, b: float) -> float:
    return abs((a - b + 180.0) % 360.0 - 180.0)


def _same_inputs(xs, ys, turn: float, tol: float = 1e-7) -> bool:
    """The inputs ``xs`` are ``ys`` turned by ``turn`` degrees (as sets on the circle)."""
    if len(xs) != len(ys):
        return False
    return all(min(_circ(x, y + turn) for y in ys) <= tol for x in xs)


def _motion_points(c) -> list[float]:
    return [e for iv in c.motion for e in iv if c.motion != ((-180.0, 180.0),)]


def assert_same_closure(c, ref, turn: float = 0.0) -> None:
    """``c`` is ``ref`` with the inputs turned by ``turn`` degrees; exactly equal when not turned."""
    assert c.verdict == ref.verdict, (c.reason, ref.reason)
    assert c.case == ref.case and c.full_rotation == ref.full_rotation
    assert c.closure_gap == pytest.approx(ref.closure_gap, rel=1e-6, abs=1e-15)
    assert len(c.assemblies) == len(ref.assemblies) and len(c.motion) == len(ref.motion)
    if turn == 0.0:
        assert c.reason == ref.reason and c.assembly_deg == ref.assembly_deg and c.motion == ref.motion
        assert c.closure_gap == ref.closure_gap and c.tol_used == ref.tol_used
    else:
        assert _same_inputs(c.assembly_deg, ref.assembly_deg, turn)
        assert _same_inputs(_motion_points(c), _motion_points(ref), turn)


def _at_pose(p: RRRSParams, th: float, a35: float, a57: float) -> RRRSParams:
    e3, e4, e5, e6, e7 = eq10(th, p.alpha24, a35, p.alpha46, a57)
    c = p.a24 * e3 + p.a35 * e4 + p.a46 * e5 + p.a57 * e6 + p.a68 * e7
    return replace(p, xc=float(c[0]), yc=float(c[1]), zc=float(c[2]) + p.a13)


BREAKING = {
    "bennett-spherical": ("a57", "zc"),
    "bennett-plano-spherical": ("alpha24", "zc"),
    "harrisberger-sphero-orthogonal": ("a68", "zc"),
    "waldron-spherical-bennett": ("a68", "xc"),
    "new-symmetric": ("a46", "xc"),
    "new-asymmetric": ("a46", "zc"),
}


def _linkage(kind: str, fid: str, seed: int) -> RRRSParams:
    """A family member, one 1e-9 or 1e-6 off it, an idle placement, or a rigid linkage."""
    rng = np.random.default_rng(seed)
    p = synthesize(
        CAT, fid, {"phi": float(rng.uniform(-180, 180)), "a13": float(rng.uniform(-2, 2))}, check=False
    )
    if kind in ("near", "off"):
        key = BREAKING[fid][seed % 2]
        eps = (1e-9 if kind == "near" else 1e-6) * (1 if seed % 3 else -1)
        p = replace(p, **{key: getattr(p, key) + eps * (1.0 if key.startswith("alpha") else p.scale)})
    elif kind == "idle":  # Eq. (26) at alpha46 = alpha24: hinge 3 on hinge 1
        a24, a68, al, s, phi = (
            1.0,
            math.hypot(1.0, 0.8 * math.sin(D(40))),
            40.0,
            0.8,
            float(rng.uniform(-180, 180)),
        )
        h = s * math.cos(D(al))
        p = RRRSParams(
            0.3,
            a24,
            0,
            a24,
            h,
            a68,
            al,
            al,
            a68 * math.cos(D(phi)),
            a68 * math.sin(D(phi)),
            0.3 + h,
            unit="deg",
        )
    elif kind == "rigid":
        v = rng.uniform(-1, 1, 8)
        base = RRRSParams(
            v[0], abs(v[1]) + 0.2, v[2], abs(v[3]) + 0.2, v[4], abs(v[5]) + 0.2, v[6] * 3, v[7] * 3, 0, 0, 0
        )
        p = _at_pose(base, *rng.uniform(-3, 3, 3))
    return p


@pytest.mark.parametrize("fid", FAMILY_IDS)
@given(
    kind=st.sampled_from(["member", "near", "off", "idle", "rigid"]),
    seed=st.integers(0, 10_000),
    shift=st.sampled_from(SHIFTS),
    turn=st.sampled_from(TURNS),
    scale=st.sampled_from(SCALES),
)
@settings(max_examples=examples(12))
@example(kind="near", seed=474, shift="9e5", turn=("1", "0"), scale="1")
def test_exact_shifts_turns_and_scalings_change_nothing(fid, kind, seed, shift, turn, scale):
    p = moved(_linkage(kind, fid, seed))
    ref = solve(p, samples=360)
    fams = member_of(CAT, p) if ref.mobile else ()
    if kind == "member":
        assert ref.verdict == "mobile" and fid in fams
    if kind in ("near", "off"):
        assert ref.verdict in ("rigid", "unassemblable"), ref.reason
    if kind == "idle":
        assert ref.verdict == "idle", ref.reason
    shifted = moved(p, shift=shift, scale=scale)
    c = solve(shifted, samples=360)
    assert_same_closure(c, ref)
    assert (member_of(CAT, shifted) if c.mobile else ()) == fams
    turned = moved(p, shift=shift, turn=turn, scale=scale)
    ct = solve(turned, samples=360)
    assert_same_closure(ct, ref, turn_deg(turn))
    assert (member_of(CAT, turned) if ct.mobile else ()) == fams


@pytest.mark.parametrize("fid", FAMILY_IDS)
@given(seed=st.integers(0, 10_000), angle=st.floats(-180, 180))
@settings(max_examples=examples(6))
def test_a_turn_rounded_to_floats_keeps_verdict_and_families(fid, seed, angle):
    """A turn by any angle rounds (xc, yc): not the same digits, but members stay members and
    misses 1e-6 off stay off."""
    for kind in ("member", "off"):
        p = _linkage(kind, fid, seed)
        ref = solve(p, samples=360)
        q = p.turned(angle, unit="deg")
        c = solve(q, samples=360)
        assert c.verdict == ref.verdict
        assert (member_of(CAT, q) if c.mobile else ()) == (member_of(CAT, p) if ref.mobile else ())


def test_a_shift_of_1530250_with_h_exactly_zero_is_read_and_mobile():
    """The 1e6 limit on a13 and zc is gone: the Waldron member (h = 0) at a13 = zc = 1530250."""
    p = synthesize(CAT, "waldron-spherical-bennett", {"a13": 0.0})
    q = moved(p, shift="1530250.0")
    assert q.a13 == q.zc == 1530250.0
    assert solve(q, samples=360).verdict == "mobile"


def test_tol_used_does_not_grow_with_the_frame_offset():
    p = moved(synthesize(CAT, "new-asymmetric"))
    floors = {solve(moved(p, shift=s), samples=360).tol_used for s in SHIFTS}
    assert floors == {solve(p, samples=360).tol_used}
