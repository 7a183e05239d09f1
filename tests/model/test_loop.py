import itertools

from overcon_cli.model.loop import Loop, joint_links, link_joints


def test_links_and_joints_are_inverse():
    for n in range(3, 12):
        for link in range(1, n + 1):
            a, b = link_joints(link, n)
            assert joint_links(a, n)[1] == link and joint_links(b, n)[0] == link


def test_canonical_form_is_invariant_under_every_rotation_and_reflection():
    loop = Loop.of(("P", 3), ("S", 4), ee_link=2, junction="none")
    n = loop.n
    forms = set()
    for r, flip in itertools.product(range(n), (False, True)):

        def new(j, r=r, flip=flip):
            k = (j - 1 + r) % n
            return (n - 1 - k) % n + 1 if flip else k + 1

        kinds = [""] * n
        for j in range(1, n + 1):
            kinds[new(j) - 1] = loop.kinds[j - 1]
        # rebuild as blocks starting at the first joint of a block
        start = next(i for i in range(n) if kinds[i] != kinds[i - 1])
        seq = kinds[start:] + kinds[:start]
        runs = [(k, len(list(g))) for k, g in itertools.groupby(seq)]
        a, b = link_joints(loop.ee_link, n)
        ee_joints = sorted(((new(a) - 1 - start) % n + 1, (new(b) - 1 - start) % n + 1))
        ee = ee_joints[0] if ee_joints[1] - ee_joints[0] == 1 else ee_joints[1]
        forms.add(Loop.of(*runs, ee_link=ee, junction="none").canonical_form())
    assert len(forms) == 1


def test_canonical_form_tells_the_ee_position():
    """In P3-S4 the ee links 1 and 2 (and 4 and 6) are mirror images; 1, 4 and 5 differ."""
    form = {k: Loop.of(("P", 3), ("S", 4), ee_link=k).canonical_form() for k in (1, 2, 4, 5, 6)}
    assert form[1] == form[2] and form[4] == form[6]
    assert len({form[1], form[4], form[5]}) == 3
