"""Kinematic-chain graphs written and read with networkx's own formats (GraphML, GML, JSON),
and as Graphviz DOT.

Links are nodes, joints are edges carrying ``joint`` (its number), ``joint_type`` (what the joint
is: ``revolute``, or ``spherical`` for an RRRS linkage's ball), ``kind`` and ``block``. ``kind`` is
not a joint type but the axis condition of the joint's block: ``P`` parallel axes, ``S`` axes
through one point (a spherical *block* of revolute joints), ``T`` skew-perpendicular axes, ``L``
Bennett-type axes; ``R`` and ``SPH`` tag an RRRS linkage's hinges and ball. Nodes carry ``role``
(ee, ground, link) and ``junction``; graph attributes carry the id (also as the data attribute
``subject_id``, since ``networkx.read_graphml`` drops the ``<graph id>``), mobility, ee link and
conditions. Values that are lists become ``"; "``-joined strings, since GraphML and GML hold only
scalars.

>>> from overcon_cli.model.chain import is_isomorphic, loop_graph
>>> from overcon_cli.model.loop import Loop
>>> g = loop_graph(Loop.of(("P", 2), ("S", 3), ee_link=1))
>>> is_isomorphic(from_json(to_json(g)), g)
True
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import networkx as nx

from overcon_cli.model.errors import OutputError
from overcon_cli.model.text import json_text, terminal_text, xml_text

__all__ = [
    "GRAPH_FORMATS",
    "JOINT_TYPES",
    "exported",
    "from_json",
    "graph_text",
    "read_graph",
    "scalar_graph",
    "to_dot",
    "to_json",
    "write_graph",
]

GRAPH_FORMATS = ("graphml", "gml", "json", "dot")


def to_json(g: nx.Graph) -> str:
    """Serialise with networkx's ``node_link_data`` (keys sorted, stable; controls escaped)."""
    return json_text(json.dumps(nx.node_link_data(g, edges="edges"), sort_keys=True, ensure_ascii=False))


def from_json(text: str | dict[str, Any]) -> nx.Graph:
    """Inverse of :func:`to_json`."""
    data = json.loads(text) if isinstance(text, str) else text
    return nx.node_link_graph(data, edges="edges" if "edges" in data else "links")


def _scalar(v: Any, text: Callable[[str], str] = str) -> Any:
    if isinstance(v, (list, tuple)):
        return text("; ".join(str(x) for x in v))
    if v is None:
        return ""
    return text(v) if isinstance(v, str) else v


def scalar_graph(g: nx.Graph, text: Callable[[str], str] = str) -> nx.Graph:
    """A copy whose graph, node and edge attributes are all scalars (for GraphML and GML), each
    string passed through ``text`` (GraphML: :func:`~overcon_cli.model.text.xml_text`)."""
    h = nx.Graph()
    h.graph.update({k: _scalar(v, text) for k, v in g.graph.items()})
    for n, d in g.nodes(data=True):
        h.add_node(n, **{k: _scalar(v, text) for k, v in d.items()})
    for a, b, d in g.edges(data=True):
        h.add_edge(a, b, **{k: _scalar(v, text) for k, v in d.items()})
    return h


def _dot_quote(v: Any) -> str:
    s = terminal_text(str(v), keep="\n").replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{s}"'


def to_dot(g: nx.Graph) -> str:
    """Graphviz DOT text (networkx's DOT writer needs pydot; this one needs nothing).

    >>> from overcon_cli.model.chain import loop_graph
    >>> from overcon_cli.model.loop import Loop
    >>> print(to_dot(loop_graph(Loop.of(("P", 3), ("S", 3)))).splitlines()[0])
    graph "loop" {
    """
    name = g.graph.get("id", "loop")
    lines = [f"graph {_dot_quote(name)} {{"]
    for k, v in g.graph.items():
        lines.append(f"  {_dot_quote(k)}={_dot_quote(_scalar(v))};")
    for n, d in g.nodes(data=True):
        attrs = {k: _scalar(v) for k, v in d.items()}
        attrs.setdefault("label", f"link {n}")
        if d.get("role") == "ee":
            attrs.update(style="filled", fillcolor="orange")
        elif d.get("role") == "ground":
            attrs.update(style="filled", fillcolor="gray80")
        lines.append(f"  {n} [" + ", ".join(f"{k}={_dot_quote(v)}" for k, v in attrs.items()) + "];")
    for a, b, d in g.edges(data=True):
        attrs = {k: _scalar(v) for k, v in d.items()}
        attrs.setdefault("label", f"{d.get('joint', '')} {d.get('kind', '')}".strip())
        lines.append(f"  {a} -- {b} [" + ", ".join(f"{k}={_dot_quote(v)}" for k, v in attrs.items()) + "];")
    lines.append("}")
    return "\n".join(lines) + "\n"


