"""A small HTML table for the notebook view of a result (``_repr_html_``), every cell escaped.

>>> html_table([["M", 2], ["ee <DoF>", None]], caption="sg4 & co")[:62]
'<table><caption>sg4 &amp; co</caption><tr><th>M</th><td>2</td>'
>>> html_table([["ee <DoF>", None]])
'<table><tr><th>ee &lt;DoF&gt;</th><td>-</td></tr></table>'
>>> html_table([["name", "a\\x1b[2Jb"]])
'<table><tr><th>name</th><td>a\\\\x1b[2Jb</td></tr></table>'
>>> html_table([[1, 2]], header=["a", "b"])
'<table><tr><th>a</th><th>b</th></tr><tr><td>1</td><td>2</td></tr></table>'
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from overcon_cli.model.text import html_text

__all__ = ["html_table"]


def _cell(value: object) -> str:
    return "-" if value is None else html_text(str(value))


def html_table(
    rows: Iterable[Sequence[object]], header: Sequence[str] | None = None, caption: str | None = None
) -> str:
    """An HTML table: a header row, or (without one) rows whose first cell is a row label.

    Parameters
    ----------
    rows : iterable of sequences
        The rows; ``None`` is shown as ``-``.
    header : sequence of str, optional
        Column titles; without them each row's first cell is its label (``<th>``).
    caption : str, optional
        The table's caption.

    Returns
    -------
    str
        The table, every text HTML-escaped.
    """
    out = ["<table>"]
    if caption is not None:
        out.append(f"<caption>{_cell(caption)}</caption>")
    if header is not None:
        out.append("<tr>" + "".join(f"<th>{_cell(h)}</th>" for h in header) + "</tr>")
    for row in rows:
        cells = [f"<td>{_cell(v)}</td>" for v in row]
        if header is None and cells:
            cells[0] = f"<th>{_cell(row[0])}</th>"
        out.append("<tr>" + "".join(cells) + "</tr>")
    return "".join(out) + "</table>"
