"""MJCF export driven in MuJoCo: every motor in turn, the loop closed, the hinges where they belong.

The models are the ones ``overcon export ... --to mjcf`` writes (:func:`subject_mjcf`): the
certified witness geometry (seed 0) of every certified angular bonding (all 92), grounded at its
default ground choice, driven by its recommended M motors (:mod:`overcon_cli.design.actuation`),
one position actuator each. Each motor in turn is ramped 0 -> high -> low -> 0 over its control
range (1 rad each way, or short of an actuation singularity with the others held, where the
export shortens the range; those bondings are listed by ``benchmarks/bench_actuation.py``), the
other motors held at 0. Measured: the driven joint follows within 0.05 rad at every step, the
loop stays closed within 1e-4 of the model size (site pairs and equality rows, every 10 ms), the
motor reaches both ends of its range (no stall), and every hinge agrees within 0.01 rad, at the
end of each hold, with an independent product-of-exponentials continuation (``mockgeo.follow``)
with the same motors held. The 92 models are slow (marked) but the README's featured model, which
runs in the quick loop.

RRRS: a mobile linkage of the catalog's new-asymmetric family follows with hinge 2 turning as the
closed-form closure says; the rigid linkages RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0,
1.0, 0.4, 0.7) and examples/rigid.yaml, exported at one of their isolated assemblies, cannot
follow with the loop closed.

A few structural tests on mock geometry (``mockgeo``) check the model itself: qpos0 is the given
configuration for both closures, the actuators, options and masses, bad input.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml

mujoco = pytest.importorskip("mujoco")

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design.enumeration import enumerate_bondings
from overcon_cli.design.rrrs_check import synthesize
from overcon_cli.design.subjects import LoopSubject, RRRSSubject, resolve
from overcon_cli.kinematics.certify import from_witness
from overcon_cli.kinematics.rrrs import RRRSParams
from overcon_cli.kinematics.screws import screw_rank
from overcon_cli.output.mjcf import loop_to_mjcf, subject_mjcf
from tests.output.mockgeo import follow, ps_loop, ss_loop
from tests.output.simcheck import closure_violation, drive

TOL_CLOSED = 1e-4  # closure mismatch / model size
TOL_HOLD = 0.01  # rad (1 % of the 1 rad stroke) at the end of each hold
TOL_TRACK = 0.05  # rad (5 %) anywhere along the smooth ramps
TOL_HINGE = 0.01  # rad: every hinge against the independent continuation
CHECK_EVERY = 10  # closure measured every 10 ms of simulated time (and at the holds)
RAMP, HOLD = 2.0, 0.6  # s: cosine ramps slow enough near singular configurations, holds to settle

ANGULAR = [b.id for b in enumerate_bondings(load_catalog(), None, ["angular"]).bondings]
QUICK = ["sg2-M4-P4S5-e1", "sg1-M2-S3S4-e1", "sg3-M3-S4P4-e1", "sg4-M5-P6P4-e2"]
RIGID = RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0, 1.0, 0.4, 0.7, name="rigid")
ROOT = Path(__file__).resolve().parents[2]


def test_every_angular_bonding_is_driven_and_the_quick_ones_are_among_them() -> None:
    table7 = sum(r.count for r in load_catalog().published_counts if r.table == 7 and r.mobility)
    assert len(ANGULAR) == table7 and set(QUICK) <= set(ANGULAR)
    assert {i.split("-")[1] for i in QUICK} == {"M2", "M3", "M4", "M5"}


def _drive_every_motor(cat, ident: str) -> None:
    s = resolve(cat, ident)
    assert isinstance(s, LoopSubject) and s.certified and s.cls == "angular"
    g = s.default_ground()
    exp = subject_mjcf(s)
    assert exp.ground_link == g and exp.motors == s.motors(g) and len(exp.motors) == s.mobility
    pts, dirs = s.geometry()
    assert screw_rank(pts, dirs) == s.n - s.mobility
    for i, (m, (lo, hi)) in enumerate(zip(exp.motors, exp.ranges, strict=True)):
        for stop, end in zip(exp.stops[i], (lo, hi), strict=True):  # 1 rad, or short of a singularity
            assert abs(end) == 1.0 if not stop else "actuation singularity" in stop
        held = [j - 1 for j in exp.motors if j != m]
        ref, res = follow(pts, dirs, m - 1, held, np.array([hi, lo, 0.0]), step=0.025)
        assert res < 1e-8, f"motor {m}: the independent continuation does not get through {lo}..{hi}"
        r = drive(exp.xml, amplitude=hi, low=lo, motor=i, ramp=RAMP, hold=HOLD, check_every=CHECK_EVERY)
        assert r.max_violation <= TOL_CLOSED and r.max_efc_eq <= TOL_CLOSED, f"motor {m}: loop opens"
        assert r.max_track <= TOL_TRACK and r.hold_track <= TOL_HOLD, f"motor {m} does not follow"
        assert r.q_range[0] <= lo + TOL_TRACK and r.q_range[1] >= hi - TOL_TRACK, f"motor {m} stalls"
        for j, q in r.hinges_at_holds.items():
            np.testing.assert_allclose(q, ref[:, j - 1], atol=TOL_HINGE, err_msg=f"motor {m}, joint {j}")


@pytest.mark.parametrize(
    "ident", [QUICK[0], *(pytest.param(i, marks=pytest.mark.slow) for i in QUICK[1:])]
)  # the featured model in the quick loop, one of each other M with the slow tests
def test_a_representative_bonding_is_driven_by_each_motor_in_turn(cat, ident: str) -> None:
    _drive_every_motor(cat, ident)


@pytest.mark.slow
@pytest.mark.parametrize("ident", [i for i in ANGULAR if i not in QUICK])
def test_every_certified_angular_bonding_is_driven_by_each_motor_in_turn(cat, ident: str) -> None:
    _drive_every_motor(cat, ident)


def test_default_export_is_the_witness_at_qpos0(cat) -> None:
    s = resolve(cat, "sg2-M4-P4S5-e1")
    exp = subject_mjcf(s)
    assert exp.ground_link == s.default_ground() == 6 and exp.motors == s.motors(6)
    assert len(exp.motors) == 4 and exp.ranges == ((-1.0, 1.0),) * 4  # no stall within 1 rad
    assert "certified witness geometry (seed 0)" in exp.xml.split("-->")[0]
    m = mujoco.MjModel.from_xml_string(exp.xml)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    pts, dirs = from_witness(s.certification.witness)
    size = float(m.stat.extent)
    assert closure_violation(m, d) < 1e-12 * size
    for j in range(m.njnt):  # every hinge on its witness axis
        num = int(m.joint(j).name[1:])
        u = dirs[num - 1]
        assert min(np.linalg.norm(d.xaxis[j] - u), np.linalg.norm(d.xaxis[j] + u)) < 1e-12
        off = d.xanchor[j] - pts[num - 1]
        assert np.linalg.norm(off - np.dot(off, u) * u) < 1e-12 * size
    assert m.nu == 4 and m.nsensor == 4 and m.neq == 2 and m.njnt == s.n - 1
    driven = [m.joint(m.actuator_trnid[a, 0]).name for a in range(m.nu)]
    assert driven == [f"j{j}" for j in exp.motors]


def _rrrs(tmp_path, p: RRRSParams, cat) -> RRRSSubject:
    f = tmp_path / f"{p.name}.yaml"
    f.write_text(yaml.safe_dump(p.to_mapping()))
    s = resolve(cat, str(f))
    assert isinstance(s, RRRSSubject)
    return s


def _alpha35_change(s: RRRSSubject, d13: np.ndarray) -> np.ndarray:
    """Closed-form alpha35 - alpha35(start) at alpha13(start) + d13, from the subject's walk."""
    w = s.walk
    assert s.periodic and s.start == 0
    a13 = np.unwrap(w[:, 0])
    x = np.concatenate([a13 - 2 * np.pi, a13])
    y = np.unwrap(np.concatenate([w[:, 1], w[:, 1]]))
    k = len(w)
    return np.interp(x[k] + d13, x, y) - y[k]


