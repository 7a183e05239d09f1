"""3D animations of a loop moving along its motion (matplotlib; GIF, self-contained HTML, MP4).

Each frame is the loop's axes at one configuration.  Every joint axis is drawn as a short line
through its joint site, every link as a segment between the sites of its two joints; the sites are
the given points, except that joints sharing one point (an S block, a hinge triad) are moved along
their axis by a fixed fraction of the model size (chosen at the first frame and kept, so the
sites stay fixed in the links when the given points move with them).  The end-effector link is
thick orange, the ground link thick dark grey; the view limits are fixed over the motion.

Formats by extension: ``.gif`` (pillow writer), ``.html`` (one file, the frames embedded as
base64 PNG by :meth:`matplotlib.animation.Animation.to_jshtml`: opens offline, its buttons are
inline SVG icons that render with any font, optionally playing on open), ``.mp4`` (needs ffmpeg on
PATH; otherwise :class:`RuntimeError` names the alternatives). Each joint's number is drawn on the
joint itself, so it moves with it and stays readable in every frame.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib import animation
from numpy.typing import ArrayLike, NDArray

from overcon_cli.model.errors import ParameterError
from overcon_cli.model.loop import link_joints
from overcon_cli.model.text import plot_text
from overcon_cli.output.loop_view import (
    Frame,
    axis_segment,
    common_points,
    link_legs,
    loop_sites,
    rrrs_loop_frames,
)
from overcon_cli.output.player import html_document

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from overcon_cli.design.subjects import Subject

__all__ = ["animate_loop", "animate_rrrs", "animate_subject", "draw_frame", "loop_sites"]

FArray = NDArray[np.float64]
EE_COLOUR = "#dd6b20"
GROUND_COLOUR = "#2d3748"
LINK_COLOUR = "#4a78b5"
LEG_COLOURS = ("#2b6cb0", "#2f855a")
MOTOR_COLOUR = "#c53030"
AXIS_COLOUR = "#718096"
BALL_COLOUR = "#805ad5"
COMMON_COLOUR = "#6b46c1"
STILL_DPI = 130
SUFFIXES = (".gif", ".html", ".mp4")


class _Scene:
    """Artists for one loop drawn on a 3D axes; ``update(k)`` moves them to frame k."""

    def __init__(
        self,
        ax: Axes,
        sites: list[FArray],
        dirs: list[FArray | None],
        size: float,
        ee_link: int | None,
        ground_link: int | None,
        ball: set[int],
        labels: bool,
        given: list[FArray] | None = None,
        motors: Sequence[int] = (),
    ) -> None:
        self.sites, self.dirs, self.size = sites, dirs, size
        self.given = given
        n = len(sites[0])
        self.n = n
        self.half = 0.16 * size
        self.links: list[Any] = []
        leg_of = link_legs(n, ee_link, ground_link)
        for link in range(1, n + 1):
            if link == ee_link:
                kw: dict[str, Any] = {"color": EE_COLOUR, "lw": 5.0, "zorder": 5}
            elif link == ground_link:
                kw = {"color": GROUND_COLOUR, "lw": 7.0, "zorder": 4}
            else:
                colour = LEG_COLOURS[leg_of[link]] if link in leg_of else LINK_COLOUR
                kw = {"color": colour, "lw": 2.6, "zorder": 3}
            (ln,) = ax.plot([], [], [], solid_capstyle="round", **kw)
            self.links.append(ln)
        self.axes: list[Any] = []
        for j in range(n):
            if j + 1 in ball:
                (ln,) = ax.plot([], [], [], "o", ms=13, color=BALL_COLOUR, mec="k", zorder=6)
            else:
                (ln,) = ax.plot([], [], [], color=AXIS_COLOUR, lw=1.6, ls="-", zorder=2)
            self.axes.append(ln)
        self.pins: Any = ax.plot([], [], [], "o", ms=5, color="k", zorder=7)[0]
        self.motors = [j - 1 for j in motors if j not in ball]
        self.motor_pins: Any = ax.plot([], [], [], "o", ms=8, color=MOTOR_COLOUR, mec="k", zorder=8)[0]
        ax3: Any = ax
        self.texts: list[Any] = [
            ax3.text(0, 0, 0, str(j + 1), **_label_style(j in self.motors)) if labels else None
            for j in range(n)
        ]
        self.ball = ball
        self.common = common_points(given[0], size, ball) if given is not None else []
        self.centres: Any = ax.plot(
            [], [], [], "x", ms=9, mew=2.2, color=COMMON_COLOUR, zorder=8, label="common point"
        )[0]

    def update(self, k: int) -> list[Any]:
        s, d = self.sites[k], self.dirs[k]
        n = self.n
        for link in range(1, n + 1):
            a, b = s[link - 1], s[link % n]
            self.links[link - 1].set_data_3d([a[0], b[0]], [a[1], b[1]], [a[2], b[2]])
        for j in range(n):
            if j + 1 in self.ball or d is None:
                self.axes[j].set_data_3d([s[j, 0]], [s[j, 1]], [s[j, 2]])
            else:
                g = self.given[k][j] if self.given is not None else None
                a, b = axis_segment(s[j], d[j], g, self.half, self.size)
                self.axes[j].set_data_3d([a[0], b[0]], [a[1], b[1]], [a[2], b[2]])
            t = self.texts[j]
            if t is not None:  # the number sits on its joint, in every frame
                t.set_position((s[j, 0], s[j, 1]))
                t.set_3d_properties(s[j, 2], None)
        hinge = [j for j in range(n) if j + 1 not in self.ball and j not in self.motors]
        self.pins.set_data_3d(s[hinge, 0], s[hinge, 1], s[hinge, 2])
        m = self.motors
        self.motor_pins.set_data_3d(s[m, 0], s[m, 1], s[m, 2])
        if self.common and self.given is not None:
            c = np.array([self.given[k][idx[0]] for idx in self.common])
            self.centres.set_data_3d(c[:, 0], c[:, 1], c[:, 2])
        return [*self.links, *self.axes, self.pins, self.motor_pins, self.centres]


def _label_style(motor: bool) -> dict[str, Any]:
    """A joint number drawn on its joint: a small disc (red for a motor), the number inside."""
    face, text = (MOTOR_COLOUR, "white") if motor else ("white", "#1a202c")
    return {
        "fontsize": 8,
        "fontweight": "bold",
        "color": text,
        "ha": "center",
        "va": "center",
        "zorder": 10,
        "bbox": {"boxstyle": "circle,pad=0.25", "fc": face, "ec": "#1a202c", "lw": 0.8},
    }


def _figure(
    sites: list[FArray], dirs: list[FArray | None], size: float, title: str, elev: float, azim: float
) -> tuple[Figure, Axes]:
    fig = plt.figure(figsize=(6.4, 6.0))
    ax = fig.add_subplot(projection="3d")
    allp = [np.vstack(sites)]
    half = 0.16 * size
    for s, d in zip(sites, dirs, strict=False):
        if d is not None:
            allp += [s + half * d, s - half * d]
    P = np.vstack(allp)
    lo, hi = P.min(axis=0), P.max(axis=0)
    c, r = 0.5 * (lo + hi), 0.5 * float((hi - lo).max()) * 1.05
    ax.set_xlim(c[0] - r, c[0] + r)
    ax.set_ylim(c[1] - r, c[1] + r)
    ax.set_zlim(c[2] - r, c[2] + r)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.tick_params(labelsize=7)
    for pane in (ax.xaxis, ax.yaxis, ax.zaxis):
        pane.set_pane_color((0.97, 0.97, 0.98, 1.0))
    ax.set_title(plot_text(title), fontsize=12, parse_math=False, usetex=False)  # the user's text as typed
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.02, top=0.93)
    return fig, ax


def _legend(
    ax: Axes, ee: bool, ground: bool, ball: bool, legs: bool = False, motor: str = "", common: bool = False
) -> None:
    from matplotlib.lines import Line2D

    h = [Line2D([], [], color=LINK_COLOUR, lw=2.6, label="link")]
    if legs:
        h = [
            Line2D([], [], color=LEG_COLOURS[0], lw=2.6, label="leg 1"),
            Line2D([], [], color=LEG_COLOURS[1], lw=2.6, label="leg 2"),
        ]
    h.append(Line2D([], [], color=AXIS_COLOUR, lw=1.6, label="joint axis"))
    if motor:
        h.append(Line2D([], [], marker="o", ls="", ms=8, color=MOTOR_COLOUR, mec="k", label=motor))
    if ee:
        h.append(Line2D([], [], color=EE_COLOUR, lw=5, label="end effector"))
    if ground:
        h.append(Line2D([], [], color=GROUND_COLOUR, lw=5, label="ground"))
    if ball:
        h.append(
            Line2D([], [], marker="o", ls="", ms=10, color=BALL_COLOUR, mec="k", label="spherical joint")
        )
    if common:
        h.append(Line2D([], [], marker="x", ls="", ms=8, mew=2, color=COMMON_COLOUR, label="axes meet here"))
    ax.legend(handles=h, loc="upper left", fontsize=8, frameon=False)


def _save(
    fig: Figure, scene: _Scene, nframes: int, path: Path, fps: int, title: str, autoplay: bool = False
) -> Path:
    suffix = path.suffix.lower()
    if suffix not in SUFFIXES:
        plt.close(fig)
        raise ValueError(f"unsupported animation format {path.suffix!r}: use .gif, .html or .mp4")
    if suffix == ".mp4" and not animation.writers.is_available("ffmpeg"):
        plt.close(fig)
        raise RuntimeError("writing .mp4 needs ffmpeg on PATH (not found); write .gif or .html instead")
    anim = animation.FuncAnimation(fig, scene.update, frames=nframes, interval=1000 / fps, blit=False)
    try:
        if suffix == ".gif":
            anim.save(str(path), writer=animation.PillowWriter(fps=fps), dpi=80)
        elif suffix == ".mp4":
            anim.save(str(path), writer=animation.FFMpegWriter(fps=fps), dpi=100)
        else:
            fig.set_dpi(72)
            with matplotlib.rc_context({"animation.embed_limit": 200.0}):
                body = anim.to_jshtml(fps=fps, embed_frames=True, default_mode="loop")
            path.write_text(html_document(body, title, autoplay), encoding="utf-8")
    finally:
        plt.close(fig)
    return path


def _loop_scene(
    frames: Sequence[Frame],
    ee_link: int | None,
    ground_link: int | None,
    title: str,
    elev: float,
    azim: float,
    labels: bool,
    motors: Sequence[int] | None,
) -> tuple[Figure, _Scene]:
    sites, dirs, size = loop_sites(frames)
    n = len(sites[0])
    for nm, v in (("ee_link", ee_link), ("ground_link", ground_link)):
        if v is not None and not 1 <= v <= n:
            raise ValueError(f"{nm} must be in 1..{n}")
    if motors is None:
        motors = link_joints(ground_link, n)[::-1] if ground_link is not None else ()
    if any(not 1 <= j <= n for j in motors):
        raise ValueError(f"motors must be joints in 1..{n}, got {list(motors)}")
    fig, ax = _figure(sites, list(dirs), size, title, elev, azim)
    given = [np.asarray(f[0], dtype=float) for f in frames]
    scene = _Scene(ax, sites, list(dirs), size, ee_link, ground_link, set(), labels, given, motors)
    legs = bool(link_legs(n, ee_link, ground_link))
    _legend(
        ax,
        ee_link is not None,
        ground_link is not None,
        False,
        legs,
        "motor joint" if motors else "",
        bool(scene.common),
    )
    return fig, scene


def animate_loop(
    frames: Sequence[Frame],
    ee_link: int | None,
    path: str | Path,
    title: str = "",
    *,
    ground_link: int | None = None,
    motors: Sequence[int] | None = None,
    fps: int = 15,
    elev: float = 22.0,
    azim: float = -60.0,
    labels: bool = True,
    autoplay: bool = False,
) -> Path:
    """Animate a loop of revolute joints along a motion.

    Parameters
    ----------
    frames : sequence of (points, dirs)
        The axes (``(n, 3)`` points and directions) at each configuration, joints in loop order.
    ee_link : int
        End-effector link (link i joins joints i and i + 1), drawn thick orange.
    path : str or Path
        ``.gif``, ``.html`` (self-contained) or ``.mp4`` (needs ffmpeg).
    title : str
        Figure title.
    ground_link : int, optional
        Drawn thick dark grey.
    motors : sequence of int, optional
        The driven joints, marked red; default the two joints of the ground link.
    fps : int
        Frames per second.
    elev, azim : float
        Fixed 3D view.
    labels : bool
        Write each joint's number on the joint.
    autoplay : bool
        ``.html`` only: start playing when the page opens.

    Returns
    -------
    Path
        The written file.
    """
    fig, scene = _loop_scene(frames, ee_link, ground_link, title, elev, azim, labels, motors)
    return _save(fig, scene, len(frames), Path(path), fps, title, autoplay)


def _save_still(fig: Figure, path: str | Path) -> None:
    """Write a still picture; a failure that names no file (a full disk) names ``path``, so that
    the error of ``animate --still`` is about the still, not the animation."""
    try:
        fig.savefig(path, dpi=STILL_DPI)
    except OSError as exc:
        if exc.filename is None:
            exc.filename = str(path)
        raise
    finally:
        plt.close(fig)


def draw_frame(
    frames: Sequence[Frame],
    ee_link: int | None,
    path: str | Path,
    index: int = 0,
    title: str = "",
    *,
    ground_link: int | None = None,
    motors: Sequence[int] | None = None,
    elev: float = 22.0,
    azim: float = -60.0,
    labels: bool = True,
) -> Path:
    """One frame of :func:`animate_loop` as a still picture (same view limits; PNG/SVG/PDF)."""
    fig, scene = _loop_scene(frames, ee_link, ground_link, title, elev, azim, labels, motors)
    scene.update(index)
    path = Path(path)
    _save_still(fig, path)
    return path


def _rrrs_scene(lf: list[Frame], title: str, elev: float, azim: float) -> tuple[Figure, _Scene]:
    """The scene of an RRRS linkage: the ball drawn at its centre, hinge 1 the motor."""
    sites, dirs, size = loop_sites(lf)
    for s, f in zip(sites, lf, strict=False):  # the ball is drawn at its centre
        s[3] = np.asarray(f[0])[3]
    fig, ax = _figure(sites, [d.copy() for d in dirs], size, title, elev, azim)
    given = [np.asarray(f[0], dtype=float) for f in lf]
    scene = _Scene(ax, sites, list(dirs), size, None, 4, {4}, True, given, (1,))
    _legend(ax, False, True, True, motor="input hinge 1 (motor)", common=bool(scene.common))
    return fig, scene


def animate_rrrs(
    frames: Sequence[tuple[ArrayLike, ArrayLike, ArrayLike]],
    path: str | Path,
    title: str = "",
    *,
    fps: int = 15,
    elev: float = 22.0,
    azim: float = -60.0,
    still: str | Path | None = None,
    still_index: int = 0,
    autoplay: bool = False,
) -> Path:
    """Animate an RRRS linkage: frames of (hinge_points (3, 3), hinge_dirs (3, 3), ball_centre).

    The loop is hinge 1, 2, 3, ball; the ground link (ball to hinge 1) is dark grey, the ball a
    purple dot.  ``still`` also writes frame ``still_index`` as a picture; ``autoplay`` starts an
    ``.html`` animation when the page opens.
    """
    lf = rrrs_loop_frames(frames)
    if still is not None:
        fig, scene = _rrrs_scene(lf, title, elev, azim)
        scene.update(still_index)
        _save_still(fig, still)
    fig, scene = _rrrs_scene(lf, title, elev, azim)
    return _save(fig, scene, len(lf), Path(path), fps, title, autoplay)


def animate_subject(
    subject: Subject,
    path: str | Path,
    frames: int,
    *,
    ground: int | None = None,
    fps: int = 15,
    still: str | Path | None = None,
    autoplay: bool = False,
    motors: Sequence[int] | None = None,
) -> int:
    """Animate a resolved subject (:func:`overcon_cli.design.subjects.resolve`) along its motion.

    A loop moves from its certified witness as ``motor1`` turns through its range with the
    other motors held (:meth:`~overcon_cli.design.subjects.LoopSubject.configurations`; the
    recommended motors, or ``motors``), seen from ``ground`` (already checked; None for the
    default), its motors marked; an RRRS linkage turns through its range of alpha13. ``still``
    also writes the first frame (the configuration the MJCF export uses); ``autoplay`` starts
    an ``.html`` animation when it is opened.

    Returns
    -------
    int
        The number of frames written.
    """
    from overcon_cli.design.subjects import LoopSubject

    if isinstance(subject, LoopSubject):
        g = subject.drive_ground(ground)
        chosen = subject.motors(g, motors)
        fr = subject.frames(frames, g, chosen)
        head = f"{subject.id}: motor1 (joint {chosen[0]}) turning, ground link {g}"
        if still is not None:
            draw_frame(fr, subject.ee_link, still, 0, head, ground_link=g, motors=chosen)
        animate_loop(
            fr, subject.ee_link, path, head, ground_link=g, motors=chosen, fps=fps, autoplay=autoplay
        )
        return len(fr)
    if motors is not None and tuple(motors) != (1,):
        raise ParameterError("motors", None, "an RRRS linkage has one motor, on hinge 1")
    rf = subject.frames(frames)
    animate_rrrs(
        rf, path, f"RRRS {subject.id}: {subject.closure.verdict}", fps=fps, still=still, autoplay=autoplay
    )
    return len(rf)
