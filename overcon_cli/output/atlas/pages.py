"""One atlas page each for a bonding, a Table 9 example and an RRRS family, with its files.

Each ``*_page`` function writes the page (from the jinja2 templates of this package) and its files
(drawing, downloads) under the site root and returns what it wrote; it needs nothing but its
subject, so the pages can be made in any order and in parallel.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from overcon_cli import __version__
from overcon_cli.output.atlas.content import (
    actuation,
    bonding_subject,
    files_dir,
    motors_text,
    recommended_motors,
)
from overcon_cli.output.atlas.files import Written, dumps, picture, script_json
from overcon_cli.output.atlas.scene import loop_figure, rrrs_figure

if TYPE_CHECKING:
    import jinja2

    from overcon_cli.design.subjects import LoopSubject
    from overcon_cli.output.atlas.content import SiteData

__all__ = ["FRAMES", "Nav", "bonding_page", "example_page", "family_page", "loop_page", "render"]

FRAMES = 40  #: frames of every 3-D motion
KIND_LABEL = {"bonding": "bonding", "example": "Table 9 example", "family": "RRRS family"}


@dataclass(frozen=True)
class Nav:
    """Links to the neighbouring pages of the same section (relative to the page)."""

    section: str
    prev: dict[str, str] | None = None
    next: dict[str, str] | None = None


@functools.lru_cache(maxsize=1)
def environment() -> jinja2.Environment:
    """The jinja2 environment of the package's templates (HTML-escaped, strict undefined)."""
    import jinja2

    return jinja2.Environment(
        loader=jinja2.PackageLoader("overcon_cli.output.atlas", "templates"),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
    )


def render(template: str, site: SiteData, root: str, **ctx: Any) -> str:
    """A page from ``template`` with the site-wide values (version, catalog digest, seed)."""
    base = {"version": __version__, "digest": site.catalog.digest, "seed": site.seed, "root": root}
    return environment().get_template(template).render(**{"nav": None, "plotly": False, **base, **ctx})


def _fmt(x: Any) -> str:
    if isinstance(x, float):
        return f"{x:.3g}" if x != 0 and (abs(x) < 1e-3 or abs(x) >= 1e4) else f"{x:.4g}"
    if isinstance(x, (list, tuple)):
        return ", ".join(_fmt(v) for v in x) if x else "none"
    return str(x)


def _certificate(s: LoopSubject) -> list[tuple[str, str]]:
    c = s.certification
    cert = dict(c.certificate)
    rows = [("certified", "yes" if c.certified else f"no: {c.reason}")]
    if "instantaneous_mobility" in cert:
        rank = s.n - int(cert["instantaneous_mobility"])
        rows += [
            ("expected mobility", _fmt(cert.get("expected_mobility", s.mobility))),
            ("screw rank at the witness", f"{rank} (n − rank = {s.n - rank})"),
            ("instantaneous mobility", _fmt(cert["instantaneous_mobility"])),
            ("finite mobility (along the path)", _fmt(cert.get("finite_mobility"))),
            ("path followed", f"{_fmt(cert.get('path_rad'))} rad"),
            ("bounded paths", _fmt(cert.get("bounded_paths", []))),
            ("largest closure residual", _fmt(cert.get("max_residual"))),
            ("locked joints", _fmt(cert.get("locked_joints", []))),
            ("idle pairs", _fmt(cert.get("idle_pairs", []))),
        ]
    rows += [("relation built under", c.relation or "none"), ("seed, trials", f"{c.seed}, {c.trials}")]
    return rows


def _where(points: Any) -> str:
    return ", ".join(p.describe() for p in points) if points else "nowhere"


def _grounds(s: LoopSubject, shown: int | None) -> list[dict[str, Any]]:
    out = []
    for g in s.certification.ground_choices:
        legs = [
            " ".join(map(str, leg)) + (" (self-motion)" if red else "")
            for leg, red in zip(g.legs, g.redundant, strict=True)
        ]
        a = actuation(s, g.ground)
        out.append(
            {
                "ground": g.ground,
                "leg1": legs[0],
                "leg2": legs[1],
                "ee_dof": g.ee_dof,
                "ee_singular": _where(g.ee_singular_at),
                "motors": motors_text(a.motors if a is not None else None),
                "on_ground": a.base_mounted if a is not None else "",
                "sigma": f"{a.min_sigma:.3g}" if a is not None else "",
                "singular": _where(a.singular_at) if a is not None else "",
                "admissible": a.admissible if a is not None else "",
                "shown": g.ground == shown,
            }
        )
    return out


