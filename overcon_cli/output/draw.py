"""Architecture picture of a single loop: a ring of joints with its blocks boxed and marked.

Joints 1..n sit clockwise on a circle from the top; link ``i`` is the arc from joint ``i`` to joint
``i + 1``.  Each block of joints is boxed by an arc band tinted by kind and marked in the paper's
spirit: an overline for parallel axes (P), parentheses for axes through one point (S), a ``⊥``
between consecutive skew-perpendicular axes (T) and braces with a ``B`` for Bennett-type blocks
(L).  The end-effector link is drawn thick orange; with a ground link it is hatched and the two
legs (ground to end effector, both ways round) are coloured, their first joints (the motors)
filled red.  The notation string and ``n``/``M`` are written in the middle.

Uses matplotlib with the Agg backend; the format follows the file extension (.png, .svg, .pdf).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import matplotlib

matplotlib.use("Agg")
import itertools

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch, Polygon, Wedge

from overcon_cli.kinematics.se3 import leg_links, legs_from_ground
from overcon_cli.model.loop import link_joints
from overcon_cli.model.text import mathtext_text

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from numpy.typing import NDArray

    from overcon_cli.design.subjects import LoopSubject

__all__ = ["KIND_NAMES", "draw_architecture", "draw_subject", "notation_text"]

Blocks = Sequence[tuple[str, Sequence[int]]]

KIND_NAMES = {
    "P": "parallel axes",
    "S": "axes through one point",
    "T": "skew-perpendicular axes",
    "L": "Bennett-type (arbitrary)",
}
KIND_FILL = {"P": "#fbe3b8", "S": "#e2d8f3", "T": "#cdeee2", "L": "#f7d3d3"}
KIND_EDGE = {"P": "#b7791f", "S": "#6b46c1", "T": "#2c7a7b", "L": "#c53030"}
LEG_COLOURS = ("#2b6cb0", "#2f855a")
EE_COLOUR = "#dd6b20"
MOTOR_COLOUR = "#c53030"
LINK_GREY = "#8a8f98"
SUFFIXES = {".png", ".svg", ".pdf"}

R_RING = 1.0
R_IN, R_OUT = 0.80, 1.20
PAD = 0.36  # a block band reaches this far (in joint spacings) beyond its end joints
LIMIT = 1.62  # half the picture's width, in ring radii


def _check(blocks: Blocks, ee_link: int | None, ground_link: int | None) -> int:
    if not blocks:
        raise ValueError("no blocks")
    joints = [j for _, js in blocks for j in js]
    n = len(joints)
    if sorted(joints) != list(range(1, n + 1)):
        raise ValueError(f"the blocks must hold joints 1..{n} once each, got {joints}")
    for kind, js in blocks:
        if kind not in KIND_NAMES:
            raise ValueError(f"unknown block kind {kind!r} (P, S, T or L)")
        if len(js) < 1:
            raise ValueError("empty block")
        for a, b in itertools.pairwise(js):
            if b != a % n + 1:
                raise ValueError(f"block {kind}{list(js)} is not contiguous in loop order")
    if ee_link is not None and not 1 <= ee_link <= n:
        raise ValueError(f"ee_link must be in 1..{n}")
    if ground_link is not None and (not 1 <= ground_link <= n or ground_link == ee_link):
        raise ValueError(f"ground_link must be in 1..{n} and differ from ee_link")
    return n


def notation_text(blocks: Blocks, ee_link: int | None = None) -> str:
    r"""Matplotlib mathtext notation, blocks in loop order, the end-effector link as a bullet.

    P: overlined joints, S: parentheses, T: ``⊥`` between joints, L: braces.

    >>> notation_text([("S", [1, 2, 3]), ("P", [4, 5, 6, 7])], ee_link=2)
    '(1 2 • 3) – $\\overline{4\\;5\\;6\\;7}$'
    """
    parts = []
    for kind, js in blocks:
        toks: list[str] = []
        for i, j in enumerate(js):
            toks.append(str(j))
            if i < len(js) - 1:
                sep = "⊥" if kind == "T" else ""
                if ee_link == j:
                    sep += "•"
                if sep:
                    toks.append(sep)
        if kind == "P":
            body = "$\\overline{" + "\\;".join(t if t != "•" else "\\bullet" for t in toks) + "}$"
        else:
            body = " ".join(toks)
        parts.append({"P": body, "S": f"({body})", "T": body, "L": f"{{{body}}}"}[kind])
    return " – ".join(parts)


def _ang(u: float, n: int) -> float:
    """Angle (degrees) of loop position u (joint j at u = j - 1), clockwise from the top."""
    return 90.0 - 360.0 * u / n


def _xy(r: float, deg: float) -> tuple[float, float]:
    return r * math.cos(math.radians(deg)), r * math.sin(math.radians(deg))


def _arc(ax: Axes, r: float, u0: float, u1: float, n: int, **kw: Any) -> None:
    us = np.linspace(u0, u1, max(8, int(abs(u1 - u0) * 40)))
    th = np.radians([_ang(u, n) for u in us])
    ax.plot(r * np.cos(th), r * np.sin(th), solid_capstyle="round", **kw)


def _cap(kind: str, t: NDArray[np.float64]) -> NDArray[np.float64]:
    """Outward bulge of a band end cap (0 at the band edges) across the band, t in [-1, 1]:
    a parenthesis for S, a brace (cusp in the middle) for L, straight otherwise."""
    s = np.abs(t)
    if kind == "S":
        return 0.10 * (1 - t**2)
    if kind == "L":
        return 0.16 * np.where(
            s > 0.6,
            0.45 * (1 - ((s - 0.6) / 0.4) ** 2),
            np.where(s > 0.18, 0.45, 0.45 + 0.55 * np.clip(1 - s / 0.18, 0, 1) ** 1.5),
        )
    return np.zeros_like(t)


def _band(ax: Axes, kind: str, us: float, ue: float, n: int, **kw: Any) -> None:
    """Arc band from loop position us to ue, its end caps shaped by kind."""
    per_unit = n / (2 * math.pi * R_RING)  # loop-position units per unit length on the ring
    uo = np.linspace(us, ue, max(16, int((ue - us) * 40)))
    t = np.linspace(1.0, -1.0, 41)
    r_cap = 0.5 * (R_OUT + R_IN) + 0.5 * (R_OUT - R_IN) * t
    bulge = _cap(kind, t) * per_unit
    u_all = np.concatenate([uo, ue + bulge, uo[::-1], us - bulge[::-1]])
    r_all = np.concatenate([np.full_like(uo, R_OUT), r_cap, np.full_like(uo, R_IN), r_cap[::-1]])
    th = np.radians([_ang(x, n) for x in u_all])
    ax.add_patch(Polygon(np.column_stack([r_all * np.cos(th), r_all * np.sin(th)]), closed=True, **kw))


def _upright_text(ax: Axes, r: float, u: float, n: int, s: str, **kw: Any) -> None:
    x, y = _xy(r, _ang(u, n))
    ax.text(x, y, s, ha="center", va="center", **kw)


def _legs(n: int, ee_link: int | None, ground_link: int | None) -> tuple[dict[int, int], dict[int, int]]:
    """Leg (0 or 1) of each link strictly inside a leg and of each leg joint, ground to ee."""
    if ee_link is None or ground_link is None:
        return {}, {}
    links = leg_links(n, ground_link, ee_link)
    joints = legs_from_ground(n, ground_link, ee_link)
    return (
        {lk: li for li, ls in enumerate(links) for lk in ls},
        {j: li for li, js in enumerate(joints) for j in js},
    )


def _canvas() -> tuple[Figure, Axes]:
    fig = plt.figure(figsize=(7.0, 7.0))
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_xlim(-LIMIT, LIMIT)
    ax.set_ylim(-LIMIT, LIMIT)
    return fig, ax


def _block(ax: Axes, kind: str, js: Sequence[int], n: int, ee_link: int | None) -> None:
    """One block: its band, its marks (overline for P, ⊥ for T) and its label outside."""
    u0 = js[0] - 1
    u1 = u0 + len(js) - 1
    edge = KIND_EDGE[kind]
    lw = 2.0 if kind in ("S", "L") else 1.4
    _band(ax, kind, u0 - PAD, u1 + PAD, n, facecolor=KIND_FILL[kind], edgecolor=edge, lw=lw, zorder=1)
    if kind == "P":
        _arc(ax, R_OUT + 0.05, u0 - PAD + 0.02, u1 + PAD - 0.02, n, color="k", lw=2.8, zorder=3)
    if kind == "T":
        for i in range(len(js) - 1):
            _upright_text(
                ax, R_RING + 0.11, u0 + i + 0.5, n, "⊥", fontsize=15, color="k", zorder=5, fontweight="bold"
            )
    lab = ("B " if kind == "L" else "") + notation_text([(kind, js)], ee_link)
    deg = _ang(0.5 * (u0 + u1), n)
    x, y = _xy(R_OUT + 0.17, deg)
    c, s_ = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    ax.text(
        x,
        y,
        lab,
        fontsize=12,
        color=edge,
        fontweight="bold",
        zorder=5,
        ha="left" if c > 0.3 else "right" if c < -0.3 else "center",
        va="bottom" if s_ > 0.3 else "top" if s_ < -0.3 else "center",
    )


def _ground_link(ax: Axes, link: int, n: int) -> None:
    """The ground link: a hatched wedge with the word ``ground`` inside the ring."""
    ax.add_patch(
        Wedge(
            (0, 0),
            R_RING + 0.055,
            _ang(link, n),
            _ang(link - 1, n),
            width=0.11,
            facecolor="white",
            edgecolor="#333333",
            hatch="////",
            lw=1.0,
            zorder=2,
        )
    )
    _upright_text(
        ax, R_IN - 0.20, link - 0.5, n, "ground", fontsize=10, color="#333333", style="italic", zorder=5
    )


def _links(ax: Axes, n: int, ee_link: int | None, ground_link: int | None, leg_link: dict[int, int]) -> None:
    """Every link as an arc: the ground hatched, the end effector thick orange, legs coloured."""
    for link in range(1, n + 1):
        if link == ground_link:
            _ground_link(ax, link, n)
        elif link == ee_link:
            _arc(ax, R_RING, link - 1, link, n, color=EE_COLOUR, lw=9, zorder=3)
            _upright_text(
                ax,
                R_IN - 0.13,
                link - 0.5,
                n,
                "EE",
                fontsize=12,
                color=EE_COLOUR,
                fontweight="bold",
                zorder=5,
            )
        else:
            colour = LEG_COLOURS[leg_link[link]] if link in leg_link else LINK_GREY
            _arc(ax, R_RING, link - 1, link, n, color=colour, lw=4.5, zorder=3)


def _joints(ax: Axes, n: int, motors: Sequence[int], leg_joint: dict[int, int]) -> None:
    """Every joint as a numbered disc: motors filled red, leg joints rimmed in their leg's colour."""
    for j in range(1, n + 1):
        x, y = _xy(R_RING, _ang(j - 1, n))
        if j in motors:
            face, txt, edge = MOTOR_COLOUR, "white", "k"
        else:
            face, txt = "white", "k"
            edge = LEG_COLOURS[leg_joint[j]] if j in leg_joint else "k"
        ax.add_patch(Circle((x, y), 0.095, facecolor=face, edgecolor=edge, lw=2.0, zorder=6))
        ax.text(x, y, str(j), ha="center", va="center", fontsize=11, color=txt, fontweight="bold", zorder=7)


