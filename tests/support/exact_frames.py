"""Exact changes of frame of an RRRS parameter file, done on its decimal text.

A linkage is written as YAML with every number as the exact decimal of its float; then
``a13`` and ``zc`` are shifted by the same decimal, ``(xc, yc)`` turned by a rotation whose cosine
and sine are exact decimals (3/5, 4/5 and the like: quarter turns, Pythagorean triples with
denominators powers of 5), and every length multiplied by a decimal, all in
:class:`decimal.Decimal` with enough digits to be exact. The result describes the same linkage
digit for digit: ``zc - a13``, ``xc**2 + yc**2`` and the ratios of lengths are unchanged.
"""

from __future__ import annotations

import math
from decimal import Context, Decimal
from typing import TYPE_CHECKING

from overcon_cli.data.params import parse_params

if TYPE_CHECKING:
    from overcon_cli.kinematics.rrrs import RRRSParams

EXACT = Context(prec=400)
#: turns about hinge 1 with exact decimal cosine and sine
TURNS: tuple[tuple[str, str], ...] = (
    ("1", "0"),
    ("0", "1"),
    ("-1", "0"),
    ("0.6", "0.8"),
    ("-0.8", "0.6"),
    ("0.28", "0.96"),
    ("-0.936", "0.352"),
    ("0.6", "-0.8"),
)
LENGTHS = ("a13", "a24", "a35", "a46", "a57", "a68", "xc", "yc", "zc")


def turn_deg(turn: tuple[str, str]) -> float:
    """The angle of a turn of :data:`TURNS`, degrees."""
    return math.degrees(math.atan2(float(turn[1]), float(turn[0])))


def numbers(p: RRRSParams) -> dict[str, Decimal]:
    """The numbers of ``p`` as the decimals its file holds (the float's own value otherwise)."""
    out = {}
    for k in LENGTHS:
        text = p.source.get(k)
        out[k] = (
            Decimal(text)
            if text is not None and float(Decimal(text)) == getattr(p, k)
            else Decimal(getattr(p, k))
        )
    return out


def yaml_text(
    p: RRRSParams,
    shift: str = "0",
    turn: tuple[str, str] = ("1", "0"),
    scale: str = "1",
) -> str:
    """The parameter file of ``p`` moved exactly (twists in radians, the ``repr`` of their floats)."""
    v = numbers(p)
    c, s, k, d = Decimal(turn[0]), Decimal(turn[1]), Decimal(scale), Decimal(shift)
    xc = EXACT.subtract(EXACT.multiply(c, v["xc"]), EXACT.multiply(s, v["yc"]))
    yc = EXACT.add(EXACT.multiply(s, v["xc"]), EXACT.multiply(c, v["yc"]))
    v.update(xc=xc, yc=yc, a13=EXACT.add(v["a13"], d), zc=EXACT.add(v["zc"], d))
    lines = [f"name: {p.name or 'linkage'}"]
    for key in LENGTHS:
        lines.append(f"{key}: {EXACT.multiply(v[key], k)}")
    lines += [f"alpha24: {p.alpha24!r}", f"alpha46: {p.alpha46!r}", "angles: rad"]
    return "\n".join(lines) + "\n"


def moved(
    p: RRRSParams, shift: str = "0", turn: tuple[str, str] = ("1", "0"), scale: str = "1"
) -> RRRSParams:
    """``p`` moved exactly and read back as a file is (see :func:`yaml_text`)."""
    return parse_params(yaml_text(p, shift, turn, scale), "moved.yaml")
