import networkx as nx
import pytest
from hypothesis import given
from hypothesis import strategies as st

from overcon_cli.model import chain
from overcon_cli.model.loop import Block, Loop
from overcon_cli.output.graphs import from_json, to_json


def test_group_graphs_have_the_group_blocks(cat):
    for g in cat.structural_groups:
        G = chain.loop_graph(Loop(g.blocks))
        assert G.number_of_nodes() == 5 and G.number_of_edges() == 5
        kinds = chain.joint_kinds(G)
        for b in g.blocks:
            assert {kinds[j - 1] for j in b.joints} == {b.kind}


def _loop(kinds, ee, junction="x"):
    """A loop from a kind string, a new block wherever the kind changes (cyclically)."""
    runs, start = [], 0
    for i in range(1, len(kinds) + 1):
        if i == len(kinds) or kinds[i] != kinds[start]:
            runs.append((kinds[start], i - start))
            start = i
    if len(runs) > 1 and runs[0][0] == runs[-1][0]:  # wrap-around run: rotate so it is whole
        k = runs[-1][1]
        return _loop(kinds[-k:] + kinds[:-k], (ee + k - 1) % len(kinds) + 1, junction)
    return Loop.of(*runs, ee_link=ee, junction=junction)


kinds_st = st.text(alphabet="PSLT", min_size=3, max_size=10)


@given(kinds_st, st.integers(0, 9), st.booleans(), st.integers(1, 10))
def test_relabelling_keeps_canonical_form_and_isomorphism(ks, r, flip, ee):
    n = len(ks)
    ee = (ee - 1) % n + 1
    a = _loop(ks, ee)
    r %= n
    ks2 = ks[r:] + ks[:r]
    ee2 = (ee - r - 1) % n + 1
    if flip:  # reflection: joint j -> n + 1 - j; link i (joints i, i+1) -> link n - i
        ks2 = ks2[::-1]
        ee2 = (n - ee2 - 1) % n + 1
    b = _loop(ks2, ee2)
    assert chain.is_isomorphic(chain.loop_graph(a), chain.loop_graph(b))
    assert a.canonical_form() == b.canonical_form()


@given(kinds_st, st.integers(1, 10), kinds_st, st.integers(1, 10))
def test_canonical_form_agrees_with_networkx(k1, e1, k2, e2):
    """The exact identity (canonical form) and networkx's isomorphism decide alike."""
    a = _loop(k1, (e1 - 1) % len(k1) + 1)
    b = _loop(k2, (e2 - 1) % len(k2) + 1)
    if a.n == b.n:
        assert (a.canonical_form() == b.canonical_form()) == chain.is_isomorphic(
            chain.loop_graph(a), chain.loop_graph(b)
        )


@pytest.mark.slow
@given(kinds_st, st.integers(1, 10))
def test_json_round_trip(ks, ee):
    lp = _loop(ks, (ee - 1) % len(ks) + 1, "equal-twist")
    g = chain.loop_graph(lp)
    g2 = from_json(to_json(g))
    assert chain.is_isomorphic(g, g2)
    assert chain.graph_loop(g2).canonical_form() == lp.canonical_form()


def test_different_tags_not_isomorphic():
    a = chain.loop_graph(Loop.of(("P", 3), ("S", 2), ee_link=1))
    assert not chain.is_isomorphic(a, chain.loop_graph(Loop.of(("P", 3), ("S", 2), ee_link=4)))
    assert not chain.is_isomorphic(
        chain.loop_graph(Loop.of(("P", 3), ("S", 2))), chain.loop_graph(Loop.of(("P", 2), ("S", 3)))
    )


def test_same_kind_blocks_are_told_apart_by_the_junction():
    """P3-P4 and one P7 block have the same joint kinds; the junction links tell them apart."""
    two = Loop.of(("P", 3), ("P", 4), junction="equal-twist")
    one = Loop((Block("P", tuple(range(1, 8))),))
    assert two.canonical_form() != one.canonical_form()
    assert not nx.is_isomorphic(chain.loop_graph(two), chain.loop_graph(one), node_match=lambda a, b: a == b)
