"""Benchmark: RRRS residual trace, closed form (vectorised) against a per-sample least-squares tracer.

The baseline solves Eq. (8) for (alpha35, alpha57) at each alpha13 with scipy.optimize.least_squares,
warm-started from the previous sample. Target: closed form at least 1000x faster per sample.
Run: python benchmarks/bench_rrrs.py [--baseline-samples N]
"""

import argparse
import time

import numpy as np

from overcon_cli.kinematics.families import synthesize
from overcon_cli.kinematics.rrrs import solve, unit_vectors


def closure_point(lengths, th, a24, a35, a46, a57):
    """Left side of Eq. (8) at one sample (a13 e2 + a24 e3 + ... + a68 e7)."""
    e = unit_vectors(np.array([th]), a24, np.array([a35]), a46, np.array([a57]))
    return np.array(
        [sum(a * e[k][i][0] for a, k in zip(lengths, range(2, 8), strict=False)) for i in range(3)]
    )


def baseline(p, thetas):
    from scipy.optimize import least_squares

    rho = np.array([p.xc, p.yc, p.zc])
    x = np.zeros(2)
    worst = 0.0

    def f(v, th):
        return closure_point(p.lengths, th, p.alpha24, v[0], p.alpha46, v[1]) - rho

    for th in thetas:
        sol = least_squares(f, x, args=(th,), xtol=1e-15, ftol=1e-15, gtol=1e-15)
        x = sol.x
        worst = max(worst, float(np.linalg.norm(sol.fun)) / p.scale)
    return worst


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--samples", type=int, default=200_000)
    ap.add_argument("--baseline-samples", type=int, default=2_000)
    args = ap.parse_args()
    p = synthesize("new-asymmetric")
    solve(p, samples=1000)  # warm up
    times = []
    for _ in range(5):
        t = time.perf_counter()
        c = solve(p, samples=args.samples)
        times.append(time.perf_counter() - t)
    fast = min(times) / args.samples
    th = np.linspace(0, 2 * np.pi, args.baseline_samples, endpoint=False)
    t = time.perf_counter()
    worst = baseline(p, th)
    slow = (time.perf_counter() - t) / args.baseline_samples
    print(
        f"closed form: {args.samples} samples in {min(times) * 1000:.1f} ms = {fast * 1e9:.0f} ns/sample, "
        f"max residual {c.max_residual:.1e}"
    )
    print(
        f"least_squares baseline: {args.baseline_samples} samples, {slow * 1e6:.0f} us/sample, "
        f"max residual {worst:.1e}"
    )
    print(f"speed-up per sample: {slow / fast:.0f}x (target >= 1000x)")


if __name__ == "__main__":
    main()
