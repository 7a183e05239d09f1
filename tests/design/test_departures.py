"""The departures from the print that the tool states (design/departures.py, docs), measured
with the independent DH oracle of tests/support/dh_oracle.py."""

import numpy as np
import pytest

from overcon_cli.cli import cli
from overcon_cli.design.enumeration import enumerate_bondings
from overcon_cli.kinematics import bennett as bn
from overcon_cli.kinematics.certify import certify, from_witness
from overcon_cli.kinematics.se3 import random_rigid, unit
from overcon_cli.model.conditions import loop_conditions
from overcon_cli.model.loop import Loop
from tests.support.dh_oracle import axes, closures, draw_parameters, screw_mobility

BENNETT_S = Loop.of(("L", 3), ("S", 4), junction="s-point-on-bennett-axis4")
DOUBLE = Loop.of(("L", 3), ("L", 4), junction="double-bennett-shared-axis")


def _mobilities(conds, n, seed, draws=3, want=3):
    """Screw mobilities of the closures of random parameter sets meeting ``conds`` (oracle)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(draws):
        p = draw_parameters(conds, n, rng)
        assert p is not None
        out += [screw_mobility(*axes(p, n, th))[0] for th in closures(p, n, rng, want=want, tries=15)]
    return out


@pytest.mark.slow
def test_group_12_printed_a34_gives_n_minus_6_and_a12_in_its_place_gives_n_minus_5():
    conds = loop_conditions(BENNETT_S, "dh")
    (k,) = [i for i, c in enumerate(conds) if c.startswith("a34 = sqrt(a12^2")]
    printed = [*conds[:k], conds[k].replace("sqrt(a12^2", "sqrt(a23^2"), *conds[k + 1 :]]
    assert set(_mobilities(conds, 7, seed=1)) == {2}
    assert set(_mobilities(printed, 7, seed=1)) <= {1}  # n - 6, or no closure at all


def test_the_double_bennett_conditions_have_a_second_mode_of_mobility_1():
    """Closures of the stated group-13 conditions: some move with 2 (two Bennett linkages sharing
    an axis), others with 1."""
    got = _mobilities(loop_conditions(DOUBLE, "dh"), 7, seed=2, draws=4, want=6)
    assert 1 in got and 2 in got and set(got) <= {1, 2}, got


def test_the_double_bennett_witness_is_on_the_mobility_2_mode(catalogue):
    """The witness is two Bennett linkages sharing an axis (turned and slid along it at random, a
    wider family than the listed conditions, which fix both): screw mobility 2 by the oracle."""
    found = 0
    for b in catalogue.listed():
        if b.relation is None or b.relation.id != "double-bennett-shared-axis":
            continue
        pts, dirs = from_witness(catalogue.certifications[b.id].witness)
        assert screw_mobility(pts, dirs) == (2, [], []), b.id
        assert catalogue.certifications[b.id].certified
        found += 1
    assert found == 3


@pytest.mark.parametrize("other", ["S", "P"])
def test_linear_angular_M5_is_empty_by_the_block_rule_not_the_kinematics(cat, other):
    """L3 + S7 and L3 + P7 (n = 10) move with mobility 5 = n - 5; only the rule's 6-joint cap on a
    block keeps them out of the listing."""
    rng = np.random.default_rng(3)
    pts, dirs = bn.bennett_axes(*bn.random_bennett(rng), base=random_rigid(rng))
    if other == "S":
        more = np.tile(pts[3] + rng.uniform(-1, 1) * dirs[3], (7, 1)), unit(rng.normal(size=(7, 3)))
    else:
        more = pts[3] + rng.uniform(-1, 1, (7, 3)), np.tile(dirs[3], (7, 1))
    c = certify(np.vstack([pts[:3], more[0]]), np.vstack([dirs[:3], more[1]]), 5, rng)
    assert c.certified and c.instantaneous_mobility == c.finite_mobility == 5, c.reason
    assert cat.rule.max_block == 6
    la5 = enumerate_bondings(cat, [5], ["linear-angular"]).bondings
    assert la5 and all(max(bl.size for bl in b.blocks) <= 6 for b in la5)


def test_show_states_the_departures_where_the_conditions_are(runner):
    out = runner.invoke(cli, ["--format", "markdown", "show", "sg7-M2-L3S4-e1-b"]).stdout
    assert "a12 in place of a23" in out and "n - 6" in out
    out = runner.invoke(cli, ["--format", "markdown", "show", "sg13-M2-L3L4-e1-bb"]).stdout
    assert "two assembly modes" in out and "M = 1" in out