def _drawing(out: Written, rel: str, s: LoopSubject, ground: int | None) -> None:
    """The architecture as ``overcon draw ID -o drawing.svg`` draws it (legs from ``ground``)."""
    from overcon_cli.output.draw import draw_subject

    picture(out, rel, lambda p: draw_subject(s, p, ground))


def _loop_downloads(out: Written, base: str, s: LoopSubject, ground: int | None) -> list[dict[str, str]]:
    from overcon_cli.output.graphs import graph_text
    from overcon_cli.output.mjcf import subject_mjcf

    record = {**s.certification.to_record(), "kind": s.kind, "class": s.cls, "joints": s.n}
    out.text(f"{base}/witness.json", dumps(record))
    out.text(f"{base}/graph.graphml", graph_text(s.graph(ground), "graphml"))
    items = [
        ("witness.json", "certificate and witness axes (as overcon verify --format json)"),
        ("graph.graphml", "the loop as a graph: links are nodes, joints edges (networkx, yEd, Gephi)"),
    ]
    if s.certified and s.mobility > 0:
        exp = subject_mjcf(s, ground)
        out.text(f"{base}/model.xml", exp.xml)
        items.append(
            (
                "model.xml",
                f"MuJoCo model (MJCF) at the witness, ground link {exp.ground_link}, a position actuator "
                f"on each recommended motor ({motors_text(exp.motors)})",
            )
        )
    name = base.rsplit("/", 1)[-1]
    return [
        {"href": f"{name}/{f}", "label": f, "size": out.size(f"{base}/{f}"), "what": what}
        for f, what in items
    ]


def _commands(s: LoopSubject) -> list[dict[str, str]]:
    seed = f" --seed {s.seed}" if s.seed else ""
    cmds = [
        (f"overcon verify {s.id}{seed}", "re-certifies the mobility with a fresh witness"),
        (f"overcon show {s.id}", f"the {KIND_LABEL[s.kind]}, its witness and ground choices in the terminal"),
    ]
    if s.certified and s.mobility > 0:
        cmds += [
            (f"overcon export {s.id}{seed} -o model.xml", "the MuJoCo model"),
            (f"overcon animate {s.id}{seed} -o motion.html --autoplay", "this motion as a stand-alone page"),
        ]
    return [{"cmd": c, "what": w} for c, w in cmds]


def _scene(s: LoopSubject, ground: int | None) -> tuple[str, str]:
    """The 3-D figure as script JSON and a note, or no figure and why."""
    if not (s.certified and s.mobility > 0):
        return "", "No certified motion to show."
    g = s.drive_ground(ground)  # the default ground, or link n for a loop without an end effector
    motors = recommended_motors(s, g) or ()
    frames = s.frames(FRAMES, g)  # driven by the recommended motors, as certified (and cached)
    fig = loop_figure(frames, s.ee_link, g, motors, f"{s.id}: certified motion, ground link {g}")
    held = motors_text(motors[1:]) if len(motors) > 1 else "none"
    drive = (
        f"motor 1 (joint {motors[0]}) turns out to the end of its range, back through the witness to "
        f"the other end and back, the other motors ({held}) held"
        if motors
        else "the certified motion"
    )
    note = (
        f"{len(frames)} closed configurations from the witness, grounded at link {g}: {drive} (as "
        "overcon animate and the MJCF model drive it). Motors are red; joints sharing one point are drawn "
        "moved along their axes, the × marks where those axes meet."
    )
    return script_json(fig), note


