"""Kinematic-chain graphs written and read with networkx's own formats.

>>> from overcon_cli.model.chain import is_isomorphic, loop_graph
>>> from overcon_cli.model.loop import Loop
>>> g = loop_graph(Loop.of(("P", 2), ("S", 3), ee_link=1))
>>> is_isomorphic(from_json(to_json(g)), g)
True
"""

from __future__ import annotations

import json
from typing import Any

import networkx as nx

__all__ = ["from_json", "to_json"]


def to_json(g: nx.Graph) -> str:
    """Serialise with networkx's ``node_link_data`` (keys sorted, stable)."""
    return json.dumps(nx.node_link_data(g, edges="edges"), sort_keys=True)


def from_json(text: str | dict[str, Any]) -> nx.Graph:
    """Inverse of :func:`to_json`."""
    data = json.loads(text) if isinstance(text, str) else text
    return nx.node_link_graph(data, edges="edges" if "edges" in data else "links")
