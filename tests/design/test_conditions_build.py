"""The printed DH conditions are sufficient: a loop built from them alone certifies.

For every certified bonding (its conditions do not depend on the end-effector link, so each
distinct set of conditions once) the DH parameters the conditions do not fix are drawn at random,
the joint angles solved for closure, and the loop certified with mobility n - 5.
"""

import numpy as np
import pytest

from overcon_cli.kinematics.certify import certify
from tests.support.dh_oracle import axes, closures, draw_parameters


def _condition_sets(catalogue):
    seen = {}
    for b in catalogue.listed():
        seen.setdefault(tuple(b.conditions("ascii", "dh")), b)
    return seen


def _builds_and_certifies(conds, b, seed, assemblies=3, draws=3, tries=40):
    rng = np.random.default_rng(seed)
    for _ in range(draws):
        p = draw_parameters(conds, b.n, rng)
        if p is None:
            continue
        for th in closures(p, b.n, rng, want=assemblies, tries=tries):
            if certify(*axes(p, b.n, th), b.mobility, rng).certified:
                return True
    return False


@pytest.mark.slow
def test_every_printed_condition_set_certifies(catalogue):
    sets = _condition_sets(catalogue)
    assert len(sets) > 40
    failed = [b.id for conds, b in sets.items() if not _builds_and_certifies(conds, b, seed=1)]
    assert failed == []


@pytest.mark.slow
@pytest.mark.parametrize("bid", ["sg1-M2-S3S4-e1", "sg3-M2-S4P3-e1"])
def test_the_paper_form_is_not_sufficient_as_dh(catalogue, bid):
    """Read literally as DH (equal offsets on an S block, no S-P height relation), it loses a DoF."""
    b = next(x for x in catalogue.listed() if x.id == bid)
    assert not _builds_and_certifies(
        b.conditions("ascii", "paper"), b, seed=2, assemblies=1, draws=2, tries=6
    )


@pytest.mark.slow
def test_a_junction_condition_is_needed(catalogue):
    """Drop the P-P junction twist: the loop no longer assembles with mobility n - 5."""
    b = next(x for x in catalogue.listed() if x.id == "sg4-M2-P3P4-e1")
    conds = b.conditions("ascii", "dh")[:-1]
    assert not _builds_and_certifies(conds, b, seed=3, assemblies=1, draws=2, tries=6)
