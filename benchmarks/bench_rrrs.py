"""Benchmark: the RRRS closure (``solve``) against a per-sample least-squares tracer.

The baseline solves Eq. (8) for (alpha35, alpha57) at each alpha13 with
``scipy.optimize.least_squares`` warm-started from the previous sample. ``solve`` does more per
sample (closed form, Gauss-Newton refinement, forward-kinematics residual, 62 fixed certification
points per interval, the exact frame-free algebra, the closure gap), so its time per sample bounds
the closed-form trace from above. Every timed call gets a fresh copy of the linkage (no cache
helps). Targets: >= 1000x per sample (aim 10 000x). Needs scipy (``pip install '.[bench]'``).

Run: ``python benchmarks/bench_rrrs.py [--samples 200000] [--baseline-samples 1000]``.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import time
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np
from scipy.optimize import least_squares

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design.rrrs_check import synthesize
from overcon_cli.kinematics.rrrs import RRRSParams, solve


def _closure_point(p: RRRSParams, th: float, a35: float, a57: float) -> np.ndarray:
    """Left side of Eq. (8) by Eq. (7) with np.cross (independent of the package's evaluator)."""
    e = [np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])]
    for ang in (th, p.alpha24, a35, p.alpha46, a57):
        e.append(np.cross(e[-1], e[-2]) * math.sin(ang) + e[-2] * math.cos(ang))
    lengths = (p.a13, p.a24, p.a35, p.a46, p.a57, p.a68)
    out: np.ndarray = np.asarray(sum(a * e[i] for a, i in zip(lengths, range(1, 7), strict=False)))
    return out


def baseline(p: RRRSParams, thetas: np.ndarray) -> float:
    """Warm-started least-squares tracer; returns the largest residual (relative to scale)."""
    rho = np.array([p.xc, p.yc, p.zc])
    x = np.zeros(2)
    worst = 0.0

    def f(v: np.ndarray, th: float) -> np.ndarray:
        r: np.ndarray = _closure_point(p, th, float(v[0]), float(v[1])) - rho
        return r

    for th in thetas:
        sol = least_squares(f, x, args=(float(th),), xtol=1e-15, ftol=1e-15, gtol=1e-15)
        x = sol.x
        worst = max(worst, float(np.linalg.norm(sol.fun)) / p.scale)
    return worst


def _fresh(p: RRRSParams) -> Callable[[], RRRSParams]:
    """Copies of ``p`` under new names: no cache of the closure sees the same linkage twice."""
    counter = itertools.count()
    return lambda: replace(p, name=f"{p.name}#{next(counter)}")


def _time(fn: Callable[[], object], reps: int) -> float:
    best = math.inf
    for _ in range(reps):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--samples", type=int, default=200_000)
    ap.add_argument("--baseline-samples", type=int, default=1_000)
    ap.add_argument("--family", default="new-asymmetric")
    args = ap.parse_args()
    p = synthesize(load_catalog(), args.family)
    solve(p, samples=1000)  # warm up
    fresh = _fresh(p)
    out: dict[str, Any] = {}
    for n in (3600, args.samples):
        t = _time(lambda n=n: solve(fresh(), samples=n), 5)
        out[f"solve_{n}"] = {"seconds": t, "ns_per_sample": t / n * 1e9}
    th = np.linspace(-np.pi, np.pi, args.baseline_samples, endpoint=False)
    t0 = time.perf_counter()
    worst = baseline(p, th)
    slow = (time.perf_counter() - t0) / args.baseline_samples
    out["baseline"] = {"samples": args.baseline_samples, "us_per_sample": slow * 1e6, "max_residual": worst}
    for n in (3600, args.samples):
        out[f"speedup_{n}"] = slow / (out[f"solve_{n}"]["seconds"] / n)
    c = solve(p, samples=args.samples)
    out["verdict"] = c.verdict
    out["max_residual_solve"] = c.max_residual
    rigid = RRRSParams(0.3, 1.0, 0.0, 1.41, 0.6, 1.16, math.radians(40), math.radians(65), 1.42, 0.82, 0.77)
    fresh_rigid = _fresh(rigid)
    t = _time(lambda: solve(fresh_rigid(), samples=args.samples), 3)  # every sample gets Gauss-Newton steps
    out["rigid_readme_example"] = {
        "ns_per_sample": t / args.samples * 1e9,
        "speedup": slow / (t / args.samples),
        "verdict": solve(rigid, samples=3600).verdict,
    }
    print(json.dumps(out, indent=1))
    print(
        f"solve: {out['solve_3600']['ns_per_sample']:.0f} ns/sample at 3600 samples, "
        f"{out[f'solve_{args.samples}']['ns_per_sample']:.0f} ns/sample at {args.samples}; "
        f"baseline {slow * 1e6:.0f} us/sample; speed-up {out['speedup_3600']:.0f}x / "
        f"{out[f'speedup_{args.samples}']:.0f}x (target >= 1000x, aim 10000x)"
    )


if __name__ == "__main__":
    main()
