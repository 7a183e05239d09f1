import dataclasses
import json
import math

import numpy as np
import pytest
import yaml
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from overcon_cli.cli import cli
from overcon_cli.data import params as params_io
from overcon_cli.design import rrrs_check
from overcon_cli.kinematics import families, rrrs
from overcon_cli.model.errors import DomainError, InputError
from tests import oracle_unitvec as unitvec

FAMILIES = [
    "bennett-spherical",
    "bennett-plano-spherical",
    "harrisberger-sphero-orthogonal",
    "waldron-spherical-bennett",
    "new-symmetric",
    "new-asymmetric",
]


def test_package_unit_vectors_match_the_oracle():
    """The package's one Eq. (10) evaluator against the independent oracle in tests/."""
    rng = np.random.default_rng(5)
    th, a35, a57 = rng.uniform(-3, 3, size=(3, 50))
    a24, a46 = 0.7, -1.2
    mine = rrrs.unit_vectors(th, a24, a35, a46, a57)
    ref = unitvec.rrrs_unit_vectors(th, a24, a35, a46, a57)
    for k in range(3, 8):
        assert np.allclose(np.stack(mine[k], axis=-1), ref[k], atol=1e-14)


def test_unit_vectors_match_eq10():
    a13, a24, a35, a46, a57 = 0.3, 0.7, -1.1, 0.4, 2.0
    e = unitvec.rrrs_unit_vectors(a13, a24, a35, a46, a57)
    C, S = math.cos, math.sin
    e5 = [
        C(a13) * C(a35) - C(a24) * S(a13) * S(a35),
        S(a13) * C(a35) + C(a24) * C(a13) * S(a35),
        S(a24) * S(a35),
    ]
    e6z = C(a24) * C(a46) - C(a35) * S(a24) * S(a46)
    assert np.allclose(e[5], e5) and np.isclose(e[6][2], e6z)
    for k in range(3, 8):  # unit, and perpendicular to the previous one
        assert np.isclose(np.linalg.norm(e[k]), 1) and abs(e[k] @ e[k - 1]) < 1e-12


def _settings(draw_angle, draw_len):
    return st.fixed_dictionaries(
        {
            "a24": draw_len,
            "a57": draw_len,
            "a68": draw_len,
            "a13": st.floats(-2, 2),
            "a35": st.floats(-1, 1),
            "alpha24": draw_angle,
            "alpha46": draw_angle,
            "phi": st.floats(0, 360),
            "h": st.floats(-0.5, 0.5),
            "R": st.floats(0.5, 3),
        }
    )


ANG = st.floats(15, 75) | st.floats(105, 165)
LEN = st.floats(0.3, 3)


@settings(max_examples=25, deadline=None)
@given(fam=st.sampled_from(FAMILIES), raw=_settings(ANG, LEN))
def test_every_family_moves_and_perturbed_does_not(cat, fam, raw):
    fixed = families.SYNTH[fam][1]
    over = {k: v for k, v in raw.items() if k not in fixed}
    if fam == "bennett-plano-spherical":  # a Grashof crank-rocker four-bar: a24 shortest
        over.update(a24=0.2, a46=1.2, a68=1.0, R=1.1)
    p = families.synthesize(fam, over)
    if fam == "bennett-spherical":  # assemblable: |S24 alpha + r4| <= a68 S46 for some |alpha| <= R
        r4 = math.cos(p.alpha24) * (p.zc - p.a13) - p.a57 * math.cos(p.alpha46)
        R = math.hypot(p.xc, p.yc)
        assume(abs(r4) - abs(math.sin(p.alpha24)) * R < p.a68 * abs(math.sin(p.alpha46)) - 1e-3)
    c = rrrs.solve(p, samples=720)
    assert c.mobile, (fam, p)
    assert c.max_residual < 1e-10
    assert fam in rrrs_check.member_of(cat, p)
    q = dataclasses.replace(p, zc=p.zc + 0.05 * p.scale, a46=p.a46 + 0.03 * p.scale)
    cq = rrrs.solve(q, samples=720)
    assert not cq.mobile


def test_generic_linkage_is_immobile(cat):
    p = rrrs.RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0, 1.0, 0.4, 0.7)
    c = rrrs.solve(p)
    assert not c.mobile and c.motion == [] and c.max_residual > 1e-6


