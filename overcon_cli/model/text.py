"""Escaping of text for every format it enters: one home, used by every writer.

Text that comes from a file (a params ``name``, a catalog entry, a cache), a file name or an
option value is escaped for the format it is written in; printable text is left alone.

=================  =========================================================================
function           what it makes of the text
=================  =========================================================================
terminal_text      every control, format (bidi, zero-width, BOM), surrogate, private-use or
                   unassigned code point and the Unicode line separators shown as ``\\n``,
                   ``\\xNN``, ``\\uNNNN`` or ``\\UNNNNNNNN`` (nothing a terminal interprets)
escape_for_line    :func:`terminal_text` of a message part, cut to a length (``…``)
short_repr         a bounded one-line description of any value (quoted strings)
json_text          JSON text (as ``json.dumps`` writes it) with DEL, the C1 controls and
                   U+2028/U+2029 as ``\\uXXXX`` and a lone surrogate as its ``\\udXXX`` escape
xml_text           the characters XML 1.0 cannot hold (C0 controls but tab and LF; lone
                   surrogates; U+FFFE, U+FFFF) and the other controls (CR, DEL, C1) as escapes
xml_comment        :func:`xml_text` that can never end a comment: no ``--``, no final ``-``
csv_cell           a text cell a spreadsheet would run as a formula (first character ``=``,
                   ``+``, ``-``, ``@``, tab or CR) gets a leading ``'``; numbers stay numbers
markdown_text      Markdown table text: ``\\ | < > * _ ` [ ] $`` backslash-escaped
latex_text         LaTeX's special characters escaped, a few symbols as math
latex_math         the same inside math mode (``\\backslash``, ``\\{``, ``\\$``; ``^`` kept)
plot_text          matplotlib text drawn with mathtext off: controls shown, newlines kept
mathtext_text      :func:`plot_text` inside a string matplotlib parses as mathtext: ``$`` is
                   ``\\$``
=================  =========================================================================

Escaping twice changes nothing for :func:`terminal_text`, :func:`xml_text` and
:func:`csv_cell` (their escapes are printable ASCII and start with a backslash or ``'``).

>>> terminal_text("a\\x1b]0;pwned\\x07b")
'a\\\\x1b]0;pwned\\\\x07b'
>>> xml_comment("x --><geom/><!-- ")
'x - -><geom/><!- - '
>>> csv_cell("=1+1"), csv_cell("-1.5"), csv_cell("-")
("'=1+1", '-1.5', '-')
"""

from __future__ import annotations

import itertools
import re
import unicodedata

__all__ = [
    "LATEX_SYMBOLS",
    "csv_cell",
    "escape_for_line",
    "html_text",
    "json_text",
    "latex_math",
    "latex_text",
    "markdown_text",
    "mathtext_text",
    "plot_text",
    "short_repr",
    "terminal_text",
    "xml_comment",
    "xml_text",
]

VALUE_LIMIT = 60
ELLIPSIS = "\u2026"
_NAMED_ESCAPES = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}


def _code(ch: str) -> str:
    o = ord(ch)
    if o < 0x100:
        return f"\\x{o:02x}"
    if o < 0x10000:
        return f"\\u{o:04x}"
    return f"\\U{o:08x}"


def _escape_char(ch: str) -> str:
    named = _NAMED_ESCAPES.get(ch)
    if named is not None:
        return named
    cat = unicodedata.category(ch)
    if cat[0] == "C" or cat in ("Zl", "Zp"):  # Cc Cf Cs Co Cn, line and paragraph separators
        return _code(ch)
    return ch


