"""Per-invocation state of the command line: global settings, the catalog, writing reports."""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import click

__all__ = ["State", "state"]

if TYPE_CHECKING:
    from overcon_cli.data.catalog import Catalog
    from overcon_cli.output.report import Report


@dataclass
class State:
    """Settings shared by every command of one invocation (``ctx.obj``)."""

    fmt: str = "table"
    catalog_path: str | None = None
    debug: bool = False
    verbose: int = 0
    quiet: bool = False
    _catalog: Catalog | None = field(default=None, repr=False)

    def catalog(self) -> Catalog:
        """The catalog in use (loaded once)."""
        if self._catalog is None:
            from overcon_cli.design.supported import load_supported

            self._catalog = load_supported(self.catalog_path)
            where = self.catalog_path if self.catalog_path is not None else "the packaged catalog"
            self.log(f"catalog {self._catalog.digest} from {where}")
        return self._catalog

    def run_info(self) -> dict[str, str]:
        """Which tool and catalog produced a result (goes into every JSON document)."""
        from overcon_cli import __version__

        return {"tool": "overcon", "version": __version__, "catalog": self.catalog().digest}

    def emit(self, report: Report, fmt: str | None = None) -> None:
        """Write a report to stdout in the requested format (JSON objects say who made them)."""
        from dataclasses import replace

        from overcon_cli.output.formats import write_report

        fmt = fmt or self.fmt
        if fmt in ("json", "jsonl") and isinstance(report.record, dict):
            report = replace(report, record={**report.record, "run": self.run_info()})
        write_report(report, fmt, sys.stdout)

    def log(self, message: str) -> None:
        """A line on stderr with ``--verbose`` only (never with ``--quiet``)."""
        if self.verbose and not self.quiet:
            self.info(message)

    def info(self, message: str, always: bool = False) -> None:
        """A progress or log line on stderr (silent with ``--quiet`` unless ``always``)."""
        if always or not self.quiet:
            from overcon_cli.model.errors import one_line

            click.echo(f"overcon: {one_line(message, 2000)}", err=True)


def state(ctx: click.Context | None = None) -> State:
    """The :class:`State` of the current invocation."""
    ctx = ctx or click.get_current_context()
    root = ctx.find_root()
    if not isinstance(root.obj, State):
        root.obj = State()
    return root.obj
