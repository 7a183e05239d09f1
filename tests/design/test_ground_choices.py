"""Ground choices of certified bondings: one per orbit of the ee-fixing symmetries, and
leg redundancy as the dependence of the leg's screws (design/certification.py)."""

import numpy as np

from overcon_cli.kinematics.se3 import legs


def test_ground_links_are_reduced_by_the_mirror_through_the_ee_link(catalogue):
    """sg4-M2-P4P3-e2 (ee link 2 in the middle of the P4 block) is mirror-symmetric about
    it, so links 1~3, 4~7, 5~6 are the same ground: three choices, not six."""
    c = catalogue.certifications["sg4-M2-P4P3-e2"]
    assert [g.ground for g in c.ground_choices] == [1, 4, 5]


def test_ground_choices_are_one_per_orbit(catalogue):
    """On every certified bonding the listed grounds are pairwise inequivalent and
    their orbits under the ee-fixing symmetries cover every other link."""
    for b in catalogue.listed():
        ee = b.loop.ee_link
        sym = [s for s in b.loop.symmetries() if s[ee] == ee]
        grounds = [g.ground for g in catalogue.certifications[b.id].ground_choices]
        orbits = [frozenset(s[g] for s in sym) for g in grounds]
        assert len(set(orbits)) == len(grounds), b.id
        assert set().union(*orbits) == set(range(1, b.n + 1)) - {ee}, b.id


def _nu(leg, blocks):
    ka, kb = (sum(j in set(bl.joints) for j in leg) for bl in blocks)
    return max(ka - 3, 0) + max(kb - 3, 0) + int(ka >= 3 and kb >= 3)


def _plucker_rank(axes, leg):
    a = np.array([axes[j - 1] for j in leg], dtype=float)
    u = a[:, 3:] / np.linalg.norm(a[:, 3:], axis=1)[:, None]
    m = np.cross(a[:, :3], u)
    s = np.linalg.svd(np.hstack([u, m]), compute_uv=False)
    return int(np.sum(s > 1e-9 * max(1.0, s[0])))


def test_leg_redundant_is_a_dependent_leg(catalogue):
    """leg_redundant says whether the leg's screws are dependent: the combinatorial rule
    of the angular blocks and an SVD of the witness lines agree with it, and both values occur."""
    seen = set()
    for b in (b for b in catalogue.listed() if b.groups[0].cls == "angular"):
        c = catalogue.certifications[b.id]
        for g in c.ground_choices:
            assert g.legs == legs(b.n, b.loop.ee_link, g.ground)
            for leg, red in zip(g.legs, g.redundant, strict=True):
                assert red == (_nu(leg, b.blocks) > 0), (b.id, g.ground, leg)
                assert red == (_plucker_rank(c.witness["axes"], leg) < len(leg)), (b.id, leg)
                seen.add(red)
    assert seen == {True, False}