def terminal_text(text: str, keep: str = "") -> str:
    """``text`` with every character a terminal could act on shown as an escape, never cut.

    Newline, carriage return and tab become ``\\n``, ``\\r``, ``\\t``; every other control,
    format, surrogate, private-use or unassigned code point and the Unicode line and paragraph
    separators become ``\\xNN``, ``\\uNNNN`` or ``\\UNNNNNNNN``. Printable text (markup such as
    ``[red]`` included) is unchanged, so is a backslash: escaping twice changes nothing. The
    characters of ``keep`` (say ``"\\n"``) are left as they are.

    Examples
    --------
    >>> terminal_text("a\\x1b[31mb\\nc"), terminal_text("[red]x \\u540d")
    ('a\\\\x1b[31mb\\\\nc', '[red]x \\u540d')
    >>> terminal_text("a\\nb\\x00", keep="\\n")
    'a\\nb\\\\x00'
    """
    if text.isprintable():
        return text
    return "".join(ch if ch in keep else _escape_char(ch) for ch in text)


def escape_for_line(text: object, limit: int = VALUE_LIMIT) -> str:
    """Make ``text`` safe for one line of a message: escape, then truncate to ``limit`` characters.

    The escapes are those of :func:`terminal_text`. A result longer than ``limit`` is cut (never
    inside an escape) and ends in ``…``. Work is proportional to ``limit``, not to
    ``len(text)`` (a 50 MB string costs nothing).

    Parameters
    ----------
    text : object
        The text; anything else is first described by :func:`short_repr`.
    limit : int
        Maximum length of the result (>= 1).

    Returns
    -------
    str
        A string without line breaks or control characters, at most ``limit`` long.

    Raises
    ------
    ValueError
        If ``limit < 1``.

    Examples
    --------
    >>> escape_for_line("a\\tb\\u202ec")
    'a\\\\tb\\\\u202ec'
    >>> escape_for_line("x" * 10, 5)
    'xxxx…'
    """
    if limit < 1:
        raise ValueError("limit must be >= 1")
    if not isinstance(text, str):
        text = short_repr(text, limit)
    if len(text) <= limit and text.isprintable():
        return text
    pieces: list[str] = []
    total = 0
    for ch in itertools.islice(text, limit + 1):
        esc = _escape_char(ch)
        pieces.append(esc)
        total += len(esc)
        if total > limit:
            break
    if total <= limit and len(pieces) == len(text):
        return "".join(pieces)
    kept: list[str] = []
    used = 0
    for esc in pieces:
        if used + len(esc) > limit - 1:
            break
        kept.append(esc)
        used += len(esc)
    return "".join(kept) + ELLIPSIS


def short_repr(value: object, limit: int = VALUE_LIMIT) -> str:
    """A bounded, one-line description of a value for an error message.

    Strings are quoted and escaped; numbers, booleans and ``None`` are shown (an integer too long
    to print is described by its size); containers by their size only. Never raises and never
    walks a container.

    Parameters
    ----------
    value : object
        The value to describe.
    limit : int
        Maximum length of an escaped string or number (at least 3 is used).

    Returns
    -------
    str
        The one-line description.

    Examples
    --------
    >>> short_repr("a\\nb"), short_repr(10**5000), short_repr([1, [2]]), short_repr(1.5)
    ("'a\\\\nb'", '<integer of about 5001 digits>', 'a list of 2 items', '1.5')
    """
    limit = max(limit, 3)
    if isinstance(value, str):
        return "'" + escape_for_line(value, limit - 2) + "'"
    if isinstance(value, bool) or value is None or isinstance(value, float):
        return repr(value)
    if isinstance(value, int):
        if value.bit_length() > 200:  # more than 60 digits: describe, never convert
            return f"<integer of about {int(value.bit_length() * 0.30103) + 1} digits>"
        return escape_for_line(str(value), limit)
    if isinstance(value, (bytes, bytearray)):
        return escape_for_line(bytes(value[: limit * 4]).decode("utf-8", "backslashreplace"), limit)
    if isinstance(value, (list, tuple)):
        return f"a list of {len(value)} item{'s' if len(value) != 1 else ''}"
    if isinstance(value, dict):
        return f"a mapping of {len(value)} key{'s' if len(value) != 1 else ''}"
    return f"<{type(value).__name__}>"


