"""The bodies of the tree: their frames at ``qpos0``, their geometry, mass and the closing sites.

Every body's frame sits on its inboard joint (origin at the joint site, z along the joint axis,
x toward the link's other joint), so each joint is written as ``pos="0 0 0" axis="0 0 ±1"`` in
its own body. Geometry is one capsule per link between its two joint sites (a sphere where they
coincide) and a short pin along every hinge axis (a sphere for a ball joint), all scaled to the
model size; one density gives the whole model a mass of 1 kg. Everything is computed in world
coordinates at the given configuration and stored in the frame of the body that carries it.

>>> import numpy as np
>>> from overcon_cli.output.mjcf.plan import plan_tree
>>> from overcon_cli.output.mjcf.spec import ModelSpec
>>> from overcon_cli.kinematics.se3 import unit
>>> pts, dirs = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.0]]), unit(np.ones((4, 3)))
>>> spec = ModelSpec(pts, dirs, ("hinge",) * 4, 4, 2, (1, 4), None, "connect", "m")
>>> b = bodies(spec, plan_tree(4, 4, spec.kinds, spec.actuated, "connect", None), 1.5)
>>> [x.name for x in b], round(total_mass(b), 12)
(['link4', 'link1', 'link3', 'link2'], 1.0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from overcon_cli.kinematics.se3 import frame_on_axis, quat_from_matrix
from overcon_cli.model.loop import joint_links, link_joints
from overcon_cli.output.mjcf.spec import (
    RGBA_EE,
    RGBA_GROUND,
    RGBA_LEG,
    RGBA_MOTOR,
    RGBA_PIN,
    ModelSpec,
)

if TYPE_CHECKING:
    from overcon_cli.output.mjcf.plan import PlannedBody, TreePlan

__all__ = [
    "Body",
    "Geom",
    "Site",
    "bodies",
    "body_poses",
    "closure_sites",
    "density",
    "link_radius",
    "link_rgba",
    "total_mass",
]

FArray = NDArray[np.float64]

LINK_RADIUS = 0.02  # of the model size
GROUND_WIDTH = 1.6  # ground link radius / link radius
PIN_RADIUS = 1.5  # pin radius / link radius
BALL_RADIUS = 1.8  # ball radius / link radius
PIN_HALF = 0.06  # half a pin's length, of the model size
SITE_RADIUS = 0.6  # closing site radius / link radius
CONNECT_HALF = 0.25  # the two connect points: this far either side of the cut site, of the size


@dataclass(frozen=True, eq=False)
class Geom:
    """A capsule (``fromto``) or sphere (``pos``) in its body's frame."""

    name: str
    type: str
    radius: float
    rgba: str
    density: float
    length: float  # of the cylinder part (for the volume; a sphere's is that of its link or 0)
    pos: FArray | None = field(default=None, repr=False)
    fromto: FArray | None = field(default=None, repr=False)

    def volume(self) -> float:
        """Its volume."""
        return capsule_volume(self.radius, self.length)


@dataclass(frozen=True, eq=False)
class Site:
    """A closing site in its body's frame (``quat`` for a weld site)."""

    name: str
    pos: FArray = field(repr=False)
    radius: float
    quat: FArray | None = field(default=None, repr=False)


@dataclass(frozen=True, eq=False)
class Body:
    """A planned body with its world pose at ``qpos0``, geoms and sites."""

    plan: PlannedBody
    pose: FArray = field(repr=False)
    geoms: tuple[Geom, ...] = ()
    sites: tuple[Site, ...] = ()

    @property
    def name(self) -> str:
        """The body's name."""
        return self.plan.name


def capsule_volume(r: float, length: float) -> float:
    """Volume of a capsule of radius ``r`` and cylinder length ``length``."""
    return math.pi * r * r * length + 4.0 / 3.0 * math.pi * r**3


def body_poses(spec: ModelSpec, plan: TreePlan) -> dict[str, FArray]:
    """World pose of every body at ``qpos0``: on its inboard joint, x toward the link's other joint."""
    n = plan.n
    poses = {}
    for b in plan.bodies:
        if b.joint is None:
            poses[b.name] = np.eye(4)
            continue
        j = b.joint
        other = link_joints(j, n)[1] if b.forward else joint_links(j, n)[0]
        poses[b.name] = frame_on_axis(spec.sites[j - 1], spec.dirs[j - 1], spec.sites[other - 1])
    return poses


def local(pose: FArray, x: FArray) -> FArray:
    """World point ``x`` in the frame ``pose``."""
    out: FArray = pose[:3, :3].T @ (x - pose[:3, 3])
    return out


def link_rgba(spec: ModelSpec, link: int) -> str:
    """Colour of a link: ground dark, end effector orange, the two legs blue and green."""
    if link == spec.ground:
        return RGBA_GROUND
    if spec.ee is not None and link == spec.ee:
        return RGBA_EE
    return RGBA_LEG[spec.leg_of_link(link)]


def link_radius(spec: ModelSpec, link: int, size: float) -> float:
    """Capsule radius of a link (the ground link wider)."""
    r = LINK_RADIUS * size
    return GROUND_WIDTH * r if link == spec.ground else r


