"""What the sweep map shows, checked independently.

* bennett-spherical is a spherical four-bar (hinges 1, 2, 3 and the line from their common point
  to the S centre): crank alpha24, coupler alpha46, follower atan2(a68, a57), ground
  atan2(R, h). Its input hinge turns fully exactly where the spherical Grashof-type condition
  holds: the arc from the crank tip to the ground end of the follower, which runs between
  |crank - ground| and min(crank + ground, 360 - crank - ground) over a turn, stays within
  the coupler-follower reach [|coupler - follower|, min(coupler + follower, 360 - coupler - follower)].
* new-asymmetric is a Bennett linkage with the S centre on its fourth axis: every member turns
  fully, whatever alpha46 and s (the brief's example map is one colour).
* the map's outcome at sampled grid points is the verdict ``check-rrrs`` gives the same linkage
  written to a file.
"""

import json
import math

import pytest

from overcon_cli.cli import cli
from overcon_cli.design.rrrs_check import synthesize
from overcon_cli.design.sweep import classify, make_spec, run_partition
from overcon_cli.output.formats import params_yaml

README_MAP = ["alpha24=0:180:61", "alpha46=0:180:61"]


def _spherical_full_turn(p, margin):
    """True / False by the spherical four-bar condition, None within ``margin`` (rad) of its boundary."""
    a, b = abs(p.alpha24), abs(p.alpha46)
    c, d = math.atan2(p.a68, p.a57), math.atan2(p.R, p.h)
    lo_need, hi_need = abs(a - d), min(a + d, 2 * math.pi - a - d)
    lo_have, hi_have = abs(b - c), min(b + c, 2 * math.pi - b - c)
    slack = min(lo_need - lo_have, hi_have - hi_need)
    if abs(slack) < margin:
        return None
    return slack > 0


@pytest.mark.slow
def test_bennett_spherical_turns_fully_where_its_spherical_four_bar_does(cat):
    spec = make_spec(cat, "bennett-spherical", ["alpha24=1:179:31", "alpha46=1:179:31"], samples=90)
    checked = {True: 0, False: 0}
    for r in run_partition(spec, 0, spec.size).records:
        if r["outcome"] == "no-member":
            continue
        p = synthesize(cat, "bennett-spherical", {k: r[k] for k in spec.keys}, check=False)
        want = _spherical_full_turn(p, margin=1e-3)
        if want is None:
            continue
        assert r["outcome"] == ("full-turn" if want else "limited"), r
        checked[want] += 1
    assert checked[True] > 50 and checked[False] > 50


def test_every_new_asymmetric_member_turns_fully(cat):
    spec = make_spec(cat, "new-asymmetric", ["alpha46=-175:175:15", "s=-3:3:7"], samples=60)
    counts = run_partition(spec, 0, spec.size).counts()
    assert counts["full-turn"] > 0
    assert counts["full-turn"] + counts["no-member"] == spec.size  # no-member: the folded alpha46 = alpha24


def test_the_map_at_sampled_points_is_what_check_rrrs_says(runner, tmp_path, cat):
    spec = make_spec(cat, "bennett-spherical", README_MAP, samples=360)
    picked = range(7, spec.size, 97)  # 39 points spread over the grid
    files, expected = [], []
    for i in picked:
        rec = classify(spec, i)
        if rec["outcome"] == "no-member":
            vals = {k: rec[k] for k in spec.keys}
            args = [f"{k}={v!r}" for k, v in vals.items()]
            r = runner.invoke(
                cli, ["synth-rrrs", "bennett-spherical", *(w for a in args for w in ("--set", a))]
            )
            assert r.exit_code == 2, r.output  # the family has no member there: synth-rrrs refuses too
            continue
        p = synthesize(cat, "bennett-spherical", {k: rec[k] for k in spec.keys}, check=False)
        path = tmp_path / f"p{i}.yaml"
        path.write_text(params_yaml(p), encoding="utf-8")
        files.append(str(path))
        expected.append(rec)
    res = runner.invoke(cli, ["check-rrrs", "--samples", "360", "--format", "json", *files])
    got = json.loads(res.stdout)
    outcome = {(True, True): "full-turn", (True, False): "limited"}
    seen = [outcome.get((g["mobile"], g["full_rotation"]), g["verdict"]) for g in got]
    assert seen == [e["outcome"] for e in expected]
    assert {"full-turn", "limited"} <= set(seen)
    assert [g["families"] for g in got] == [e["families"] for e in expected]


@pytest.mark.slow
def test_the_readme_map_has_the_counts_the_readme_gives(runner, tmp_path):
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    args = ["sweep", "bennett-spherical", *(w for v in README_MAP for w in ("--vary", v))]
    assert "overcon " + " ".join(args) in readme
    r = runner.invoke(cli, [*args, "-o", str(tmp_path / "d"), "--workers", "0", "--format", "json"])
    assert r.exit_code == 0, r.output
    counts = json.loads(r.stdout)["counts"]
    for outcome, n in counts.items():
        if n:
            assert f"{n} {outcome}" in readme, (outcome, n)
