"""Graph export of real bondings: GraphML, GML and JSON read back by networkx, DOT as text."""

from __future__ import annotations

import re
from pathlib import Path
from typing import TYPE_CHECKING

import pytest

from overcon_cli.design.subjects import resolve
from overcon_cli.model.chain import graph_loop, is_isomorphic, rrrs_graph
from overcon_cli.model.errors import OutputError
from overcon_cli.output.graphs import GRAPH_FORMATS, graph_text, read_graph, write_graph

if TYPE_CHECKING:
    import networkx as nx

IDS = ["sg2-M4-P4S5-e1", "sg1-M2-S4S3-e2", "sg5-M3-L3P5-e1-m", "ex-9.1"]


def _edges(g: nx.Graph) -> dict[int, tuple[str, int, frozenset[int]]]:
    return {
        int(d["joint"]): (str(d["kind"]), int(d["block"]), frozenset((a, b)))
        for a, b, d in g.edges(data=True)
    }


def _scalar(v: object) -> object:
    return "; ".join(map(str, v)) if isinstance(v, list) else v


@pytest.mark.parametrize("fmt", ["graphml", "gml", "json"])
@pytest.mark.parametrize("ident", IDS)
def test_round_trip_is_isomorphic_with_tags(cat, tmp_path: Path, fmt: str, ident: str) -> None:
    s = resolve(cat, ident)
    ground = s.default_ground() or s.n  # an example has no ee link, so no ground choices
    g = s.graph(ground)
    f = tmp_path / f"g.{fmt}"
    write_graph(g, fmt, f)
    h = read_graph(fmt, f)
    assert is_isomorphic(h, g)  # joint kinds, link roles (ee, ground), junction tags
    assert _edges(h) == _edges(g)  # and the very same joint numbering and blocks
    assert {n: (d["role"], d["junction"]) for n, d in h.nodes(data=True)} == {
        n: (d["role"], d["junction"]) for n, d in g.nodes(data=True)
    }
    assert graph_loop(h) == s.loop.with_ground(ground)
    for key in ("id", "mobility", "ee_link", "relation", "notation", "ground_link"):
        assert h.graph[key] == g.graph[key], key
    want = g.graph["conditions"] if fmt == "json" else _scalar(g.graph["conditions"])
    assert h.graph["conditions"] == want and h.graph["conditions_paper"]
    assert bool(h.graph["certified"]) is s.certified
    assert h.graph["ee_link"] == (s.ee_link or "") and h.graph["mobility"] == s.mobility


def test_graph_attributes_of_a_bonding(cat) -> None:
    s = resolve(cat, "sg2-M4-P4S5-e1")
    a = s.graph().graph
    assert a["id"] == "sg2-M4-P4S5-e1" and a["mobility"] == 4 and a["ee_link"] == 1 and a["n"] == 9
    assert a["ee_joints"] == [1, 2] and a["certified"] is True and a["relation"] == "sp-equal-height"
    assert (
        a["conditions"][0] == "α12 = α23 = α34 = 0" and a["conditions_paper"][-1] == "d5 = d6 = d7 = d8 = d9"
    )
    assert a["notation_ascii"] == "[$*$$$]-($$$$$)"
    kinds = [d["kind"] for _, _, d in sorted(s.graph().edges(data=True), key=lambda e: e[2]["joint"])]
    assert kinds == ["P"] * 4 + ["S"] * 5


def test_rrrs_graph_round_trip(tmp_path: Path) -> None:
    g = rrrs_graph("rrrs", {"verdict": "mobile", "families": ["new-asymmetric"]})
    assert sorted(d["kind"] for _, _, d in g.edges(data=True)) == ["R", "R", "R", "SPH"]
    assert [n for n, d in g.nodes(data=True) if d["role"] == "ground"] == [4]
    for fmt in ("graphml", "gml", "json"):
        write_graph(g, fmt, tmp_path / f"r.{fmt}")
        h = read_graph(fmt, tmp_path / f"r.{fmt}")
        assert is_isomorphic(h, g) and _edges(h) == _edges(g) and h.graph["id"] == "rrrs"


_STMT = re.compile(
    r'^  (?:"(?:[^"\\]|\\.)*"="(?:[^"\\]|\\.)*";'  # graph attribute
    r'|\d+ \[(?:[a-z_]+="(?:[^"\\]|\\.)*"(?:, )?)+\];'  # node
    r'|\d+ -- \d+ \[(?:[a-z_]+="(?:[^"\\]|\\.)*"(?:, )?)+\];)$'  # edge
)


def test_dot_is_well_formed_text(cat) -> None:
    s = resolve(cat, "sg2-M4-P4S5-e1")
    g = s.graph(6)
    g.graph["tricky"] = 'a "quoted"\nline \\ end'
    text = graph_text(g, "dot")
    lines = text.splitlines()
    assert lines[0] == 'graph "sg2-M4-P4S5-e1" {' and lines[-1] == "}"
    assert all(_STMT.match(ln) for ln in lines[1:-1]), [ln for ln in lines[1:-1] if not _STMT.match(ln)]
    edges = [ln for ln in lines if " -- " in ln]
    nodes = [ln for ln in lines if re.match(r"^  \d+ \[", ln)]
    assert len(edges) == len(nodes) == 9
    assert 'fillcolor="orange"' in nodes[0] and 'fillcolor="gray80"' in nodes[5]  # ee 1, ground 6
    assert '"tricky"="a \\"quoted\\"\\nline \\\\ end";' in text


def test_errors_are_output_errors(tmp_path: Path) -> None:
    g = rrrs_graph("x")
    with pytest.raises(OutputError):
        graph_text(g, "svg")
    with pytest.raises(OutputError, match="cannot write"):
        write_graph(g, "json", tmp_path / "missing" / "g.json")
    with pytest.raises(OutputError, match="cannot read"):
        read_graph("json", tmp_path / "none.json")
    with pytest.raises(OutputError):
        read_graph("dot", tmp_path / "none.dot")
    assert set(GRAPH_FORMATS) == {"graphml", "gml", "json", "dot"}


@pytest.mark.parametrize("ident", ["sg2-M4-P4S5-e1", "ex-9.1"])
def test_plain_networkx_read_graphml_keeps_the_id_and_every_joint_is_revolute(
    cat, tmp_path: Path, ident: str
) -> None:
    """A user's ``networkx.read_graphml`` (not our reader) drops ``<graph id>``: the id is a graph
    data attribute too; each edge says ``joint_type: revolute`` beside its block's axis condition."""
    import networkx as nx

    s = resolve(cat, ident)
    f = tmp_path / "g.graphml"
    write_graph(s.graph(s.default_ground() or s.n), "graphml", f)
    h = nx.read_graphml(f, node_type=int)
    assert h.graph["subject_id"] == ident
    assert {d["joint_type"] for _, _, d in h.edges(data=True)} == {"revolute"}
    assert {d["kind"] for _, _, d in h.edges(data=True)} <= {"P", "S", "T", "L"}


def test_an_rrrs_graph_has_revolute_hinges_and_a_spherical_ball(tmp_path: Path) -> None:
    import networkx as nx

    f = tmp_path / "r.graphml"
    write_graph(rrrs_graph("g"), "graphml", f)
    h = nx.read_graphml(f)
    assert {d["kind"]: d["joint_type"] for _, _, d in h.edges(data=True)} == {
        "R": "revolute",
        "SPH": "spherical",
    }
    assert h.graph["subject_id"] == "g"
