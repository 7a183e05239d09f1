"""The MJCF document: options, the body tree, the closing equalities, actuators and sensors.

Only :mod:`xml.etree.ElementTree` is used; nothing here imports mujoco.

Text from the user (a params ``name``, a catalog id) enters the document escaped for XML
(:func:`~overcon_cli.model.text.xml_text` in attributes, ``xml_comment`` in the comment): it
can neither leave the comment nor hold a character an XML reader refuses.

>>> fmt([1.0, -0.0, 1e-16, 0.1 + 0.2])
'1 0 0 0.3'
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from overcon_cli.kinematics.se3 import model_size, quat_from_matrix
from overcon_cli.model.text import terminal_text, xml_comment, xml_text
from overcon_cli.output.mjcf.bodies import Body, Geom, Site, bodies
from overcon_cli.output.mjcf.plan import TreePlan, plan_tree
from overcon_cli.output.mjcf.spec import RGBA_SITE, ModelSpec, SolverSettings

__all__ = ["fmt", "mjcf_document"]

FArray = NDArray[np.float64]


def fmt(v: ArrayLike) -> str:
    """Numbers as MJCF writes them: 15 significant digits, round-off noise below 1e-13 as 0."""
    out = []
    for x in np.atleast_1d(np.asarray(v, dtype=float)):
        s = f"{x:.15g}" if abs(x) > 1e-13 else "0"  # round-off noise of the frame algebra
        out.append("0" if s == "-0" else s)
    return " ".join(out)


def _options(mj: ET.Element, solver: SolverSettings, size: float, centre: FArray) -> None:
    """Compiler, solver options (contacts and gravity off), statistic, visual, sky, defaults."""
    ET.SubElement(mj, "compiler", angle="radian", autolimits="true")
    opt = ET.SubElement(
        mj,
        "option",
        timestep=fmt(solver.timestep),
        gravity="0 0 0",
        integrator="implicitfast",
        solver="Newton",
        iterations=str(solver.iterations),
        tolerance=fmt(solver.tolerance),
    )
    ET.SubElement(opt, "flag", contact="disable", gravity="disable")
    ET.SubElement(mj, "statistic", extent=fmt(size), center=fmt(centre))
    vis = ET.SubElement(mj, "visual")
    ET.SubElement(vis, "global", azimuth="120", elevation="-25")
    ET.SubElement(vis, "headlight", ambient="0.35 0.35 0.35", diffuse="0.6 0.6 0.6")
    asset = ET.SubElement(mj, "asset")
    ET.SubElement(
        asset,
        "texture",
        name="sky",
        type="skybox",
        builtin="gradient",
        rgb1="0.95 0.96 0.98",
        rgb2="0.70 0.76 0.84",
        width="256",
        height="256",
    )
    default = ET.SubElement(mj, "default")
    ET.SubElement(
        default,
        "joint",
        damping=fmt(solver.joint_damping * size**2),
        armature=fmt(solver.armature * size**2),
    )
    ET.SubElement(default, "geom", contype="0", conaffinity="0")


def _geom(g: Geom) -> ET.Element:
    el = ET.Element("geom", name=g.name, type=g.type, size=fmt(g.radius))
    if g.pos is not None:
        el.set("pos", fmt(g.pos))
    if g.fromto is not None:
        el.set("fromto", fmt(g.fromto))
    el.set("rgba", g.rgba)
    el.set("density", fmt(g.density))
    return el


def _site(s: Site) -> ET.Element:
    el = ET.Element("site", name=s.name, pos=fmt(s.pos))
    if s.quat is not None:
        el.set("quat", fmt(s.quat))
    el.set("size", fmt(s.radius))
    el.set("rgba", RGBA_SITE)
    el.set("group", "4")
    return el


def _joint(el: ET.Element, spec: ModelSpec, b: Body) -> None:
    """The loop joint a body hangs on, at its frame origin along its z axis (flipped backward)."""
    j = b.plan.joint
    if j is None:
        return
    if spec.kinds[j - 1] == "ball":
        ET.SubElement(el, "joint", name=f"j{j}", type="ball", pos="0 0 0")
        return
    axis = "0 0 1" if b.plan.forward else "0 0 -1"
    ET.SubElement(el, "joint", name=f"j{j}", type="hinge", pos="0 0 0", axis=axis)


def _emit_body(
    parent_el: ET.Element, spec: ModelSpec, plan: TreePlan, by_name: dict[str, Body], b: Body, parent: FArray
) -> None:
    """A body element (pose relative to its parent), its joint, geoms, sites, then its children."""
    el = ET.SubElement(parent_el, "body", name=b.name)
    if b.plan.parent is not None:
        rel = np.linalg.inv(parent) @ b.pose
        el.set("pos", fmt(rel[:3, 3]))
        el.set("quat", fmt(quat_from_matrix(rel[:3, :3])))
    _joint(el, spec, b)
    for g in b.geoms:
        el.append(_geom(g))
    for s in b.sites:
        el.append(_site(s))
    for child in plan.children(b.name):
        _emit_body(el, spec, plan, by_name, by_name[child.name], b.pose)


def _equality(spec: ModelSpec, plan: TreePlan, size: float) -> ET.Element:
    """The loop-closing constraints between the two branch ends' sites."""
    eq = ET.Element("equality")
    solimp = list(spec.solver.eq_solimp)
    solimp[2] *= size
    attrs = {"solref": fmt(spec.solver.eq_solref), "solimp": fmt(solimp)}
    c = plan.cut
    if plan.closure == "connect":
        for tag in ("p", "m"):
            ET.SubElement(
                eq,
                "connect",
                {"name": f"close_j{c}{tag}", "site1": f"cut{c}{tag}_f", "site2": f"cut{c}{tag}_b", **attrs},
            )
        return eq
    ET.SubElement(
        eq,
        "weld",
        {
            "name": f"close_l{c}",
            "site1": f"split{c}_f",
            "site2": f"split{c}_b",
            "torquescale": fmt(size),
            **attrs,
        },
    )
    return eq


