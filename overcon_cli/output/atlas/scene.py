"""The interactive 3-D view of a loop's motion: a plotly figure (data, layout, frames) as plain data.

The figure is built here as dicts and lists (no plotly import: the page loads plotly.js from the
site's assets and draws it). Each frame is the loop at one configuration of its certified motion:

* links are segments between joint sites, coloured by leg (ground to end effector, both ways
  round the loop), the end-effector link thick orange, the ground link thick dark grey;
* every joint axis is a short grey segment through its site
  (:func:`~overcon_cli.output.loop_view.axis_segment`: axes of a common point drawn to meet
  there, marked ``x``); joints sharing a point are moved along their axes as in ``overcon
  animate`` (:func:`~overcon_cli.output.loop_view.loop_sites`);
* each joint carries its number, drawn at the joint in every frame; motors are red, a spherical
  joint (RRRS) purple.

Coordinates are rounded to :data:`DIGITS` decimals and the view's ranges are fixed over the motion,
so the same frames give the same bytes.

>>> import numpy as np
>>> pts = np.array([[1.0, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [0, 0, 1]])
>>> dirs = np.tile([0.0, 0.0, 1.0], (5, 1))
>>> fig = loop_figure([(pts, dirs), (pts * 1.1, dirs)], ee_link=1, ground_link=3, motors=(4,))
>>> len(fig["frames"]), [t["name"] for t in fig["data"]][:4]
(2, ['leg 1', 'leg 2', 'end effector', 'ground'])
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from overcon_cli.output.animate import (
    AXIS_COLOUR,
    BALL_COLOUR,
    COMMON_COLOUR,
    EE_COLOUR,
    GROUND_COLOUR,
    LEG_COLOURS,
    LINK_COLOUR,
    MOTOR_COLOUR,
)
from overcon_cli.output.loop_view import axis_segment, common_points, link_legs, loop_sites, rrrs_loop_frames

__all__ = ["DIGITS", "loop_figure", "rrrs_figure"]

DIGITS = 5  #: decimals of every coordinate written
FArray = NDArray[np.float64]
Point = FArray | None  # None: a gap between segments


def _num(x: float) -> float:
    v = round(float(x), DIGITS)
    return 0.0 if v == 0.0 else v  # no "-0.0"


def _xyz(points: Sequence[Point]) -> dict[str, list[float | None]]:
    out: dict[str, list[float | None]] = {"x": [], "y": [], "z": []}
    for p in points:
        for k, key in enumerate("xyz"):
            out[key].append(None if p is None else _num(p[k]))
    return out


def _segments(pairs: Sequence[tuple[FArray, FArray]]) -> list[Point]:
    pts: list[Point] = []
    for a, b in pairs:
        pts += [a, b, None]
    return pts[:-1]


def _line(name: str, colour: str, width: float) -> dict[str, Any]:
    return {
        "type": "scatter3d",
        "mode": "lines",
        "name": name,
        "line": {"color": colour, "width": width},
        "hoverinfo": "skip",
    }


def _markers(name: str, colour: str, size: float, symbol: str = "circle") -> dict[str, Any]:
    return {
        "type": "scatter3d",
        "mode": "markers",
        "name": name,
        "marker": {"color": colour, "size": size, "symbol": symbol, "line": {"color": "#1a202c", "width": 1}},
        "hoverinfo": "skip",
    }


class _Layers:
    """The traces of one loop picture and how each is computed from a frame."""

    def __init__(
        self, n: int, ee: int | None, ground: int | None, motors: Sequence[int], ball: frozenset[int]
    ) -> None:
        leg_of = link_legs(n, ee, ground)
        self.links: dict[str, list[int]] = {
            "links": [],
            "leg 1": [],
            "leg 2": [],
            "end effector": [],
            "ground": [],
        }
        for link in range(1, n + 1):
            key = (
                "end effector"
                if link == ee
                else "ground"
                if link == ground
                else f"leg {leg_of[link] + 1}"
                if link in leg_of
                else "links"
            )
            self.links[key].append(link)
        self.n, self.ee, self.ground = n, ee, ground
        self.motors = [m for m in motors if m not in ball]
        self.ball = sorted(ball)

    def traces(self, common: bool) -> list[dict[str, Any]]:
        style = {
            "links": (LINK_COLOUR, 5),
            "leg 1": (LEG_COLOURS[0], 6),
            "leg 2": (LEG_COLOURS[1], 6),
            "end effector": (EE_COLOUR, 12),
            "ground": (GROUND_COLOUR, 14),
        }
        out = [_line(k, *style[k]) for k, v in self.links.items() if v]
        out.append(_line("joint axes", AXIS_COLOUR, 3))
        joints = _markers("joints", "#ffffff", 6)
        joints.update(
            mode="markers+text",
            text=[str(j) for j in range(1, self.n + 1)],
            textposition="top center",
            textfont={"size": 15, "color": "#1a202c"},
        )
        out.append(joints)
        if self.motors:
            out.append(_markers("motors", MOTOR_COLOUR, 9))
        if self.ball:
            out.append(_markers("spherical joint", BALL_COLOUR, 11))
        if common:
            out.append(_markers("axes meet here", COMMON_COLOUR, 6, "x"))
        tags = [t for t, link in (("end effector", self.ee), ("ground", self.ground)) if link is not None]
        if tags:
            out.append(
                {
                    "type": "scatter3d",
                    "mode": "text",
                    "name": "labels",
                    "text": tags,
                    "textposition": "bottom center",
                    "textfont": {"size": 12, "color": "#4a5568"},
                    "showlegend": False,
                    "hoverinfo": "skip",
                }
            )
        return out

    def frame(
        self, s: FArray, d: FArray, given: FArray, half: float, size: float, common: list[list[int]]
    ) -> list[dict[str, list[float | None]]]:
        n = self.n

        def ends(link: int) -> tuple[FArray, FArray]:
            return s[link - 1], s[link % n]

        out = [_xyz(_segments([ends(k) for k in v])) for v in self.links.values() if v]
        axes = [axis_segment(s[j], d[j], given[j], half, size) for j in range(n) if j + 1 not in self.ball]
        out.append(_xyz(_segments(axes)))
        out.append(_xyz(list(s)))
        if self.motors:
            out.append(_xyz([s[m - 1] for m in self.motors]))
        if self.ball:
            out.append(_xyz([s[b - 1] for b in self.ball]))
        if common:
            out.append(_xyz([given[g[0]] for g in common]))
        tags: list[Point] = [
            0.5 * (ends(link)[0] + ends(link)[1]) for link in (self.ee, self.ground) if link is not None
        ]
        if tags:
            out.append(_xyz(tags))
        return out


def _ranges(sites: list[FArray], dirs: list[FArray], half: float) -> list[list[float]]:
    allp = np.vstack([np.vstack([s, s + half * d, s - half * d]) for s, d in zip(sites, dirs, strict=True)])
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    c, r = 0.5 * (lo + hi), 0.5 * float((hi - lo).max()) * 1.12
    return [[_num(c[k] - r), _num(c[k] + r)] for k in range(3)]


def _layout(title: str, ranges: list[list[float]]) -> dict[str, Any]:
    axis = {"showbackground": True, "backgroundcolor": "#f7f8fa", "gridcolor": "#dde1e7", "zeroline": False}
    scene = {
        "aspectmode": "cube",
        "camera": {"eye": {"x": 1.15, "y": -1.15, "z": 0.7}},
        **{
            f"{k}axis": {**axis, "range": r, "title": {"text": k}} for k, r in zip("xyz", ranges, strict=True)
        },
    }
    return {
        "title": {"text": title, "font": {"size": 14}, "x": 0.5},
        "margin": {"l": 0, "r": 0, "t": 34, "b": 0},
        "legend": {"x": 0, "y": 1, "bgcolor": "rgba(255,255,255,0.75)", "font": {"size": 12}},
        "paper_bgcolor": "#ffffff",
        "scene": scene,
        "uirevision": "motion",
        "height": 560,
    }


def loop_figure(
    frames: Sequence[tuple[ArrayLike, ArrayLike]],
    ee_link: int | None,
    ground_link: int | None,
    motors: Sequence[int] = (),
    title: str = "",
    ball: frozenset[int] = frozenset(),
) -> dict[str, Any]:
    """A plotly figure of a loop moving through ``frames``: ``data`` (frame 0), ``layout``, ``frames``.

    Parameters
    ----------
    frames : sequence of (points, dirs)
        The axes (``(n, 3)`` points and directions) at each configuration, joints in loop order.
    ee_link, ground_link : int or None
        The end-effector and ground links (link i joins joints i and i + 1).
    motors : sequence of int
        Joints to mark as motors.
    title : str
        Figure title.
    ball : frozenset of int
        Joints that are spherical (drawn as a ball at the given point, no axis).

    Returns
    -------
    dict
        ``data``, ``layout`` and ``frames`` (named ``"0"``, ``"1"``, ...) for ``Plotly.newPlot``
        and ``Plotly.addFrames``.
    """
    sites, dirs, size = loop_sites(frames)
    given = [np.asarray(f[0], dtype=float) for f in frames]
    for s, g in zip(sites, given, strict=True):  # a ball is drawn at its centre
        for b in ball:
            s[b - 1] = g[b - 1]
    n = len(sites[0])
    half = 0.16 * size
    layers = _Layers(n, ee_link, ground_link, motors, ball)
    common = common_points(given[0], size, set(ball))
    per_frame = [
        layers.frame(s, d, g, half, size, common) for s, d, g in zip(sites, dirs, given, strict=True)
    ]
    data = [{**t, **xyz} for t, xyz in zip(layers.traces(bool(common)), per_frame[0], strict=True)]
    indices = list(range(len(data)))
    return {
        "data": data,
        "layout": _layout(title, _ranges(sites, dirs, half)),
        "frames": [{"name": str(k), "data": f, "traces": indices} for k, f in enumerate(per_frame)],
    }


def rrrs_figure(frames: Sequence[tuple[ArrayLike, ArrayLike, ArrayLike]], title: str = "") -> dict[str, Any]:
    """The figure of an RRRS linkage: hinges 1-3 and the ball (joint 4), grounded at link 4 (ball to
    hinge 1), hinge 1 the input (motor).

    Parameters
    ----------
    frames : sequence of (hinge_points (3, 3), hinge_dirs (3, 3), ball_centre (3,))
        The linkage at each configuration.
    title : str
        Figure title.

    Returns
    -------
    dict
        As :func:`loop_figure`.
    """
    return loop_figure(rrrs_loop_frames(frames), None, 4, (1,), title, frozenset({4}))