def _centre_lines(
    n: int, mobility: int | None, ee_link: int | None, ground_link: int | None, notes: Sequence[str]
) -> list[str]:
    info = [f"n = {n} joints", f"M = {n - 5 if mobility is None else mobility}"]
    if ee_link is not None:
        info.append(f"end effector: link {ee_link}")
    if ground_link is not None:
        info.append(f"ground: link {ground_link}")
    return info + list(notes)


def _legend(
    ax: Axes, blocks: Blocks, ee_link: int | None, ground_link: int | None, legs: bool, motors: bool
) -> None:
    """Block kinds in order of appearance, then the end effector, ground, legs and motors."""
    handles: list[object] = [
        Patch(facecolor=KIND_FILL[kind], edgecolor=KIND_EDGE[kind], label=f"{kind}: {KIND_NAMES[kind]}")
        for kind in dict.fromkeys(kind for kind, _ in blocks)
    ]
    if ee_link is not None:
        handles.append(Line2D([], [], color=EE_COLOUR, lw=6, label="end-effector link"))
    if ground_link is not None:
        handles.append(Patch(facecolor="white", edgecolor="#333333", hatch="////", label="ground link"))
    if legs:
        handles.append(Line2D([], [], color=LEG_COLOURS[0], lw=4, label="leg 1"))
        handles.append(Line2D([], [], color=LEG_COLOURS[1], lw=4, label="leg 2"))
    if motors:
        handles.append(
            Line2D(
                [],
                [],
                marker="o",
                ls="",
                markerfacecolor=MOTOR_COLOUR,
                markeredgecolor="k",
                markersize=11,
                label="motor joint",
            )
        )
    ax.legend(
        handles=handles,
        loc="upper center",
        ncol=2,
        fontsize=10,
        frameon=False,
        bbox_to_anchor=(0.5, 0.02),
        handlelength=2.2,
    )


