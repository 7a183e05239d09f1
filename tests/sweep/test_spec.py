"""The sweep's grid: what it accepts, what it refuses, and how points and partitions are named."""

import itertools

import pytest

from overcon_cli.design.sweep import (
    COLUMNS,
    MAX_POINTS,
    OUTCOMES,
    SweepSpecError,
    Vary,
    classify,
    make_spec,
    parse_vary,
    partitions,
    run_partition,
)


@pytest.mark.parametrize(
    ("text", "why"),
    [
        ("s", "not KEY=LO:HI:N"),
        ("s=0:1", "not KEY=LO:HI:N"),
        ("=0:1:3", "not KEY=LO:HI:N"),
        ("s=a:1:3", "must be numbers"),
        ("s=0:1:2.5", "must be numbers"),
        ("s=0:inf:3", "finite"),
        ("s=1:0:3", "reversed range"),
        ("s=1:1:3", "empty range"),
        ("s=0:1:0", "at least 2"),
        ("s=0:1:-4", "at least 2"),
        ("s=0:1:1", "at least 2"),
        (f"s=0:1:{MAX_POINTS + 1}", "more than"),
    ],
)
def test_a_malformed_range_is_refused_with_its_reason(text, why):
    with pytest.raises(SweepSpecError, match=why) as err:
        parse_vary(text)
    assert "\n" not in str(err.value)


def test_values_run_from_lo_to_hi_exactly_at_both_ends():
    v = parse_vary("alpha46=-180:180:25")
    vals = [v.value(j) for j in range(v.n)]
    assert vals[0] == -180.0 and vals[-1] == 180.0 and vals[12] == 0.0
    assert all(b > a for a, b in itertools.pairwise(vals))


@pytest.mark.parametrize(
    ("family", "varies", "sets", "why"),
    [
        ("no-such-family", ["s=0:1:3"], {}, "not an RRRS family"),
        ("new-asymmetric", ["zz=0:1:3"], {}, "not settable"),
        ("new-asymmetric", ["s=0:1:3"], {"zz": 1.0}, "not settable"),
        ("new-asymmetric", ["s=0:1:3", "s=0:2:3"], {}, "given twice"),
        ("new-asymmetric", ["s=0:1:3"], {"s": 0.5}, "given twice"),
        ("new-asymmetric", [], {}, "nothing to sweep"),
        ("new-asymmetric", ["alpha46=0:400:3"], {}, "out of range"),
        ("new-asymmetric", ["s=0:1:3"], {"a24": float("nan")}, "finite"),
        ("new-asymmetric", ["s=0:1:10000", "alpha46=1:90:10001"], {}, "more than"),
    ],
)
def test_a_sweep_that_cannot_run_is_refused_before_any_point(cat, family, varies, sets, why):
    with pytest.raises(SweepSpecError, match=why):
        make_spec(cat, family, varies, sets)


def test_points_are_row_major_with_the_first_key_outermost(cat):
    spec = make_spec(cat, "new-asymmetric", ["alpha46=10:30:3", "s=0:1:2"])
    assert [tuple(spec.values(i).values()) for i in range(spec.size)] == [
        (a, s) for a in (10.0, 20.0, 30.0) for s in (0.0, 1.0)
    ]
    assert list(spec.values(0)) == ["alpha46", "s"]


def test_partitions_cover_the_grid_once_without_holding_it(cat):
    spec = make_spec(cat, "new-asymmetric", ["alpha46=1:90:10000", "s=0:1:10000"], partition=1000)
    assert spec.size == 10**8
    parts = partitions(spec)
    assert next(parts) == (0, 1000)  # generated lazily: 10^5 ranges are never listed
    small = make_spec(cat, "new-asymmetric", ["s=0:1:7"], partition=3)
    assert list(partitions(small)) == [(0, 3), (3, 6), (6, 7)]


def test_the_digest_changes_with_everything_that_decides_the_records(cat):
    base = make_spec(cat, "new-asymmetric", ["s=0:1:5"])
    others = [
        make_spec(cat, "new-asymmetric", ["s=0:1:6"]),
        make_spec(cat, "new-asymmetric", ["s=0:2:5"]),
        make_spec(cat, "new-asymmetric", ["s=0:1:5"], {"a24": 2.0}),
        make_spec(cat, "new-asymmetric", ["s=0:1:5"], samples=720),
        make_spec(cat, "new-asymmetric", ["s=0:1:5"], partition=2),
        make_spec(cat, "waldron-spherical-bennett", ["a24=1:2:5"]),
    ]
    assert len({base.digest, *(o.digest for o in others)}) == 1 + len(others)
    assert make_spec(cat, "new-asymmetric", ["s=0:1:5"]).digest == base.digest


def test_a_point_without_a_member_is_recorded_with_the_reason(cat):
    spec = make_spec(cat, "bennett-spherical", ["alpha46=0:90:2"])
    rec = classify(spec, 0)
    assert rec["outcome"] == "no-member" and "sin(alpha46) = 0" in rec["reason"]
    assert rec["verdict"] is None and rec["motion"] == []


def test_records_have_the_columns_of_the_spec_and_a_known_outcome(cat):
    spec = make_spec(cat, "bennett-spherical", ["alpha46=-170:170:9", "h=-1.2:1.2:7"], samples=90)
    part = run_partition(spec, 0, spec.size)
    assert [r["index"] for r in part.records] == list(range(spec.size))
    for r in part.records:
        assert tuple(r) == spec.columns() == ("index", "alpha46", "h", *COLUMNS)
        assert r["outcome"] in OUTCOMES
        if r["outcome"] in ("full-turn", "limited"):
            assert r["verdict"] == "mobile" and r["motion"] and r["families"] == ["bennett-spherical"]
            assert r["full_rotation"] == (r["outcome"] == "full-turn")
            lo, hi = r["alpha35_range"]
            assert lo <= hi
    assert sum(part.counts().values()) == spec.size
    assert {"full-turn", "limited", "no-member"} <= {o for o, n in part.counts().items() if n}


def test_a_full_turn_moves_the_input_over_the_whole_circle(cat):
    spec = make_spec(cat, "new-asymmetric", ["s=0:2:3"], samples=90)
    for r in run_partition(spec, 0, 3).records:
        assert r["outcome"] == "full-turn" and r["motion"] == [[-180.0, 180.0]]


def test_vary_text_is_what_the_command_line_takes():
    v = Vary("s", 0.0, 1.5, 4)
    assert parse_vary(v.text()) == v


def test_a_mobile_point_records_a_closure_gap_of_zero_within_rounding(cat):
    spec = make_spec(cat, "new-asymmetric", ["s=0:2:3"], samples=60)
    recs = run_partition(spec, 0, 3).records
    from overcon_cli.kinematics.rrrs import Closure

    if "closure_gap" not in getattr(Closure, "__dataclass_fields__", {}):
        assert all(r["closure_gap"] is None for r in recs)  # the closure does not report it yet
        return
    assert all(0.0 <= r["closure_gap"] < 1e-9 for r in recs)