def test_mobile_rrrs_follows(cat, tmp_path) -> None:
    s = _rrrs(tmp_path, synthesize(cat, "new-asymmetric"), cat)
    assert s.closure.verdict == "mobile" and s.residual() < 1e-12
    exp = subject_mjcf(s)
    r = drive(exp.xml, check_every=CHECK_EVERY, ramp=2.0, hold=0.5)
    assert r.max_violation <= TOL_CLOSED and r.max_efc_eq <= TOL_CLOSED
    assert r.hold_track <= TOL_HOLD and r.max_track <= TOL_TRACK
    assert r.q_range[0] < -0.98 and r.q_range[1] > 0.98
    # hinge 2 turns as the closed-form closure (Eqs. 19-22) says at alpha13 +- 1 rad
    np.testing.assert_allclose(r.hinges_at_holds[2], _alpha35_change(s, r.q_at_holds), atol=0.01)


@pytest.mark.parametrize("which", ["generic", "examples/rigid.yaml"])
def test_rigid_rrrs_cannot_follow_closed(cat, tmp_path, which: str) -> None:
    # examples/rigid.yaml is mobile.yaml moved off its family by a few hundredths: nearly mobile, the hard case
    s = _rrrs(tmp_path, RIGID, cat) if which == "generic" else resolve(cat, str(ROOT / which))
    assert isinstance(s, RRRSSubject)
    assert s.closure.verdict == "rigid" and not s.moving
    a13 = np.degrees(s.configuration()[0])
    assert min(abs(a13 - a[0]) for a in s.closure.assemblies) < 1e-9  # exported at an assembly
    assert s.residual() < 1e-9
    r = drive(subject_mjcf(s).xml, check_every=CHECK_EVERY, ramp=2.0, hold=0.5)
    follows_closed = r.q_range[1] > 0.9 and r.q_range[0] < -0.9 and r.max_violation <= TOL_CLOSED
    assert not follows_closed
    assert max(abs(r.q_range[0]), abs(r.q_range[1])) < 0.05  # the input hinge stays
    assert r.hold_track > 0.9  # commanded +-1 rad, it does not get there


