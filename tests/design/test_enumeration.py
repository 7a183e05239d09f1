import itertools
import json

import pytest

from overcon_cli.cli import cli
from overcon_cli.design.compare import compare_with_paper
from overcon_cli.design.enumeration import enumerate_bondings
from overcon_cli.model import chain
from overcon_cli.model.notation import loop_relabelings, parse_conditions, relabel_conditions


@pytest.fixture(scope="module")
def angular(cat):
    return enumerate_bondings(cat, classes=["angular"])


def test_reproduces_table7(cat, angular):
    published = {r.mobility: r.count for r in cat.published_counts if r.mobility}
    for m, row in angular.counts.items():
        assert row["total"] == published[m]
    per_col = {m: {row[c] for c in "abcd"} for m, row in angular.counts.items()}
    assert per_col == {2: {3}, 3: {5}, 4: {8}, 5: {7}}
    assert angular.total == 92
    assert all(c.agrees for c in compare_with_paper(cat, angular))


def test_no_two_bondings_isomorphic(cat):
    """networkx, independent of the canonical form used for dedupe, finds no two alike."""
    res = enumerate_bondings(cat)
    graphs = {b.id: b.loop.graph() for b in res.bondings}
    for b1, b2 in itertools.combinations(res.bondings, 2):
        if b1.n == b2.n and b1.table == b2.table:
            assert not chain.is_isomorphic(graphs[b1.id], graphs[b2.id]), (b1.id, b2.id)


def test_every_dropped_candidate_is_isomorphic_to_a_kept_one(cat):
    """The rule's duplicates are real: count them with networkx instead of canonical forms."""
    from overcon_cli.design.enumeration import REJECT_DUPLICATE, _bonding, _splits

    res = enumerate_bondings(cat, classes=["angular"])
    kept = [b.loop.graph() for b in res.bondings]
    dups = 0
    for g in cat.structural_groups:
        if g.cls != "angular":
            continue
        for m in cat.mobilities():
            for a, b, ok in _splits(g, m, cat.rule.min_block, cat.rule.max_block):
                for k in range(1, a):
                    if ok:
                        hits = sum(
                            chain.is_isomorphic(
                                _bonding(cat, g, m, cat.chain_for(m), a, b, k).loop.graph(), h
                            )
                            for h in kept
                        )
                        assert hits == 1
                        dups += 1
    assert dups - res.total == res.rejected[REJECT_DUPLICATE]


def test_every_bonding_obeys_the_rule(angular):
    for b in angular.bondings:
        sizes = [bl.size for bl in b.blocks]
        assert sum(sizes) == b.mobility + 5 and all(3 <= s <= 6 for s in sizes)
        assert set(b.ee_link) <= set(b.blocks[0].joints)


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


def test_linear_angular_counts_snapshot(cat):
    """Snapshot (no published table exists): the figures the rule gave when they were checked by
    hand against the block sizes; a change of the rule must update them deliberately."""
    res = enumerate_bondings(cat, classes=["linear-angular"])
    assert {m: row["total"] for m, row in res.counts.items()} == {2: 30, 3: 50, 4: 80, 5: 70}


def test_cli_json(runner):
    res = runner.invoke(
        cli, ["enumerate", "--mobility", "all", "--conditions", "angular", "--format", "json"]
    )
    assert res.exit_code == 0
    d = json.loads(res.stdout)
    assert d["total"] == 92 and {k: v["total"] for k, v in d["counts"].items()} == {
        "2": 12,
        "3": 20,
        "4": 32,
        "5": 28,
    }
    b = d["bondings"][0]
    assert {
        "id",
        "column",
        "group",
        "ee_chain",
        "mobility",
        "blocks",
        "ee_link",
        "notation",
        "conditions",
    } <= set(b)
    assert len({x["id"] for x in d["bondings"]}) == 92


def test_cli_table_and_csv(runner):
    res = runner.invoke(cli, ["enumerate", "--mobility", "3"])
    assert res.exit_code == 0 and res.stdout.count("sg") >= 20 and "Table 7" in res.stdout
    res = runner.invoke(cli, ["enumerate", "--mobility", "2", "--format", "csv"])
    assert res.exit_code == 0 and res.stdout.splitlines()[0].startswith("id,group,bonding")


def test_compare_paper_exit_codes(runner, catalog_copy):
    assert runner.invoke(cli, ["enumerate", "--compare-paper"]).exit_code == 0
    p = catalog_copy / "published_counts.yaml"
    p.write_text(p.read_text().replace("mobility: 3, count: 20", "mobility: 3, count: 21"))
    res = runner.invoke(cli, ["--catalog", str(catalog_copy), "enumerate", "--compare-paper"])
    assert res.exit_code == 1 and "computed 20, published 21" in res.stdout


def test_ground_choices(runner):
    res = runner.invoke(cli, ["enumerate", "--mobility", "2", "--ground", "--format", "json"])
    d = json.loads(res.stdout)
    b = d["bondings"][0]
    grounds = b["ground_choices"]
    assert grounds and all(len(g["legs"]) == 2 for g in grounds)
    n = b["joints"]
    for g in grounds:
        assert sorted(g["legs"][0] + g["legs"][1]) == list(range(1, n + 1))
        # a leg of more than lambda = 5 joints always has dependent screws
        for leg, red in zip(g["legs"], g["leg_redundant"], strict=False):
            if len(leg) > 5:
                assert red is True