def test_table2_rows_differ_from_derived(cat):
    p = families.synthesize("waldron-spherical-bennett", {"a13": 0.0})
    assert "waldron-spherical-bennett" in rrrs_check.printed_rows(cat, p)
    # the printed Waldron row omits r3 = 0: a linkage meeting only the printed row does not move
    q = dataclasses.replace(p, a68=p.a68 * 1.3, xc=p.xc * 1.3, yc=p.yc * 1.3)
    assert "waldron-spherical-bennett" in rrrs_check.printed_rows(cat, q)
    assert not rrrs.solve(q).mobile


@pytest.mark.parametrize("fam", FAMILIES)
def test_coefficients_vanish_for_families(fam):
    p = families.synthesize(fam)
    assert all(abs(v) < 1e-9 for v in rrrs.coefficients(p).values()), fam


def _assembled_at(theta0, rng):
    """A generic (rigid) linkage built to close at alpha13 = theta0: the S centre is put where
    forward kinematics (the oracle of Eq. 10) takes the chain at random hinge angles."""
    a13, a35, a57 = rng.uniform(-1, 1, 3)
    a24, a46, a68 = rng.uniform(0.3, 2, 3)
    al24, al46, al35, al57 = rng.uniform(-3, 3, 4)
    c = unitvec.closure_point((a13, a24, a35, a46, a57, a68), theta0, al24, al35, al46, al57)
    return rrrs.RRRSParams(a13, a24, a35, a46, a57, a68, al24, al46, *map(float, c))


def _eq24(p, theta):
    c = rrrs.coefficients(p)
    al = p.xc * np.sin(theta) - p.yc * np.cos(theta)
    be = p.xc * np.cos(theta) + p.yc * np.sin(theta)
    return c["A"] * al**2 + c["B"] * al + c["C"] * be + c["D"] * al * be + c["E"]


def test_eq24_vanishes_at_an_isolated_assembly():
    """Eq. (24) holds where the loop closes and not elsewhere: flipping the sign of B or C
    (as printed in the OCR copy) breaks it."""
    rng = np.random.default_rng(21)
    for _ in range(20):
        theta0 = rng.uniform(0, 2 * np.pi)
        p = _assembled_at(theta0, rng)
        scale = max(abs(v) for v in rrrs.coefficients(p).values())
        assert abs(_eq24(p, theta0)) < 1e-10 * scale
        assert abs(_eq24(p, theta0 + 0.3)) > 1e-6 * scale
        for key in ("B", "C"):
            flipped = dict(rrrs.coefficients(p))
            flipped[key] = -flipped[key]
            al = p.xc * np.sin(theta0) - p.yc * np.cos(theta0)
            be = p.xc * np.cos(theta0) + p.yc * np.sin(theta0)
            val = (
                flipped["A"] * al**2
                + flipped["B"] * al
                + flipped["C"] * be
                + flipped["D"] * al * be
                + flipped["E"]
            )
            if abs(rrrs.coefficients(p)[key]) > 1e-3 * scale:
                assert abs(val) > 1e-8 * scale


def test_limited_motion_four_bar(cat):
    p = families.synthesize("bennett-plano-spherical", {"a24": 0.9, "a46": 1.0, "a68": 0.7, "R": 1.2})
    c = rrrs.solve(p)
    assert c.mobile and not c.full_rotation and len(c.branches) == 2
    assert all(0 < b - a < 360 for a, b in c.motion)


def _write(tmp_path, name, data):
    f = tmp_path / name
    f.write_text(data if isinstance(data, str) else yaml.safe_dump(data))
    return str(f)


def test_deg_and_rad_agree(cat, tmp_path):
    p = families.synthesize("new-asymmetric")
    deg = _write(tmp_path, "d.yaml", p.to_mapping("deg"))
    rad = _write(tmp_path, "r.yaml", p.to_mapping("rad"))
    assert params_io.load_params(deg) == dataclasses.replace(params_io.load_params(rad))


