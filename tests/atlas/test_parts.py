"""The atlas's parts without a browser: the 3-D figure, the animate HTML player, Table 2's printed
rows as measured, the index of a narrowed site, and the command line's refusals."""

from __future__ import annotations

import json

import numpy as np
import pytest

from overcon_cli.cli import cli
from overcon_cli.design.rrrs_families import holds
from overcon_cli.design.table2 import measure_printed_row, printed_placement
from overcon_cli.kinematics.se3 import leg_links
from overcon_cli.output.animate import animate_loop
from overcon_cli.output.atlas.files import script_json
from overcon_cli.output.atlas.scene import loop_figure, rrrs_figure
from overcon_cli.output.player import html_document


@pytest.fixture(scope="module")
def subject(cat):
    from overcon_cli.design.subjects import resolve

    return resolve(cat, "sg2-M4-P4S5-e1")


def _points(trace: dict) -> np.ndarray:
    return np.array(
        [[x, y, z] for x, y, z in zip(trace["x"], trace["y"], trace["z"], strict=True) if x is not None]
    )


def test_the_figure_has_one_frame_per_configuration_and_fixed_ranges(subject) -> None:
    g = subject.default_ground()
    frames = subject.frames(24, g)
    fig = loop_figure(frames, subject.ee_link, g, (), "t")
    assert len(fig["frames"]) == len(frames) == 24
    ranges = [fig["layout"]["scene"][f"{k}axis"]["range"] for k in "xyz"]
    for f in fig["frames"]:
        assert len(f["data"]) == len(fig["data"]) and f["traces"] == list(range(len(fig["data"])))
        for trace in f["data"]:
            p = _points(trace)
            for k, (lo, hi) in enumerate(ranges):
                assert (p[:, k] >= lo).all() and (p[:, k] <= hi).all()
    joints = next(t for t in fig["data"] if t["name"] == "joints")
    assert joints["text"] == [str(j) for j in range(1, subject.n + 1)]
    # the first frame's joints are the sites of the first configuration (labels sit on their joints)
    assert np.allclose(_points(fig["frames"][0]["data"][fig["data"].index(joints)]), _points(joints))


def test_links_are_coloured_by_leg_and_the_motors_marked(subject) -> None:
    g, n, ee = subject.default_ground(), subject.n, subject.ee_link
    fig = loop_figure(subject.frames(4, g), ee, g, (g % n + 1, g), "t")
    names = [t["name"] for t in fig["data"]]
    fwd, bwd = leg_links(n, g, ee)
    for name, links in (("leg 1", fwd), ("leg 2", bwd)):
        trace = fig["data"][names.index(name)]
        assert trace["x"].count(None) == len(links) - 1  # one segment per link of the leg
    assert "motors" in names and len(fig["data"][names.index("motors")]["x"]) == 2
    assert "motors" not in [t["name"] for t in loop_figure(subject.frames(4, g), ee, g, (), "t")["data"]]


def test_the_figure_json_has_fixed_bytes_and_nothing_to_break_a_script(subject) -> None:
    g = subject.default_ground()
    a = script_json(loop_figure(subject.frames(8, g), subject.ee_link, g, (), "</script><b>"))
    b = script_json(loop_figure(subject.frames(8, g), subject.ee_link, g, (), "</script><b>"))
    assert a == b and "<" not in a and ">" not in a
    assert json.loads(a)["layout"]["title"]["text"] == "</script><b>"
    assert "-0.0," not in a and "NaN" not in a


def test_an_rrrs_figure_marks_the_ball_and_the_input_hinge(cat) -> None:
    from overcon_cli.output.atlas.content import family_subject

    s = family_subject(cat, "new-asymmetric")
    fig = rrrs_figure(s.frames(20), "t")
    names = [t["name"] for t in fig["data"]]
    assert {"spherical joint", "motors", "ground"} <= set(names)
    assert len(fig["frames"]) == 20


@pytest.mark.slow
def test_the_animate_page_uses_svg_buttons_a_fixed_id_and_can_autoplay(tmp_path, subject) -> None:
    g = subject.default_ground()
    frames = subject.frames(4, g)
    one = animate_loop(
        frames, subject.ee_link, tmp_path / "a.html", "t", ground_link=g, autoplay=True
    ).read_text()
    two = animate_loop(
        frames, subject.ee_link, tmp_path / "b.html", "t", ground_link=g, autoplay=True
    ).read_text()
    assert one == two  # the same frames give the same bytes
    assert 'class="fa' not in one and one.count('<svg class="anim-icon"') == 9
    assert "animovercon.play_animation()" in one and "http" not in one
    still = animate_loop(frames, subject.ee_link, tmp_path / "c.html", "t", ground_link=g).read_text()
    assert "play_animation();},0)" not in still


def test_html_document_keeps_every_button_and_escapes_the_title() -> None:
    body = "".join(f'<button><i class="fa fa-{k}"></i></button>' for k in ("play", "pause", "plus", "minus"))
    doc = html_document(
        '<img id="_anim_img12ab">' + body + '<i class="fa fa-play fa-flip-horizontal"></i>', "<t>"
    )
    assert doc.count("<svg") == 5 and "fa-" not in doc and "<title>&lt;t&gt;</title>" in doc


@pytest.mark.parametrize(
    ("family", "verdict"),
    [
        ("bennett-spherical", "mobile"),
        ("harrisberger-sphero-orthogonal", "idle"),
        ("waldron-spherical-bennett", "rigid"),
    ],
)
def test_a_printed_table2_row_measures_as_docs_rrrs_says(cat, family, verdict) -> None:
    row = measure_printed_row(cat, family, wanted=2)
    assert row.verdicts and set(row.verdicts) == {verdict}, row
    assert row.to_record()["verdicts"] == list(row.verdicts)


def test_a_printed_placement_meets_every_printed_equation(cat) -> None:
    from overcon_cli.design.rrrs_families import synthesize

    fam = cat.family("new-asymmetric")
    found = [
        printed_placement(fam.published, synthesize(cat, fam.id), np.random.default_rng([0, t]))
        for t in range(12)
    ]
    placements = [p for p in found if p is not None]
    assert placements and all(holds(fam.published, p) for p in placements)


def test_atlas_refuses_a_file_and_a_foreign_directory_in_one_line(runner, tmp_path) -> None:
    (tmp_path / "mine.txt").write_text("x", encoding="utf-8")
    for target in (tmp_path, tmp_path / "mine.txt"):
        res = runner.invoke(cli, ["atlas", "-o", str(target)])
        assert res.exit_code == 2, res.output
        assert res.stderr.count("\n") == 1 and str(target) in res.stderr
    assert (tmp_path / "mine.txt").read_text(encoding="utf-8") == "x"


def test_atlas_is_listed_and_its_help_names_the_extra(runner) -> None:
    res = runner.invoke(cli, ["atlas", "--help"])
    assert res.exit_code == 0 and "atlas" in res.stdout
    assert "atlas" in runner.invoke(cli, ["--help"]).stdout


@pytest.mark.slow
def test_a_narrowed_site_lists_each_certified_bonding_once_then_every_example_and_family(cat) -> None:
    from overcon_cli.output.atlas.content import gather, index_rows

    site = gather(cat, use_cache=False, mobilities=[2], classes=["angular"])
    rows = index_rows(site)
    bondings = [r.id for r in rows if r.kind == "bonding"]
    assert len(bondings) == len(set(bondings)) == site.certified.counts()[2]["total"]
    assert [r.kind for r in rows] == ["bonding"] * len(bondings) + ["example"] * len(
        cat.example_manipulators
    ) + ["family"] * len(cat.rrrs_families)
