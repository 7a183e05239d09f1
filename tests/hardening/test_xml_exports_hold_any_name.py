"""Every XML document the tool writes stays well-formed and means what it meant, whatever text
a user's file holds (issue 20, cases 3-7).

* MJCF: a params ``name`` with ``-->`` left the model's comment (a geom MuJoCo loaded); ``--``
  made the document invalid; a control character or U+FFFE/U+FFFF gave a file no reader took.
* GraphML: the same characters in the graph's attributes.
* SVG of ``draw --title`` and of ``animate --still``: matplotlib keeps the text in comments.
* JUnit: names and messages of a check-rrrs batch, file names that are not UTF-8 included.

Each document is parsed back with a strict reader (``xml.dom.minidom``: expat refuses every
character XML 1.0 cannot hold), MJCF with MuJoCo's own loader, GraphML with networkx.
"""

from __future__ import annotations

import os
import xml.dom.minidom
from pathlib import Path

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from overcon_cli.cli import cli
from tests.conftest import examples
from tests.hardening.fuzz_support import good_documents, yaml_quote
from tests.hardening.support import HOSTILE_NAMES, hostile_text

BONDING = "sg4-M2-P3P4-e1"


def _in_yaml(name: str) -> bool:
    """A params file can hold the name: YAML holds no surrogate, the reader refuses NUL."""
    return not any("\ud800" <= c <= "\udfff" or c == "\x00" for c in name)


YAML_NAMES = [n for n in HOSTILE_NAMES if _in_yaml(n)]


def _params(tmp_path: Path, name: str, file: str = "p.yaml") -> Path:
    body = good_documents()[1][0].split("\n", 1)[1]  # bennett-spherical: a mobile RRRS linkage
    path = tmp_path / file
    path.write_text(f"name: {yaml_quote(name)}\n{body}", encoding="utf-8")
    return path


def _export(runner, tmp_path: Path, source: str, out: str) -> bytes:
    res = runner.invoke(cli, ["export", source, "-o", str(tmp_path / out)])
    assert res.exit_code == 0, res.stderr
    return (tmp_path / out).read_bytes()


def _shape(node: xml.dom.minidom.Element) -> list[object]:
    """The element tree without attribute values: tags, nesting and the names of the geoms."""
    out: list[object] = []
    for child in node.childNodes:
        if child.nodeType == child.ELEMENT_NODE:
            out.append(
                (child.tagName, child.getAttribute("name") if child.tagName == "geom" else "", _shape(child))
            )
        elif child.nodeType == child.COMMENT_NODE:
            out.append("comment")
    return out


@pytest.fixture(scope="module")
def benign_mjcf(tmp_path_factory):
    from click.testing import CliRunner

    d = tmp_path_factory.mktemp("benign")
    return _export(CliRunner(), d, str(_params(d, "plain")), "m.xml")


def _mjcf_is_the_benign_model(data: bytes, benign: bytes) -> None:
    doc = xml.dom.minidom.parseString(data)  # raises on anything that is not well-formed XML 1.0
    assert _shape(doc.documentElement) == _shape(xml.dom.minidom.parseString(benign).documentElement)
    mujoco = pytest.importorskip("mujoco")
    model, ref = (
        mujoco.MjModel.from_xml_string(data.decode()),
        mujoco.MjModel.from_xml_string(benign.decode()),
    )
    geoms = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, i) for i in range(model.ngeom)]
    assert geoms == [mujoco.mj_id2name(ref, mujoco.mjtObj.mjOBJ_GEOM, i) for i in range(ref.ngeom)]
    assert "injected" not in geoms and model.nbody == ref.nbody


@pytest.mark.parametrize("name", YAML_NAMES)
def test_an_mjcf_export_is_the_same_model_whatever_the_name(runner, tmp_path, benign_mjcf, name):
    data = _export(runner, tmp_path, str(_params(tmp_path, name)), "m.xml")
    _mjcf_is_the_benign_model(data, benign_mjcf)


@pytest.mark.slow
@settings(max_examples=examples(15))
@given(name=hostile_text().filter(_in_yaml))
@example(name="-->")
@example(name="x-")
def test_an_mjcf_comment_can_never_be_left(tmp_path_factory, benign_mjcf, name):
    from click.testing import CliRunner

    d = tmp_path_factory.mktemp("mjcf")
    _mjcf_is_the_benign_model(_export(CliRunner(), d, str(_params(d, name)), "m.xml"), benign_mjcf)


@pytest.mark.parametrize("name", YAML_NAMES)
def test_a_graphml_export_reads_back_with_any_name(runner, tmp_path, name):
    import networkx as nx

    data = _export(runner, tmp_path, str(_params(tmp_path, name)), "g.graphml")
    xml.dom.minidom.parseString(data)
    g = nx.read_graphml(tmp_path / "g.graphml", node_type=int)
    assert g.number_of_nodes() == 4 and g.number_of_edges() == 4 and g.graph["kind"] == "RRRS"


