"""The certified catalogue: what is listed is what the numerics certify, checked independently."""

from collections import Counter, defaultdict

import numpy as np
import pytest

from overcon_cli.design.certified import certify_all
from overcon_cli.design.compare import compare_with_paper
from overcon_cli.design.enumeration import enumerate_bondings
from overcon_cli.kinematics.certify import from_witness
from overcon_cli.kinematics.se3 import legs
from tests.support import witness_oracle as oracle


def _by_class(catalogue, cls):
    return [b for b in catalogue.enumeration.bondings if b.group.cls == cls]


def test_all_angular_candidates_certify_and_reproduce_table7(cat, catalogue):
    ang = _by_class(catalogue, "angular")
    certs = catalogue.certifications
    assert all(certs[b.id].certified for b in ang)
    listed = [b for b in catalogue.listed() if b.group.cls == "angular"]
    comps = compare_with_paper(cat, listed, catalogue.enumeration.mobilities)
    assert comps and all(c.agrees for c in comps)
    assert Counter(b.mobility for b in listed) == {
        r.mobility: r.count for r in cat.published_counts if r.mobility
    }


def test_certified_means_n_minus_5_over_a_radian(catalogue):
    for b in catalogue.listed():
        c = catalogue.certifications[b.id].certificate
        assert c["instantaneous_mobility"] == c["finite_mobility"] == b.mobility == b.n - 5, b.id
        assert c["path_rad"] >= 1.0 and c["locked_joints"] == [] and c["idle_pairs"] == [], b.id


def _nu(leg, blocks):
    """Self-motions of a leg: (kA - 3)+ + (kB - 3)+ + [kA >= 3 and kB >= 3] (two 3-systems
    share a 1-system), an independent combinatorial rule for angular blocks."""
    ka, kb = (sum(j in set(bl.joints) for j in leg) for bl in blocks)
    return max(ka - 3, 0) + max(kb - 3, 0) + int(ka >= 3 and kb >= 3)


def test_angular_ee_dof_matches_the_leg_rule_on_every_ground_link(catalogue):
    for b in _by_class(catalogue, "angular"):
        c = catalogue.certifications[b.id]
        for g in c.ground_choices:
            expect = b.mobility - sum(_nu(leg, b.blocks) for leg in legs(b.n, b.loop.ee_link, g.ground))
            assert g.ee_dof == expect, (b.id, g.ground)
        assert c.ee_dof == max(g.ee_dof for g in c.ground_choices)


def _ee_shortfall_table(catalogue, shortfall):
    """``table[M][k]``: how many angular bondings of mobility M give the end effector M - k DoF at
    best, ``shortfall(b)`` being that k."""
    table = defaultdict(Counter)
    for b in _by_class(catalogue, "angular"):
        table[b.mobility][shortfall(b)] += 1
    return table


def _shortfall_by_the_leg_rule(b) -> int:
    """M minus the best ee DoF over every link but the ee link as ground, by the leg rule alone."""
    ee = b.loop.ee_link
    best = max(
        b.mobility - sum(_nu(leg, b.blocks) for leg in legs(b.n, ee, g)) for g in range(1, b.n + 1) if g != ee
    )
    return b.mobility - best


def test_the_ee_dof_counts_are_what_the_leg_rule_counts_over_every_ground_link(catalogue):
    certified = _ee_shortfall_table(catalogue, lambda b: b.mobility - catalogue.certifications[b.id].ee_dof)
    assert certified == _ee_shortfall_table(catalogue, _shortfall_by_the_leg_rule)


@pytest.mark.regression_snapshot
def test_how_many_bondings_give_the_end_effector_its_full_mobility(catalogue):
    """Regression snapshot: the figures the rule gave when this test was written (the README's
    row "end effector gets M DoF": 12 / 20 / 20 / 12, 64 in all); a change here must be explained.
    The independent check is the test above (the leg rule)."""
    table = _ee_shortfall_table(catalogue, lambda b: b.mobility - catalogue.certifications[b.id].ee_dof)
    # 28 of the 92 never give the end effector M DoF; four of them give M - 2
    assert sum(c[0] for c in table.values()) == 64
    assert table[5][2] == 4 and table[2][0] == 12 and table[3][0] == 20


def _sample(bondings, key):
    picked = {}
    for b in bondings:
        picked.setdefault(key(b), b)
    return list(picked.values())


