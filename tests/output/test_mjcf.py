"""MJCF export driven in MuJoCo: the loop stays closed while the driven joint follows.

Each mock loop is first checked with an independent product-of-exponentials continuation
(``mockgeo.follow``): with the second motor joint held at 0, the first one really can travel
through +-1 rad.  Then the exported model is loaded, ``motor1`` is ramped 0 -> +1 -> -1 -> 0 rad
(cosine ramps of 2 s, 0.5 s holds, ``motor2`` at 0) and the closure mismatch (from the
loop-closing site poses and from ``efc_pos`` of the equality rows) and the tracking error are
measured.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

from overcon_cli.output.mjcf import leg_joints, loop_to_mjcf, rrrs_to_mjcf
from tests.output.mockgeo import (
    bennett_spherical_rrrs,
    follow,
    ps_loop,
    rigid_rrrs,
    rrrs_as_loop,
    screw_mobility,
    ss_loop,
)
from tests.output.simcheck import closure_violation, drive

TOL_CLOSED = 1e-3  # closure mismatch / model size
TOL_HOLD = 0.01  # rad (1 % of the 1 rad stroke) at the end of each hold
TOL_TRACK = 0.05  # rad (5 %) anywhere along the smooth ramps
TARGETS = np.array([1.0, -1.0, 0.0])

# (generator, k, m, seed, ground link, ee link); M = k + m - 5
LOOPS = [
    ("ss", 3, 4, 0, 7, 3),
    ("ss", 4, 4, 1, 6, 2),
    ("ss", 4, 5, 0, 8, 3),
    ("ss", 5, 5, 1, 3, 8),
    ("ps", 3, 4, 1, 7, 3),
    ("ps", 4, 4, 1, 3, 6),
    ("ps", 3, 6, 0, 5, 1),
    ("ps", 5, 5, 0, 10, 4),
]


def _loop(kind: str, k: int, m: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    return (ss_loop if kind == "ss" else ps_loop)(k, m, seed)


def _ids(case: tuple) -> str:
    kind, k, m, _, g, e = case
    return f"{kind}{k}{m}-M{k + m - 5}-g{g}-e{e}"


@pytest.mark.parametrize("case", LOOPS, ids=_ids)
def test_loop_holds_closed_while_driven(case: tuple) -> None:
    kind, k, m, seed, g, e = case
    pts, dirs = _loop(kind, k, m, seed)
    n = k + m
    assert screw_mobility(pts, dirs) == n - 5
    a1, a2 = g % n + 1, g
    ref, res = follow(pts, dirs, a1 - 1, [a2 - 1], TARGETS)
    assert res < 1e-8, "mock geometry cannot make the stroke (independent check)"
    r = drive(loop_to_mjcf(pts, dirs, g, e, _ids(case)))
    assert r.max_violation <= TOL_CLOSED
    assert r.max_efc_eq <= TOL_CLOSED
    assert r.hold_track <= TOL_HOLD
    assert r.max_track <= TOL_TRACK
    assert r.q_range[0] < -0.98 and r.q_range[1] > 0.98
    if n - 5 == 2:  # one motor held, one driven: the configuration is determined -> compare all
        for j, q in r.hinges_at_holds.items():
            np.testing.assert_allclose(q, ref[:, j - 1], atol=0.01, err_msg=f"joint {j}")


@pytest.mark.parametrize("case", [LOOPS[1], LOOPS[5]], ids=_ids)
def test_weld_closure_variant(case: tuple) -> None:
    kind, k, m, seed, g, e = case
    pts, dirs = _loop(kind, k, m, seed)
    r = drive(loop_to_mjcf(pts, dirs, g, e, "weld", closure="weld"))
    assert r.max_violation <= TOL_CLOSED
    assert r.hold_track <= TOL_HOLD
    assert r.max_track <= TOL_TRACK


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


def test_mobile_rrrs_follows() -> None:
    hp, hd, c = bennett_spherical_rrrs(1)
    lp, ld = rrrs_as_loop(hp, hd, c)
    assert screw_mobility(lp, ld) == 1
    ref, res = follow(lp, ld, 0, [], TARGETS)
    assert res < 1e-8
    r = drive(rrrs_to_mjcf(hp, hd, c, "rrrs_mobile"))
    assert r.max_violation <= TOL_CLOSED
    assert r.hold_track <= TOL_HOLD and r.max_track <= TOL_TRACK
    np.testing.assert_allclose(r.hinges_at_holds[2], ref[:, 1], atol=0.01)


@pytest.mark.parametrize("seed", [0, 1])
def test_rigid_rrrs_cannot_follow(seed: int) -> None:
    hp, hd, c = rigid_rrrs(seed)
    lp, ld = rrrs_as_loop(hp, hd, c)
    assert screw_mobility(lp, ld) == 0
    r = drive(rrrs_to_mjcf(hp, hd, c, "rrrs_rigid"))
    follows_closed = r.q_range[1] > 0.9 and r.q_range[0] < -0.9 and r.max_violation <= TOL_CLOSED
    assert not follows_closed
    assert max(abs(r.q_range[0]), abs(r.q_range[1])) < 0.05  # the joint stays


def test_bad_input() -> None:
    pts, dirs = ss_loop(3, 4, 0)
    with pytest.raises(ValueError):
        loop_to_mjcf(pts, dirs, 7, 7, "x")
    with pytest.raises(ValueError):
        loop_to_mjcf(pts[:, :2], dirs, 7, 3, "x")
    with pytest.raises(ValueError):
        loop_to_mjcf(pts, dirs, 7, 3, "x", cut=1)  # actuated joint
