"""The RRRS results as a library user meets them: keyword-built, short reprs, one serializer,
typed verdicts, angle units named, errors that name parameters."""

from __future__ import annotations

import json
import math
import pickle
from dataclasses import FrozenInstanceError, replace
from typing import get_args

import numpy as np
import pytest

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design.rrrs_batch import CheckSettings, Tally, Task, check_batch, check_one
from overcon_cli.design.rrrs_families import synthesize
from overcon_cli.kinematics.rrrs import VERDICTS, Closure, RRRSParams, Verdict, solve
from overcon_cli.kinematics.rrrs.families import SynthesisError

CAT = load_catalog()
RIGID = RRRSParams(0.3, 1.0, 0.0, 1.41, 0.6, 1.16, 40, 65, 1.42, 0.82, 0.77, "x" * 200, unit="deg")


@pytest.mark.parametrize("samples", [360, 100_000])
def test_reprs_are_short_whatever_the_samples(samples):
    long_name = replace(synthesize(CAT, "bennett-spherical"), name="n" * 200)
    for p in (long_name, RIGID):
        c = solve(p, samples=samples)
        assert len(repr(c)) < 300, repr(c)
        assert all(len(repr(b)) < 300 for b in c.branches)


def test_closure_is_frozen_and_built_with_keywords():
    c = solve(RIGID, samples=360)
    with pytest.raises(FrozenInstanceError):
        c.verdict = "mobile"  # type: ignore[misc]
    with pytest.raises(TypeError):
        Closure(c.params, c.alpha13)  # type: ignore[misc]


def test_to_record_is_plain_json_and_the_only_serializer():
    c = solve(synthesize(CAT, "bennett-spherical"), samples=360)
    rec = c.to_record()
    assert json.loads(json.dumps(rec)) == rec
    assert rec["verdict"] == "mobile" and len(rec["branches"]) == 2
    assert not hasattr(c, "to_dict")


def test_verdicts_are_the_literal_type():
    assert VERDICTS == get_args(Verdict) == ("mobile", "idle", "rigid", "unassemblable")
    assert solve(RIGID, samples=360).verdict in VERDICTS


def test_params_take_twists_in_the_unit_named():
    deg = RRRSParams(0, 1, 0, 1, 0, 1, 40, 65, 1, 0, 0, unit="deg")
    rad = RRRSParams(0, 1, 0, 1, 0, 1, math.radians(40), math.radians(65), 1, 0, 0)
    assert deg == rad
    assert replace(deg, a24=2.0).alpha24 == deg.alpha24  # replace keeps the stored radians
    assert deg.to_mapping(unit="deg")["alpha24"] == pytest.approx(40.0)
    with pytest.raises(ValueError, match="unit must be 'deg' or 'rad'"):
        RRRSParams(0, 1, 0, 1, 0, 1, 40, 65, 1, 0, 0, unit="grad")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"^a24: must be a number"):
        RRRSParams(0, "1", 0, 1, 0, 1, 40, 65, 1, 0, 0)  # type: ignore[arg-type]


def test_synthesize_takes_its_angles_in_the_unit_named():
    a = synthesize(CAT, "new-asymmetric", {"alpha46": 70.0})
    b = synthesize(CAT, "new-asymmetric", {"alpha46": math.radians(70.0)}, unit="rad")
    assert a == b


def test_synthesis_errors_name_the_key_not_a_flag():
    with pytest.raises(SynthesisError) as exc:
        synthesize(CAT, "new-symmetric", {"h": 0.2})
    assert str(exc.value).startswith("h: not a key of family new-symmetric")
    assert exc.value.key == "h" and "--set" not in str(exc.value)


def test_check_one_is_picklable_and_isolates_its_input(tmp_path):
    settings = CheckSettings.of(CAT, samples=360)
    good = tmp_path / "good.yaml"
    good.write_text(
        "\n".join(f"{k}: {v!r}" for k, v in synthesize(CAT, "waldron-spherical-bennett").to_mapping().items())
    )
    bad = tmp_path / "bad.yaml"
    bad.write_text("a13: [")
    again = pickle.loads(pickle.dumps((check_one, settings, Task(str(good)))))
    assert again[0](again[2], again[1]).mobile
    results = list(check_batch([str(bad), str(good), str(tmp_path / "none.yaml"), "-"], settings))
    assert [r.file for r in results] == [str(bad), str(good), str(tmp_path / "none.yaml"), "-"]
    assert [bool(r.error) for r in results] == [True, False, True, True]
    tally = Tally()
    for r in results:
        tally.add(r)
    assert tally.code() == 2


def test_check_batch_runs_through_any_mapper_in_input_order(tmp_path):
    files = []
    for i, fid in enumerate(("new-asymmetric", "bennett-spherical")):
        f = tmp_path / f"{i}.yaml"
        f.write_text("\n".join(f"{k}: {v!r}" for k, v in synthesize(CAT, fid).to_mapping().items()))
        files.append(str(f))
    seen = []

    def mapper(fn, tasks):
        for t in tasks:
            seen.append(t.source)
            yield fn(t)

    settings = CheckSettings.of(CAT, samples=360)
    results = list(check_batch(files, settings, mapper=mapper))
    assert seen == files and [r.families for r in results] == [("new-asymmetric",), ("bennett-spherical",)]
    assert np.all([r.mobile for r in results])
