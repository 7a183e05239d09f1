"""MJCF (MuJoCo XML) export of closed single-loop linkages.

A single loop of ``n`` joints is given by its axes at one closed configuration: joint ``i`` lies on
the line through ``points[i-1]`` with direction ``dirs[i-1]``; link ``i`` is the rigid body between
joints ``i`` and ``i + 1`` (link ``n`` closes the loop to joint 1).  MuJoCo simulates trees, so the
loop is opened into two branches that grow from the (world-fixed) ground link and closed again by
equality constraints (:mod:`.plan`):

* ``closure="connect"`` (default): the loop is **cut at one joint** ``c``.  Joint ``c`` is not a
  MuJoCo joint; two ``<connect>`` constraints hold two points of its axis (one each side of the
  joint site, ``±h`` along the axis) on both neighbouring links, so only the rotation about the
  axis stays free -- a hinge made of constraints.  Six constraint rows, five independent (the
  distance between the two points is rigid in both bodies); MuJoCo's soft, regularised
  constraints handle the redundant row without trouble.
* ``closure="weld"``: every joint stays a real MuJoCo joint (all ``n`` angles in ``qpos``) and one
  **link is split** into two bodies, one at the end of each branch, held together by one
  ``<weld>`` (six independent rows).

Every body's frame sits on its inboard joint (origin at the joint site, z along the joint axis),
so each joint is written as ``pos="0 0 0" axis="0 0 1"`` in its own body; the body poses are
chosen so that ``qpos0`` (all hinge angles zero, ball quaternions identity) *is* the given
configuration (:mod:`.bodies`).  Angles follow the loop convention whichever branch a joint is in:
a positive ``j{i}`` turns link ``i`` relative to link ``i - 1`` about ``+dirs[i-1]`` (in the
backward branch the child body is link ``i - 1``, so its hinge axis is written ``0 0 -1``).  Each
motor joint gets one position actuator and one ``jointpos`` sensor.  Contacts and gravity are
off; geometry is one capsule per link between its two joint sites plus a short pin along every
joint axis, scaled to the model size.  Total mass is 1 kg and actuator gains scale with the model
size squared, so the dynamics do not depend on the units of the witness (:mod:`.xml`).

Only :mod:`xml.etree.ElementTree` and :mod:`numpy` are used; nothing here imports mujoco.

>>> pts, dirs = ss_loop_example()
>>> xml = loop_to_mjcf(pts, dirs, ground_link=7, ee_link=3, name="ss34")
>>> xml.startswith("<mujoco model=\\"ss34\\"")
True
"""

from overcon_cli.kinematics.se3 import model_size
from overcon_cli.output.mjcf.loops import (
    Export,
    loop_to_mjcf,
    motor_sentence,
    rrrs_to_mjcf,
    ss_loop_example,
    subject_mjcf,
    witness_motors,
)
from overcon_cli.output.mjcf.spec import ModelSpec, SolverSettings
from overcon_cli.output.sites import joint_sites

__all__ = [
    "Export",
    "ModelSpec",
    "SolverSettings",
    "joint_sites",
    "loop_to_mjcf",
    "model_size",
    "motor_sentence",
    "rrrs_to_mjcf",
    "ss_loop_example",
    "subject_mjcf",
    "witness_motors",
]
