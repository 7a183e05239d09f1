"""Kinematic chains as networkx graphs (links are nodes, joints are edges).

A single-loop chain of n revolute joints numbered 1..n has n links; link ``i`` joins joints ``i``
and ``i + 1`` (link ``n`` closes the loop to joint 1). Each joint (edge) carries its axis-condition
tag ``kind`` (P parallel, S one common point, T skew-perpendicular, L Bennett-type arbitrary) and
its ``block`` index; each link (node) carries its ``role`` (``ee`` for the end effector, ``ground``
or ``link``) and a ``junction`` tag when it joins two blocks.

>>> g = loop_graph("SSPPP", ee_link=None, junction="none")
>>> sorted(d["joint"] for _, _, d in g.edges(data=True))
[1, 2, 3, 4, 5]
>>> is_isomorphic(g, loop_graph("PPPSS", junction="none"))
True
"""

from __future__ import annotations

import json
from typing import Any, Sequence

import networkx as nx
from networkx.algorithms import isomorphism as iso

from overcon_cli.catalog import Block, StructuralGroup

_NODE_MATCH = iso.categorical_node_match(["role", "junction"], ["link", ""])
_EDGE_MATCH = iso.categorical_edge_match("kind", None)


def link_joints(link: int, n: int) -> tuple[int, int]:
    """The two joints a link joins.

    >>> link_joints(7, 7)
    (7, 1)
    """
    return (link, link % n + 1)


def joint_links(joint: int, n: int) -> tuple[int, int]:
    """The two links a joint connects (the link before it and the link after it)."""
    return ((joint - 2) % n + 1, joint)


def loop_graph(
    kinds: Sequence[str],
    ee_link: int | None = None,
    junction: str = "none",
    ground_link: int | None = None,
    blocks: Sequence[int] | None = None,
) -> nx.Graph:
    """Build the tagged graph of a single loop whose joints 1..n have the given kinds.

    Parameters
    ----------
    kinds : sequence of str
        Axis-condition tag of each joint in loop order.
    ee_link, ground_link : int, optional
        Link numbers of the end effector and of the ground.
    junction : str
        Tag given to links that join two different blocks.
    blocks : sequence of int, optional
        Block index of each joint; default: a new block wherever the kind changes.
    """
    n = len(kinds)
    if blocks is None:
        blocks, b = [], 0
        for i, k in enumerate(kinds):
            if i and k != kinds[i - 1]:
                b += 1
            blocks.append(b)
        if n > 1 and kinds[0] == kinds[-1] and blocks[-1] != 0:
            blocks = [0 if x == blocks[-1] else x for x in blocks]
    g = nx.Graph(n=n)
    for link in range(1, n + 1):
        j1, j2 = link_joints(link, n)
        role = "ee" if link == ee_link else "ground" if link == ground_link else "link"
        tag = junction if blocks[j1 - 1] != blocks[j2 - 1] else ""
        g.add_node(link, role=role, junction=tag, joints=[j1, j2])
    for j in range(1, n + 1):
        a, b = joint_links(j, n)
        g.add_edge(a, b, joint=j, kind=kinds[j - 1], block=blocks[j - 1])
    return g


def blocks_graph(blocks: Sequence[Block], ee_link: int | None = None, junction: str = "none") -> nx.Graph:
    """Graph of a loop given as blocks (joints numbered 1..n in loop order)."""
    n = sum(len(b.joints) for b in blocks)
    kinds, index = [""] * n, [0] * n
    for bi, b in enumerate(blocks):
        for j in b.joints:
            kinds[j - 1], index[j - 1] = b.kind, bi
    return loop_graph(kinds, ee_link=ee_link, junction=junction, blocks=index)


def group_graph(group: StructuralGroup) -> nx.Graph:
    """The 5R loop of a structural group (Table 5)."""
    return blocks_graph(group.blocks, junction=junction_tag(group))


def junction_tag(group: StructuralGroup) -> str:
    """Tag of links between the group's blocks; linear-angular groups keep their own relations."""
    return f"group:{group.id}" if group.junction == "group" else group.junction


def joint_kinds(g: nx.Graph) -> list[str]:
    """Joint kinds in joint order."""
    edges = sorted(g.edges(data=True), key=lambda e: e[2]["joint"])
    return [d["kind"] for _, _, d in edges]


def is_isomorphic(g1: nx.Graph, g2: nx.Graph) -> bool:
    """Isomorphism of tagged chains: joint kinds, link roles and junction tags must match."""
    return nx.is_isomorphic(g1, g2, node_match=_NODE_MATCH, edge_match=_EDGE_MATCH)


def automorphisms(g: nx.Graph) -> list[dict[int, int]]:
    """All tag-preserving automorphisms (as link maps)."""
    gm = iso.GraphMatcher(g, g, node_match=_NODE_MATCH, edge_match=_EDGE_MATCH)
    return list(gm.isomorphisms_iter())


def to_json(g: nx.Graph) -> str:
    """Serialise with ``node_link_data``.

    >>> g = loop_graph("PPSSS", ee_link=1)
    >>> is_isomorphic(from_json(to_json(g)), g)
    True
    """
    try:
        data = nx.node_link_data(g, edges="edges")
    except TypeError:  # networkx < 3.4
        data = nx.node_link_data(g)
    return json.dumps(data, sort_keys=True)


def from_json(text: str | dict[str, Any]) -> nx.Graph:
    """Inverse of :func:`to_json`."""
    data = json.loads(text) if isinstance(text, str) else text
    key = "edges" if "edges" in data else "links"
    try:
        return nx.node_link_graph(data, edges=key)
    except TypeError:  # networkx < 3.4
        return nx.node_link_graph(data, link=key)