def _actuators(mj: ET.Element, spec: ModelSpec, size: float) -> None:
    """One position actuator and one ``jointpos`` sensor per motor."""
    act = ET.SubElement(mj, "actuator")
    ranges = spec.ranges or [(-math.pi, math.pi)] * len(spec.actuated)
    for i, (j, r) in enumerate(zip(spec.actuated, ranges, strict=True)):
        ET.SubElement(
            act,
            "position",
            name=f"motor{i + 1}",
            joint=f"j{j}",
            kp=fmt(spec.solver.kp * size**2),
            dampratio=fmt(spec.solver.dampratio),
            ctrlrange=fmt(r),
        )
    sens = ET.SubElement(mj, "sensor")
    for i, j in enumerate(spec.actuated):
        ET.SubElement(sens, "jointpos", name=f"q_motor{i + 1}", joint=f"j{j}")


def _comment(spec: ModelSpec, plan: TreePlan, size: float) -> ET.Element[Any]:
    """What the model is: loop, ground, ee, the cut, the size, where the geometry comes from."""
    if plan.closure == "connect":
        cut = f"; cut at joint {plan.cut} (two connects along its axis)"
    else:
        cut = f"; link {plan.cut} split in two bodies held by a weld"
    text = (
        f"{spec.name}: {spec.n}-joint loop, ground link {spec.ground}"
        + (f", end effector link {spec.ee}" if spec.ee is not None else "")
        + cut
        + f"; model size {size:.6g}; qpos0 is the witness configuration"
        + (f"; {spec.note}" if spec.note else "")
    )
    return ET.Comment(f" {xml_comment(terminal_text(text))} ")


def mjcf_document(spec: ModelSpec) -> str:
    """The MJCF document of a loop (see :mod:`overcon_cli.output.mjcf`).

    Raises
    ------
    ValueError
        For a motor on a ball joint, or a cut that is not allowed.
    """
    for j in spec.actuated:
        if spec.kinds[j - 1] != "hinge":
            raise ValueError(f"actuated joint {j} must be a hinge")
    size = model_size(spec.sites)
    plan = plan_tree(spec.n, spec.ground, spec.kinds, spec.actuated, spec.closure, spec.cut)
    bs = bodies(spec, plan, size)
    mj = ET.Element("mujoco", model=xml_text(spec.name))
    centre = 0.5 * (spec.sites.min(axis=0) + spec.sites.max(axis=0))
    _options(mj, spec.solver, size, centre)
    world = ET.SubElement(mj, "worldbody")
    ET.SubElement(
        world,
        "light",
        name="key",
        pos=fmt(centre + np.array([0, 0, 3 * size])),
        dir="0 0 -1",
        directional="true",
    )
    by_name = {b.name: b for b in bs}
    _emit_body(world, spec, plan, by_name, bs[0], np.eye(4))
    mj.append(_equality(spec, plan, size))
    _actuators(mj, spec, size)
    mj.insert(0, _comment(spec, plan, size))
    ET.indent(mj, space="  ")
    return ET.tostring(mj, encoding="unicode") + "\n"
