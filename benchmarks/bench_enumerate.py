"""Benchmark: full enumeration (all M, both kinds, isomorphism pruning, conditions) and CLI start-up.

Targets: enumeration under 0.5 s; ``overcon --help`` under 0.3 s. Run: python benchmarks/bench_enumerate.py
"""

import statistics
import subprocess
import sys
import time

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design.enumeration import enumerate_bondings


def main() -> None:
    t0 = time.perf_counter()
    cat = load_catalog()
    t_load = time.perf_counter() - t0
    runs = []
    for _ in range(5):
        t = time.perf_counter()
        res = enumerate_bondings(cat)
        runs.append(time.perf_counter() - t)
    helps = []
    for _ in range(5):
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "overcon_cli", "--help"], check=True, capture_output=True)
        helps.append(time.perf_counter() - t)
    cold = []
    for _ in range(3):
        t = time.perf_counter()
        subprocess.run(
            [
                sys.executable,
                "-m",
                "overcon_cli",
                "enumerate",
                "--mobility",
                "all",
                "--conditions",
                "all",
                "--format",
                "json",
            ],
            check=True,
            capture_output=True,
        )
        cold.append(time.perf_counter() - t)
    print(f"catalog load (first, cold cache): {t_load * 1000:.1f} ms")
    print(
        f"enumerate all M, both kinds: {res.total} bondings, {res.candidates} candidates, "
        f"rejected {res.rejected}"
    )
    print(
        f"  median {statistics.median(runs) * 1000:.1f} ms, best {min(runs) * 1000:.1f} ms (target < 500 ms)"
    )
    print(f"overcon --help (process): median {statistics.median(helps) * 1000:.1f} ms (target < 300 ms)")
    print(
        "overcon enumerate --conditions all --format json (process): "
        f"median {statistics.median(cold) * 1000:.1f} ms"
    )


if __name__ == "__main__":
    main()
