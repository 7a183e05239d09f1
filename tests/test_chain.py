from hypothesis import given
from hypothesis import strategies as st

from overcon_cli import chain


def test_group_graphs_load(cat):
    for g in cat.structural_groups:
        G = chain.group_graph(g)
        assert G.number_of_nodes() == 5 and G.number_of_edges() == 5
        kinds = chain.joint_kinds(G)
        for b in g.blocks:
            assert {kinds[j - 1] for j in b.joints} == {b.kind}


kinds = st.lists(st.sampled_from("PSLT"), min_size=3, max_size=10)


@given(kinds, st.integers(0, 9), st.booleans())
def test_relabelling_gives_isomorphic_chain(ks, r, flip):
    n = len(ks)
    g = chain.loop_graph(ks, ee_link=1, junction="x")
    r %= n
    ks2 = ks[r:] + ks[:r]
    ee = (1 - r - 1) % n + 1
    if flip:  # reflection: joint j -> n + 1 - j, link i (j=i,i+1) -> n - i (mod n)
        ks2 = ks2[::-1]
        ee = (n - ee - 1) % n + 1
    assert chain.is_isomorphic(g, chain.loop_graph(ks2, ee_link=ee, junction="x"))


@given(kinds)
def test_json_round_trip(ks):
    g = chain.loop_graph(ks, ee_link=2, junction="equal-twist")
    g2 = chain.from_json(chain.to_json(g))
    assert chain.is_isomorphic(g, g2)
    assert chain.joint_kinds(g2) == list(ks)


def test_different_tags_not_isomorphic():
    assert not chain.is_isomorphic(chain.loop_graph("PPPSS", ee_link=1), chain.loop_graph("PPPSS", ee_link=4))
    assert not chain.is_isomorphic(chain.loop_graph("PPPSS"), chain.loop_graph("PPSSS"))
