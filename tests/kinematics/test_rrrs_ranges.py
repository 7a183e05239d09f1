"""Joint ranges of the RRRS branches, and what --tol does (it never decides the verdict)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design import rrrs_families
from overcon_cli.kinematics.rrrs import solve

CAT = load_catalog()


def synthesize(fid, overrides=None):
    return rrrs_families.synthesize(CAT, fid, overrides)


def test_joint_ranges_start_in_the_principal_interval() -> None:
    """Ranges are unwrapped over the motion and start in (-180, 180]: a full turn of a hinge
    reads [lo, lo + 360], never [-523, -163]."""

    from overcon_cli.data.params import load_params

    c = solve(load_params(Path(__file__).parents[2] / "examples" / "mobile.yaml"), samples=720)
    assert c.verdict == "mobile"
    for b in c.branches:
        for key in ("alpha35", "alpha57"):
            lo, hi = b.joint_ranges_deg[key]
            assert -180.0 < lo <= 180.0 and hi >= lo, (key, lo, hi)


def test_ranges_over_several_intervals_do_not_add_turns() -> None:
    """A plano-spherical four-bar moving on two intervals: its hinge stays within half a turn on
    each branch, and the merged range says so (not the 540 degrees of a naive hull)."""
    p = synthesize("bennett-plano-spherical", {"R": 1.5, "a46": 0.5, "a24": 1.5})
    c = solve(p, samples=3600)
    assert c.verdict == "mobile" and len(c.motion) == 2
    for b in c.branches:
        for key in ("alpha35", "alpha57"):
            lo, hi = b.joint_ranges_deg[key]
            assert -180.0 < lo <= 180.0 and 0.0 <= hi - lo <= 360.0, (b.label, key, lo, hi)
            for iv in b.interval_ranges_deg:
                a, z = iv[key]
                shift = 360.0 * math.floor((a - lo + 1e-9) / 360.0)
                assert lo - 1e-9 <= a - shift and z - shift <= hi + 1e-9, (key, iv[key], lo, hi)


def _sampled_arc_deg(values_deg: np.ndarray) -> float:
    """Width of the shortest arc of the circle holding the angles (the circle less its widest gap)."""
    s = np.sort(np.mod(values_deg, 360.0))
    return float(360.0 - np.max(np.diff(np.concatenate([s, [s[0] + 360.0]]))))


@pytest.mark.parametrize("phi", [180.0, 0.0])
def test_joint_ranges_are_the_arc_traced_when_branches_exchange_at_180(phi):
    """A full-turn plano-spherical four-bar at its change point (|R - a24| = |a46 - a68|): the two
    branches touch and trade places at alpha13 = phi (phi = 180: at the +-180 deg seam of the
    samples). Each branch's range of alpha57 is the shortest arc holding every angle it traces
    (not the 360 degrees an unwrap across the exchange made of it), and it holds them all."""
    p = synthesize("bennett-plano-spherical", {"a24": 1.0, "R": 3.0, "a46": 1.5, "a68": 3.5, "phi": phi})
    c = solve(p, samples=3600)
    assert c.verdict == "mobile" and c.full_rotation and len(c.branch_points_deg) == 1
    assert abs((c.branch_points_deg[0] - phi + 180.0) % 360.0 - 180.0) < 1e-9
    for b in c.branches:
        lo, hi = b.joint_ranges_deg["alpha57"]
        traced = np.degrees(b.alpha57[b.closed])
        assert hi - lo == pytest.approx(_sampled_arc_deg(traced), abs=0.2)  # the fixed points add a little
        assert hi - lo < 200.0
        assert all((x - lo + 1e-9) % 360.0 <= hi - lo + 2e-9 for x in traced)
        lo, hi = b.joint_ranges_deg["alpha35"]  # at most one turn, holding every angle traced
        assert hi - lo <= 360.0 + 1e-9 and -180.0 < lo <= 180.0
        assert all((x - lo + 1e-9) % 360.0 <= hi - lo + 2e-9 for x in np.degrees(b.alpha35[b.closed]))


@pytest.mark.parametrize("tol", [1e-15, 1e-12, 1e-9, 1e-6, 1e-3])
def test_tol_never_changes_the_verdict(tol: float) -> None:
    """--tol is the certification tolerance of the samples: verdict, assemblies and gap stay."""
    from tests.kinematics.test_rrrs_heldout import HELD_OUT

    for make in HELD_OUT.values():
        p = make()
        ref, c = solve(p, samples=360), solve(p, samples=360, tol=tol)
        assert (c.verdict, c.assembly_deg, c.motion, c.closure_gap) == (
            ref.verdict,
            ref.assembly_deg,
            ref.motion,
            ref.closure_gap,
        )
