"""Architecture drawings, animations and RRRS plots: files written, right format, not blank."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("matplotlib")
Image = pytest.importorskip("PIL.Image")

from overcon_cli.output.animate import animate_loop, draw_frame
from overcon_cli.output.draw import draw_architecture, notation_text
from overcon_cli.output.plots import BranchTrace, Trace, angle_runs, plot_rrrs
from tests.output.mockgeo import follow, loop_frames, ss_loop, stroke


def _not_blank(path: Path) -> None:
    im = np.asarray(Image.open(path).convert("L"), dtype=float)
    assert im.std() > 5 and (im < 128).mean() > 0.005


@pytest.mark.parametrize(
    "blocks,ee,ground",
    [
        ([("S", [1, 2, 3]), ("S", [4, 5, 6, 7])], 2, 5),
        ([("P", [1, 2, 3, 4, 5]), ("S", [6, 7, 8, 9, 10])], 3, None),
        ([("T", [1, 2, 3, 4]), ("L", [5, 6, 7])], 2, 6),
        ([("S", [6, 7, 1, 2]), ("P", [3, 4, 5])], 7, 4),
    ],
)
def test_draw_png_and_svg(tmp_path: Path, blocks: list, ee: int, ground: int | None) -> None:
    if ground is None:
        svg = draw_architecture(blocks, ee, tmp_path / "a.svg", ground_link=ground)
        text = svg.read_text()
        assert text.lstrip().startswith("<?xml") and "<svg" in text
    else:
        _not_blank(draw_architecture(blocks, ee, tmp_path / "a.png", ground_link=ground, title="t"))


def test_draw_rejects_bad_input(tmp_path: Path) -> None:
    with pytest.raises(ValueError):
        draw_architecture([("S", [1, 2, 3]), ("S", [5, 4, 6, 7])], 2, tmp_path / "a.png")
    with pytest.raises(ValueError):
        draw_architecture([("X", [1, 2, 3]), ("S", [4, 5, 6])], 2, tmp_path / "a.png")
    with pytest.raises(ValueError):
        draw_architecture([("S", [1, 2, 3]), ("S", [4, 5, 6])], 2, tmp_path / "a.jpg")
    with pytest.raises(ValueError):
        draw_architecture([("S", [1, 2, 3]), ("S", [4, 5, 6])], 2, tmp_path / "a.png", ground_link=2)


def test_notation_marks() -> None:
    assert notation_text([("S", [1, 2, 3]), ("T", [4, 5, 6])], 2) == "(1 2 • 3) – 4 ⊥ 5 ⊥ 6"
    assert notation_text([("L", [1, 2, 3])]) == "{1 2 3}"
    assert "\\overline" in notation_text([("P", [1, 2, 3])])


@pytest.fixture(scope="module")
def ss_frames() -> list:
    pts, dirs = ss_loop(4, 5, 0)
    th, res = follow(pts, dirs, 4, [3], stroke(1.0, 1), step=0.05)
    assert res < 1e-8
    return loop_frames(pts, dirs, th, 4)


@pytest.mark.slow
def test_animate_gif_html_and_still(tmp_path: Path, ss_frames: list) -> None:
    gif = animate_loop(ss_frames, 7, tmp_path / "m.gif", "S-S", ground_link=4)
    with Image.open(gif) as im:
        assert im.format == "GIF" and im.n_frames == len(ss_frames)
    html = animate_loop(ss_frames, 7, tmp_path / "m.html", "S-S").read_text()
    assert html.count("data:image/png;base64") == len(ss_frames)
    assert "http" not in html and "<script" in html  # nothing fetched: opens offline
    _not_blank(draw_frame(ss_frames, 7, tmp_path / "f.png", index=2, ground_link=4))


def test_animate_mp4_needs_ffmpeg(tmp_path: Path, ss_frames: list) -> None:
    from matplotlib import animation

    if animation.writers.is_available("ffmpeg"):
        pytest.skip("ffmpeg present")
    with pytest.raises(RuntimeError, match="ffmpeg"):
        animate_loop(ss_frames, 7, tmp_path / "m.mp4")
    with pytest.raises(ValueError):
        animate_loop(ss_frames, 7, tmp_path / "m.avi")


def test_angle_runs_gaps_and_unwrap() -> None:
    x = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    wrapped = (2 * x + np.pi) % (2 * np.pi) - np.pi
    closed = np.ones(200, bool)
    closed[50:60] = False
    y = angle_runs(wrapped, closed)
    assert np.isnan(y[50:60]).all() and np.isfinite(y[:50]).all()
    assert np.abs(np.diff(y[60:])).max() < 5  # no +-180 jumps inside a run
    assert np.abs(np.diff(y[:50])).max() < 5


def _trace(seed: int, frac: float) -> Trace:
    rng = np.random.default_rng(seed)
    x = np.linspace(0, 2 * np.pi, 120, endpoint=False)
    closed = x < frac * 2 * np.pi
    res = np.where(closed, 1e-15, 1e-2) * (1 + rng.random(120))
    br = BranchTrace((3 * x) % (2 * np.pi) - np.pi, np.sin(x), res, closed)
    return Trace(x, (br, BranchTrace(-br.alpha35, np.cos(x), res, closed)), 1e-9)


@pytest.mark.slow
def test_plots_per_file_and_small_multiples(tmp_path: Path) -> None:
    many = plot_rrrs(
        [("a.yaml", _trace(0, 0.6)), ("b.yaml", _trace(1, 0.3))], tmp_path / "p.png", layout="per-file"
    )
    assert [p.name for p in many] == ["p-1-a.png", "p-2-b.png"]
    _not_blank(many[0])
    grid = plot_rrrs([(f"f{i}.yaml", _trace(i, f)) for i, f in enumerate((1.0, 0.0))], tmp_path / "g.svg")
    assert "<svg" in grid[0].read_text()
    with pytest.raises(ValueError):
        plot_rrrs([], tmp_path / "x.png")


def test_draw_without_ee_link(tmp_path: Path) -> None:
    png = draw_architecture([("S", [1, 2, 3]), ("S", [4, 5])], None, tmp_path / "g.png", notes=["group"])
    _not_blank(png)


def test_angle_runs_centre_each_run() -> None:
    x = np.linspace(-np.pi, np.pi, 181)
    wrapped = np.angle(np.exp(1j * (-2 * x - 2.8)))  # turns twice, backwards
    y = angle_runs(wrapped, np.ones(181, bool))
    assert np.abs(np.diff(y)).max() < 5
    assert -180 < 0.5 * (y.min() + y.max()) <= 180


@pytest.mark.slow
def test_plots_of_real_closures_mark_isolated_assemblies(cat, tmp_path: Path) -> None:
    from overcon_cli.design.rrrs_check import synthesize
    from overcon_cli.kinematics.rrrs import RRRSParams, solve
    from overcon_cli.output.plots import _summary, _ticks

    mobile = solve(synthesize(cat, "bennett-spherical"), samples=360)
    rigid = solve(RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0, 1.0, 0.4, 0.7), samples=360)
    assert _summary(mobile) == "mobile: closes for every α13"
    assert _summary(rigid) == "rigid: closes only at α13 = -9.4°, 63.9°"
    assert _ticks(np.degrees(mobile.alpha13), 90).tolist() == [-180, -90, 0, 90, 180]
    grid = plot_rrrs([("m.yaml", mobile), ("r.yaml", rigid)], tmp_path / "g.png", title="RRRS loop closure")
    _not_blank(grid[0])
