"""Where a sweep's records go: one file per partition, and a manifest naming the sweep.

A sweep directory holds ``manifest.json`` (the spec, its digest, the file format and columns)
and one file per finished partition, ``part-START-STOP.EXT`` with the records of grid points
``START .. STOP - 1``. A partition file is written under a temporary name and renamed when
complete, so a file of that name is always whole: an interrupted sweep keeps every partition it
finished, and a resumed one skips them. A directory made by another spec (another digest) is
refused, never mixed.

Formats: ``csv`` (a header row; lists as compact JSON, booleans ``true``/``false``, missing
values empty), ``jsonl`` (one JSON object per line) and ``parquet`` (needs ``pyarrow``; lists as
JSON text as in CSV, the digest in the file's metadata).
"""

from __future__ import annotations

import csv
import io
import json
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from overcon_cli.model.errors import DependencyError, OutputError, escape_for_line
from overcon_cli.model.text import csv_cell

if TYPE_CHECKING:
    from overcon_cli.design.sweep import Partition, SweepSpec

__all__ = ["FORMATS", "MANIFEST", "SweepStore", "cell"]

FORMATS = ("csv", "jsonl", "parquet")
MANIFEST = "manifest.json"
_PREFIX = "part-"


def cell(value: Any) -> str | None:
    """A value as CSV/Parquet text: lists as compact JSON, booleans in lower case, ``None`` kept.

    >>> cell([[-180.0, 180.0]]), cell(True), cell(0.25), cell(None)
    ('[[-180.0,180.0]]', 'true', '0.25', None)
    """
    if value is None:
        return None
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple, dict)):
        return json.dumps(value, separators=(",", ":"), allow_nan=False)
    if isinstance(value, float):
        return repr(value)
    return str(value)


