import dataclasses
import json
import math

import numpy as np
import pytest
import yaml
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from overcon_cli import families, rrrs, unitvec
from overcon_cli.cli import cli
from overcon_cli.errors import DomainError, InputError

FAMILIES = ["bennett-spherical", "bennett-plano-spherical", "harrisberger-sphero-orthogonal",
            "waldron-spherical-bennett", "new-symmetric", "new-asymmetric"]


def test_unit_vectors_match_eq10():
    a13, a24, a35, a46, a57 = 0.3, 0.7, -1.1, 0.4, 2.0
    e = unitvec.rrrs_unit_vectors(a13, a24, a35, a46, a57)
    C, S = math.cos, math.sin
    e5 = [C(a13) * C(a35) - C(a24) * S(a13) * S(a35), S(a13) * C(a35) + C(a24) * C(a13) * S(a35), S(a24) * S(a35)]
    e6z = C(a24) * C(a46) - C(a35) * S(a24) * S(a46)
    assert np.allclose(e[5], e5) and np.isclose(e[6][2], e6z)
    for k in range(3, 8):  # unit, and perpendicular to the previous one
        assert np.isclose(np.linalg.norm(e[k]), 1) and abs(e[k] @ e[k - 1]) < 1e-12


def _settings(draw_angle, draw_len):
    return st.fixed_dictionaries({
        "a24": draw_len, "a57": draw_len, "a68": draw_len, "a13": st.floats(-2, 2), "a35": st.floats(-1, 1),
        "alpha24": draw_angle, "alpha46": draw_angle, "phi": st.floats(0, 360), "h": st.floats(-0.5, 0.5),
        "R": st.floats(0.5, 3),
    })


ANG = st.floats(15, 75) | st.floats(105, 165)
LEN = st.floats(0.3, 3)


@settings(max_examples=25, deadline=None)
@given(fam=st.sampled_from(FAMILIES), raw=_settings(ANG, LEN))
def test_every_family_moves_and_perturbed_does_not(cat, fam, raw):
    f = cat.family(fam)
    fixed = families.SYNTH[fam][1]
    over = {k: v for k, v in raw.items() if k not in fixed}
    if fam == "bennett-plano-spherical":  # a Grashof crank-rocker four-bar: a24 shortest
        over.update(a24=0.2, a46=1.2, a68=1.0, R=1.1)
    p = families.synthesize(f, over)
    if fam == "bennett-spherical":  # assemblable: |S24 alpha + r4| <= a68 S46 for some |alpha| <= R
        r4 = math.cos(p.alpha24) * (p.zc - p.a13) - p.a57 * math.cos(p.alpha46)
        R = math.hypot(p.xc, p.yc)
        assume(abs(r4) - abs(math.sin(p.alpha24)) * R < p.a68 * abs(math.sin(p.alpha46)) - 1e-3)
    c = rrrs.solve(p, samples=720)
    assert c.mobile, (fam, p)
    assert c.max_residual < 1e-10
    assert fam in families.member_of(cat, p)
    q = dataclasses.replace(p, zc=p.zc + 0.05 * p.scale, a46=p.a46 + 0.03 * p.scale)
    cq = rrrs.solve(q, samples=720)
    assert not cq.mobile


def test_generic_linkage_is_immobile(cat):
    p = rrrs.RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0, 1.0, 0.4, 0.7)
    c = rrrs.solve(p)
    assert not c.mobile and c.motion == [] and c.max_residual > 1e-6


def test_table2_rows_differ_from_derived(cat):
    p = families.synthesize(cat.family("waldron-spherical-bennett"), {"a13": 0.0})
    assert "waldron-spherical-bennett" in families.printed_rows(cat, p)
    # the printed Waldron row omits r3 = 0: a linkage meeting only the printed row does not move
    q = dataclasses.replace(p, a68=p.a68 * 1.3, xc=p.xc * 1.3, yc=p.yc * 1.3)
    assert "waldron-spherical-bennett" in families.printed_rows(cat, q)
    assert not rrrs.solve(q).mobile


def test_coefficients_vanish_for_families(cat):
    for fam in FAMILIES:
        p = families.synthesize(cat.family(fam))
        if fam != "bennett-plano-spherical":
            assert all(abs(v) < 1e-9 for v in rrrs.coefficients(p).values()), fam


def test_limited_motion_four_bar(cat):
    p = families.synthesize(cat.family("bennett-plano-spherical"), {"a24": 0.9, "a46": 1.0, "a68": 0.7, "R": 1.2})
    c = rrrs.solve(p)
    assert c.mobile and not c.full_rotation and len(c.branches) == 2
    assert all(0 < b - a < 360 for a, b in c.motion)


def _write(tmp_path, name, data):
    f = tmp_path / name
    f.write_text(data if isinstance(data, str) else yaml.safe_dump(data))
    return str(f)