# ----------------------------------------------------------------------------- the model itself


@pytest.mark.parametrize("closure", ["connect", "weld"])
def test_qpos0_is_the_given_configuration(closure: str) -> None:
    pts, dirs = ss_loop(4, 5, 0)
    xml = loop_to_mjcf(pts, dirs, 8, 3, "frames", closure=closure)
    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    size = float(m.stat.extent)
    assert closure_violation(m, d) < 1e-12 * size
    for j in range(m.njnt):
        num = int(m.joint(j).name[1:])
        p, u = pts[num - 1], dirs[num - 1]
        assert min(np.linalg.norm(d.xaxis[j] - u), np.linalg.norm(d.xaxis[j] + u)) < 1e-12
        off = d.xanchor[j] - p
        assert np.linalg.norm(off - np.dot(off, u) * u) < 1e-12 * size  # anchor on the axis
    n_joints = len(pts)
    assert m.njnt == (n_joints - 1 if closure == "connect" else n_joints)


def test_weld_closure_variant_holds(cat) -> None:
    s = resolve(cat, "sg1-M3-S3S5-e1")
    pts, dirs = s.geometry()
    motors = s.motors(5)
    ranges = s.motor_ranges(motors)
    xml = loop_to_mjcf(pts, dirs, 5, s.ee_link, "weld", motors, closure="weld", ranges=ranges)
    (lo, hi) = ranges[0]
    r = drive(xml, amplitude=hi, low=lo, ramp=1.5, hold=0.25, check_every=CHECK_EVERY)
    assert r.max_violation <= TOL_CLOSED
    assert r.hold_track <= TOL_HOLD
    assert r.max_track <= TOL_TRACK


def test_structure_actuators_and_options() -> None:
    pts, dirs = ps_loop(4, 4, 1)  # P4 S4: mobility 3
    xml = loop_to_mjcf(pts, dirs, 3, 6, "s")
    root = ET.fromstring(xml)
    assert root.find("option/flag").get("contact") == "disable"
    assert root.find("option").get("gravity") == "0 0 0"
    motors = [int(a.get("joint")[1:]) for a in root.find("actuator")]
    assert len(motors) == 8 - screw_rank(pts, dirs) == 3  # every freedom driven
    held = np.array([j - 1 for j in range(1, 9) if j not in motors])
    assert screw_rank(pts[held], dirs[held]) == 5  # holding the motors leaves the loop rigid
    assert [s.get("joint") for s in root.find("sensor")] == [f"j{j}" for j in motors]
    assert len(root.find("equality")) == 2
    ee = [gm for gm in root.iter("geom") if gm.get("name") == "link6"]
    assert ee and ee[0].get("rgba").startswith("0.92")
    m = mujoco.MjModel.from_xml_string(xml)
    assert m.nu == 3 and m.neq == 2 and abs(m.body_subtreemass[0] - 1.0) < 1e-9


def test_given_motors_and_ranges_are_written_as_given() -> None:
    pts, dirs = ps_loop(4, 4, 1)
    xml = loop_to_mjcf(pts, dirs, 3, 6, "s", (5, 1, 2), ranges=[(-0.5, 0.25), (-1, 1), (-math.pi, 2)])
    acts = list(ET.fromstring(xml).find("actuator"))
    assert [a.get("joint") for a in acts] == ["j5", "j1", "j2"]
    assert [a.get("ctrlrange") for a in acts] == ["-0.5 0.25", "-1 1", f"{-math.pi:.15g} 2"]
    with pytest.raises(ValueError, match="one \\(low, high\\) per motor"):
        loop_to_mjcf(pts, dirs, 3, 6, "s", (5, 1, 2), ranges=[(-1, 1)])


def test_loop_without_ee_link_and_a_safe_comment() -> None:
    pts, dirs = ss_loop(3, 4, 0)
    xml = loop_to_mjcf(pts, dirs, 7, None, "noee", note="from -- a test\n")
    head = xml.split("-->")[0]
    assert "from - - a test" in head and "\n" not in head.split("<!--")[1].strip()
    m = mujoco.MjModel.from_xml_string(xml)
    assert m.nu == 2  # S3 S4: mobility 2


def test_bad_input() -> None:
    pts, dirs = ss_loop(3, 4, 0)
    with pytest.raises(ValueError):
        loop_to_mjcf(pts, dirs, 7, 7, "x")
    with pytest.raises(ValueError):
        loop_to_mjcf(pts[:, :2], dirs, 7, 3, "x")
    with pytest.raises(ValueError):
        loop_to_mjcf(pts, dirs, 7, 3, "x", cut=1)  # actuated joint
