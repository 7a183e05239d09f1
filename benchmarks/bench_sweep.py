"""Benchmark: ``overcon sweep`` of 10^5 linkages (10^6 with ``--large``) on 1 and 2 Dask workers.

Runs the same sweep of bennett-spherical over alpha24 x alpha46 (the README's map, finer) at
``--samples 360`` twice, with ``--workers 1`` and ``--workers 2`` of the local cluster, each into
its own scratch directory, and prints per run: the wall time (with the cluster's start-up), the
linkages per second the sweep reports (from its first task to its last record), the driver's
peak RSS (``VmHWM`` of the ``overcon`` process, workers not included: it stays flat however
large the grid) and the outcome counts; then the ratio of the two rates. The two runs must write
identical records (checked). The machine is shared: the load average is printed with the figures.

``--flat N`` measures the driver's memory over a grid of N points instead: bennett-spherical
at ``alpha24 = 0`` (hinges 1 and 2 coaxial, so every point is a quick ``no-member``) through the
same Dask path, so that 10^6 or 10^7 records stream back in minutes; its peak RSS against a
small grid's shows that the driver does not grow with the grid.

Run: ``python benchmarks/bench_sweep.py [--large] [--points N] [--workers 1,2] [--flat N] [--keep]``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_load import hwm_mb


def _grid(points: int) -> list[str]:
    n = max(2, math.isqrt(points))
    m = max(2, -(-points // n))
    return ["--vary", f"alpha24=0:180:{n}", "--vary", f"alpha46=0:180:{m}"]


def run(workers: int, grid: list[str], out: Path, samples: int) -> tuple[dict[str, object], float, float]:
    """One sweep: (its JSON summary, wall seconds, driver peak RSS in MiB)."""
    argv = [
        sys.executable,
        "-m",
        "overcon_cli",
        "-q",
        "--format",
        "json",
        "sweep",
        "bennett-spherical",
        *grid,
    ]
    argv += ["--samples", str(samples), "-o", str(out), "--workers", str(workers)]
    with tempfile.TemporaryFile() as so, tempfile.TemporaryFile() as se:
        t0 = time.perf_counter()
        p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=so, stderr=se)
        hwm = 0.0
        while p.poll() is None:
            hwm = max(hwm, hwm_mb(p.pid))
            time.sleep(0.05)
        wall = time.perf_counter() - t0
        so.seek(0)
        se.seek(0)
        if p.returncode != 0:
            sys.exit(f"bench_sweep: exit {p.returncode}: {se.read().decode(errors='replace')[-500:]}")
        return json.loads(so.read()), wall, hwm


def digest(out: Path) -> str:
    """SHA-256 over the partition files, in name order."""
    h = hashlib.sha256()
    for path in sorted(out.glob("part-*")):
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


def flat(points: int, samples: int) -> None:
    """Driver peak RSS for a grid of 10^4 and of ``points`` quick no-member points, 2 workers."""
    root = Path(tempfile.mkdtemp(prefix="overcon-bench-sweep-flat-"))
    try:
        for n in (10**4, points):
            grid = ["--set", "alpha24=0", "--vary", f"h=-1:1:{n}"]
            doc, wall, hwm = run(2, grid, root / str(n), samples)
            print(f"  flat: {doc['points']} no-member points in {wall:.1f} s, driver peak RSS {hwm:.1f} MiB")
            shutil.rmtree(root / str(n))
    finally:
        shutil.rmtree(root, ignore_errors=True)


def main() -> None:
    ap = argparse.ArgumentParser(
        description="overcon sweep throughput on 1 and 2 workers (see the module doc)"
    )
    ap.add_argument("--large", action="store_true", help="10^6 linkages instead of 10^5")
    ap.add_argument("--points", type=int, default=None, help="about this many linkages instead")
    ap.add_argument("--workers", default="1,2", help="worker counts to run, comma-separated (default 1,2)")
    ap.add_argument("--samples", type=int, default=360)
    ap.add_argument("--keep", action="store_true", help="keep the scratch directories")
    ap.add_argument("--flat", type=int, default=None, help="driver memory over N no-member points")
    args = ap.parse_args()
    if args.flat:
        flat(args.flat, args.samples)
        return
    points = args.points or (10**6 if args.large else 10**5)
    grid = _grid(points)
    root = Path(tempfile.mkdtemp(prefix="overcon-bench-sweep-"))
    print(
        f"bench_sweep: bennett-spherical {' '.join(grid[1::2])} at --samples {args.samples}; "
        f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at the start"
    )
    rates: dict[int, float] = {}
    digests = set()
    try:
        for w in (int(x) for x in args.workers.split(",")):
            doc, wall, hwm = run(w, grid, root / f"w{w}", args.samples)
            rates[w] = float(doc["linkages_per_s"])  # type: ignore[arg-type]
            digests.add(digest(root / f"w{w}"))
            print(
                f"  --workers {w}: {doc['points']} linkages in {wall:7.1f} s wall, "
                f"{rates[w]:7.0f} linkages/s, driver peak RSS {hwm:6.1f} MiB, "
                f"load {os.getloadavg()[0]:.2f}; {json.dumps(doc['counts'])}"
            )
            if not args.keep:
                shutil.rmtree(root / f"w{w}")
    finally:
        if not args.keep:
            shutil.rmtree(root, ignore_errors=True)
    if 1 in rates and 2 in rates:
        print(f"  speed-up at 2 workers: {rates[2] / rates[1]:.2f}x")
    if len(digests) != 1:
        sys.exit("bench_sweep: the runs wrote different records")
    print("  records identical across runs")


if __name__ == "__main__":
    main()
