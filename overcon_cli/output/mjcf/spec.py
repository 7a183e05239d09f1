"""What an MJCF model is built from: the loop at its closed configuration and the choices made.

>>> import numpy as np
>>> s = ModelSpec(np.zeros((4, 3)), np.eye(3)[[0, 1, 2, 0]], ("hinge",) * 4, 4, None, (1,), None,
...               "connect", "m")
>>> s.n, s.leg_of_link(2)
(4, 0)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "RGBA_EE",
    "RGBA_GROUND",
    "RGBA_LEG",
    "RGBA_MOTOR",
    "RGBA_PIN",
    "RGBA_SITE",
    "Closure",
    "JointKind",
    "ModelSpec",
    "SolverSettings",
]

Closure = Literal["connect", "weld"]
JointKind = Literal["hinge", "ball"]
FArray = NDArray[np.float64]

# colours (rgba) shared with draw.py / animate.py in spirit
RGBA_GROUND = "0.25 0.25 0.25 1"
RGBA_LEG = ("0.22 0.45 0.80 1", "0.20 0.62 0.35 1")
RGBA_EE = "0.92 0.45 0.10 1"
RGBA_PIN = "0.55 0.55 0.60 1"
RGBA_MOTOR = "0.80 0.15 0.15 1"
RGBA_SITE = "1 1 0 1"


@dataclass(frozen=True)
class SolverSettings:
    """Simulation options written into the model.

    Parameters
    ----------
    timestep : float
        Integration step in seconds.
    iterations : int
        Maximum constraint-solver iterations per step.
    tolerance : float
        Solver tolerance.
    eq_solref : tuple of float
        ``(timeconst, dampratio)`` of the loop-closing equality constraints; MuJoCo clamps the
        time constant to at least two time steps.
    eq_solimp : tuple of float
        ``(dmin, dmax, width, midpoint, power)`` impedance of the equality constraints; ``width``
        is given relative to the model size and is scaled by it on export.
    kp : float
        Position-actuator stiffness for a model of size 1 and mass 1 (N m / rad); scaled by
        ``size**2``.
    dampratio : float
        Actuator damping ratio (MuJoCo computes kv from the joint's effective inertia).
    joint_damping : float
        Viscous damping of every joint for size 1 (N m s / rad); scaled by ``size**2``.
    armature : float
        Rotor inertia added to every joint for size 1 (kg m^2); scaled by ``size**2``.
    """

    timestep: float = 1e-3
    iterations: int = 100
    tolerance: float = 1e-10
    eq_solref: tuple[float, float] = (0.002, 1.0)
    eq_solimp: tuple[float, float, float, float, float] = (0.99, 0.9999, 1e-3, 0.5, 2.0)
    kp: float = 2000.0
    dampratio: float = 1.0
    joint_damping: float = 0.5
    armature: float = 0.01


@dataclass(frozen=True, eq=False)
class ModelSpec:
    """A single loop to model: its joint sites and axes at ``qpos0`` and how it is driven.

    Parameters
    ----------
    sites, dirs : (n, 3) arrays
        Where each joint is drawn on its axis, and the unit axis directions, joints 1..n in loop
        order (joint ``i`` joins link ``i - 1`` and link ``i``).
    kinds : tuple of {"hinge", "ball"}
        The MuJoCo joint type of each loop joint.
    ground : int
        The link fixed to the world.
    ee : int or None
        The end-effector link (drawn orange), if any.
    actuated : tuple of int
        The motor joints (hinges), ``motor1`` first.
    cut : int or None
        The joint to cut (``connect``) or the link to split (``weld``); None: about half way
        round the loop from the ground.
    closure : {"connect", "weld"}
        How the loop is closed again (see :mod:`overcon_cli.output.mjcf`).
    name : str
        Model name.
    solver : SolverSettings
        Solver, constraint and actuator settings.
    legs : pair of tuples of int
        The links of each leg strictly between the ground and the end effector (coloured).
    note : str
        Added to the comment at the top of the document.
    ranges : tuple of (float, float)
        The control range of each motor (rad); empty for ``(-pi, pi)`` each.
    """

    sites: FArray = field(repr=False)
    dirs: FArray = field(repr=False)
    kinds: tuple[JointKind, ...]
    ground: int
    ee: int | None
    actuated: tuple[int, ...]
    cut: int | None
    closure: Closure
    name: str
    solver: SolverSettings = SolverSettings()
    legs: tuple[tuple[int, ...], tuple[int, ...]] = ((), ())
    note: str = ""
    ranges: tuple[tuple[float, float], ...] = ()

    @property
    def n(self) -> int:
        """Number of joints (and links) of the loop."""
        return len(self.sites)

    def leg_of_link(self, link: int) -> int:
        """The leg (0 or 1) a link belongs to; 0 for a link of neither."""
        return 1 if link in self.legs[1] else 0
