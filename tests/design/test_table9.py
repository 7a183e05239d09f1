"""Table 9 as printed: every reading's witness meets its conditions (DH recomputed from the axes),
the literal reading is the print, and an independent oracle measures what ``verify`` reports."""

import json

import numpy as np
import pytest

from overcon_cli.cli import cli
from overcon_cli.design.table9 import READINGS, measure_reading
from overcon_cli.kinematics.certify import from_witness
from tests.support.dh_oracle import (
    axes,
    closures,
    dh_from_axes,
    draw_parameters,
    equations,
    printed_as_formula,
    screw_mobility,
)

SIZE = {"ex-9.1": (7, 2), "ex-9.2": (9, 4), "ex-9.3": (8, 3), "ex-9.4": (10, 5)}
CASES = [(ex, k) for ex, rs in READINGS.items() for k in range(len(rs))]


@pytest.fixture(scope="module")
def measured():
    return {
        (ex, k): measure_reading(READINGS[ex][k], *SIZE[ex], np.random.default_rng([0, k])) for ex, k in CASES
    }


def test_every_example_has_a_literal_reading_equal_to_its_print(cat):
    for ex in cat.example_manipulators:
        first = READINGS[ex.id][0]
        assert first.name == "as printed"
        norm = [printed_as_formula(c).replace(" ", "") for c in ex.conditions]
        assert [printed_as_formula(c).replace(" ", "") for c in first.conditions] == norm, ex.id
        assert SIZE[ex.id] == (sum(b.size for b in ex.blocks), ex.mobility)


@pytest.mark.parametrize(("ex", "k"), CASES)
def test_a_reading_witness_meets_every_condition_of_the_reading(measured, ex, k):
    """DH parameters recomputed from the witness axes satisfy each printed equation; a reading
    has no witness only when it does not assemble (9.2's, see the next test)."""
    res = measured[(ex, k)]
    if res.witness is None:
        assert res.assembled == 0, (ex, res.reading.name)
        return
    pts, dirs = from_witness(res.witness)
    params = dh_from_axes(pts, dirs)
    n = SIZE[ex][0]
    for f in equations([printed_as_formula(c) for c in res.reading.conditions], n):
        assert abs(f.residual(params)) < 1e-7, (ex, res.reading.name, f.text, f.residual(params))


def test_what_each_reading_measures(measured):
    """The figures of the issue, measured: 9.1 moves with 2 as printed; 9.2 does not assemble as
    printed (nor with offsets 0); 9.3 moves with 2 = n - 6, not 3; 9.4 has 4 screw DoF with axes
    8 and 9 on one line (an idle counter-rotation) and joints 7 and 10 locked, in both readings."""
    got = {
        key: (r.assembled > 0, r.instantaneous_mobility, r.idle_pairs, r.locked_joints, r.certified)
        for key, r in measured.items()
    }
    assert got[("ex-9.1", 0)] == (True, 2, (), (), True)
    assert got[("ex-9.2", 0)][:2] == got[("ex-9.2", 1)][:2] == (False, None)
    assert got[("ex-9.3", 0)] == (True, 2, (), (), False)
    assert got[("ex-9.4", 0)] == got[("ex-9.4", 1)] == (True, 4, ((8, 9),), (7, 10), False)


@pytest.mark.slow
@pytest.mark.parametrize(("ex", "k"), CASES)
def test_an_independent_oracle_measures_the_same(ex, k, measured):
    """tests/support/dh_oracle.py builds each reading on its own (finite-difference Gauss-Newton
    and LM, its own label parser) and measures the screw mobility, coaxial pairs and locked joints
    by its own SVD."""
    n, _ = SIZE[ex]
    conds = [printed_as_formula(c) for c in READINGS[ex][k].conditions]
    rng = np.random.default_rng(7)
    seen = []
    for _ in range(2):
        p = draw_parameters(conds, n, rng)
        assert p is not None
        for th in closures(p, n, rng, want=1, tries=12):
            seen.append(screw_mobility(*axes(p, n, th)))
    mine = measured[(ex, k)]
    if not mine.assembled:
        assert seen == []
        return
    assert seen and all(
        s == (mine.instantaneous_mobility, list(mine.idle_pairs), list(mine.locked_joints)) for s in seen
    )


@pytest.mark.slow
def test_verify_reports_the_readings_and_the_construction_apart(runner):
    res = runner.invoke(cli, ["--format", "json", "verify", "ex-9.2", "ex-9.3"])
    assert res.exit_code == 1, res.output
    by_id = {r["id"]: r for r in json.loads(res.stdout)}
    r2, r3 = by_id["ex-9.2"], by_id["ex-9.3"]
    assert r2["certified"] and r2["construction"]["relation"] == "sp-equal-height"
    assert any("d9" in c and "cos" in c for c in r2["construction"]["conditions"])  # the height relation
    assert [r["assembled"] for r in r2["readings"]] == [0, 0] and r2["readings"][0]["reading"] == "as printed"
    assert not r3["certified"] and r3["construction"] == {"relation": None, "conditions": []}
    assert r3["readings"][0]["instantaneous_mobility"] == 2 and "measures mobility" not in r3["reason"]


def test_show_lists_each_reading_as_a_row(runner):
    res = runner.invoke(cli, ["--format", "markdown", "show", "ex-9.4"])
    assert res.exit_code == 0, res.output
    assert "| as printed |" in res.stdout and "| a for alpha |" in res.stdout
    assert "idle 8 ≡ 9, locked joints 7, 10" in res.stdout and "The project's construction" in res.stdout
