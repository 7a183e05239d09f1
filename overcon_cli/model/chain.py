"""Kinematic chains as networkx graphs: links are nodes, joints are edges.

Each joint (edge) carries its number ``joint``, its axis-condition tag ``kind`` (P, S, T, L) and
its ``block`` index; each link (node) carries its ``role`` (``ee``, ``ground`` or ``link``) and a
``junction`` tag when it joins two blocks. Graph attributes hold ``n``.

>>> from overcon_cli.model.loop import Loop
>>> g = loop_graph(Loop.of(("S", 2), ("P", 3)))
>>> sorted(d["joint"] for _, _, d in g.edges(data=True))
[1, 2, 3, 4, 5]
>>> is_isomorphic(g, loop_graph(Loop.of(("P", 3), ("S", 2))))
True
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import networkx as nx
from networkx.algorithms import isomorphism as iso

from overcon_cli.model.loop import Block, Loop, joint_links, link_joints

if TYPE_CHECKING:
    from collections.abc import Mapping

__all__ = [
    "automorphisms",
    "graph_loop",
    "is_isomorphic",
    "joint_kinds",
    "loop_graph",
    "rrrs_graph",
]

_NODE_MATCH = iso.categorical_node_match(["role", "junction"], ["link", ""])
_EDGE_MATCH = iso.categorical_edge_match("kind", None)


def loop_graph(loop: Loop, attrs: Mapping[str, Any] | None = None) -> nx.Graph:
    """The tagged graph of a single loop.

    Parameters
    ----------
    loop : Loop
        The loop.
    attrs : mapping, optional
        Extra graph attributes (id, mobility, conditions, ...).

    Returns
    -------
    networkx.Graph
        ``n`` nodes (links) and ``n`` edges (joints).

    Examples
    --------
    >>> from overcon_cli.model.loop import Loop
    >>> g = loop_graph(Loop.of(("S", 2), ("P", 3)), {"id": "x"})
    >>> g.number_of_nodes(), g.graph["n"], g.graph["id"]
    (5, 5, 'x')
    """
    n = loop.n
    g = nx.Graph(n=n, **dict(attrs or {}))
    for link in range(1, n + 1):
        j1, j2 = link_joints(link, n)
        g.add_node(link, role=loop.link_role(link), junction=loop.link_junction(link), joints=[j1, j2])
    for j in range(1, n + 1):
        a, b = joint_links(j, n)
        g.add_edge(a, b, joint=j, kind=loop.kinds[j - 1], block=loop.block_index[j - 1])
    return g


def graph_loop(g: nx.Graph) -> Loop:
    """Rebuild the :class:`Loop` a graph of :func:`loop_graph` describes.

    Parameters
    ----------
    g : networkx.Graph
        A graph built by :func:`loop_graph`.

    Returns
    -------
    Loop
        The loop with the graph's blocks, end-effector link, junction tag and ground link.

    Examples
    --------
    >>> lp = Loop.of(("P", 3), ("S", 4), ee_link=2, junction="none")
    >>> graph_loop(loop_graph(lp)) == lp
    True
    """
    edges = sorted(g.edges(data=True), key=lambda e: int(e[2]["joint"]))
    groups: dict[int, list[int]] = {}
    kinds: dict[int, str] = {}
    for _, _, d in edges:
        groups.setdefault(int(d["block"]), []).append(int(d["joint"]))
        kinds[int(d["block"])] = str(d["kind"])
    blocks = tuple(Block(kinds[b], tuple(js)) for b, js in sorted(groups.items()))
    roles = {str(d.get("role")): int(v) for v, d in g.nodes(data=True)}
    tags = {str(d.get("junction", "")) for _, d in g.nodes(data=True)} - {""}
    return Loop(blocks, roles.get("ee"), tags.pop() if tags else "none", roles.get("ground"))


def joint_kinds(g: nx.Graph) -> list[str]:
    """Joint kinds in joint order.

    Parameters
    ----------
    g : networkx.Graph
        A graph built by :func:`loop_graph`.

    Returns
    -------
    list of str
        The ``kind`` tag of each joint (edge), joints 1..n.

    Examples
    --------
    >>> from overcon_cli.model.loop import Loop
    >>> joint_kinds(loop_graph(Loop.of(("S", 2), ("P", 3))))
    ['S', 'S', 'P', 'P', 'P']
    """
    edges = sorted(g.edges(data=True), key=lambda e: int(e[2]["joint"]))
    return [str(d["kind"]) for _, _, d in edges]


def is_isomorphic(g1: nx.Graph, g2: nx.Graph) -> bool:
    """Isomorphism of tagged chains: joint kinds, link roles and junction tags must match.

    Parameters
    ----------
    g1, g2 : networkx.Graph
        Graphs built by :func:`loop_graph`.

    Returns
    -------
    bool
        Whether some link bijection maps one graph onto the other, keeping every tag.

    Examples
    --------
    >>> from overcon_cli.model.loop import Loop
    >>> is_isomorphic(loop_graph(Loop.of(("P", 3), ("S", 3))), loop_graph(Loop.of(("S", 3), ("P", 3))))
    True
    """
    return bool(nx.is_isomorphic(g1, g2, node_match=_NODE_MATCH, edge_match=_EDGE_MATCH))


def automorphisms(g: nx.Graph) -> list[dict[int, int]]:
    """All tag-preserving automorphisms (as link maps).

    Parameters
    ----------
    g : networkx.Graph
        A graph built by :func:`loop_graph`.

    Returns
    -------
    list of dict
        One ``{link: image link}`` map per automorphism, the identity included.

    Examples
    --------
    >>> from overcon_cli.model.loop import Loop
    >>> len(automorphisms(loop_graph(Loop.of(("P", 3), ("S", 3)))))
    2
    """
    gm = iso.GraphMatcher(g, g, node_match=_NODE_MATCH, edge_match=_EDGE_MATCH)
    return list(gm.isomorphisms_iter())


def rrrs_graph(name: str, attrs: dict[str, Any] | None = None) -> nx.Graph:
    """The graph of an RRRS linkage: links 1-4 (4 = ground), hinges 1-3 (``R``), ball 4 (``SPH``)."""
    g = nx.Graph(id=name, n=4, **dict(attrs or {}))
    for link in range(1, 5):
        g.add_node(link, role="ground" if link == 4 else "link", junction="", joints=[link, link % 4 + 1])
    for j in range(1, 5):
        a, b = (j - 2) % 4 + 1, j
        g.add_edge(a, b, joint=j, kind="SPH" if j == 4 else "R", block=0 if j < 4 else 1)
    return g