# characters JSON may hold raw that break lines for some readers (str.splitlines, JavaScript)
# or that a terminal takes for a control (C1: CSI, OSC)
_JSON_BREAKS = re.compile("[\x7f-\x9f\u2028\u2029]")


def json_text(text: str) -> str:
    """JSON text (as ``json.dumps(..., ensure_ascii=False)`` writes it) in which every control
    character is an escape: the C0 ones JSON escapes itself; DEL, the C1 controls and the
    Unicode line separators become ``\\uXXXX`` (so only ``\\n`` ends a line and a terminal
    shown the text acts on none of it) and a lone surrogate its ``\\udXXX`` escape (text UTF-8
    can hold). These characters stand only inside JSON strings, where the escape is the same
    value.

    Examples
    --------
    >>> import json
    >>> json_text(json.dumps(["\\x9b\\u2028\\ud800"], ensure_ascii=False))
    '["\\\\u009b\\\\u2028\\\\ud800"]'
    """
    if _JSON_BREAKS.search(text):
        text = _JSON_BREAKS.sub(lambda m: f"\\u{ord(m.group()):04x}", text)
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:  # a lone surrogate
        text = text.encode("utf-8", "backslashreplace").decode("utf-8")
    return text


# XML 1.0 Char is #x9 | #xA | #xD | [#x20-#xD7FF] | [#xE000-#xFFFD] | [#x10000-#x10FFFF];
# DEL and the C1 controls are allowed there but shown too (no reader or viewer needs them raw),
# and CR, which a reader turns into LF in text and comments
_NOT_XML = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\ud800-\udfff\ufffe\uffff]")


def xml_text(text: str) -> str:
    """``text`` that any XML 1.0 reader accepts, and reads back as it is, in an attribute, an
    element or a comment (after the writer's own ``&<>"`` escaping): the characters XML cannot
    hold, carriage return, DEL and the C1 controls as ``\\r`` / ``\\xNN`` / ``\\uNNNN``
    escapes; tab, newline and the rest unchanged.

    Examples
    --------
    >>> xml_text("a\\x01b\\ufffe\\ud800\\r \\u540d\\n")
    'a\\\\x01b\\\\ufffe\\\\ud800\\\\r \\u540d\\n'
    """
    return _NOT_XML.sub(lambda m: _escape_char(m.group()), text)


def html_text(text: str) -> str:
    """``text`` for an HTML element or attribute: the characters of :func:`terminal_text`
    shown as escapes (a control character is a parse error in HTML), then ``&<>"'`` escaped.

    Examples
    --------
    >>> html_text("<b>\\x1b[1m & 'x'\\u2028")
    '&lt;b&gt;\\\\x1b[1m &amp; &#x27;x&#x27;\\\\u2028'
    """
    import html

    return html.escape(terminal_text(text))


def xml_comment(text: str) -> str:
    """Text that can stand inside ``<!-- -->``: :func:`xml_text`, every ``--`` broken as
    ``- -`` and a final ``-`` followed by a space, so that nothing in it ends the comment.

    Examples
    --------
    >>> xml_comment("a---b-")
    'a- - -b- '
    """
    out = xml_text(text)
    while "--" in out:
        out = out.replace("--", "- -")
    return out + " " if out.endswith("-") else out


_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")
_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")


def csv_cell(text: str) -> str:
    """A CSV cell a spreadsheet shows as text: a cell that starts with ``=``, ``+``, ``-``,
    ``@``, tab or carriage return and is not a number (``-1.5``, ``+2e-3``) nor a lone ``-``
    gets a leading ``'``, the guard spreadsheets themselves use; every other cell is unchanged.

    Examples
    --------
    >>> [csv_cell(x) for x in ("@SUM(A1)", "+1", "-0.5..0.5", "a=b", "1e5")]
    ["'@SUM(A1)", '+1', "'-0.5..0.5", 'a=b', '1e5']
    """
    if text.startswith(_FORMULA_START) and text != "-" and not _NUMBER.fullmatch(text):
        return "'" + text
    return text