def _segments(spec: ModelSpec, plan: TreePlan) -> list[tuple[str, int, FArray, FArray, str]]:
    """(body, link, start, end, geom name) of every link capsule, a split link in two halves."""
    n, sites = plan.n, spec.sites
    out = []
    for link in range(1, n + 1):
        j0, j1 = link_joints(link, n)
        a, b = sites[j0 - 1], sites[j1 - 1]
        if plan.closure == "weld" and link == plan.cut:
            mid = 0.5 * (a + b)
            out.append((plan.body_of(link, j0), link, a, mid, f"link{link}_a"))
            out.append((plan.body_of(link, j1), link, mid, b, f"link{link}_b"))
        else:
            out.append((plan.body_of(link, j0), link, a, b, f"link{link}"))
    return out


def _link_geom(spec: ModelSpec, seg: tuple[str, int, FArray, FArray, str], pose: FArray, size: float) -> Geom:
    _, link, a, b, name = seg
    r, rgba = link_radius(spec, link, size), link_rgba(spec, link)
    length = float(np.linalg.norm(b - a))
    if length < 1e-6 * size:
        return Geom(name, "sphere", r, rgba, 0.0, length, pos=local(pose, a))
    ends = np.concatenate([local(pose, a), local(pose, b)])
    return Geom(name, "capsule", r, rgba, 0.0, length, fromto=ends)


def _pin_geom(spec: ModelSpec, j: int, pose: FArray, size: float) -> Geom:
    """The pin of joint ``j`` (a sphere for a ball), on the link after the joint."""
    r, s = LINK_RADIUS * size, spec.sites[j - 1]
    rgba = RGBA_MOTOR if j in spec.actuated else RGBA_PIN
    if spec.kinds[j - 1] == "ball":
        return Geom(f"ball{j}", "sphere", BALL_RADIUS * r, rgba, 0.0, 0.0, pos=local(pose, s))
    h = PIN_HALF * size
    u = spec.dirs[j - 1] * h
    ends = np.concatenate([local(pose, s - u), local(pose, s + u)])
    return Geom(f"pin{j}", "capsule", PIN_RADIUS * r, rgba, 0.0, 2 * h, fromto=ends)


def _geoms(spec: ModelSpec, plan: TreePlan, poses: dict[str, FArray], size: float) -> list[tuple[str, Geom]]:
    """(body, geom) at zero density: every link capsule in link order, then every pin."""
    out = []
    for seg in _segments(spec, plan):
        out.append((seg[0], _link_geom(spec, seg, poses[seg[0]], size)))
    for j in range(1, plan.n + 1):
        body = plan.body_of(j, j)
        out.append((body, _pin_geom(spec, j, poses[body], size)))
    return out


def density(geoms: list[tuple[str, Geom]]) -> float:
    """The density that gives all geoms together a mass of 1 kg."""
    vol = 0.0
    for _, g in geoms:
        vol += g.volume()
    return 1.0 / vol


def closure_sites(
    spec: ModelSpec, plan: TreePlan, poses: dict[str, FArray], size: float
) -> dict[str, list[Site]]:
    """The sites the equality constraints hold together, on the two branch ends.

    ``connect``: two points of the cut joint's axis, ``±h`` either side of its site (tags ``p``
    and ``m``), on both ends. ``weld``: the middle of the split link, with the world orientation
    (the weld holds the two ends' relative pose at ``qpos0``).
    """
    r = SITE_RADIUS * LINK_RADIUS * size
    ends = ((plan.forward_end, "f"), (plan.backward_end, "b"))
    out: dict[str, list[Site]] = {name: [] for name, _ in ends}
    c = plan.cut
    if plan.closure == "connect":
        sc, dc = spec.sites[c - 1], spec.dirs[c - 1]
        h = CONNECT_HALF * size
        for tag, x in (("p", sc + h * dc), ("m", sc - h * dc)):
            for name, side in ends:
                out[name].append(Site(f"cut{c}{tag}_{side}", local(poses[name], x), r))
        return out
    mid = 0.5 * (spec.sites[c - 1] + spec.sites[link_joints(c, plan.n)[1] - 1])
    for name, side in ends:
        inv = np.asarray(np.linalg.inv(poses[name]), dtype=np.float64)
        out[name].append(Site(f"split{c}_{side}", local(poses[name], mid), r, quat_from_matrix(inv[:3, :3])))
    return out


def bodies(spec: ModelSpec, plan: TreePlan, size: float) -> list[Body]:
    """Every body of the plan with its pose, geoms (density for 1 kg in total) and sites."""
    poses = body_poses(spec, plan)
    geoms = _geoms(spec, plan, poses, size)
    rho = density(geoms)
    sites = closure_sites(spec, plan, poses, size)
    return [
        Body(
            b,
            poses[b.name],
            tuple(replace(g, density=rho) for body, g in geoms if body == b.name),
            tuple(sites.get(b.name, ())),
        )
        for b in plan.bodies
    ]


def total_mass(bs: list[Body]) -> float:
    """Mass of the model (density times volume over every geom)."""
    return sum(g.density * g.volume() for b in bs for g in b.geoms)
