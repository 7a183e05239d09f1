"""Where the project's sufficient conditions depart from the paper's print, said where they are used.

Each note is a finding the tests measure (``tests/design/test_departures.py``): it is printed by
``show`` beside the conditions of every bonding built under that relation.

>>> sorted(DEPARTURES)
['double-bennett-shared-axis', 's-point-on-bennett-axis4']
"""

from __future__ import annotations

__all__ = ["DEPARTURES"]

DEPARTURES: dict[str, str] = {
    "s-point-on-bennett-axis4": (
        "departs from Table 5.12: the print has a34 = (a23² + d3²·tan²α12)^½, with which the loop "
        "does not assemble or measures n - 6; the condition here has a12 in place of a23, which "
        "gives n - 5 and agrees with Eq. 26's a68 = (a24² + a57²·tan²α24)^½"
    ),
    "double-bennett-shared-axis": (
        "these conditions have two assembly modes: closed as two Bennett linkages sharing an axis "
        "the loop moves with M = 2; the other closures of the same parameters move with M = 1. "
        "The witness is built on the M = 2 mode, as two Bennett linkages sharing an axis (turned "
        "and slid along it at random: a wider family than these conditions, which fix both)"
    ),
}
"""Relation id -> how its conditions depart from, or go beyond, what the paper prints."""
