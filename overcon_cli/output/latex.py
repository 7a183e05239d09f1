"""LaTeX text: the paper's notation with real overlines, and tables.

The Unicode notation writes a parallel block as ``$̅$̅$̅`` (a combining overline on each joint);
LaTeX gets ``\\overline{\\$\\$\\$}``, ``⊥`` becomes ``\\perp`` and the end-effector mark ``•``
becomes ``\\bullet``.

>>> latex_notation("$\\u0305\\u2022$\\u0305$\\u0305-($$$)")
'$\\\\overline{\\\\$\\\\bullet\\\\$\\\\$}$-$(\\\\$\\\\$\\\\$)$'

Plain text is escaped by :func:`overcon_cli.model.text.latex_text` (re-exported here), text in
math mode by :func:`~overcon_cli.model.text.latex_math`: whatever a catalog holds, it is text.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from overcon_cli.model.text import LATEX_SYMBOLS, latex_math, latex_text

if TYPE_CHECKING:
    from overcon_cli.output.report import Column, Table

__all__ = ["PREAMBLE", "latex_cell", "latex_conditions", "latex_notation", "latex_table", "latex_text"]

_SYM = re.compile(r"(Sα|Cα|α|a|d)(\d+(?:,\d+)?)")
_SYM_TEX = {"Sα": r"S\alpha", "Cα": r"C\alpha", "α": r"\alpha", "a": "a", "d": "d"}

_MATH_IN = {**{k: v if k == "²" else v + " " for k, v in LATEX_SYMBOLS.items()}, "−": "-"}
_OVER = "\u0305"


def latex_notation(text: str) -> str:
    """The Unicode bonding notation as LaTeX math, overlines over runs of parallel axes."""
    out: list[str] = []
    i = 0
    while i < len(text):
        if text[i] == "$" and text[i + 1 : i + 2] == _OVER:  # a run of parallel joints
            run = []
            while i < len(text) and (text[i] == "$" or text[i] in "•⊥"):
                if text[i] == "$":
                    if text[i + 1 : i + 2] != _OVER:
                        break
                    run.append(r"\$")
                    i += 2
                else:
                    run.append(r"\bullet" if text[i] == "•" else r"\perp")
                    i += 1
            out.append("$\\overline{" + "".join(run) + "}$")
            continue
        if text[i] == "(":
            j = text.find(")", i)
            inner = text[i + 1 : j] if j > 0 else text[i + 1 :]
            body = latex_math(inner).replace("•", r"\bullet").replace("⊥", r"\perp")
            out.append(f"$({body})$")
            i = (j + 1) if j > 0 else len(text)
            continue
        ch = text[i]
        out.append({"$": r"$\$$", "•": r"$\bullet$", "⊥": r"$\perp$"}.get(ch) or latex_text(ch))
        i += 1
    return "".join(out)


def latex_conditions(text: str) -> str:
    r"""Joint-numbered conditions (``α12 = α23 = 0; d2 = 0``) as inline math, one per item.

    >>> print(latex_conditions("α12 = α23 = 0; a12/Sα12 = a23/Sα23"))
    $\alpha_{12} = \alpha_{23} = 0$; $a_{12}/S\alpha_{12} = a_{23}/S\alpha_{23}$
    >>> print(latex_conditions("a12 = 0}\\input{x}%"))
    $a_{12} = 0\}\backslash{}input\{x\}\%$
    """
    items = []
    for item in text.split("; "):
        body = _SYM.sub(lambda m: f"{_SYM_TEX[m.group(1)]}_{{{m.group(2)}}}", latex_math(item))
        body = "".join(_MATH_IN.get(ch, ch) for ch in body)
        items.append(f"${body}$")
    return "; ".join(items)


def latex_cell(text: str, kind: str) -> str:
    """A table cell: notation and conditions keep the paper's marks, the rest is escaped text."""
    if kind == "notation":
        return latex_notation(text)
    if kind == "conditions" and text:
        return latex_conditions(text)
    return latex_text(text).replace("\n", " ")


PREAMBLE = ("booktabs", "tabularx", "array")
"""The packages a table needs (``\\usepackage{booktabs,tabularx,array}``)."""
WIDE = 24
"""A column whose longest cell or header has more characters than this wraps (an ``X`` column)."""


def _wraps(c: Column, cells: list[str]) -> bool:
    return c.wrap != "never" or c.kind == "conditions" or max(map(len, [c.header, *cells])) > WIDE


def latex_table(t: Table) -> str:
    r"""A table that fits the text width: ``tabularx`` of ``\linewidth``, wide columns wrapping.

    Columns of short values (ids, numbers) keep their natural width; a column that may wrap, holds
    conditions, or has a cell longer than :data:`WIDE` characters becomes a ragged-right ``X``
    column that shares what is left of the line. Needs the packages of :data:`PREAMBLE`.

    Examples
    --------
    >>> from overcon_cli.output.report import Column, Table
    >>> t = Table("T", [Column("id"), Column("note", wrap="words")], [["a", "x " * 40]])
    >>> latex_table(t).splitlines()[3]
    '\\begin{tabularx}{\\linewidth}{l>{\\raggedright\\arraybackslash}X}'
    """
    rows = t.cells()
    spec = ""
    for k, c in enumerate(t.columns):
        if _wraps(c, [r[k] for r in rows]):
            spec += (
                r">{\raggedleft\arraybackslash}X"
                if c.justify == "right"
                else r">{\raggedright\arraybackslash}X"
            )
        else:
            spec += "r" if c.justify == "right" else "l"
    if "X" not in spec:  # tabularx needs one X column; the last one takes the slack
        spec = spec[:-1] + r">{\raggedright\arraybackslash}X"
    lines = [
        "\\begin{table}[ht]",
        "\\centering\\footnotesize\\setlength{\\tabcolsep}{3pt}",
        f"\\caption{{{latex_text(t.title)}}}",
        f"\\begin{{tabularx}}{{\\linewidth}}{{{spec}}}",
        "\\toprule",
        " & ".join(latex_text(c.header) for c in t.columns) + " \\\\",
        "\\midrule",
    ]
    for row in rows:
        lines.append(" & ".join(latex_cell(x, c.kind) for x, c in zip(row, t.columns, strict=True)) + " \\\\")
    lines += ["\\bottomrule", "\\end{tabularx}"]
    if t.caption:
        lines.append(f"\\par\\smallskip{{\\footnotesize {latex_text(t.caption)}}}")
    lines.append("\\end{table}")
    return "\n".join(lines) + "\n"
