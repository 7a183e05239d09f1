"""The HTML player of ``overcon animate -o motion.html``: matplotlib's ``to_jshtml`` made offline,
font-independent and reproducible.

``to_jshtml`` writes the frames as base64 PNG with a small JavaScript player whose buttons are
Font Awesome icons loaded from a CDN. :func:`html_document` removes that link and draws every
button as an inline SVG icon (shapes, so they show with any font and need no network), replaces
the random element id with a fixed one (the same frames give the same bytes) and can start the
player when the page opens.
"""

from __future__ import annotations

import html
import re

__all__ = ["html_document"]

# to_jshtml links Font Awesome from a CDN for its button icons: each icon becomes an inline SVG
# (drawn shapes render with any font, and nothing is fetched)
_ICON_PATHS = {
    "fast-backward": "M15 2 9 8l6 6zM9 2 3 8l6 6zM1 2h2v12H1z",
    "step-backward": "M13 2 5 8l8 6zM3 2h2v12H3z",
    "play-backward": "M12 2 2 8l10 6z",
    "play": "M4 2l10 6-10 6z",
    "pause": "M3 2h4v12H3zM9 2h4v12H9z",
    "step-forward": "M3 2l8 6-8 6zM11 2h2v12h-2z",
    "fast-forward": "M1 2l6 6-6 6zM7 2l6 6-6 6zM13 2h2v12h-2z",
    "minus": "M2 7h12v2H2z",
    "plus": "M7 2h2v5h5v2H9v5H7V9H2V7h5z",
}
_ICON = re.compile(r'<i class="fa fa-([a-z-]+)( fa-flip-horizontal)?"></i>')
_CDN_LINK = re.compile(r"<link[^>]*font-awesome[^>]*>", re.S)
_ANIM_ID = re.compile(r'id="_anim_img([0-9a-f]+)"')
_ICON_CSS = (
    "<style>.anim-buttons button{display:inline-flex;align-items:center;justify-content:center;"
    "min-width:2.2em;min-height:2em}.anim-icon{width:16px;height:16px}</style>"
)


def _icon(m: re.Match[str]) -> str:
    name = "play-backward" if m.group(1) == "play" and m.group(2) else m.group(1)
    path = _ICON_PATHS.get(name, _ICON_PATHS["play"])
    return (
        '<svg class="anim-icon" viewBox="0 0 16 16" width="16" height="16" aria-hidden="true" '
        f'focusable="false"><path fill="currentColor" d="{path}"/></svg>'
    )


def html_document(body: str, title: str, autoplay: bool = False) -> str:
    """A self-contained page around matplotlib's ``to_jshtml`` player.

    The Font Awesome link (a CDN) goes, every button icon becomes an inline SVG (it renders with
    any font), the random element id becomes a fixed one (the same frames give the same bytes),
    and ``autoplay`` starts the player when the page opens.

    Examples
    --------
    >>> doc = html_document('<img id="_anim_img0a1b"><i class="fa fa-play"></i>', "t", autoplay=True)
    >>> "<svg" in doc and "fa-play" not in doc and "anim0a1b" not in doc and "play_animation" in doc
    True
    """
    body = _CDN_LINK.sub("", body)
    found = _ANIM_ID.search(body)
    if found is not None:
        body = body.replace(found.group(1), "overcon")
    body = _ICON.sub(_icon, body)
    start = "<script>setTimeout(function(){animovercon.play_animation();},0);</script>\n" if autoplay else ""
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{html.escape(title)}</title>{_ICON_CSS}</head>\n<body>\n{body}\n{start}</body></html>\n"
    )