class SweepStore:
    """The directory of one sweep (see the module doc).

    Parameters
    ----------
    root : path-like
        The directory (made when missing; its parent must exist).
    spec : SweepSpec
        The sweep whose records it holds.
    fmt : str
        One of :data:`FORMATS`.
    """

    def __init__(self, root: str | os.PathLike[str], spec: SweepSpec, fmt: str) -> None:
        if fmt not in FORMATS:
            raise OutputError(f"{fmt!r}: not a sweep file format ({', '.join(FORMATS)})")
        self.root, self.spec, self.fmt = Path(root), spec, fmt
        self.shown = escape_for_line(str(self.root), 200)

    def manifest(self) -> dict[str, Any]:
        """What ``manifest.json`` holds."""
        from overcon_cli import __version__

        return {
            "overcon_sweep": 1,
            "digest": self.spec.digest,
            "spec": self.spec.to_record(),
            "format": self.fmt,
            "columns": list(self.spec.columns()),
            "points": self.spec.size,
            "partitions": -(-self.spec.size // self.spec.partition),
            "tool": f"overcon {__version__}",
        }

    def check(self, resume: bool) -> None:
        """Whether the directory can take this sweep, without writing anything.

        Raises
        ------
        OutputError
            The directory holds another sweep (another digest or format), or holds this one and
            ``resume`` is false, or holds other files and no manifest, or its parent is missing.
        DependencyError
            Parquet was asked for and ``pyarrow`` is not installed.
        """
        if self.fmt == "parquet":
            _pyarrow()
        try:
            if not self.root.exists():
                if not self.root.parent.is_dir():
                    raise OutputError(f"{self.shown}: the parent directory does not exist")
                return
            if not self.root.is_dir():
                raise OutputError(f"{self.shown}: not a directory")
            old = self._read_manifest()
            if old is None and any(self.root.iterdir()):
                raise OutputError(f"{self.shown}: not empty and not a sweep directory (no {MANIFEST})")
            if old is not None:
                self._same_sweep(old, resume)
        except OSError as exc:
            raise OutputError(f"{self.shown}: cannot use the directory: {exc.strerror or exc}") from None

    def open(self, resume: bool) -> set[int]:
        """:meth:`check`, then make the directory and its manifest; the starts of the partitions
        already finished (removing the temporary files of a process that was killed)."""
        self.check(resume)
        try:
            self.root.mkdir(exist_ok=True)
            if self._read_manifest() is None:
                _atomic_write(self.root / MANIFEST, json.dumps(self.manifest(), indent=2).encode() + b"\n")
                return set()
            for stale in self.root.glob(".*.tmp"):
                stale.unlink()
            return self._done()
        except OSError as exc:
            raise OutputError(f"{self.shown}: cannot use the directory: {exc.strerror or exc}") from None

    def _read_manifest(self) -> dict[str, Any] | None:
        path = self.root / MANIFEST
        if not path.exists():
            return None
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (ValueError, UnicodeError):
            raise OutputError(f"{self.shown}: {MANIFEST} is not a sweep manifest") from None
        if not isinstance(data, dict) or "digest" not in data:
            raise OutputError(f"{self.shown}: {MANIFEST} is not a sweep manifest")
        return data

    def _same_sweep(self, old: Mapping[str, Any], resume: bool) -> None:
        if old.get("digest") != self.spec.digest or old.get("format") != self.fmt:
            raise OutputError(
                f"{self.shown}: holds another sweep (spec {old.get('digest')!s:.16}, "
                f"{old.get('format')!s:.10}; this one is {self.spec.digest}, {self.fmt}): "
                "use another directory"
            )
        if not resume:
            raise OutputError(f"{self.shown}: already holds this sweep: add --resume to finish it")

    def _done(self) -> set[int]:
        """Starts of the partition files present whose range is one of this spec's."""
        done = set()
        p = self.spec.partition
        for path in self.root.glob(f"{_PREFIX}*.{self.fmt}"):
            try:
                start, stop = (int(x) for x in path.name[len(_PREFIX) :].split(".")[0].split("-"))
            except ValueError:
                continue
            if start % p == 0 and stop == min(start + p, self.spec.size):
                done.add(start)
        return done

    def path(self, start: int, stop: int) -> Path:
        """The file of the partition ``start .. stop - 1``."""
        width = len(str(self.spec.size))
        return self.root / f"{_PREFIX}{start:0{width}d}-{stop:0{width}d}.{self.fmt}"

    def write(self, part: Partition) -> Path:
        """Write one partition's file atomically (temporary name, then rename)."""
        path = self.path(part.start, part.stop)
        cols = self.spec.columns()
        if self.fmt == "jsonl":
            data = "".join(json.dumps(dict(r), allow_nan=False) + "\n" for r in part.records).encode()
        elif self.fmt == "csv":
            data = _csv_bytes(cols, part.records)
        else:
            data = _parquet_bytes(cols, part.records, self.spec)
        try:
            _atomic_write(path, data)
        except OSError as exc:
            raise OutputError(f"{self.shown}: cannot write {path.name}: {exc.strerror or exc}") from None
        return path

    def read_outcomes(self, start: int, stop: int) -> list[str]:
        """The ``outcome`` column of a finished partition file, in index order."""
        path = self.path(start, stop)
        if self.fmt == "jsonl":
            with open(path, encoding="utf-8") as fh:
                return [json.loads(line)["outcome"] for line in fh]
        if self.fmt == "csv":
            with open(path, encoding="utf-8", newline="") as fh:
                return [row["outcome"] for row in csv.DictReader(fh)]
        pq = _pyarrow().parquet
        return [str(x) for x in pq.read_table(path, columns=["outcome"]).column("outcome").to_pylist()]


def _csv_bytes(cols: Sequence[str], records: Sequence[Mapping[str, Any]]) -> bytes:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for r in records:  # a text cell a spreadsheet would run as a formula gets a leading '
        w.writerow([csv_cell(v) if isinstance(v := r.get(c), str) else cell(v) or "" for c in cols])
    return buf.getvalue().encode("utf-8")


def _parquet_bytes(cols: Sequence[str], records: Sequence[Mapping[str, Any]], spec: SweepSpec) -> bytes:
    pa = _pyarrow()
    pq = pa.parquet
    types = {"index": pa.int64(), "assemblies": pa.int64(), "full_rotation": pa.bool_()}
    types.update(dict.fromkeys(spec.keys, pa.float64()))
    arrays = []
    for c in cols:
        t = types.get(c, pa.string())
        vals = [r.get(c) for r in records]
        arrays.append(pa.array(vals if c in types else [cell(v) for v in vals], type=t))
    table = pa.Table.from_arrays(arrays, names=list(cols))
    table = table.replace_schema_metadata({"overcon_sweep_digest": spec.digest})
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink)
    data: bytes = sink.getvalue().to_pybytes()
    return data


def _pyarrow() -> Any:
    try:
        import pyarrow
        import pyarrow.parquet
    except ImportError:
        raise DependencyError("--store parquet needs pyarrow: pip install pyarrow") from None
    return pyarrow


def _atomic_write(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` so that ``path`` is either absent, the old file or whole."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