JOINT_TYPES = {"SPH": "spherical"}
"""``joint_type`` of an edge by its ``kind``; every other joint is ``revolute``."""


def exported(g: nx.Graph) -> nx.Graph:
    """A copy of ``g`` as it is written: every edge with its ``joint_type``, the id also as
    ``subject_id`` (a graph data attribute that every reader keeps).

    Examples
    --------
    >>> from overcon_cli.model.chain import loop_graph
    >>> from overcon_cli.model.loop import Loop
    >>> h = exported(loop_graph(Loop.of(("P", 3), ("S", 3)), {"id": "x"}))
    >>> h.graph["subject_id"], {d["joint_type"] for _, _, d in h.edges(data=True)}
    ('x', {'revolute'})
    """
    h = g.copy()
    if "id" in h.graph:
        h.graph["subject_id"] = h.graph["id"]
    for _, _, d in h.edges(data=True):
        d["joint_type"] = JOINT_TYPES.get(str(d.get("kind")), "revolute")
    return h


def graph_text(g: nx.Graph, fmt: str) -> str:
    """The text of ``g`` (as :func:`exported` makes it) in ``graphml``, ``gml``, ``json`` or ``dot``
    (networkx's own writers)."""
    g = exported(g)
    if fmt == "graphml":
        return "\n".join(nx.generate_graphml(scalar_graph(g, xml_text), prettyprint=True)) + "\n"
    if fmt == "gml":
        return "\n".join(nx.generate_gml(scalar_graph(g))) + "\n"
    if fmt == "json":
        return to_json(g) + "\n"
    if fmt == "dot":
        return to_dot(g)
    raise OutputError(f"unknown graph format {fmt!r} (known: {', '.join(GRAPH_FORMATS)})")


def write_graph(g: nx.Graph, fmt: str, path: str | Path) -> None:
    """Write ``g`` as ``graphml``, ``gml``, ``json`` or ``dot``; a write failure is an OutputError."""
    text = graph_text(g, fmt)
    try:
        Path(path).write_text(text, encoding="utf-8")
    except OSError as exc:
        raise OutputError(f"{path}: cannot write: {exc.strerror or exc}") from None


def _graphml_id(text: str) -> str | None:
    """The ``id`` of the ``<graph>`` element (networkx writes the ``id`` attribute there)."""
    import xml.etree.ElementTree as ET

    root = ET.fromstring(text)
    for el in root.iter():
        if el.tag.rsplit("}", 1)[-1] == "graph":
            return el.get("id")
    return None


def read_graph(fmt: str, path: str | Path) -> nx.Graph:
    """Read a graph written by :func:`write_graph` (not DOT) back with networkx.

    GraphML keeps the graph's ``id`` as the id of its ``<graph>`` element; it is put back into the
    graph attributes. GML and GraphML turn lists into ``"; "``-joined strings (see
    :func:`scalar_graph`) and GML booleans into 0/1.
    """
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise OutputError(f"{path}: cannot read: {exc.strerror or exc}") from None
    if fmt == "graphml":
        g = nx.parse_graphml(text, node_type=int)
        gid = _graphml_id(text)
        if gid is not None:
            g.graph["id"] = gid
        for k in ("node_default", "edge_default"):
            if not g.graph.get(k):
                g.graph.pop(k, None)
        return g
    if fmt == "gml":
        return nx.parse_gml(text, destringizer=int)
    if fmt == "json":
        return from_json(text)
    raise OutputError(f"cannot read {fmt!r} graphs back")
