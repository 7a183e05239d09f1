"""Benchmark: how fast hostile input is refused (the speed figures the tests no longer assert).

The tests pin the claims without a clock (work counters, memory peaks, recursion limits, events):
an escape reads at most ``limit + 1`` characters, a 3 GiB file is refused by its size, an alias
bomb is never expanded, deep nesting never recurses, a hostile catalog is refused in one line.
This script prints how long each refusal takes on this machine, with the targets the tests once
asserted (0.05 s, 0.1 s, 0.2 s, 1 s), and the latency of a real Ctrl-C (SIGINT to exit).

Run: ``python benchmarks/bench_refusals.py`` (from the repository root). Exit status 0 when every
median meets its target.
"""

from __future__ import annotations

import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from click.testing import CliRunner

from overcon_cli.cli import cli
from overcon_cli.data.safe_yaml import parse_text, read_document
from overcon_cli.model.errors import InputError, escape_for_line

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.hardening.test_fuzz_catalog import COMMANDS, HOSTILE, copy_catalog


def _median_s(fn: Callable[[], object], k: int = 5) -> float:
    out = []
    for _ in range(k):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return statistics.median(out)


def _refuse(text: str, fast: bool = True) -> None:
    try:
        parse_text(text, "f.yaml", fast=fast)
    except InputError:
        return
    raise AssertionError("not refused")


def _bomb() -> str:
    lines = ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    for i in range(1, 10):
        prev, cur = chr(ord("a") + i - 1), chr(ord("a") + i)
        lines.append(f"{cur}: &{cur} [" + ",".join([f"*{prev}"] * 9) + "]")
    return "\n".join(lines) + "\nname: *j\n"


def _sparse_refusal(tmp: Path) -> Callable[[], None]:
    big = tmp / "big.yaml"
    with open(big, "wb") as fh:
        fh.truncate(3 << 30)

    def run() -> None:
        try:
            read_document(big)
        except InputError:
            return
        raise AssertionError("not refused")

    return run


def _ctrl_c_latency(tmp: Path) -> float:
    """Seconds from SIGINT (sent after the first record) to the exit of a 300-file batch."""
    good = (Path(__file__).resolve().parents[1] / "examples" / "mobile.yaml").read_text()
    paths = []
    for i in range(300):
        (tmp / f"g{i:03d}.yaml").write_text(good)
        paths.append(str(tmp / f"g{i:03d}.yaml"))
    argv = [sys.executable, "-m", "overcon_cli", "--format", "json", "check-rrrs", "--samples", "20000"]
    with tempfile.TemporaryFile() as out:
        p = subprocess.Popen([*argv, *paths], stdout=out, stderr=subprocess.DEVNULL)
        while b'"verdict"' not in os.pread(out.fileno(), 1 << 16, 0):
            time.sleep(0.005)
        t = time.perf_counter()
        p.send_signal(signal.SIGINT)
        p.wait()
        return time.perf_counter() - t


def main() -> int:
    rows: list[tuple[str, float, float]] = []
    big = "y" * 50_000_000
    rows.append(("escape_for_line of a 50 MB string", _median_s(lambda: escape_for_line(big, 60)), 0.05))
    labels = ("p" * 50_000_000, "k" * 10_000_000, "r" * 10_000_000)
    rows.append(("InputError with 70 MB of labels", _median_s(lambda: str(InputError(*labels))), 0.05))
    rows.append(("alias bomb refused", _median_s(lambda: _refuse(_bomb())), 0.2))
    for name, shape in [
        ("100 000 nested [", "a13: " + "[" * 100_000 + "]" * 100_000),
        ("100 000 nested {a:", "a13: " + "{a: " * 100_000 + "1" + "}" * 100_000),
        ("1 000 000 [", "[" * 1_000_000),
    ]:
        for fast in (True, False):
            what = f"deep nesting refused ({name}, {'libyaml' if fast else 'python'} loader)"
            rows.append((what, _median_s(lambda s=shape, f=fast: _refuse(s, f), 3), 1.0))
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        rows.append(("sparse 3 GiB file refused", _median_s(_sparse_refusal(tmp)), 0.1))
        worst = 0.0
        for name, mutate in sorted(HOSTILE.items()):
            root = copy_catalog(tmp / f"cat-{name}")
            mutate(root)
            for args in COMMANDS:
                worst = max(
                    worst,
                    _median_s(lambda a=args, r=root: CliRunner().invoke(cli, ["--catalog", str(r), *a]), 1),
                )
        rows.append((f"slowest of {len(HOSTILE)} hostile catalogs x {len(COMMANDS)} commands", worst, 1.0))
        ctrl = tmp / "ctrl-c"
        ctrl.mkdir()
        rows.append(("Ctrl-C: SIGINT to exit of a check-rrrs batch", _ctrl_c_latency(ctrl), 6.0))
    ok = True
    for what, sec, target in rows:
        ok &= sec < target
        print(f"{what}: {sec * 1000:.1f} ms (target < {target * 1000:.0f} ms)")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