def draw_architecture(
    blocks: Blocks,
    ee_link: int | None,
    path: str | Path,
    ground_link: int | None = None,
    motors: Sequence[int] | None = None,
    title: str | None = None,
    mobility: int | None = None,
    notes: Sequence[str] = (),
) -> Path:
    """Draw the loop as a ring of joints with its blocks boxed and marked.

    Parameters
    ----------
    blocks : sequence of (kind, joints)
        Blocks in loop order; kind is ``P``, ``S``, ``T`` or ``L``; the joints of a block are
        consecutive in the loop (``[6, 7, 1]`` is allowed), all blocks together hold 1..n.
    ee_link : int or None
        End-effector link (link i joins joints i and i + 1); None for a loop without one (a
        structural group), which then has no legs.
    path : str or Path
        Output file; ``.png``, ``.svg`` or ``.pdf``.
    ground_link : int, optional
        Ground link; hatched, and the two legs (ground to end effector, both ways round the loop)
        are coloured.
    motors : sequence of int, optional
        The driven joints, filled red; default, with a ground link and an end effector, the two
        joints of the ground link (each leg's first joint).
    title : str, optional
        Figure title (default: the notation).
    mobility : int, optional
        Shown in the middle; default ``n - 5``.
    notes : sequence of str
        More lines for the middle (for example the end effector's DoF).

    Returns
    -------
    Path
        The written file.
    """
    n = _check(blocks, ee_link, ground_link)
    path = Path(path)
    if path.suffix.lower() not in SUFFIXES:
        raise ValueError(f"unsupported picture format {path.suffix!r}: use .png, .svg or .pdf")
    leg_link, leg_joint = _legs(n, ee_link, ground_link)
    if motors is None:
        motors = link_joints(ground_link, n)[::-1] if leg_joint and ground_link is not None else ()
    if any(not 1 <= j <= n for j in motors):
        raise ValueError(f"motors must be joints in 1..{n}, got {list(motors)}")
    fig, ax = _canvas()
    for kind, js in blocks:
        _block(ax, kind, js, n, ee_link)
    _links(ax, n, ee_link, ground_link, leg_link)
    _joints(ax, n, motors, leg_joint)
    info = _centre_lines(n, mobility, ee_link, ground_link, notes)
    ax.text(0, 0, "\n".join(info), ha="center", va="center", fontsize=11, color="#333333", linespacing=1.6)
    head = title if title is not None else notation_text(blocks, ee_link)
    ax.set_title(head, fontsize=14, pad=4, usetex=False)  # mathtext: the notation's overlines
    _legend(ax, blocks, ee_link, ground_link, bool(leg_joint), bool(motors))
    fig.savefig(path, dpi=110, bbox_inches="tight", pad_inches=0.15)
    plt.close(fig)
    return path


