"""Benchmark and survey: the actuation analysis of every certified bonding, and the motor ranges.

Prints (1) the time the actuation analysis adds to a cold certification of every candidate (the
same certification with the analysis switched off, in one run; CPU and wall time), (2) what the
recommended motors of the certified angular bondings at their default ground choice are like
(how many on the ground link, actuation singularities and end-effector DoF drops on the certified
paths, over every ground choice too), and (3) the bondings whose motors cannot each turn 1 rad
both ways from the witness with the others held: the range ``export --to mjcf`` writes for them.

Run: ``python benchmarks/bench_actuation.py``
"""

from __future__ import annotations

import time
from collections import Counter

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design import certification
from overcon_cli.design.certified import certify_all
from overcon_cli.design.enumeration import enumerate_bondings
from overcon_cli.design.subjects import resolve


def _cold(cat, analysis: bool) -> tuple[float, float]:
    saved = certification.Shape.actuation_analysis
    if not analysis:
        certification.Shape.actuation_analysis = lambda self, mobility: None  # type: ignore[method-assign,assignment]
    try:
        cpu, wall = time.process_time(), time.perf_counter()
        certify_all(enumerate_bondings(cat), use_cache=False)
        return time.process_time() - cpu, time.perf_counter() - wall
    finally:
        certification.Shape.actuation_analysis = saved  # type: ignore[method-assign]


def main() -> None:
    cat = load_catalog()
    _cold(cat, True)  # warm the imports
    off, on = _cold(cat, False), _cold(cat, True)
    print(
        f"cold certification of every candidate: {off[0]:.2f} s CPU ({off[1]:.2f} s wall) without the "
        f"actuation analysis, {on[0]:.2f} s CPU ({on[1]:.2f} s wall) with it: "
        f"+{on[0] - off[0]:.2f} s CPU (+{on[1] - off[1]:.2f} s wall; target < 5 s)"
    )
    full = certify_all(enumerate_bondings(cat), use_cache=False)
    grounds = [g for b in full.listed() for g in full.certifications[b.id].ground_choices]
    singular = sum(bool(g.actuation is not None and g.actuation.singular_at) for g in grounds)
    drops = sum(bool(g.ee_singular_at) for g in grounds)
    print(
        f"{len(full.listed())} certified bondings, {len(grounds)} ground choices: recommended sets with an "
        f"actuation singularity on the certified paths {singular}, end-effector DoF drops on them {drops}"
    )
    angular = [b for b in full.listed() if b.group.cls == "angular"]
    base: Counter[int] = Counter()
    limited = []
    for b in angular:
        s = resolve(cat, b.id)
        g = s.default_ground()
        act = s.actuation(g)
        base[act.base_mounted] += 1
        ranges = s.motor_ranges(act.motors)
        short = [(m, lo, hi) for m, (lo, hi) in zip(act.motors, ranges, strict=True) if min(-lo, hi) < 1.0]
        if short:
            limited.append((b.id, g, act.motors, short))
    print(
        f"{len(angular)} certified angular bondings at their default ground: motors on the ground link "
        + ", ".join(f"{k} in {base[k]}" for k in sorted(base, reverse=True))
    )
    print(f"{len(limited)} of them have a motor that cannot turn 1 rad both ways with the others held:")
    for ident, g, motors, short in limited:
        parts = ", ".join(f"joint {m} {lo:+.2f}..{hi:+.2f}" for m, lo, hi in short)
        print(f"  {ident} (ground {g}, motors {' '.join(map(str, motors))}): {parts} rad")


if __name__ == "__main__":
    main()
