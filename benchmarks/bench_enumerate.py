"""Benchmark: enumeration by rule, the certified catalogue (cold and cached), CLI start-up.

Targets: full enumeration under 0.5 s; ``overcon --help`` under 0.3 s. Also printed: the
process cost of ``import overcon_cli`` beside ``python -c pass`` (the API is lazy) and of
``oc.catalogue()`` from the cache. The certification of every candidate is numeric (paths to
1 rad); its results are cached on disk per catalog and engine, so the first listing on a machine
is slower than the next ones: both are printed.

Run: ``python benchmarks/bench_enumerate.py``
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time

from overcon_cli.data.catalog import load_catalog
from overcon_cli.design.certified import certify_all
from overcon_cli.design.enumeration import enumerate_bondings


def _runs(fn, k):
    out = []
    for _ in range(k):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return out


def _process(args, env, k):
    return _runs(
        lambda: subprocess.run(
            [sys.executable, "-m", "overcon_cli", *args], check=True, capture_output=True, env=env
        ),
        k,
    )


def main() -> None:
    t0 = time.perf_counter()
    cat = load_catalog()
    t_load = time.perf_counter() - t0
    res = enumerate_bondings(cat)
    rule = _runs(lambda: enumerate_bondings(cat), 5)
    cold = _runs(lambda: certify_all(enumerate_bondings(cat), use_cache=False), 1)
    with tempfile.TemporaryDirectory() as d:
        env = {**os.environ, "OVERCON_CACHE_DIR": d}
        os.environ["OVERCON_CACHE_DIR"] = d
        certify_all(enumerate_bondings(cat))  # fill the cache
        warm = _runs(lambda: certify_all(enumerate_bondings(cat)), 5)
        helps = _process(["--help"], env, 5)
        bare, imports = (
            _runs(lambda c=c: subprocess.run([sys.executable, "-c", c], check=True, env=env), 5)
            for c in ("pass", "import overcon_cli")
        )
        api = _runs(
            lambda: subprocess.run(
                [sys.executable, "-c", "import overcon_cli as oc; oc.catalogue()"], check=True, env=env
            ),
            3,
        )
        cli_warm = _process(["enumerate", "--conditions", "all", "--format", "json"], env, 3)
    listed = certify_all(res, use_cache=False).listed()
    print(f"catalog load (first): {t_load * 1000:.1f} ms")
    print(f"rule: {res.candidates} candidates -> {res.total} distinct bondings; rejected {res.rejected}")
    print(f"  enumeration by rule: median {statistics.median(rule) * 1000:.1f} ms (target < 500 ms)")
    print(
        f"certified catalogue ({len(listed)} certified of {res.total}): cold {cold[0]:.2f} s, "
        f"cached median {statistics.median(warm) * 1000:.1f} ms (target < 500 ms)"
    )
    print(f"overcon --help (process): median {statistics.median(helps) * 1000:.1f} ms (target < 300 ms)")
    print(
        f"python -c 'import overcon_cli' (process): median {statistics.median(imports) * 1000:.1f} ms"
        f" (python -c pass: {statistics.median(bare) * 1000:.1f} ms)"
    )
    print(f"oc.catalogue() (process, cached): median {statistics.median(api) * 1000:.1f} ms")
    print(
        f"overcon enumerate --conditions all --format json (process, cached): "
        f"median {statistics.median(cli_warm) * 1000:.1f} ms"
    )


if __name__ == "__main__":
    main()