BAD = [
    ("unknown.yaml", "a13: 0\naplha24: 3\n", "aplha24", "did you mean 'alpha24'"),
    ("nonnum.yaml", None, "a24", "must be a number"),
    ("nan.yaml", None, "a46", "non-finite number"),
    ("neg.yaml", None, "a68", ">= 0"),
    ("unit.yaml", None, "angles", "unknown unit"),
    ("empty.yaml", "", None, "empty"),
    ("list.yaml", "- 1\n- 2\n", None, "expected a mapping"),
    ("syntax.yaml", "a13: [1\n", "a13[1]", "YAML syntax error"),
]


def _bad_file(tmp_path, cat, name, text):
    if text is not None:
        return _write(tmp_path, name, text)
    d = families.synthesize("new-symmetric").to_mapping()
    d.update(
        {
            "nonnum.yaml": {"a24": "one"},
            "nan.yaml": {"a46": float("nan")},
            "neg.yaml": {"a68": -1.0},
            "unit.yaml": {"angles": "grad"},
        }[name]
    )
    return _write(tmp_path, name, d)


@pytest.mark.parametrize("name,text,key,reason", BAD)
def test_bad_inputs(cat, tmp_path, runner, name, text, key, reason):
    path = _bad_file(tmp_path, cat, name, text)
    with pytest.raises(InputError) as exc:
        params_io.load_params(path)
    assert exc.value.key == key and reason in str(exc.value) and path in str(exc.value)
    good = _write(tmp_path, "good.yaml", families.synthesize("new-symmetric").to_mapping())
    res = runner.invoke(cli, ["check-rrrs", path, good, "--format", "json"])
    assert res.exit_code == 2
    assert len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr
    out = json.loads(res.stdout)
    assert [r["file"] for r in out] == [path, good]
    assert out[0]["error"] and out[1]["mobile"] is True and out[1]["error"] is None


def test_cli_exit_codes_and_json(cat, tmp_path, runner):
    good = _write(tmp_path, "g.yaml", families.synthesize("new-asymmetric").to_mapping())
    bad = _write(
        tmp_path,
        "b.yaml",
        rrrs.RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0, 1.0, 0.4, 0.7).to_mapping(),
    )
    res = runner.invoke(cli, ["check-rrrs", good, "--format", "json"])
    out = json.loads(res.stdout)
    assert res.exit_code == 0 and isinstance(out, list) and len(out) == 1
    d = out[0]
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
    good = _write(tmp_path, "g.yaml", families.synthesize("new-asymmetric").to_mapping())
    res = runner.invoke(cli, ["check-rrrs", good, "--plot", str(tmp_path / "p.png")])
    assert res.exit_code == 2 and "pip install 'overcon[plot]'" in res.stderr


@pytest.mark.parametrize("fam", FAMILIES)
def test_synth_check_round_trip(runner, tmp_path, fam):
    out = tmp_path / f"{fam}.yaml"
    res = runner.invoke(cli, ["synth-rrrs", fam, "-o", str(out)])
    assert res.exit_code == 0
    res = runner.invoke(cli, ["check-rrrs", str(out), "--format", "json"])
    d = json.loads(res.stdout)[0]
    assert res.exit_code == 0 and fam in d["families"]


def test_synth_refuses(runner, cat):
    res = runner.invoke(cli, ["synth-rrrs", "new-asymmetric", "--set", "alpha24=0"])
    assert res.exit_code == 2 and "singular" in res.stderr
    res = runner.invoke(cli, ["synth-rrrs", "new-asymmetric", "--set", "a46=2"])
    assert res.exit_code == 2 and "determined by the conditions" in res.stderr
    res = runner.invoke(cli, ["synth-rrrs", "nope"])
    assert res.exit_code == 2 and "not a RRRS family of the catalog" in res.stderr
    with pytest.raises(DomainError):
        families.synthesize("new-asymmetric", {"alpha24": 90})


def test_family_membership_tolerance(cat):
    """A member stays a member at rounding-level noise and drops out when perturbed by 1e-4."""
    p = families.synthesize("new-asymmetric")
    assert "new-asymmetric" in rrrs_check.member_of(cat, p)
    tiny = dataclasses.replace(p, a46=p.a46 * (1 + 1e-12))
    assert "new-asymmetric" in rrrs_check.member_of(cat, tiny)
    off = dataclasses.replace(p, a46=p.a46 * (1 + 1e-4))
    assert "new-asymmetric" not in rrrs_check.member_of(cat, off)
