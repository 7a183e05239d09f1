"""Table 9 as printed: each example built from its printed DH conditions alone, and measured.

A *reading* is one way to take the printed conditions of an example as Denavit-Hartenberg
equations (link ``ij`` joins joints ``i`` and ``j`` in either order; ``a`` the common-normal
length, ``alpha`` the signed twist, ``d`` the offset, as in :mod:`overcon_cli.kinematics.bennett`).
Every parameter the conditions leave free is drawn at random, the parameter set is moved onto the
equations (minimum-norm Gauss-Newton, so the free ones stay random), the joint angles are solved
for closure (:func:`~overcon_cli.kinematics.dh.close_dh_loop`) and the closed loop is certified
(:func:`~overcon_cli.kinematics.certify.certify`). What a reading measures: it does not assemble,
or its screw mobility with the idle pairs (coaxial axes: a counter-rotation, no mechanism) and
locked joints. The first reading of each example is the print taken literally; the others are
named departures. Nothing here is the project's construction: that is the bonding ``verify``
certifies beside the readings.

>>> r = READINGS["ex-9.2"][0]
>>> r.name, r.conditions[1]
('as printed', 'd1 = d2 = d3 = d4')
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass
from typing import Any

import numpy as np

from overcon_cli.data.formula import Formula
from overcon_cli.kinematics.bennett import dh_axes
from overcon_cli.kinematics.certify import certify, to_witness
from overcon_cli.kinematics.dh import close_dh_loop

__all__ = ["READINGS", "Reading", "ReadingResult", "dh_formulas", "draw_dh", "measure_reading"]


@dataclass(frozen=True)
class Reading:
    """One reading of an example's printed conditions.

    Attributes
    ----------
    name : str
        ``as printed`` for the literal one.
    note : str
        How it reads the print (what it departs from, if anything).
    conditions : tuple of str
        The equations (ASCII, the paper's link labels; ``S(x)`` is ``sin(x)``).
    """

    name: str
    note: str
    conditions: tuple[str, ...]


READINGS: dict[str, tuple[Reading, ...]] = {
    "ex-9.1": (
        Reading(
            "as printed",
            "the print, twists signed in loop order",
            ("alpha12 = alpha23 = 0", "alpha17 = alpha34", "alpha45 = alpha56 = alpha67 = 0"),
        ),
    ),
    "ex-9.2": (
        Reading(
            "as printed",
            "the print: one common offset d1 = d2 = d3 = d4, free (axes 1-4 then meet pairwise "
            "only); nothing ties the S block's point to the P block's plane",
            ("a12 = a23 = a34 = 0", "d1 = d2 = d3 = d4", "alpha56 = alpha67 = alpha78 = alpha89 = 0"),
        ),
        Reading(
            "offsets zero",
            "departure: the common offset taken as 0 (axes 1-4 through one point)",
            ("a12 = a23 = a34 = 0", "d1 = d2 = d3 = d4 = 0", "alpha56 = alpha67 = alpha78 = alpha89 = 0"),
        ),
    ),
    "ex-9.3": (
        Reading(
            "as printed",
            "the print (a18, alpha18: the closing link from joint 8 to joint 1)",
            (
                "d1 = d2 = d3 = d4 = 0",
                "d5 = d6 = d7 = d8 = 0",
                "a12/S(alpha12) = a18/S(alpha18)",
                "a12 = a78",
                "a23 = a67",
                "a34 = a56",
                "alpha12 = alpha23 = alpha34",
                "alpha56 = alpha67 = alpha78",
            ),
        ),
    ),
    "ex-9.4": (
        Reading(
            "as printed",
            "the print: alpha12 = ... = alpha56 = 0 makes axes 1-6 parallel; a89 = alpha89 = 0 "
            "puts axes 8 and 9 on one line",
            (
                "d1 = d2 = d3 = d4 = d5 = d6 = 0",
                "alpha12 = alpha23 = alpha34 = alpha45 = alpha56 = 0",
                "a10,9/S(alpha10,9) = a87/S(alpha87)",
                "a89 = 0",
                "a10,9 = (a87^2 + d7^2*tan(alpha10,9)^2)^0.5",
                "alpha89 = 0",
            ),
        ),
        Reading(
            "a for alpha",
            "departure: a12 = ... = a56 = 0 in place of the printed twists (axes 1-6 through one "
            "point, the S block the notation shows); the rest as printed",
            (
                "d1 = d2 = d3 = d4 = d5 = d6 = 0",
                "a12 = a23 = a34 = a45 = a56 = 0",
                "a10,9/S(alpha10,9) = a87/S(alpha87)",
                "a89 = 0",
                "a10,9 = (a87^2 + d7^2*tan(alpha10,9)^2)^0.5",
                "alpha89 = 0",
            ),
        ),
    ),
}
"""The readings of each Table 9 example, the literal one first."""

_TERM = re.compile(r"\b(alpha|a|d)(\d+(?:,\d+)?)\b")


def _link(label: str, n: int) -> int:
    """0-based link index of a label joining two consecutive joints of an n-loop (either order)."""
    i, j = (int(x) for x in label.split(",")) if "," in label else (int(label[0]), int(label[1:]))
    for first, second in ((i, j), (j, i)):
        if first % n + 1 == second:
            return first - 1
    raise ValueError(f"link {label} does not join consecutive joints of a {n}-joint loop")


def dh_formulas(conditions: tuple[str, ...], n: int) -> list[Formula]:
    """The conditions as formulas over ``a_k``, ``alpha_k``, ``d_k`` (``k`` from 0).

    Parameters
    ----------
    conditions : tuple of str
        Equations or equality chains in the paper's notation.
    n : int
        Joints of the loop.

    Returns
    -------
    list of Formula
        One formula per ``=`` of each chain.

    Examples
    --------
    >>> [f.text for f in dh_formulas(("a10,9 = a87 = 0",), 10)]
    ['a_8 = a_6', 'a_6 = 0']
    """

    def name(m: re.Match[str]) -> str:
        kind, label = m.group(1), m.group(2)
        k = int(label) - 1 if kind == "d" else _link(label, n)
        return f"{kind}_{k}"

    names = {f"{k}_{i}" for k in ("a", "alpha", "d") for i in range(n)}
    out = []
    for cond in conditions:
        text = _TERM.sub(name, cond.replace("^", "**").replace("S(", "sin("))
        text = re.sub(r"\(([^()]*(?:\([^()]*\)[^()]*)*)\)\*\*0\.5", r"sqrt(\1)", text)
        sides = [s.strip() for s in text.split("=")]
        out += [Formula.parse(f"{lhs} = {rhs}", names) for lhs, rhs in itertools.pairwise(sides)]
    return out


def draw_dh(formulas: list[Formula], n: int, rng: np.random.Generator) -> dict[str, float] | None:
    """Random DH parameters moved onto the formulas (None when the iteration does not converge).

    Parameters
    ----------
    formulas : list of Formula
        From :func:`dh_formulas`.
    n : int
        Joints of the loop.
    rng : numpy.random.Generator
        Source of the free parameters.

    Returns
    -------
    dict or None
        ``{"a_0": ..., "alpha_0": ..., "d_0": ..., ...}``.
    """
    keys = [f"{k}_{i}" for k in ("a", "alpha", "d") for i in range(n)]
    x = np.concatenate(
        [rng.uniform(0.4, 1.4, n), rng.uniform(0.4, np.pi - 0.4, n), rng.uniform(-0.8, 0.8, n)]
    )

    def residuals(v: np.ndarray) -> np.ndarray:
        env = dict(zip(keys, v.tolist(), strict=True))
        return np.array([f.residual(env) for f in formulas])

    h = 1e-7
    for _ in range(50):
        r = residuals(x)
        if not np.all(np.isfinite(r)):
            return None
        if np.abs(r).max(initial=0.0) < 1e-13:
            return dict(zip(keys, x.tolist(), strict=True))
        jac = np.column_stack([(residuals(x + h * e) - r) / h for e in np.eye(len(x))])
        x = x - np.linalg.lstsq(jac, r, rcond=1e-10)[0]
    return None


@dataclass(frozen=True)
class ReadingResult:
    """What one reading of an example measures.

    Attributes
    ----------
    reading : Reading
        The reading.
    draws, assembled : int
        Parameter sets drawn, and how many of them assemble.
    instantaneous_mobility, finite_mobility : int or None
        Of the first assembled draw (None when none assembles).
    idle_pairs, locked_joints : tuple
        Of that draw.
    certified : bool
        That draw moves with the example's mobility, no joint locked, no idle pair.
    residual : float
        Smallest closure error reached when nothing assembled (else 0).
    witness : dict or None
        That draw's axes (see :func:`~overcon_cli.kinematics.certify.to_witness`).
    """

    reading: Reading
    draws: int
    assembled: int
    instantaneous_mobility: int | None
    finite_mobility: int | None
    idle_pairs: tuple[tuple[int, int], ...]
    locked_joints: tuple[int, ...]
    certified: bool
    residual: float
    witness: dict[str, Any] | None = None

    @property
    def measures(self) -> str:
        """One sentence: what the reading measures."""
        if not self.assembled:
            return f"does not assemble (no closure in {self.draws} draws; smallest error {self.residual:.1e})"
        out = f"screw mobility {self.instantaneous_mobility}, finite {self.finite_mobility}"
        if self.idle_pairs:
            out += ", idle " + ", ".join(f"{i} ≡ {j}" for i, j in self.idle_pairs)
        if self.locked_joints:
            out += ", locked joints " + ", ".join(map(str, self.locked_joints))
        return out + (" (certified)" if self.certified else "")

    def to_record(self) -> dict[str, Any]:
        """Plain data (the reading, its conditions and measurement, the witness)."""
        return {
            "reading": self.reading.name,
            "note": self.reading.note,
            "conditions": list(self.reading.conditions),
            "draws": self.draws,
            "assembled": self.assembled,
            "instantaneous_mobility": self.instantaneous_mobility,
            "finite_mobility": self.finite_mobility,
            "idle_pairs": [list(p) for p in self.idle_pairs],
            "locked_joints": list(self.locked_joints),
            "certified": self.certified,
            "measures": self.measures,
            "witness": self.witness,
        }


def measure_reading(
    reading: Reading, n: int, expected: int, rng: np.random.Generator, draws: int = 3
) -> ReadingResult:
    """Build ``reading`` on ``draws`` random parameter sets and certify the first that assembles.

    Parameters
    ----------
    reading : Reading
        The reading.
    n : int
        Joints of the loop.
    expected : int
        The example's mobility.
    rng : numpy.random.Generator
        Source of every random choice.
    draws : int
        Parameter sets tried.

    Returns
    -------
    ReadingResult
    """
    formulas = dh_formulas(reading.conditions, n)
    assembled, best, first = 0, float("inf"), None
    for _ in range(draws):
        p = draw_dh(formulas, n, rng)
        if p is None:
            continue
        a, alpha, d = ([p[f"{k}_{i}"] for i in range(n)] for k in ("a", "alpha", "d"))
        found = close_dh_loop(a, alpha, d, rng, want=1, tries=25)
        best = min(best, found.residual)
        if not found.closures:
            continue
        assembled += 1
        if first is None:
            first = dh_axes(a, alpha, d, found.closures[0])
    if first is None:
        return ReadingResult(reading, draws, 0, None, None, (), (), False, best)
    c = certify(*first, expected, rng)
    return ReadingResult(
        reading,
        draws,
        assembled,
        c.instantaneous_mobility,
        c.finite_mobility,
        c.idle_pairs,
        c.locked_joints,
        c.certified,
        0.0,
        to_witness(*first, None),
    )
