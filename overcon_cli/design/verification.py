"""Which loops ``verify`` certifies: enumerated bondings, a structural group, or a Table 9 example.

>>> from overcon_cli.data.catalog import load_catalog
>>> jobs = verify_jobs(load_catalog(), None, ("angular",), None, "3")
>>> [(j.id, j.expected) for j in jobs]
[('sg-3', 0)]
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from overcon_cli.design.enumeration import enumerate_bondings
from overcon_cli.kinematics.certify import Verdict, verify_loop
from overcon_cli.model.loop import Loop

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog

__all__ = ["Job", "verify_jobs"]


@dataclass(frozen=True)
class Job:
    """One loop to certify and the mobility it should have."""

    id: str
    loop: Loop
    expected: int

    def run(self, seed: int, trials: int) -> Verdict:
        """Certify the loop on ``trials`` seeded random geometries."""
        return verify_loop(self.id, self.loop, self.expected, seed, trials)


def verify_jobs(
    catalog: Catalog,
    mobilities: Sequence[int] | None,
    classes: Sequence[str] | None,
    example: str | None = None,
    group: str | None = None,
) -> list[Job]:
    """The loops to certify: an example (by number or id), a group (by number), or bondings."""
    if example is not None:
        eid = example if example.startswith("ex-") else f"ex-{example}"
        ex = catalog.example(eid)
        return [Job(ex.id, Loop(ex.blocks), ex.mobility)]
    if group is not None:
        g = catalog.group(f"sg-{group}")
        return [Job(g.id, Loop(g.blocks), 0)]
    res = enumerate_bondings(catalog, mobilities, classes)
    return [Job(b.id, b.loop, b.mobility) for b in res.bondings]