def _facts(s: LoopSubject, site: SiteData) -> list[tuple[str, str]]:
    rows = [("class", s.cls), ("mobility M", str(s.mobility)), ("joints n", str(s.n))]
    rows.append(("blocks", " – ".join(f"{b.kind} {list(b.joints)}" for b in s.loop.blocks)))
    if s.ee_link is not None:
        rows.append(("end-effector link", f"{s.ee_link} (joints {s.ee_link} and {s.ee_link % s.n + 1})"))
    if s.kind == "bonding":
        b = next(x for x in site.bondings if x.id == s.id)
        rows += [
            ("table and column", f"Table {b.table}, column {b.group.column}"),
            ("structural groups", ", ".join(f"{g.id} ({g.name})" for g in b.groups)),
            ("end-effector chain", b.chain.id),
        ]
    c = s.certification
    if c.ee_dof is not None:
        rows.append(("ee DoF (best ground)", f"{c.ee_dof} of {s.mobility}"))
    rows.append(("notation (ASCII)", s.notation_ascii))
    return rows


def loop_page(site: SiteData, s: LoopSubject, nav: Nav, out: Written, extra: dict[str, Any]) -> None:
    """A bonding's or an example's page and files (``extra``: more template values)."""
    kind = s.kind
    base = files_dir(kind, s.id)
    ground = s.default_ground() if s.certified else None
    _drawing(out, f"{base}/drawing.svg", s, ground)
    scene_json, scene_note = _scene(s, ground)
    relation = next((b.relation for b in site.bondings if b.id == s.id), None)
    ctx: dict[str, Any] = {
        "title": s.id,
        "page_class": kind,
        "kind_label": KIND_LABEL[kind],
        "id": s.id,
        "notation": s.notation,
        "lead": extra.pop("lead", ""),
        "drawing": f"{s.id}/drawing.svg",
        "drawing_caption": "The loop as a ring of joints, blocks boxed by kind; "
        + ("legs coloured from the ground link shown in 3-D." if ground is not None else "no ground link."),
        "facts": _facts(s, site),
        "scene_json": scene_json,
        "frames": FRAMES,
        "scene_note": scene_note,
        "plotly": bool(scene_json),
        "conditions_dh": list(s.conditions),
        "conditions_paper": list(s.conditions_paper),
        "paper_title": "The paper's form",
        "relation_text": relation.sentence if relation is not None else "",
        "condition_notes": [],
        "grounds": _grounds(s, ground),
        "mobility": s.mobility,
        "readings": [],
        "printed": [],
        "certificate": _certificate(s),
        "downloads": _loop_downloads(out, base, s, ground),
        "commands": _commands(s),
        "nav": nav,
        **extra,
    }
    out.text(f"{base}.html", render("bonding.html", site, "../", **ctx))


def bonding_page(site: SiteData, ident: str, nav: Nav, out: Written) -> None:
    """A certified bonding: its architecture, certified motion, conditions and certificate."""
    b = next(x for x in site.bondings if x.id == ident)
    article = "An" if b.group.cls[0] in "aeiou" else "A"
    lead = (
        f"{article} {b.group.cls} structural bonding of mobility {b.mobility}: {b.chain.id} bonded into "
        f"{b.group.id} ({b.group.name}), certified on a random witness geometry."
    )
    loop_page(site, bonding_subject(site, b), nav, out, {"lead": lead})


def example_page(site: SiteData, ident: str, nav: Nav, out: Written) -> None:
    """A Table 9 example: its printed conditions read literally and measured, and the project's
    construction (certified, or none)."""
    ex = site.catalog.example(ident)
    example = site.examples[ident]
    s = example.subject
    article = "An" if ex.cls[0] in "aeiou" else "A"
    built = (
        f"The 3-D view and the certificate are the project's certified construction of its blocks "
        f"under the relation {s.certification.relation} (overcon verify {ex.id} builds the same)."
        if s.certified
        else "No relation of the catalog builds its blocks: the project has no construction of it."
    )
    lead = (
        f"{ex.source} of the paper: {article.lower()} {ex.cls} manipulator of mobility {ex.mobility} from "
        f"{ex.group} and {ex.ee_chain} (decoding confidence: {ex.confidence}). Its printed conditions are "
        f"built literally, on random parameters, and measured below. {built}"
    )
    readings = [
        {
            "name": r.reading.name,
            "note": r.reading.note,
            "conditions": list(r.reading.conditions),
            "measures": r.measures,
        }
        for r in example.readings
    ]
    printed = [("printed notation", ex.notation), ("source", ex.source)]
    extra = {
        "lead": lead,
        "printed": printed,
        "readings": readings,
        "paper_title": "The paper's form (decoded)",
    }
    loop_page(site, s, nav, out, extra)