@pytest.mark.slow
@pytest.mark.parametrize("cls", ["angular", "linear-angular"])
def test_witnesses_pass_the_independent_checker(catalogue, cls):
    """Rebuilt from witness.axes alone: M = n - 5 along >= 1 rad, no lock, same ee DoF."""
    listed = [b for b in catalogue.listed() if b.group.cls == cls]
    # one per relation, the largest mobility (benchmarks/check_witnesses.py checks them all)
    for b in _sample(sorted(listed, key=lambda b: -b.mobility), lambda b: b.relation.id):
        c = catalogue.certifications[b.id]
        chk = oracle.check(c.witness)
        assert chk.ok, (b.id, chk.as_dict())
        for g in c.ground_choices:
            assert chk.ee_dof[g.ground] <= g.ee_dof, (b.id, g.ground)


def test_independent_ee_rank_at_the_witness(catalogue):
    for b in _sample(catalogue.listed(), lambda b: (b.group.cls, b.mobility, b.loop.ee_link)):
        c = catalogue.certifications[b.id]
        loop = oracle.loop_of(c.witness)
        fd = oracle.ee_dof_all(loop, b.loop.ee_link, [np.zeros(loop.n)])
        for g in c.ground_choices:
            assert fd[g.ground] == g.ee_dof, (b.id, g.ground)


def test_linear_angular_listing_is_the_certified_set(catalogue):
    la = _by_class(catalogue, "linear-angular")
    certs = catalogue.certifications
    listed = {b.id for b in catalogue.listed() if b.group.cls == "linear-angular"}
    assert listed == {b.id for b in la if certs[b.id].certified}
    assert listed == {b.id for b in la if b.relation is not None}  # every relation-built candidate certifies
    assert not any(b.mobility == 5 for b in la if b.id in listed)  # the angular block would need 7 joints


@pytest.mark.slow
def test_uncovered_candidates_measure_n_minus_6(cat, catalogue):
    la = [b for b in _by_class(catalogue, "linear-angular") if b.relation is None]
    assert la and all(
        "no relation of the catalog builds it" in catalogue.certifications[b.id].reason for b in la
    )
    res = enumerate_bondings(cat, [2, 3], ["linear-angular"])
    measured = certify_all(res, use_cache=False, measure_uncovered=True)
    grown = [
        b
        for b in res.bondings
        if b.relation is None and any(bl.kind in "LT" and bl.size >= 4 for bl in b.blocks)
    ]
    assert grown
    for b in grown:
        c = measured.certifications[b.id]
        assert not c.certified and "= n - 6" in c.reason, (b.id, c.reason)


def test_witness_round_trips(catalogue):
    b = catalogue.listed()[0]
    w = catalogue.certifications[b.id].witness
    pts, _dirs = from_witness(w)
    assert pts.shape == (b.n, 3) and w["ee_link"] == list(b.ee_link)


def test_structural_groups_certify_as_structures(cat):
    """A group at its smallest (n = 5) is a structure: built from its printed blocks, rank 5."""
    from overcon_cli.design.verification import select_jobs

    jobs = select_jobs(cat, [g.id for g in cat.structural_groups])
    assert len(jobs) == len(cat.structural_groups)
    for job in jobs:
        c = job.run(seed=0, trials=2)
        assert c.certified, (job.id, c.reason)
        assert c.certificate["instantaneous_mobility"] == c.certificate["finite_mobility"] == 0


def test_a_bounded_two_dof_motion_certifies(cat):
    """Geometry 18 of sg4-M2-P4P3: the 2-DoF motion keeps every joint well within 1 rad. Which way
    each path ends (back at its start, or after 10 rad of closed, rank-5 arc: bounded) depends on
    the floating-point kernel (it differs between OpenBLAS's Haswell and SkylakeX code), so the
    claim is the property: certified, mobility 2 held over the motion, every path a success by a
    turn of 1 rad, a return, or a bounded run. The bounded-motion rule itself is pinned by
    construction in tests/kinematics/test_certify.py (a triple rocker)."""
    from overcon_cli.design.certification import _shape_key, stable_hash
    from overcon_cli.kinematics.certify import certify
    from overcon_cli.kinematics.relations import build

    loop = next(b.loop for b in enumerate_bondings(cat, [2], ["angular"]).bondings if "P4P3" in b.id)
    rng = np.random.default_rng([0, stable_hash(_shape_key(loop)), 18])
    pts, dirs = build(loop, loop.junction, rng)
    c = certify(pts, dirs, 2, rng)
    assert c.certified, c.reason
    assert c.instantaneous_mobility == c.finite_mobility == 2
    assert c.path_rad < 1.0  # bounded: no path gets a joint to 1 rad
    assert all(p.ok and (p.turn >= 1.0 or p.closed or p.bounded) for p in c.paths)
