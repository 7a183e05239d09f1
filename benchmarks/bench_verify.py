"""Benchmark: certify every listed bonding (angular and linear-angular), 3 geometries each.

Target: the 92 angular bondings in under 30 s. Prints the smallest path turn reached and the
largest closure residual along the paths. Run: ``python benchmarks/bench_verify.py``
"""

from __future__ import annotations

import time

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design.verification import select_jobs


def main() -> None:
    cat = load_catalog()
    for cls in ("angular", "linear-angular"):
        jobs = [j for j in select_jobs(cat, classes=[cls]) if j.loop.junction != "printed"]
        shapes: dict[str, object] = {}
        t = time.perf_counter()
        certs = [j.run(seed=0, trials=3, shapes=shapes) for j in jobs]
        dt = time.perf_counter() - t
        ok = sum(c.certified for c in certs)
        path = min(c.certificate["path_rad"] for c in certs)
        res = max(c.certificate["max_residual"] for c in certs)
        print(
            f"verify {cls}: {len(certs)} bondings x 3 geometries in {dt:.2f} s; certified {ok}/{len(certs)}; "
            f"smallest path turn {path:.3f} rad; largest residual {res:.1e}"
        )


if __name__ == "__main__":
    main()