@pytest.mark.parametrize("out", ["g.graphml", "m.xml"])
def test_a_bonding_of_a_hostile_catalog_exports_well_formed_xml(runner, tmp_path, hostile_catalog, out):
    import networkx as nx

    res = runner.invoke(
        cli, ["--catalog", str(hostile_catalog), "export", BONDING, "-o", str(tmp_path / out)]
    )
    assert res.exit_code == 0, res.stderr
    doc = xml.dom.minidom.parse(str(tmp_path / out))
    if out.endswith(".graphml"):
        g = nx.read_graphml(tmp_path / out, node_type=int)
        assert g.number_of_nodes() == 7 and "\\x1b]0;pwned" in g.graph["notation"]
    else:
        assert len([n for n in doc.documentElement.childNodes if n.nodeType == n.COMMENT_NODE]) == 1


@pytest.mark.parametrize("title", [*HOSTILE_NAMES, "$x^$"])
@pytest.mark.slow
def test_a_drawn_svg_is_well_formed_whatever_the_title(runner, tmp_path, title):
    pytest.importorskip("matplotlib")
    res = runner.invoke(cli, ["draw", BONDING, "-o", str(tmp_path / "d.svg"), "--title", title])
    assert res.exit_code == 0, res.stderr
    xml.dom.minidom.parse(str(tmp_path / "d.svg"))


@pytest.mark.slow
@pytest.mark.parametrize("name", YAML_NAMES)
def test_an_animation_still_svg_is_well_formed_whatever_the_name(runner, tmp_path, name):
    pytest.importorskip("matplotlib")
    path = _params(tmp_path, name)
    res = runner.invoke(
        cli,
        [
            "animate",
            str(path),
            "-o",
            str(tmp_path / "a.gif"),
            "--frames",
            "2",
            "--still",
            str(tmp_path / "s.svg"),
        ],
    )
    assert res.exit_code == 0, res.stderr
    xml.dom.minidom.parse(str(tmp_path / "s.svg"))


def _hostile_files(tmp_path: Path) -> list[str]:
    paths = [str(_params(tmp_path, n, f"n{i}.yaml")) for i, n in enumerate(YAML_NAMES)]
    raw = os.fsencode(tmp_path) + b"/bad\xff\x01name.yaml"  # a file name that is not UTF-8
    with open(raw, "wb") as fh:
        fh.write(good_documents()[0][0].encode())
    return [*paths, os.fsdecode(raw), str(tmp_path / "missing \x1b]0;x\x07.yaml")]


def test_a_junit_report_is_well_formed_whatever_the_names(runner, tmp_path):
    files = _hostile_files(tmp_path)
    res = runner.invoke(cli, ["--format", "junit", "check-rrrs", "--samples", "360", *files])
    assert res.exit_code == 2, res.stderr  # the missing file
    doc = xml.dom.minidom.parseString(res.stdout_bytes)
    cases = doc.getElementsByTagName("testcase")
    assert len(cases) == len(files) and len(doc.getElementsByTagName("error")) == 1


@pytest.mark.slow
def test_a_plot_of_hostile_files_is_a_well_formed_svg(runner, tmp_path):
    pytest.importorskip("matplotlib")
    files = _hostile_files(tmp_path)[:-1]
    for k, group in enumerate((files[:1], files)):  # one file: three panels; several: a grid
        out = tmp_path / f"p{k}.svg"
        res = runner.invoke(cli, ["check-rrrs", "--samples", "360", "--plot", str(out), *group])
        assert res.exit_code == 0, res.stderr
        xml.dom.minidom.parse(str(out))


@given(st.text(max_size=30) | hostile_text())
def test_xml_text_is_text_every_xml_reader_takes(text):
    from xml.etree import ElementTree as ET

    from overcon_cli.model.text import xml_comment, xml_text

    el = ET.Element("e", a=xml_text(text))
    el.text = xml_text(text)
    el.append(ET.Comment(f" {xml_comment(text)} "))
    doc = xml.dom.minidom.parseString(ET.tostring(el, encoding="utf-8"))
    assert doc.documentElement.getAttribute("a") == xml_text(text)
    (comment,) = [n for n in doc.documentElement.childNodes if n.nodeType == n.COMMENT_NODE]
    assert comment.data == f" {xml_comment(text)} "
    assert xml_text(xml_text(text)) == xml_text(text)


@pytest.mark.parametrize("dims", [1, 2, 3])
def test_a_sweep_map_of_hostile_keys_is_a_well_formed_svg(cat, tmp_path, dims):
    """The map's title and axes name the family and its keys (catalog text): drawn as typed."""
    pytest.importorskip("matplotlib")
    from dataclasses import replace

    import numpy as np

    from overcon_cli.design.sweep import make_spec
    from overcon_cli.output.sweep_view import plot_map

    varies = ["alpha46=-170:170:3", "h=-1.2:1.2:2", "alpha24=10:20:2"][:dims]
    spec = make_spec(cat, "bennett-spherical", varies, samples=36)
    hostile = [replace(v, key=f"$x^$ {v.key} \x1b]0;x\x07 --\ufffe") for v in spec.varies]
    spec = replace(spec, family="$\\frac{$ \x01 -->", varies=tuple(hostile))
    plot_map(spec, np.zeros(spec.size, dtype=np.uint8), {"full-turn": spec.size}, tmp_path / "m.svg")
    xml.dom.minidom.parse(str(tmp_path / "m.svg"))
