"""MJCF export driven in MuJoCo: the loop stays closed while the driven joint follows.

The models are the ones ``overcon export ... --to mjcf`` writes (:func:`subject_mjcf`): for one
certified bonding of every angular structural group (sg-1..sg-4) and every M (2..5), the certified
witness geometry (seed 0) grounded at a link where the end effector has its full M DoF. Before
MuJoCo is asked, an independent product-of-exponentials continuation (``mockgeo.follow``) checks
that with the second motor joint held the first one really can travel through +-1 rad (some
ground choices meet a genuine limit of the loop; that would be physics, not a broken export).
Then ``motor1`` is ramped 0 -> +1 -> -1 -> 0 rad (cosine ramps of 2 s, 0.5 s holds, ``motor2`` at
0) and the closure mismatch (from the loop-closing site pairs and from ``efc_pos`` of the
equality rows, both relative to the model size, every 5 ms) and the tracking error (every 1 ms
step) are measured.

RRRS: a mobile linkage of the catalog's new-asymmetric family follows with hinge 2 turning as the
closed-form closure says; the rigid linkages RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0,
1.0, 0.4, 0.7) and examples/rigid.yaml, exported at one of their isolated assemblies, cannot
follow with the loop closed.

A few structural tests on mock geometry (``mockgeo``) check the model itself: qpos0 is the given
configuration for both closures, the actuators, options and masses, bad input.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml

mujoco = pytest.importorskip("mujoco")

from overcon_cli.design.rrrs_check import synthesize
from overcon_cli.design.subjects import LoopSubject, RRRSSubject, resolve
from overcon_cli.kinematics.certify import from_witness
from overcon_cli.kinematics.rrrs import RRRSParams
from overcon_cli.kinematics.se3 import legs_from_ground as leg_joints
from overcon_cli.output.mjcf import loop_to_mjcf, subject_mjcf
from tests.output.mockgeo import follow, ps_loop, ss_loop
from tests.output.simcheck import closure_violation, drive

TOL_CLOSED = 1e-3  # closure mismatch / model size
TOL_HOLD = 0.01  # rad (1 % of the 1 rad stroke) at the end of each hold
TOL_TRACK = 0.05  # rad (5 %) anywhere along the smooth ramps
TARGETS = np.array([1.0, -1.0, 0.0])
CHECK_EVERY = 5  # closure measured every 5 ms of simulated time (and at the holds)

# one certified bonding per angular group and M, and a ground link with ee DoF = M at which the
# first motor can make the +-1 rad stroke with the second held (checked below, independently)
BONDINGS = [
    ("sg1-M2-S4S3-e1", 4),
    ("sg2-M2-P4S3-e1", 4),
    ("sg3-M2-S3P4-e1", 4),
    ("sg4-M2-P3P4-e1", 6),
    ("sg1-M3-S3S5-e1", 5),
    ("sg2-M3-P3S5-e1", 5),
    ("sg3-M3-S3P5-e1", 5),
    ("sg4-M3-P3P5-e1", 5),
    ("sg1-M4-S3S6-e1", 6),
    ("sg2-M4-P3S6-e1", 6),
    ("sg3-M4-S3P6-e1", 6),
    ("sg4-M4-P3P6-e1", 6),
    ("sg1-M5-S4S6-e2", 7),
    ("sg2-M5-P4S6-e2", 7),
    ("sg3-M5-S4P6-e2", 7),
    ("sg4-M5-P4P6-e2", 7),
]
RIGID = RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0, 1.0, 0.4, 0.7, name="rigid")
ROOT = Path(__file__).resolve().parents[2]


def test_the_table_covers_every_angular_group_and_mobility() -> None:
    seen = {(i.split("-")[0], i.split("-")[1]) for i, _ in BONDINGS}
    assert seen == {(f"sg{g}", f"M{m}") for g in range(1, 5) for m in range(2, 6)}


@pytest.mark.parametrize(("ident", "ground"), BONDINGS, ids=[f"{i}-g{g}" for i, g in BONDINGS])
def test_certified_bonding_holds_closed_while_driven(cat, ident: str, ground: int) -> None:
    s = resolve(cat, ident)
    assert isinstance(s, LoopSubject) and s.certified and s.cls == "angular"
    assert s.ground_choice(ground).ee_dof == s.mobility  # full ee DoF at this ground
    pts, dirs = s.geometry()
    a1, a2 = s.motors(s.n, ground)
    ref, res = follow(pts, dirs, a1 - 1, [a2 - 1], TARGETS, step=0.05)
    assert res < 1e-8, "the loop cannot make the stroke with the second motor held (independent check)"
    exp = subject_mjcf(s, ground)
    assert exp.ground_link == ground and exp.motors == (a1, a2)
    r = drive(exp.xml, check_every=CHECK_EVERY)
    assert r.max_violation <= TOL_CLOSED
    assert r.max_efc_eq <= TOL_CLOSED
    assert r.hold_track <= TOL_HOLD
    assert r.max_track <= TOL_TRACK
    assert r.q_range[0] < -0.98 and r.q_range[1] > 0.98
    if s.mobility == 2:  # one motor held, one driven: the configuration is determined
        for j, q in r.hinges_at_holds.items():
            np.testing.assert_allclose(q, ref[:, j - 1], atol=0.01, err_msg=f"joint {j}")


def test_default_export_is_the_witness_at_qpos0(cat) -> None:
    s = resolve(cat, "sg2-M4-P4S5-e1")
    exp = subject_mjcf(s)
    assert exp.ground_link == s.default_ground() == 6 and exp.motors == (7, 6)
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
    assert m.nu == 2 and m.neq == 2 and m.njnt == s.n - 1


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
    r = drive(exp.xml, check_every=CHECK_EVERY)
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
    r = drive(subject_mjcf(s).xml, check_every=CHECK_EVERY)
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
    xml = loop_to_mjcf(pts, dirs, 5, s.ee_link, "weld", closure="weld")
    r = drive(xml, ramp=1.5, hold=0.25, check_every=CHECK_EVERY)
    assert r.max_violation <= TOL_CLOSED
    assert r.hold_track <= TOL_HOLD
    assert r.max_track <= TOL_TRACK


def test_structure_actuators_and_options() -> None:
    pts, dirs = ps_loop(4, 4, 1)
    xml = loop_to_mjcf(pts, dirs, 3, 6, "s")
    root = ET.fromstring(xml)
    assert root.find("option/flag").get("contact") == "disable"
    assert root.find("option").get("gravity") == "0 0 0"
    motors = [a.get("joint") for a in root.find("actuator")]
    fwd, bwd = leg_joints(8, 3, 6)
    assert motors == [f"j{fwd[0]}", f"j{bwd[0]}"] == ["j4", "j3"]
    assert len(root.find("equality")) == 2
    ee = [gm for gm in root.iter("geom") if gm.get("name") == "link6"]
    assert ee and ee[0].get("rgba").startswith("0.92")
    m = mujoco.MjModel.from_xml_string(xml)
    assert m.nu == 2 and m.neq == 2 and abs(m.body_subtreemass[0] - 1.0) < 1e-9


def test_loop_without_ee_link_and_a_safe_comment() -> None:
    pts, dirs = ss_loop(3, 4, 0)
    xml = loop_to_mjcf(pts, dirs, 7, None, "noee", note="from -- a test\n")
    head = xml.split("-->")[0]
    assert "from - - a test" in head and "\n" not in head.split("<!--")[1].strip()
    m = mujoco.MjModel.from_xml_string(xml)
    assert m.nu == 2


def test_bad_input() -> None:
    pts, dirs = ss_loop(3, 4, 0)
    with pytest.raises(ValueError):
        loop_to_mjcf(pts, dirs, 7, 7, "x")
    with pytest.raises(ValueError):
        loop_to_mjcf(pts[:, :2], dirs, 7, 3, "x")
    with pytest.raises(ValueError):
        loop_to_mjcf(pts, dirs, 7, 3, "x", cut=1)  # actuated joint