def draw_subject(
    subject: LoopSubject,
    path: str | Path,
    ground: int | None,
    title: str | None = None,
    motors: Sequence[int] | None = None,
) -> Path:
    """Draw a resolved bonding, group or example, grounded at ``ground`` (checked; None: none).

    With a ground link the motors are marked: the recommended set of a certified loop (or
    ``motors``, when admissible), the ones ``export --to mjcf`` drives. The middle says the end
    effector's DoF at that ground (of M), or that the loop is a structural group or not
    certified; the title defaults to the id and the notation.
    """
    notes = []
    gc = subject.ground_choice(ground) if ground is not None else None
    if gc is not None:
        notes.append(f"ee DoF {gc.ee_dof} of {subject.mobility}")
    if subject.kind == "group":
        notes.append("structural group (Table 5)")
    elif not subject.certified:
        notes.append("not certified")
    blocks = [(b.kind, list(b.joints)) for b in subject.loop.blocks]
    if title is not None:  # the user's text, shown as typed (no mathtext, no control character)
        head = mathtext_text(title)
    else:
        head = f"{mathtext_text(subject.id)}:   " + notation_text(blocks, subject.ee_link)
    chosen: Sequence[int] = ()
    if ground is not None and (motors is not None or (subject.certified and subject.mobility >= 1)):
        chosen = subject.motors(ground, motors)
    return draw_architecture(
        blocks,
        subject.ee_link,
        path,
        ground_link=ground,
        motors=chosen,
        title=head,
        mobility=subject.mobility,
        notes=notes,
    )
