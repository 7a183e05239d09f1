"""Build the whole atlas: the index, every page (in a process pool), and the shared assets.

The site is a directory that works from ``file://`` and from any static server: pages link to
each other and to their files by relative paths, plotly.js is copied once into ``assets/`` from the
installed plotly package, and nothing refers to another host. The same catalog and seed give the
same bytes (no dates; keys sorted; coordinates rounded; matplotlib's ids salted with a fixed string).

A directory that holds anything but a previous atlas is refused, so that building never deletes
someone's files; a previous atlas (marked by :data:`MARKER`) is replaced.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from overcon_cli.design.parallel import ordered_map, resolve_jobs
from overcon_cli.model.errors import DependencyError, OutputError
from overcon_cli.output.atlas.content import KINDS, Row, SiteData, index_rows
from overcon_cli.output.atlas.files import Written

__all__ = [
    "ATLAS_HINT",
    "MARKER",
    "BuildResult",
    "build_site",
    "check_dependencies",
    "check_target",
    "default_jobs",
    "plotly_js",
]

ATLAS_HINT = "pip install 'overcon[atlas]'"
MARKER = ".overcon-atlas"  #: the file that marks a directory as an atlas (safe to replace)
SECTIONS = {"bonding": "bondings", "example": "examples", "family": "families"}
STATIC = ("atlas.css", "atlas.js")
Task = tuple[str, str, dict[str, Any]]  # kind, id, nav


@dataclass(frozen=True)
class BuildResult:
    """What a build wrote: files (relative path -> bytes) and the pages by kind."""

    root: str
    files: dict[str, int] = field(repr=False)
    pages: dict[str, int]

    @property
    def total_bytes(self) -> int:
        """Size of the whole site."""
        return sum(self.files.values())

    def to_record(self) -> dict[str, Any]:
        """Plain-data form: ``root``, ``pages``, ``files`` (count) and ``bytes``."""
        return {
            "root": self.root,
            "pages": dict(self.pages),
            "files": len(self.files),
            "bytes": self.total_bytes,
        }


def check_dependencies() -> None:
    """jinja2, plotly and matplotlib, or a DependencyError naming the extra."""
    for module in ("jinja2", "plotly", "matplotlib"):
        try:
            __import__(module)
        except ImportError:
            raise DependencyError(f"overcon atlas needs {module}: {ATLAS_HINT}") from None


def plotly_js() -> bytes:
    """The minified plotly.js shipped with the installed plotly package (read offline)."""
    from importlib import resources

    try:
        return resources.files("plotly").joinpath("package_data").joinpath("plotly.min.js").read_bytes()
    except (ModuleNotFoundError, FileNotFoundError, OSError) as exc:
        raise DependencyError(
            f"plotly.min.js not found in the plotly package ({exc}): {ATLAS_HINT}"
        ) from None


def default_jobs() -> int:
    """Worker processes by default: the CPUs this process may use, at most 8."""
    return min(8, resolve_jobs("auto"))


def check_target(out: str | os.PathLike[str]) -> Path:
    """``out`` as a directory the atlas may write: new, empty, or a previous atlas.

    Raises
    ------
    OutputError
        For a file, or a non-empty directory that is not an atlas (nothing is deleted).
    """
    path = Path(out)
    if path.exists() and not path.is_dir():
        raise OutputError(f"{path}: exists and is not a directory")
    if path.is_dir() and any(path.iterdir()) and not (path / MARKER).is_file():
        raise OutputError(f"{path}: not empty and not an atlas; choose a new or empty directory")
    return path


def _prepare(out: Path) -> None:
    check_target(out)
    if (out / MARKER).is_file():
        for name in (*SECTIONS.values(), "assets", "index.html", MARKER):
            target = out / name
            if target.is_dir():
                shutil.rmtree(target)
            elif target.exists():
                target.unlink()
    try:
        out.mkdir(parents=True, exist_ok=True)
        for d in (*SECTIONS.values(), "assets"):
            (out / d).mkdir(exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{out}: cannot create: {exc.strerror or exc}") from None


def _render(site: SiteData, task: tuple[str, str, dict[str, Any], str]) -> dict[str, int]:
    """Make one page (in a worker, or in this process when not parallel)."""
    from overcon_cli.output.atlas import pages

    kind, ident, nav, root = task
    out = Written(Path(root))
    make = {"bonding": pages.bonding_page, "example": pages.example_page, "family": pages.family_page}[kind]
    make(site, ident, pages.Nav(**nav), out)
    return out.sizes


def _tasks(rows: Sequence[Row], root: Path) -> list[tuple[str, str, dict[str, Any], str]]:
    out = []
    for kind in KINDS:
        same = [r for r in rows if r.kind == kind]
        for i, r in enumerate(same):
            nav: dict[str, Any] = {"section": SECTIONS[kind]}
            if i > 0:
                nav["prev"] = {"id": same[i - 1].id, "href": same[i - 1].href.rsplit("/", 1)[-1]}
            if i + 1 < len(same):
                nav["next"] = {"id": same[i + 1].id, "href": same[i + 1].href.rsplit("/", 1)[-1]}
            out.append((kind, r.id, nav, str(root)))
    return out


def _count_table(site: SiteData) -> dict[str, Any]:
    counts = site.certified.counts()
    ee = site.certified.ee_full()
    columns = sorted({c for row in counts.values() for c in row if c != "total"})
    rows: list[dict[str, Any]] = [
        {
            "m": m,
            "cells": [row.get(c, 0) for c in columns],
            "total": row["total"],
            "ee_full": ee[m]["ee_full"],
        }
        for m, row in counts.items()
    ]
    everything = {
        "cells": [sum(r["cells"][i] for r in rows) for i in range(len(columns))],
        "total": sum(r["total"] for r in rows),
        "ee_full": sum(r["ee_full"] for r in rows),
    }
    return {"count_columns": columns, "count_rows": rows, "count_all": everything}


def _index(site: SiteData, rows: Sequence[Row], out: Written) -> None:
    from overcon_cli.output.atlas.pages import render

    sections: list[dict[str, Any]] = [
        {"id": "bondings", "kind": "bonding", "title": "Certified bondings", "note": ""},
        {
            "id": "examples",
            "kind": "example",
            "title": "Table 9 examples",
            "note": "The paper's four example manipulators: what their printed conditions measure, "
            "built literally (overcon show ex-9.N), and whether the project has a certified construction.",
        },
        {
            "id": "families",
            "kind": "family",
            "title": "RRRS families (Table 2)",
            "note": "Each family's genuine member (overcon synth-rrrs ID), solved by overcon check-rrrs.",
        },
    ]
    for s in sections:
        s["rows"] = [r for r in rows if r.kind == s["kind"]]
    mobilities = sorted({r.mobility for r in rows if r.mobility is not None})
    text = render(
        "index.html",
        site,
        "",
        title="Atlas",
        page_class="index",
        total=len(site.bondings),
        sections=sections,
        rows=rows,
        classes=[("angular", "angular"), ("linear-angular", "linear-angular"), ("rrrs", "RRRS")],
        mobilities=mobilities,
        groups=sorted({g for r in rows for g in r.groups}, key=lambda g: (len(g), g)),
        columns=sorted({r.column for r in rows if r.column}),
        **_count_table(site),
    )
    out.text("index.html", text)


def _assets(out: Written) -> None:
    from importlib import resources

    static = resources.files("overcon_cli.output.atlas").joinpath("static")
    for name in STATIC:
        out.text(f"assets/{name}", static.joinpath(name).read_text(encoding="utf-8"))
    data = plotly_js()
    (out.root / "assets" / "plotly.min.js").write_bytes(data)
    out.sizes["assets/plotly.min.js"] = len(data)


def build_site(
    site: SiteData,
    out_dir: str | os.PathLike[str],
    jobs: int | None = None,
    progress: Callable[[], None] | None = None,
    only: Callable[[Row], bool] | None = None,
) -> BuildResult:
    """Write the atlas of ``site`` into ``out_dir``.

    Parameters
    ----------
    site : SiteData
        What to show (:func:`~overcon_cli.output.atlas.content.gather`).
    out_dir : path-like
        The site's directory: created, or a previous atlas replaced.
    jobs : int, optional
        Worker processes for the pages (default: the CPUs available, at most 8; 1 builds in this
        process).
    progress : callable, optional
        Called after each page.
    only : callable, optional
        Make pages only for the rows it accepts (the index still lists every row).

    Returns
    -------
    BuildResult
        The files written.

    Raises
    ------
    OutputError
        When ``out_dir`` cannot be used or written.
    DependencyError
        When jinja2, plotly or matplotlib is missing.
    """
    check_dependencies()
    root = Path(out_dir)
    _prepare(root)
    rows = index_rows(site)
    out = Written(root)
    tasks = [t for t, r in zip(_tasks(rows, root), _ordered(rows), strict=True) if only is None or only(r)]
    workers = jobs if jobs is not None else default_jobs()
    try:
        for sizes in ordered_map(_render, site, tasks, workers, chunk=2):
            out.sizes.update(sizes)
            if progress is not None:
                progress()
        _index(site, rows, out)
        _assets(out)
        out.text(MARKER, "overcon atlas: this directory is rebuilt by 'overcon atlas'\n")
    except OSError as exc:
        raise OutputError(f"{root}: cannot write: {exc.strerror or exc}") from None
    pages = {kind: sum(1 for t in tasks if t[0] == kind) for kind in KINDS}
    return BuildResult(str(root), dict(sorted(out.sizes.items())), pages)


def _ordered(rows: Sequence[Row]) -> list[Row]:
    return [r for kind in KINDS for r in rows if r.kind == kind]
