import itertools
from collections import Counter

import pytest

from overcon_cli.design.enumeration import (
    NO_RELATION,
    REJECT_DUPLICATE,
    _candidates,
    _splits,
    enumerate_bondings,
)
from overcon_cli.model import chain
from overcon_cli.model.loop import Loop
from overcon_cli.model.notation import loop_relabelings, parse_conditions, relabel_conditions


@pytest.fixture(scope="module")
def angular(cat):
    return enumerate_bondings(cat, classes=["angular"])


def test_angular_candidates_by_rule(cat, angular):
    """The rule's angular candidates: 3, 5, 8, 7 per group at M = 2..5 (Table 7 has them too)."""
    per = Counter((b.mobility, b.group.column) for b in angular.bondings)
    assert {m: {per[(m, c)] for c in "abcd"} for m in (2, 3, 4, 5)} == {2: {3}, 3: {5}, 4: {8}, 5: {7}}
    assert all(b.relation is not None for b in angular.bondings)


def _bucket(loop):
    """A cheap invariant: isomorphic loops share it (so only same-bucket pairs need networkx)."""
    return (loop.n, tuple(sorted(Counter(loop.kinds).items())), loop.junction)


def test_no_two_bondings_isomorphic(cat):
    """networkx, independent of the canonical form used for dedupe, finds no two alike."""
    res = enumerate_bondings(cat)
    buckets = {}
    for b in res.bondings:
        buckets.setdefault(_bucket(b.loop), []).append(b)
    for group in buckets.values():
        for b1, b2 in itertools.combinations(group, 2):
            assert not chain.is_isomorphic(chain.loop_graph(b1.loop), chain.loop_graph(b2.loop)), (
                b1.id,
                b2.id,
            )


@pytest.mark.slow
def test_every_dropped_candidate_is_isomorphic_to_a_kept_one(cat):
    """The duplicates the rule drops are real: checked with networkx, not canonical forms."""
    res = enumerate_bondings(cat)
    kept = {}
    for b in res.bondings:
        kept.setdefault(_bucket(b.loop), []).append(chain.loop_graph(b.loop))
    admitted = 0
    for g in cat.structural_groups:
        for m in cat.mobilities():
            for a, b, ok in _splits(g, m, cat.rule.min_block, cat.rule.max_block):
                for k in range(1, a if ok else 1):
                    bare = Loop.of((g.three_block.kind, a), (g.two_block.kind, b), ee_link=k)
                    for loop in _candidates(g, bare):
                        same = kept.get(_bucket(loop), [])
                        assert sum(chain.is_isomorphic(chain.loop_graph(loop), h) for h in same) == 1
                        admitted += 1
    assert admitted - res.total == res.rejected[REJECT_DUPLICATE]


def test_every_bonding_obeys_the_rule(cat):
    for b in enumerate_bondings(cat).bondings:
        sizes = [bl.size for bl in b.blocks]
        assert sum(sizes) == b.mobility + 5 and all(3 <= s <= 6 for s in sizes)
        assert set(b.ee_link) <= set(b.blocks[0].joints)


def test_groups_with_the_same_blocks_and_relation_coincide(cat):
    """Groups 7, 12 and 14 (L3 + S, ee in the L block) give the same bondings; so do 8 and 11."""
    res = enumerate_bondings(cat, classes=["linear-angular"])
    by_groups = Counter(tuple(g.number for g in b.groups) for b in res.bondings if b.relation is not None)
    assert by_groups[(7, 12, 14)] > 0 and by_groups[(8, 11)] > 0
    assert not any(b.group.number in (11, 12, 14) for b in res.bondings if b.relation is not None)


def test_candidates_no_relation_covers(cat):
    res = enumerate_bondings(cat, classes=["linear-angular"])
    bare = [b for b in res.bondings if b.relation is None]
    assert bare and all(b.loop.junction == NO_RELATION for b in bare)
    assert all(any(bl.kind in "LT" and bl.size != 3 for bl in b.blocks) or b.group.number == 13 for b in bare)


def _matches(example, bondings):
    n = sum(b.size for b in example.blocks)
    target = parse_conditions(example.conditions)
    for b in bondings:
        if b.group.id != example.group or b.mobility != example.mobility:
            continue
        mine = parse_conditions(b.conditions("ascii", "paper"))
        if any(relabel_conditions(mine, m) == target for m in loop_relabelings(n)):
            return b
    return None


@pytest.mark.parametrize("eid", ["ex-9.1", "ex-9.2"])
def test_table9_examples_appear(cat, angular, eid):
    assert _matches(cat.example(eid), angular.bondings) is not None


def test_example_check_can_fail(cat, angular):
    ex = cat.example("ex-9.1")
    wrong = type(ex)(
        **{**ex.__dict__, "conditions": ("alpha12 = alpha23 = 0", "alpha45 = alpha56 = alpha67 = 0")}
    )
    assert _matches(wrong, angular.bondings) is None


def test_bonding_record_schema(angular):
    rec = angular.bondings[0].to_record()
    assert {
        "id",
        "column",
        "group",
        "groups",
        "ee_chain",
        "mobility",
        "blocks",
        "ee_link",
        "relation",
        "notation",
        "conditions",
        "conditions_paper",
    } <= set(rec)
    assert rec["conditions"] != rec["conditions_paper"] or rec["relation"] == "pp-equal-twist"