def _family_params(p: Any) -> list[tuple[str, str]]:
    rows = []
    for k, v in p.to_mapping("deg").items():
        if isinstance(v, str):
            continue
        unit = " deg" if k.startswith("alpha") else ""
        rows.append((k, f"{float(v):.6g}{unit}"))
    return rows


def _closure_rows(c: Any, fams: tuple[str, ...]) -> list[tuple[str, str]]:
    motion = ", ".join(f"{lo:.4g}° .. {hi:.4g}°" for lo, hi in c.motion) or "none"
    return [
        ("verdict", c.verdict),
        ("why", c.reason),
        ("input α13 closes on", motion),
        ("largest closure residual", _fmt(float(c.max_residual))),
        ("families it belongs to", ", ".join(fams) or "none"),
    ]


def family_page(site: SiteData, ident: str, nav: Nav, out: Written) -> None:
    """An RRRS family of Table 2: its genuine member moving, its closure, its printed row measured."""
    from overcon_cli.output.formats import params_yaml
    from overcon_cli.output.graphs import graph_text
    from overcon_cli.output.mjcf import subject_mjcf
    from overcon_cli.output.plots import plot_rrrs

    fam = site.catalog.family(ident)
    s, row = site.families[ident].subject, site.families[ident].printed
    base = files_dir("family", ident)
    picture(out, f"{base}/closure.svg", lambda p: plot_rrrs([(ident, s.closure)], p, title=fam.name))
    frames = s.frames(FRAMES)
    fig = rrrs_figure(frames, f"{fam.name}: hinge 1 turning (input), link 4 grounded")
    out.text(f"{base}/params.yaml", params_yaml(s.params))
    out.text(f"{base}/graph.graphml", graph_text(s.graph(), "graphml"))
    out.text(f"{base}/model.xml", subject_mjcf(s).xml)
    printed = [
        (
            "placements built",
            f"{len(row.verdicts)} meeting every printed equation to rounding ({row.tried} random starts)",
        ),
        ("measured", row.summary),
        *[
            (f"placement {k + 1}", f"{v}: {r}")
            for k, (v, r) in enumerate(zip(row.verdicts, row.reasons, strict=True))
        ],
        ("the member above meets the printed row", "yes" if row.member_meets_row else "no"),
    ]
    downloads = [
        ("params.yaml", "the member, for overcon check-rrrs / export / animate"),
        ("graph.graphml", "the linkage as a graph"),
        ("model.xml", "MuJoCo model (MJCF) at a closed configuration, hinge 1 motored"),
    ]
    turn = "a full turn of" if s.periodic else "out and back over the range of"
    ctx = {
        "title": fam.name,
        "page_class": "family",
        "id": ident,
        "name": fam.name,
        "notation": fam.notation,
        "lead": f"{fam.source}. {fam.note}",
        "scene_json": script_json(fig),
        "frames": len(frames),
        "scene_note": f"{len(frames)} closed configurations, {turn} the input α13; "
        "hinge 1 (red) is the motor, the ball purple.",
        "plotly": True,
        "params": _family_params(s.params),
        "closure": _closure_rows(s.closure, s.families),
        "plot": f"{ident}/closure.svg",
        "derived": [c.text for c in fam.derived],
        "published": [c.text for c in fam.published],
        "idle": [" and ".join(c.text for c in group) for group in fam.idle_if],
        "note": "Requires: " + "; ".join(fam.requires) if fam.requires else "",
        "printed": printed,
        "downloads": [
            {"href": f"{ident}/{f}", "label": f, "size": out.size(f"{base}/{f}"), "what": w}
            for f, w in downloads
        ],
        "commands": [
            {
                "cmd": f"overcon synth-rrrs {ident} -o p.yaml && overcon check-rrrs p.yaml",
                "what": "this member, checked",
            },
            {
                "cmd": "overcon check-rrrs params.yaml --plot closure.png",
                "what": "the download, checked and plotted",
            },
        ],
        "nav": nav,
    }
    out.text(f"{base}.html", render("family.html", site, "../", **ctx))
