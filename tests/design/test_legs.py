from overcon_cli.design.enumeration import enumerate_bondings
from overcon_cli.design.legs import ground_choices, legs_of


def _bonding(cat, bid):
    return next(b for b in enumerate_bondings(cat, classes=["angular"]).bondings if b.id == bid)


def test_symmetric_bonding_has_half_the_ground_choices(cat):
    """P4-P3 with the ee link in the middle of the P4 block is mirror-symmetric: the six other
    links pair up (1-3, 4-7, 5-6), so there are 3 distinct ground choices, not 6."""
    b = _bonding(cat, "sg4-M2-P4P3-e2")
    choices = ground_choices(b)
    assert sorted(g.ground for g in choices) == [1, 4, 5]


def test_asymmetric_bonding_keeps_every_ground_choice(cat):
    b = _bonding(cat, "sg4-M2-P4P3-e1")
    assert len(ground_choices(b)) == b.n - 1


def test_legs_cover_the_loop_once(cat):
    for b in enumerate_bondings(cat, [3], ["angular"]).bondings:
        for g in ground_choices(b):
            legs = legs_of(b.n, b.loop.ee_link, g.ground)
            assert sorted(legs[0] + legs[1]) == list(range(1, b.n + 1))