_MARKDOWN = re.compile(r"([\\|<>*_`\[\]$])")


def markdown_text(text: str) -> str:
    """Text for a Markdown table cell or title: :func:`terminal_text`, then the characters that
    Markdown or HTML would act on (``\\ | < > * _ ` [ ] $``) backslash-escaped.

    Examples
    --------
    >>> markdown_text("a|b <b>x</b>")
    'a\\\\|b \\\\<b\\\\>x\\\\</b\\\\>'
    """
    return _MARKDOWN.sub(r"\\\1", terminal_text(text))


_LATEX_SPECIAL = {
    "\\": r"\textbackslash{}",
    "&": r"\&",
    "%": r"\%",
    "$": r"\$",
    "#": r"\#",
    "_": r"\_",
    "{": r"\{",
    "}": r"\}",
    "~": r"\textasciitilde{}",
    "^": r"\textasciicircum{}",
}
LATEX_SYMBOLS = {
    "α": r"\alpha",
    "π": r"\pi",
    "⊥": r"\perp",
    "•": r"\bullet",
    "²": "^2",
    "±": r"\pm",
    "·": r"\cdot",
    "√": r"\surd",
    "≡": r"\equiv",
}
"""The symbols of the notation and the conditions as LaTeX math (the minus sign ``−`` is ``-``)."""
_LATEX_MATH = {**{k: f"${v}$" for k, v in LATEX_SYMBOLS.items()}, "−": "-"}
_OVERLINE = "\u0305"


def latex_text(text: str) -> str:
    """Escape LaTeX's special characters (after :func:`terminal_text`); Greek and a few symbols
    go to math mode, combining overlines are dropped.

    Examples
    --------
    >>> latex_text("a_1 & 50%\\x1b")
    'a\\\\_1 \\\\& 50\\\\%\\\\textbackslash{}x1b'
    """
    out = []
    for ch in terminal_text(text):
        if ch == _OVERLINE:
            continue
        out.append(_LATEX_SPECIAL.get(ch) or _LATEX_MATH.get(ch) or ch)
    return "".join(out)


_LATEX_MATH_SPECIAL = {**_LATEX_SPECIAL, "\\": r"\backslash{}", "~": r"\sim{}", "^": "^"}


def latex_math(text: str) -> str:
    r"""Escape LaTeX's special characters for math mode (after :func:`terminal_text`): nothing
    can leave math mode, start a command, a group, a comment or an alignment; ``^`` keeps its
    meaning (an exponent) and the symbols the caller turns into commands are unchanged.

    Examples
    --------
    >>> print(latex_math("a_1 = {x}^2 \\input ~ $%"))
    a\_1 = \{x\}^2 \backslash{}input \sim{} \$\%
    """
    return "".join(_LATEX_MATH_SPECIAL.get(ch, ch) for ch in terminal_text(text))


def plot_text(text: str) -> str:
    """Text for a matplotlib ``Text`` drawn with mathtext off (``parse_math=False``): every
    control as in :func:`terminal_text` (an SVG holds the text in comments), newlines kept.

    Examples
    --------
    >>> plot_text("$x^$\\x01\\nb")
    '$x^$\\\\x01\\nb'
    """
    return terminal_text(text, keep="\n")


def mathtext_text(text: str) -> str:
    """:func:`plot_text` for a string matplotlib parses as mathtext: each ``$`` written ``\\$``,
    so the text is shown as it is (next to mathtext of the tool's own, such as the notation).

    Examples
    --------
    >>> mathtext_text("$x^$ costs $5")
    '\\\\$x^\\\\$ costs \\\\$5'
    """
    return plot_text(text).replace("$", "\\$")
