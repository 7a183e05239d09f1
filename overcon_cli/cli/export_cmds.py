"""``overcon export``, ``draw`` and ``animate``: graphs, MuJoCo models, pictures and motions.

Heavy modules (numpy work, networkx writers, matplotlib) are imported inside the commands, so
``overcon --help`` stays fast.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

import click

from overcon_cli.cli import options
from overcon_cli.cli.options import common
from overcon_cli.cli.state import state

if TYPE_CHECKING:
    from overcon_cli.design.subjects import LoopSubject, Subject

__all__ = ["COMMANDS", "animate_cmd", "draw_cmd", "export_cmd"]

EXPORT_FORMATS = ("graphml", "gml", "json", "dot", "mjcf")
SUFFIX_FORMATS = {
    ".graphml": "graphml",
    ".gml": "gml",
    ".json": "json",
    ".dot": "dot",
    ".gv": "dot",
    ".xml": "mjcf",
    ".mjcf": "mjcf",
}
PICTURE_SUFFIXES = (".png", ".svg", ".pdf")
ANIMATION_SUFFIXES = (".gif", ".html", ".mp4")
PLOT_HINT = "pip install 'overcon[plot]'"
_LOOP_ONLY = (
    "'{command}' takes a bonding, structural group or example id; "
    "for an RRRS linkage use 'overcon animate' or 'overcon export'"
)

seed_option = options.seed_option("Seed of the certified witness geometry of a bonding.")
ground_option = click.option(
    "--ground",
    type=click.IntRange(min=1),
    default=None,
    metavar="LINK",
    help="Ground link (not the ee link); default: the certified ground choice with the largest ee DoF.",
)


def _target(ctx: click.Context, _: click.Parameter, value: str) -> str:
    if not value.strip():
        raise click.BadParameter("must be an id or a params file", ctx)
    return value


def _resolve(target: str, seed: int) -> Subject:
    from overcon_cli.design.subjects import resolve

    return resolve(state().catalog(), target, seed)


def _write_text(path: str, text: str) -> None:
    from overcon_cli.model.errors import OutputError

    if path == "-":
        sys.stdout.write(text)
        return
    try:
        Path(path).write_text(text, encoding="utf-8")
    except OSError as exc:
        raise OutputError(f"{path}: cannot write: {exc.strerror or exc}") from None


def _where(path: str) -> str:
    return "standard output" if path == "-" else path


def _need_plot(command: str) -> None:
    """matplotlib and pillow, or a DependencyError with the install hint."""
    from overcon_cli.model.errors import DependencyError

    for module, name in (("matplotlib", "matplotlib"), ("PIL", "pillow")):
        try:
            __import__(module)
        except ImportError:
            raise DependencyError(f"{command} needs {name}: {PLOT_HINT}") from None


def _suffix(path: str, allowed: tuple[str, ...], what: str) -> str:
    suffix = Path(path).suffix.lower()
    if suffix not in allowed:
        raise click.BadParameter(
            f"{path!r}: unsupported {what} format {suffix or '(none)'!r} (use {', '.join(allowed)})",
            param_hint="'-o'",
        )
    return suffix


def _saving(path: str, call: Any, *args: Any, **kwargs: Any) -> Any:
    """Run a picture writer; file-system failures become one-line OutputErrors (naming the file
    that failed, else ``path``)."""
    from overcon_cli.model.errors import OutputError

    try:
        return call(*args, **kwargs)
    except OSError as exc:
        raise OutputError(f"{exc.filename or path}: cannot write: {exc.strerror or exc}") from None


@click.command("export")
@click.argument(
    "target", metavar="ID|PARAMS.yaml", callback=_target, shell_complete=options.complete_ids_or_files
)
@click.option(
    "--to",
    "to",
    type=click.Choice(EXPORT_FORMATS),
    default=None,
    help="Format (default from the -o suffix: .graphml .gml .json .dot/.gv .xml/.mjcf).",
)
@options.output_file("Output file ('-' for stdout).", allow_dash=True)
@ground_option
@options.motors_option
@seed_option
@common
def export_cmd(
    target: str, to: str | None, out: str, ground: int | None, motors: tuple[int, ...] | None, seed: int
) -> None:
    """Export a bonding, group, example or RRRS linkage as a graph or a MuJoCo (MJCF) model.

    Graphs (graphml, gml, json with networkx's writers; dot): links are nodes (role, junction),
    joints are edges (joint number, kind P/S/T/L, or R/SPH for RRRS, and block); graph
    attributes carry the id, mobility, ee link, conditions (DH and paper), notation, relation and
    whether it is certified. mjcf: the certified witness geometry as a tree of bodies from the
    ground link, the loop cut at one joint and closed by <equality> constraints, a position
    actuator and a jointpos sensor on each of the M motors (the recommended set, or --motors;
    RRRS: hinge 1), each motor's range where it turns with the others held, contacts off.
    Writing MJCF does not need mujoco; open it with 'python -m mujoco.viewer --mjcf=FILE'.
    """
    fmt = to or SUFFIX_FORMATS.get(Path(out).suffix.lower())
    if fmt is None:
        raise click.UsageError(f"cannot tell the format from {out!r}: give --to {'|'.join(EXPORT_FORMATS)}")
    st = state()
    subject = _resolve(target, seed)
    g = subject.pick_ground(ground)
    if fmt == "mjcf":
        from overcon_cli.output.mjcf import motor_sentence, subject_mjcf

        exp = subject_mjcf(subject, g, motors=motors)
        _write_text(out, exp.xml)
        head = f"wrote {_where(out)}: MJCF of {subject.id}, ground link {exp.ground_link}"
        st.info(f"{head}, {motor_sentence(exp.motors)}")
        for m, lo, hi in exp.limited:
            why = "an actuation singularity with the other motors held"
            st.info(f"joint {m} turns {lo:+.3g}..{hi:+.3g} rad only ({why})")
        return
    if motors is not None:
        raise click.UsageError("--motors is for --to mjcf")
    from overcon_cli.design.subjects import LoopSubject
    from overcon_cli.output.graphs import graph_text

    graph = subject.graph(ground) if isinstance(subject, LoopSubject) else subject.graph()
    _write_text(out, graph_text(graph, fmt))
    st.info(
        f"wrote {_where(out)}: {fmt} graph of {subject.id} ({graph.number_of_nodes()} links, "
        f"{graph.number_of_edges()} joints)"
    )


def _loop_only(subject: Subject, command: str) -> LoopSubject:
    from overcon_cli.design.subjects import LoopSubject

    if not isinstance(subject, LoopSubject):
        raise click.UsageError(_LOOP_ONLY.format(command=command))
    return subject


def _draw_ground(value: str | None) -> int | str | None:
    if value is None or value == "auto":
        return None
    if value == "none":
        return "none"
    try:
        g = int(value)
    except ValueError:
        raise click.BadParameter(
            f"{value!r} is not a link number, 'auto' or 'none'", param_hint="'--ground'"
        ) from None
    if g < 1:
        raise click.BadParameter(f"{g} is not a link number (>= 1)", param_hint="'--ground'")
    return g


@click.command("draw")
@click.argument("ident", metavar="ID", callback=_target, shell_complete=options.complete_ids)
@options.output_file("Picture file: .png, .svg or .pdf.")
@click.option(
    "--ground",
    "ground_text",
    default=None,
    metavar="LINK|auto|none",
    help="Ground link to highlight with its two legs and the motors (auto: the certified ground with "
    "the largest ee DoF; none: the architecture only).",
)
@click.option("--title", default=None, help="Picture title (default: the id and the notation).")
@options.motors_option
@seed_option
@common
def draw_cmd(
    ident: str,
    out: str,
    ground_text: str | None,
    title: str | None,
    motors: tuple[int, ...] | None,
    seed: int,
) -> None:
    """Draw an architecture: the loop as a ring of joints, each block boxed and marked.

    Overline for parallel axes, parentheses for axes through one point, ⊥ for skew-perpendicular,
    braces for Bennett-type blocks; joint numbers, the end-effector link, and the ground link with
    the two legs and the M motor joints (those export --to mjcf drives). Needs matplotlib (the
    'plot' extra).
    """
    _suffix(out, PICTURE_SUFFIXES, "picture")
    _need_plot("draw")
    st = state()
    from overcon_cli.design.subjects import is_params_file

    if is_params_file(ident):
        raise click.UsageError(_LOOP_ONLY.format(command="draw"))
    subject = _loop_only(_resolve(ident, seed), "draw")
    choice = _draw_ground(ground_text)
    if choice == "none" and motors is not None:
        raise click.UsageError("--motors needs a ground link (not --ground none)")
    g = None if choice == "none" else subject.pick_ground(choice if isinstance(choice, int) else None)
    from overcon_cli.output.draw import draw_subject

    _saving(out, draw_subject, subject, out, g, title, motors)
    st.info(f"wrote {out}: {subject.id}" + (f", ground link {g}" if g is not None else ""))


@click.command("animate")
@click.argument(
    "target", metavar="ID|PARAMS.yaml", callback=_target, shell_complete=options.complete_ids_or_files
)
@options.output_file("Animation: .gif, .html (one self-contained file) or .mp4 (needs ffmpeg).")
@click.option(
    "--frames",
    type=click.IntRange(2, 400),
    default=40,
    show_default=True,
    help="Number of frames.",
)
@click.option("--fps", type=click.IntRange(1, 60), default=15, show_default=True, help="Frames per second.")
@click.option(
    "--still",
    type=click.Path(dir_okay=False),
    default=None,
    help="Also write the first frame (the exported configuration) as a picture (.png, .svg, .pdf).",
)
@click.option("--autoplay", is_flag=True, help="An .html animation starts playing when it is opened.")
@ground_option
@options.motors_option
@seed_option
@common
def animate_cmd(
    target: str,
    out: str,
    frames: int,
    fps: int,
    still: str | None,
    autoplay: bool,
    ground: int | None,
    motors: tuple[int, ...] | None,
    seed: int,
) -> None:
    """Animate a bonding (its certified witness geometry) or an RRRS linkage along its motion.

    A bonding moves from its witness configuration as motor1 turns through its range with the
    other motors held (the motors export --to mjcf drives, marked red), out and back both ways;
    an RRRS linkage turns through its range of alpha13. Axes are lines, links segments, the end
    effector orange, the ground dark. Needs matplotlib and pillow (the 'plot' extra).
    """
    suffix = _suffix(out, ANIMATION_SUFFIXES, "animation")
    if still is not None:
        _suffix(still, PICTURE_SUFFIXES, "picture")
    _need_plot("animate")
    from overcon_cli.model.errors import DependencyError

    if suffix == ".mp4":
        from matplotlib import animation

        if not animation.writers.is_available("ffmpeg"):
            raise DependencyError(
                "writing .mp4 needs ffmpeg on PATH (not found); write .gif or .html instead"
            )
    st = state()
    subject = _resolve(target, seed)
    g = subject.pick_ground(ground)
    from overcon_cli.output.animate import animate_subject

    count = _saving(
        out,
        animate_subject,
        subject,
        out,
        frames,
        ground=g,
        fps=fps,
        still=still,
        autoplay=autoplay,
        motors=motors,
    )
    st.info(f"wrote {out}: {count} frames of {subject.id}")


COMMANDS = [export_cmd, draw_cmd, animate_cmd]