def test_deg_and_rad_agree(cat, tmp_path):
    p = families.synthesize(cat.family("new-asymmetric"))
    deg = _write(tmp_path, "d.yaml", p.to_mapping("deg"))
    rad = _write(tmp_path, "r.yaml", p.to_mapping("rad"))
    assert rrrs.load_params(deg) == dataclasses.replace(rrrs.load_params(rad))


BAD = [
    ("unknown.yaml", "a13: 0\naplha24: 3\n", "aplha24", "did you mean 'alpha24'"),
    ("nonnum.yaml", None, "a24", "must be a number"),
    ("nan.yaml", None, "a46", "must be finite"),
    ("neg.yaml", None, "a68", ">= 0"),
    ("unit.yaml", None, "angles", "unknown unit"),
    ("empty.yaml", "", None, "empty"),
    ("list.yaml", "- 1\n- 2\n", None, "expected a mapping"),
    ("syntax.yaml", "a13: [1\n", None, "YAML syntax error"),
]


def _bad_file(tmp_path, cat, name, text):
    if text is not None:
        return _write(tmp_path, name, text)
    d = families.synthesize(cat.family("new-symmetric")).to_mapping()
    d.update({"nonnum.yaml": {"a24": "one"}, "nan.yaml": {"a46": float("nan")}, "neg.yaml": {"a68": -1.0},
              "unit.yaml": {"angles": "grad"}}[name])
    return _write(tmp_path, name, d)


@pytest.mark.parametrize("name,text,key,reason", BAD)
def test_bad_inputs(cat, tmp_path, runner, name, text, key, reason):
    path = _bad_file(tmp_path, cat, name, text)
    with pytest.raises(InputError) as exc:
        rrrs.load_params(path)
    assert exc.value.key == key and reason in str(exc.value) and path in str(exc.value)
    good = _write(tmp_path, "good.yaml", families.synthesize(cat.family("new-symmetric")).to_mapping())
    res = runner.invoke(cli, ["check-rrrs", path, good, "--format", "json"])
    assert res.exit_code == 2
    assert len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr
    out = json.loads(res.stdout)
    assert [r["file"] for r in out] == [path, good]
    assert out[0]["error"] and out[1]["mobile"] is True and out[1]["error"] is None


def test_cli_exit_codes_and_json(cat, tmp_path, runner):
    good = _write(tmp_path, "g.yaml", families.synthesize(cat.family("new-asymmetric")).to_mapping())
    bad = _write(tmp_path, "b.yaml", rrrs.RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0, 1.0, 0.4, 0.7).to_mapping())
    res = runner.invoke(cli, ["check-rrrs", good, "--format", "json"])
    d = json.loads(res.stdout)
    assert res.exit_code == 0 and isinstance(d, dict)
    assert d["mobile"] and d["mobility"] == 1 and d["full_rotation"] and d["families"] == ["new-asymmetric"]
    assert {"file", "name", "max_residual", "motion", "error"} <= set(d)
    res = runner.invoke(cli, ["check-rrrs", good, bad, "--format", "json"])
    assert res.exit_code == 1 and [r["mobile"] for r in json.loads(res.stdout)] == [True, False]
    res = runner.invoke(cli, ["check-rrrs", good, bad, "--table", str(tmp_path / "t.csv")])
    assert res.exit_code == 1 and "not mobile" in res.stdout
    assert (tmp_path / "t.csv").read_text().count("\n") == 1 + 3600 + 3600


def test_plot_without_matplotlib(cat, tmp_path, runner, monkeypatch):
    import builtins

    real = builtins.__import__

    def fake(name, *a, **k):
        if name.startswith("matplotlib"):
            raise ImportError(name)
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", fake)
    good = _write(tmp_path, "g.yaml", families.synthesize(cat.family("new-asymmetric")).to_mapping())
    res = runner.invoke(cli, ["check-rrrs", good, "--plot", str(tmp_path / "p.png")])
    assert res.exit_code == 2 and "pip install 'overcon[plot]'" in res.stderr


@pytest.mark.parametrize("fam", FAMILIES)
def test_synth_check_round_trip(runner, tmp_path, fam):
    out = tmp_path / f"{fam}.yaml"
    res = runner.invoke(cli, ["synth-rrrs", fam, "-o", str(out)])
    assert res.exit_code == 0
    res = runner.invoke(cli, ["check-rrrs", str(out), "--format", "json"])
    d = json.loads(res.stdout)
    assert res.exit_code == 0 and fam in d["families"]


def test_synth_refuses(runner, cat):
    res = runner.invoke(cli, ["synth-rrrs", "new-asymmetric", "--set", "alpha24=0"])
    assert res.exit_code == 2 and "singular" in res.stderr
    res = runner.invoke(cli, ["synth-rrrs", "new-asymmetric", "--set", "a46=2"])
    assert res.exit_code == 2 and "determined by the conditions" in res.stderr
    res = runner.invoke(cli, ["synth-rrrs", "nope"])
    assert res.exit_code == 2 and "unknown family" in res.stderr
    with pytest.raises(DomainError):
        families.synthesize(cat.family("new-asymmetric"), {"alpha24": 90})
