"""export, draw and animate through the command line: exit codes, files, one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml

from overcon_cli.cli import cli
from overcon_cli.design.rrrs_check import synthesize
from overcon_cli.design.subjects import resolve
from overcon_cli.kinematics.rrrs import RRRSParams
from overcon_cli.model.chain import is_isomorphic
from overcon_cli.output.graphs import read_graph

ID = "sg2-M4-P4S5-e1"  # n = 9, ee link 1, default ground 6 (ee DoF 4)
RIGID = RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 1.4, 0.6, 1.0, 1.0, 0.4, 0.7, name="rigid")
FAR = RRRSParams(0.2, 1.0, 0.3, 1.1, 0.5, 0.1, 0.6, 1.0, 10.0, 0.4, 0.7, name="far")  # cannot close


@pytest.fixture(scope="module")
def params(cat, tmp_path_factory) -> dict[str, str]:
    d = tmp_path_factory.mktemp("params")
    out = {}
    for key, p in (("mobile", synthesize(cat, "new-asymmetric")), ("rigid", RIGID), ("far", FAR)):
        f = d / f"{key}.yaml"
        f.write_text(yaml.safe_dump(p.to_mapping()))
        out[key] = str(f)
    return out


def _ok(res) -> None:
    assert res.exit_code == 0, res.stderr
    assert "Traceback" not in res.stderr


def _one_line_error(res, needle: str) -> None:
    assert res.exit_code == 2, (res.exit_code, res.stdout, res.stderr)
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("overcon: error: "), res.stderr
    assert needle in lines[0], lines[0]
    assert "Traceback" not in res.stderr


@pytest.mark.parametrize(
    ("name", "to"),
    [("g.graphml", None), ("g.gml", None), ("g.json", None), ("g.txt", "json"), ("g.gv", None)],
)
def test_export_graph_formats(cat, runner, tmp_path: Path, name: str, to: str | None) -> None:
    out = tmp_path / name
    args = ["export", ID, "-o", str(out), "--ground", "6"] + (["--to", to] if to else [])
    res = runner.invoke(cli, args)
    _ok(res)
    assert res.stdout == "" and f"wrote {out}" in res.stderr
    fmt = to or {"graphml": "graphml", "gml": "gml", "json": "json", "gv": "dot"}[name.split(".")[1]]
    if fmt == "dot":
        assert out.read_text().startswith(f'graph "{ID}" {{')
        return
    h = read_graph(fmt, out)
    assert is_isomorphic(h, resolve(cat, ID).graph(6))
    assert h.graph["id"] == ID and h.graph["mobility"] == 4 and h.graph["ground_link"] == 6


def test_export_to_stdout_and_rrrs_graph(runner, params) -> None:
    res = runner.invoke(cli, ["export", params["mobile"], "--to", "json", "-o", "-"])
    _ok(res)
    doc = json.loads(res.stdout)
    assert doc["graph"]["verdict"] == "mobile" and "new-asymmetric" in doc["graph"]["families"]
    assert sorted(e["kind"] for e in doc["edges"]) == ["R", "R", "R", "SPH"]


@pytest.mark.slow
def test_export_mjcf_needs_no_mujoco(cat, runner, tmp_path: Path, monkeypatch, params) -> None:
    monkeypatch.setitem(sys.modules, "mujoco", None)  # import mujoco would fail
    out = tmp_path / "model.xml"
    res = runner.invoke(cli, ["export", ID, "--to", "mjcf", "-o", str(out)])
    _ok(res)
    motors = resolve(cat, ID).motors(6)  # the recommended set of the default ground choice
    assert len(motors) == 4 and motors[0] in (6, 7)  # M = 4 motors, base-mounted first
    assert (
        "ground link 6" in res.stderr
        and f"joints {', '.join(map(str, motors[:3]))} and {motors[3]}" in res.stderr
    )
    root = ET.parse(out).getroot()
    assert root.tag == "mujoco" and root.get("model") == ID
    assert [a.get("joint") for a in root.find("actuator")] == [f"j{j}" for j in motors]
    assert [x.get("joint") for x in root.find("sensor")] == [f"j{j}" for j in motors]
    res = runner.invoke(cli, ["export", params["rigid"], "-o", str(tmp_path / "rigid.xml")])
    _ok(res)
    assert "motor on joint 1" in res.stderr


@pytest.mark.slow
def test_exported_files_load_in_mujoco(runner, tmp_path: Path, params) -> None:
    mujoco = pytest.importorskip("mujoco")
    for target, extra, nu in ((ID, ["--ground", "3"], 4), ("ex-9.1", [], 2), (params["mobile"], [], 1)):
        out = tmp_path / "m.xml"
        _ok(runner.invoke(cli, ["export", target, "-o", str(out), *extra]))
        m = mujoco.MjModel.from_xml_path(str(out))
        d = mujoco.MjData(m)
        mujoco.mj_forward(m, d)
        assert m.nu == nu and m.neq == 2
        gap = np.linalg.norm(d.site_xpos[m.eq_obj1id] - d.site_xpos[m.eq_obj2id], axis=1).max()
        assert gap < 1e-9 * m.stat.extent  # qpos0 closes the loop


@pytest.mark.slow
def test_draw(runner, tmp_path: Path) -> None:
    from PIL import Image

    png = tmp_path / "arch.png"
    res = runner.invoke(cli, ["draw", ID, "-o", str(png), "--ground", "6"])
    _ok(res)
    assert "ground link 6" in res.stderr
    im = np.asarray(Image.open(png).convert("L"), dtype=float)
    assert im.std() > 5 and (im < 128).mean() > 0.005
    svg = tmp_path / "arch.svg"
    _ok(runner.invoke(cli, ["draw", "sg-1", "-o", str(svg), "--ground", "none"]))
    assert "<svg" in svg.read_text()
    res = runner.invoke(cli, ["draw", ID, "-o", str(tmp_path / "auto.pdf")])
    _ok(res)
    assert "ground link 6" in res.stderr  # the default: the ground with the largest ee DoF


@pytest.mark.slow
def test_animate_bonding_and_rrrs(runner, tmp_path: Path, params) -> None:
    from PIL import Image

    gif, still = tmp_path / "m.gif", tmp_path / "m.png"
    res = runner.invoke(cli, ["animate", ID, "-o", str(gif), "--frames", "4", "--still", str(still)])
    _ok(res)
    with Image.open(gif) as im:
        assert im.format == "GIF" and im.n_frames == 4
    assert still.stat().st_size > 1000
    html = tmp_path / "r.html"
    _ok(runner.invoke(cli, ["animate", params["mobile"], "-o", str(html), "--frames", "3"]))
    text = html.read_text()
    assert text.count("data:image/png;base64") == 3 and "http" not in text


@pytest.mark.slow
def test_frames_follow_motor1_through_its_range_with_the_other_motors_held(cat, params) -> None:
    from overcon_cli.kinematics.screws import closure_and_jacobian, twists

    s = resolve(cat, ID)
    pts, dirs = s.geometry()
    motors = s.motors(6)
    configs = np.array(s.configurations(40))
    (lo, hi), *_ = s.motor_ranges(motors)
    assert len(configs) == 40 and lo == -1.0 and hi == 1.0  # motor1 turns 1 rad each way here
    m1 = configs[:, motors[0] - 1]
    step = np.abs(np.diff(m1)).max()  # the frames sample the stroke: its ends lie within a step
    assert step < 0.2 and 0 <= hi - m1.max() <= step and 0 <= m1.min() - lo <= step
    assert np.abs(configs[:, [j - 1 for j in motors[1:]]]).max() < 1e-9  # the other motors held
    xis = twists(pts, dirs)
    assert max(np.linalg.norm(closure_and_jacobian(xis, th)[0]) for th in configs) < 1e-9
    frames = s.frames(40)
    g = s.default_ground()
    for p, d in frames:  # the ground link's two joints stay where the witness has them
        np.testing.assert_allclose(p[[g - 1, g % s.n]], pts[[g - 1, g % s.n]], atol=1e-9)
        np.testing.assert_allclose(
            np.abs((d[[g - 1, g % s.n]] * dirs[[g - 1, g % s.n]]).sum(1)), 1, atol=1e-9
        )
    r = resolve(cat, params["mobile"])
    rf = r.frames(12)
    assert len(rf) == 12
    for hp, hd, c in rf:  # hinge 1 and the ball centre are fixed in the ground; links keep length
        np.testing.assert_allclose(hd[0], [0, 0, 1])
        np.testing.assert_allclose(c, [r.params.xc, r.params.yc, r.params.zc])
        assert abs(np.linalg.norm(hp[1] - hp[0]) - r.params.a24) < 1e-9


def _errors(params: dict[str, str], tmp: Path) -> list[tuple[list[str], str]]:
    x = str(tmp / "x.xml")
    return [
        (["export", "nope", "-o", x], "no bonding or catalog entry 'nope'"),
        (["export", "ee-3", "-o", x], "not a bonding, structural group"),
        (["export", ID, "-o", x, "--ground", "1"], "--ground 1: link 1 is the end effector"),
        (["export", ID, "-o", x, "--ground", "10"], "--ground 10: sg2-M4-P4S5-e1 has links 1..9"),
        (["export", ID, "-o", x, "--ground", "0"], "'--ground'"),
        (["export", "sg-1", "-o", x], "mobility 0"),
        (["export", "sg5-M2-L4P3-e1", "-o", x], "no certified geometry"),
        (["export", params["far"], "-o", x], "unassemblable"),
        (["export", str(tmp / "missing.yaml"), "-o", x], "file not found"),
        (["export", ID, "-o", str(tmp / "a.txt")], "cannot tell the format"),
        (["export", ID, "-o", str(tmp / "no" / "dir" / "a.json")], "cannot write"),
        (
            ["export", params["mobile"], "-o", x, "--ground", "2"],
            "--ground 2: an RRRS linkage is grounded at link 4",
        ),
        (["draw", ID, "-o", str(tmp / "a.jpg")], "unsupported picture format"),
        (["draw", ID, "-o", str(tmp / "a.png"), "--ground", "x"], "not a link number"),
        (["draw", ID, "-o", str(tmp / "a.png"), "--ground", "1"], "end effector"),
        (["draw", params["mobile"], "-o", str(tmp / "a.png")], "takes a bonding"),
        (["animate", params["rigid"], "-o", str(tmp / "a.gif")], "nothing moves"),
        (["animate", "sg-1", "-o", str(tmp / "a.gif")], "mobility 0"),
        (["animate", ID, "-o", str(tmp / "a.avi")], "unsupported animation format"),
        (["animate", ID, "-o", str(tmp / "a.gif"), "--frames", "1"], "'--frames'"),
        (["export", ID, "-o", x, "--motors", "1,2,3,4"], "--motors 1,2,3,4: not an admissible actuation set"),
        (
            ["export", ID, "-o", x, "--motors", "1,2,3"],
            "--motors 1,2,3: sg2-M4-P4S5-e1 has mobility 4, so it takes 4 motors, not 3",
        ),
        (["export", ID, "-o", x, "--motors", "1,1,2,3"], "--motors 1,1,2,3: must be distinct joints of 1..9"),
        (["export", ID, "-o", x, "--motors", "1,2,3,10"], "distinct joints of 1..9"),
        (["export", ID, "-o", x, "--motors", "a,b"], "comma-separated joint numbers"),
        (["export", ID, "-o", str(tmp / "g.json"), "--motors", "6,7,9,2"], "--motors is for --to mjcf"),
        (
            ["export", params["mobile"], "-o", x, "--motors", "2"],
            "--motors: an RRRS linkage has one motor, on hinge 1",
        ),
        (["draw", ID, "-o", str(tmp / "a.png"), "--ground", "none", "--motors", "6,7,9,2"], "needs a ground"),
        (["draw", ID, "-o", str(tmp / "a.png"), "--motors", "1,2,3,4"], "not an admissible"),
        (["animate", ID, "-o", str(tmp / "a.gif"), "--motors", "1,2,3,4"], "not an admissible"),
    ]


@pytest.mark.slow
def test_bad_input_is_one_line_and_exit_2(runner, tmp_path: Path, params) -> None:
    for args, needle in _errors(params, tmp_path):
        _one_line_error(runner.invoke(cli, args), needle)
    assert not (tmp_path / "x.xml").exists()


@pytest.mark.slow
def test_chosen_motors_are_driven_in_their_order(cat, runner, tmp_path: Path) -> None:
    out = tmp_path / "m.xml"
    res = runner.invoke(cli, ["export", ID, "-o", str(out), "--motors", "6,7,9,2"])
    _ok(res)
    assert "motors on joints 6, 7, 9 and 2" in res.stderr
    root = ET.parse(out).getroot()
    assert [a.get("joint") for a in root.find("actuator")] == ["j6", "j7", "j9", "j2"]


def test_actuation_is_in_the_json_of_show_and_enumerate(runner) -> None:
    res = runner.invoke(cli, ["show", ID, "--format", "json"])
    _ok(res)
    grounds = json.loads(res.stdout)["certification"]["ground_choices"]
    res = runner.invoke(cli, ["enumerate", "--ground", "--id", ID, "--format", "json"])
    _ok(res)
    (item,) = json.loads(res.stdout)["bondings"]
    assert item["ground_choices"] == grounds
    for g in grounds:
        a = g["actuation"]
        assert set(a) == {"motors", "min_sigma", "singular_at", "admissible_sets", "base_mounted"}
        assert len(a["motors"]) == 4 and a["admissible_sets"] == 100 and a["min_sigma"] > 0
        assert g["ee_singular_at"] == []


def test_mp4_without_ffmpeg(runner, tmp_path: Path) -> None:
    from matplotlib import animation

    if animation.writers.is_available("ffmpeg"):
        pytest.skip("ffmpeg present")
    _one_line_error(runner.invoke(cli, ["animate", ID, "-o", str(tmp_path / "m.mp4")]), "needs ffmpeg")


@pytest.mark.parametrize(("module", "name"), [("matplotlib", "matplotlib"), ("PIL", "pillow")])
def test_missing_plot_extra(runner, tmp_path: Path, monkeypatch, module: str, name: str) -> None:
    # import both for real first, so that hiding one does not leave the other half-imported
    pytest.importorskip("matplotlib.pyplot")
    pytest.importorskip("PIL.Image")
    monkeypatch.setitem(sys.modules, module, None)
    for cmd, out in (("draw", "a.png"), ("animate", "a.gif")):
        res = runner.invoke(cli, [cmd, ID, "-o", str(tmp_path / out)])
        _one_line_error(res, f"{cmd} needs {name}: pip install 'overcon[plot]'")


def test_help_stays_light() -> None:
    code = (
        "import sys\n"
        "from overcon_cli.cli import cli\n"
        "heavy = ['matplotlib', 'mujoco', 'overcon_cli.design.subjects', 'overcon_cli.output.mjcf',\n"
        "         'overcon_cli.output.animate', 'overcon_cli.output.draw']\n"
        "print([m for m in heavy if m in sys.modules])\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_rrrs_with_a_limited_range_is_exported_mid_range(cat, tmp_path: Path) -> None:
    # Bennett-spherical placement that closes only for alpha13 in about -93.4 .. -74.6 deg
    p = RRRSParams(
        0.3, 0.0, 0.0, 0.0, 0.8227666875830844, 0.4076605890282021, np.radians(125.09721625934066),
        np.radians(29.044058776219728), -0.8603502461482425, -0.09082827248544503, 0.607700921209589,
        name="limited",
    )  # fmt: skip
    f = tmp_path / "limited.yaml"
    f.write_text(yaml.safe_dump(p.to_mapping()))
    s = resolve(cat, str(f))
    ((lo, hi),) = s.closure.motion
    assert s.closure.verdict == "mobile" and not s.periodic and hi - lo < 20
    a13 = np.degrees(s.configuration()[0])
    assert lo + 5 < a13 < hi - 5 and s.residual() < 1e-12  # room to move both ways
    frames = s.frames(8)  # there and back over the whole range
    seen = [np.degrees(np.arctan2(hd[1][0], -hd[1][1])) for _, hd, _ in frames]  # e4 turns with alpha13
    assert len(frames) == 8 and abs(min(seen) - lo) < 1 and abs(max(seen) - hi) < 1


@pytest.mark.parametrize(
    "args",
    [
        ["export", ID, "-o", "{d}/x.graphml"],
        ["draw", ID, "-o", "{d}/a.png"],
        ["animate", ID, "--frames", "4", "-o", "{d}/a.gif"],
        pytest.param(["check-rrrs", "{mobile}", "--plot", "{d}/p.png"], marks=pytest.mark.slow),
        ["check-rrrs", "{mobile}", "--table", "{d}/t.csv"],
        ["synth-rrrs", "new-asymmetric", "-o", "{d}/p.yaml"],
    ],
)
def test_no_writer_creates_a_missing_directory(runner, tmp_path, args):
    pytest.importorskip("matplotlib")
    missing = tmp_path / "no" / "such"
    mobile = str(Path(__file__).resolve().parents[2] / "examples" / "mobile.yaml")
    res = runner.invoke(cli, [a.format(d=missing, mobile=mobile) for a in args])
    assert res.exit_code == 2 and not (tmp_path / "no").exists()
    assert len(res.stderr.strip().splitlines()) == 1 and "No such file or directory" in res.stderr
