"""Benchmark: certify all 92 angular bondings, 3 trials each (target under 10 s).

Run: python benchmarks/bench_verify.py
"""

import time

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design.enumeration import enumerate_bondings
from overcon_cli.kinematics.certify import verify_loop


def main() -> None:
    cat = load_catalog()
    bondings = enumerate_bondings(cat, classes=["angular"]).bondings
    t = time.perf_counter()
    verdicts = [verify_loop(b.id, b.loop, b.mobility, seed=0, trials=3) for b in bondings]
    dt = time.perf_counter() - t
    ok = sum(v.certified for v in verdicts)
    print(
        f"verify: {len(verdicts)} bondings x 3 trials in {dt:.2f} s (target < 10 s); "
        f"certified {ok}/{len(verdicts)}"
    )
    print(f"largest closure residual along the paths: {max(v.max_residual for v in verdicts):.1e}")


if __name__ == "__main__":
    main()
