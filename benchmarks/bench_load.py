"""Benchmark: one ``overcon check-rrrs`` call over a large batch (issue 10): time and peak memory.

Writes N params files (default 10 000) into a scratch directory: good ones of six families made
by ``overcon synth-rrrs`` (every tenth moved off its family, so not mobile), each under its own
name, plus about 5 % bad ones (missing or unknown keys, NaN, duplicate keys, an alias bomb, deep
nesting, a huge integer, an octal-looking number, a NUL byte, invalid UTF-8, an empty file, a
sparse 2 MiB file, a directory and a FIFO). Then runs ``overcon --format jsonl check-rrrs`` and
``overcon --format json check-rrrs`` over all of them at ``-j 1`` and at ``-j 2`` (``--jobs``),
and prints the wall time, the files per second and the child's peak RSS of each run, and the
speed-up of each ``-j`` over ``-j 1`` (goal: 10 000 files in < 10 s and >= 1.7x at ``-j 2`` on
2 cores). The load average is printed beside the figures (the machine may be shared). Output
goes to a file, never into this process.

Peak RSS is the child's own high-water mark (``VmHWM`` in ``/proc/PID/status``, polled every
10 ms; the pool's workers are separate processes and not counted), so that a fork's copy of
this process does not count; the ``wait4`` figure
(``ru_maxrss``) is printed beside it and may include that copy. Target: < 300 MB. The run also
checks one record per file, in order, each good file with its expected verdict (its template's
verdict alone) and each bad one with an error, and the exit code 2.

Run: ``python benchmarks/bench_load.py [N] [--jobs 1,2] [--formats jsonl,json] [--overcon CMD]
[--dir DIR] [--keep] [--samples S]``.
Exit status 0 when both runs meet the target and every check holds.
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

FAMILIES = [
    "bennett-spherical",
    "bennett-plano-spherical",
    "waldron-spherical-bennett",
    "harrisberger-sphero-orthogonal",
    "new-symmetric",
    "new-asymmetric",
]
BAD_EVERY = 20  # one file in 20 is bad (5 %)


def _bomb() -> str:
    items = ['&l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    items += [f"&l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]" for i in range(1, 10)]
    return "[" + ", ".join(items) + "]"


def bad_templates(good: str) -> list[tuple[str, bytes | None]]:
    """``(kind, content)`` of the bad files; ``None`` content: a directory or a FIFO."""
    lines = good.splitlines(keepends=True)
    return [
        ("missing-key", "".join(ln for ln in lines if not ln.startswith("a68:")).encode()),
        ("unknown-key", (good + "a99: 1.0\n").encode()),
        ("nan", good.replace("a57: ", "a57: .nan #", 1).encode()),
        ("duplicate-key", (good + "a13: 0.9\n").encode()),
        ("alias-bomb", good.replace("a13: ", "a13: " + _bomb() + " #", 1).encode()),
        ("deep", ("a13: " + "[" * 20_000 + "]" * 20_000 + "\n").encode()),
        ("huge-int", good.replace("xc: ", "xc: 1" + "0" * 400 + " #", 1).encode()),
        ("octal", good.replace("alpha24: ", "alpha24: 040 #", 1).encode()),
        ("nul", good.encode() + b"\x00"),
        ("invalid-utf8", good.encode() + b"# caf\xe9\n"),
        ("empty", b""),
        ("sparse-2mib", b""),
        ("directory", None),
        ("fifo", None),
    ]


def _run(argv: list[str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(argv, capture_output=True, text=True, check=False)


def make_files(root: Path, n: int, overcon: list[str], samples: int) -> list[tuple[str, str | None]]:
    """Write ``n`` inputs under ``root``; return ``(name, expected verdict or None for an error)``."""
    tdir = root / "_templates"
    tdir.mkdir()
    texts = []
    for fam in FAMILIES:
        out = tdir / f"{fam}.yaml"
        r = _run([*overcon, "synth-rrrs", fam, "-o", str(out)])
        if r.returncode != 0:
            sys.exit(f"bench_load: synth-rrrs {fam} failed: {r.stderr.strip()}")
        text = out.read_text(encoding="utf-8")
        texts.append(text)
        off = "".join(
            f"zc: {float(ln.split(':', 1)[1]) + 0.3!r}\n" if ln.startswith("zc:") else ln
            for ln in text.splitlines(keepends=True)
        )
        (tdir / f"{fam}-off.yaml").write_text(off, encoding="utf-8")
        texts.append(off)
    names = [str(tdir / f"{fam}{v}.yaml") for fam in FAMILIES for v in ("", "-off")]
    r = _run([*overcon, "--format", "jsonl", "check-rrrs", "--samples", str(samples), *names])
    verdicts = [json.loads(line)["verdict"] for line in r.stdout.splitlines()]
    if len(verdicts) != len(texts) or None in verdicts:
        sys.exit(f"bench_load: cannot check the templates: {r.stderr.strip()[:300]}")
    shutil.rmtree(tdir)
    bads = bad_templates(texts[-2])
    files: list[tuple[str, str | None]] = []
    for i in range(n):
        name = f"f{i:05d}.yaml"
        path = root / name
        if i % BAD_EVERY == BAD_EVERY - 1:
            kind, data = bads[(i // BAD_EVERY) % len(bads)]
            if kind == "directory":
                path.mkdir()
            elif kind == "fifo":
                os.mkfifo(path)
            else:
                path.write_bytes(data or b"")
                if kind == "sparse-2mib":
                    os.truncate(path, 2 << 20)
            files.append((name, None))
            continue
        k = 2 * (i % len(FAMILIES)) + (1 if i % 10 == 9 else 0)
        text = texts[k]
        body = "".join(
            f'name: "bench-{i}"\n' if ln.startswith("name:") else ln for ln in text.splitlines(keepends=True)
        )
        path.write_text(body, encoding="utf-8")
        files.append((name, verdicts[k]))
    return files


def hwm_mb(pid: int) -> float:
    """The peak RSS (``VmHWM``) of process ``pid`` in MiB, 0 when it cannot be read."""
    try:
        with open(f"/proc/{pid}/status", "rb") as fh:
            for line in fh:
                if line.startswith(b"VmHWM:"):
                    return int(line.split()[1]) / 1024.0
    except (OSError, ValueError, IndexError):
        pass
    return 0.0


def measure(argv: list[str], cwd: Path, out_path: Path) -> tuple[int, float, float, float, str]:
    """Run ``argv`` with stdout to ``out_path``: (exit code, seconds, VmHWM MB, wait4 MB, stderr)."""
    with open(out_path, "wb") as out, tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        p = subprocess.Popen(argv, cwd=cwd, stdin=subprocess.DEVNULL, stdout=out, stderr=err)
        hwm = 0.0
        while True:
            pid, status, usage = os.wait4(p.pid, os.WNOHANG)
            if pid == p.pid:
                break
            hwm = max(hwm, hwm_mb(p.pid))
            time.sleep(0.01)
        seconds = time.perf_counter() - start
        p.returncode = os.waitstatus_to_exitcode(status)
        err.seek(0)
        stderr = err.read().decode("utf-8", "replace")
    mb = 1024 * 1024 / 1e6  # MiB -> MB
    return p.returncode, seconds, hwm * mb, usage.ru_maxrss / 1024.0 * mb, stderr


def check_records(out_path: Path, fmt: str, files: list[tuple[str, str | None]]) -> str:
    """'' when there is one record per file, in order, with the expected verdicts; else why not."""
    with open(out_path, encoding="utf-8") as fh:
        recs = [json.loads(line) for line in fh] if fmt == "jsonl" else json.load(fh)
    if len(recs) != len(files):
        return f"{len(recs)} records for {len(files)} files"
    keys = {frozenset(r) for r in recs}
    if len(keys) != 1:
        return f"{len(keys)} different key sets"
    for rec, (name, verdict) in zip(recs, files, strict=True):
        if rec["file"] != name:
            return f"record for {rec['file']!r} where {name!r} was expected"
        if verdict is None and not rec["error"]:
            return f"{name}: a verdict ({rec['verdict']}) for a bad file"
        if verdict is not None and rec["verdict"] != verdict:
            return f"{name}: {rec['verdict']} ({rec['error']}), expected {verdict}"
    return ""


def run_once(
    overcon: list[str],
    fmt: str,
    jobs: str,
    names: list[str],
    files: list[tuple[str, str | None]],
    root: Path,
    args: argparse.Namespace,
) -> tuple[bool, float]:
    """One ``check-rrrs`` run over every file: (target met and every check held, files/s)."""
    bad = sum(v is None for _, v in files)
    out_path = root / f"_out.{fmt}"
    argv = [*overcon, "--format", fmt, "check-rrrs", "-j", jobs, "--samples", str(args.samples), *names]
    code, seconds, hwm, maxrss, stderr = measure(argv, root, out_path)
    problem = check_records(out_path, fmt, files)
    lines = stderr.splitlines()
    if "Traceback" in stderr:
        problem = problem or "a traceback on stderr"
    elif len(lines) != bad:
        problem = problem or f"{len(lines)} stderr lines for {bad} bad files"
    if code != (2 if bad else 1):
        problem = problem or f"exit {code}"
    passed = not problem and hwm < args.limit_mb
    print(
        f"  --format {fmt:5s} -j {jobs}: {seconds:7.2f} s, {len(files) / seconds:6.0f} files/s, "
        f"peak RSS {hwm:6.1f} MB (wait4 {maxrss:.1f} MB), exit {code}, load {os.getloadavg()[0]:.2f}, "
        f"{problem or 'one record per file, verdicts as expected'} -> {'PASS' if passed else 'FAIL'}"
    )
    out_path.unlink()
    return passed, len(files) / seconds


def main() -> None:
    ap = argparse.ArgumentParser(description="Load benchmark of overcon check-rrrs (see the module doc).")
    ap.add_argument("n", nargs="?", type=int, default=10_000, help="number of files (default 10 000)")
    ap.add_argument("--overcon", default=None, help="command to run (default: this Python's overcon)")
    ap.add_argument("--dir", default=None, help="scratch directory (default: a new one under /tmp)")
    ap.add_argument("--keep", action="store_true", help="keep the scratch directory")
    ap.add_argument("--samples", type=int, default=3600, help="--samples of check-rrrs (default 3600)")
    ap.add_argument("--limit-mb", type=float, default=300.0, help="peak RSS target (default 300 MB)")
    ap.add_argument("--formats", default="jsonl,json")
    ap.add_argument("--jobs", default="1,2", help="-j values to run, comma-separated (default 1,2)")
    args = ap.parse_args()
    overcon = shlex.split(args.overcon) if args.overcon else [sys.executable, "-m", "overcon_cli"]
    root = Path(args.dir) if args.dir else Path(tempfile.mkdtemp(prefix="overcon-bench-load-"))
    root.mkdir(parents=True, exist_ok=True)
    ok = True
    try:
        t = time.perf_counter()
        files = make_files(root, args.n, overcon, args.samples)
        bad = sum(v is None for _, v in files)
        mobile = sum(v == "mobile" for _, v in files)
        print(
            f"bench_load: {len(files)} files in {root} ({len(files) - bad} good, {mobile} of them "
            f"mobile; {bad} bad), written in {time.perf_counter() - t:.1f} s; "
            f"target peak RSS < {args.limit_mb:.0f} MB; {os.cpu_count()} cores, load {os.getloadavg()[0]:.2f}"
        )
        names = [name for name, _ in files]
        for fmt in args.formats.split(","):
            rates: dict[str, float] = {}
            for jobs in args.jobs.split(","):
                passed, rates[jobs] = run_once(overcon, fmt, jobs, names, files, root, args)
                ok &= passed
            if "1" in rates:
                for jobs, rate in rates.items():
                    if jobs != "1":
                        print(f"  --format {fmt:5s}: speed-up at -j {jobs}: {rate / rates['1']:.2f}x")
    finally:
        if not args.keep:
            shutil.rmtree(root, ignore_errors=True)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
