"""The files of one atlas page: drawings, plots and downloads, written with fixed bytes.

Pictures come from the project's own writers (:func:`~overcon_cli.output.draw.draw_architecture`,
:func:`~overcon_cli.output.plots.plot_rrrs`) as SVG with text kept as text, matplotlib's ids
salted with a fixed string and the metadata block (date, matplotlib version) removed, so the same
subject gives the same bytes. Downloads are the tool's own exports: the certification record
(``overcon verify ID --format json``), the GraphML graph (``overcon export ID --to graphml``) and
the MJCF model (``overcon export ID --to mjcf``).

>>> dumps({"b": [1.0, -0.0], "a": "<x>"})
'{\\n "a": "<x>",\\n "b": [\\n  1.0,\\n  -0.0\\n ]\\n}\\n'
>>> script_json({"a": "</script>"})
'{"a":"\\\\u003c/script\\\\u003e"}'
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from collections.abc import Callable

__all__ = ["Written", "dumps", "picture", "script_json", "size_text"]

SVG_RC: dict[str, Any] = {"svg.fonttype": "none", "svg.hashsalt": "overcon-atlas"}
_METADATA = re.compile(r"\s*<metadata>.*?</metadata>", re.S)


def dumps(obj: Any) -> str:
    """JSON for a download: keys sorted, one space indent, a final newline."""
    return json.dumps(obj, sort_keys=True, indent=1, ensure_ascii=False, allow_nan=False) + "\n"


def script_json(obj: Any) -> str:
    """Compact JSON safe inside ``<script type="application/json">`` (no ``<``, ``>`` or ``&``)."""
    text = json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=False, allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def size_text(n: int) -> str:
    """``8.2 kB``-style size of a file.

    >>> size_text(950), size_text(8200), size_text(3_400_000)
    ('950 B', '8.2 kB', '3.4 MB')
    """
    if n < 1000:
        return f"{n} B"
    if n < 1_000_000:
        return f"{n / 1000:.1f} kB"
    return f"{n / 1_000_000:.1f} MB"


class Written:
    """The files one page wrote under the site root (relative path -> size in bytes)."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.sizes: dict[str, int] = {}

    def text(self, rel: str, text: str) -> int:
        """Write ``text`` (UTF-8, ``\\n`` line ends) at ``rel``; returns its size."""
        path = self.root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        data = text.encode("utf-8")
        path.write_bytes(data)
        self.sizes[rel] = len(data)
        return len(data)

    def size(self, rel: str) -> str:
        """The size of a file written, as text."""
        return size_text(self.sizes[rel])


def picture(out: Written, rel: str, draw: Callable[[Path], Any]) -> None:
    """Run a matplotlib writer into ``rel`` (an ``.svg``) with fixed ids and no metadata."""
    import matplotlib

    path = out.root / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    with matplotlib.rc_context(SVG_RC):  # type: ignore[arg-type]
        draw(path)
    out.text(rel, _METADATA.sub("", path.read_text(encoding="utf-8")))
