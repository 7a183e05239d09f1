"""The ``overcon`` command line (thin layer over the pure core; the only click user).

Exit codes: 0 success; 1 a check did not pass (not mobile, not certified, counts differ from the
paper); 2 bad input or usage (one line on stderr, no traceback unless ``--debug``).
"""

from __future__ import annotations

import os
import sys
from typing import Any, Sequence

import click

from overcon_cli import __version__
from overcon_cli.errors import OverconError

FORMATS = ("table", "json")


class OverconGroup(click.Group):
    """Turns every error into one line on stderr with exit code 2 (``--debug`` shows tracebacks)."""

    def main(self, args: Sequence[str] | None = None, prog_name: str | None = None, **extra: Any) -> Any:  # type: ignore[override]
        argv = list(sys.argv[1:] if args is None else args)
        debug = "--debug" in argv or os.environ.get("OVERCON_DEBUG") == "1"
        extra.pop("standalone_mode", None)
        try:
            rv = super().main(argv, prog_name or "overcon", standalone_mode=False, **extra)
        except click.exceptions.Exit as e:  # pragma: no cover - click returns it in practice
            sys.exit(e.exit_code)
        except click.exceptions.Abort:
            click.echo("overcon: aborted", err=True)
            sys.exit(1)
        except click.UsageError as e:
            if debug:
                raise
            click.echo(f"overcon: error: {e.format_message()}", err=True)
            sys.exit(2)
        except (OverconError, click.ClickException) as e:
            if debug:
                raise
            msg = e.format_message() if isinstance(e, click.ClickException) else str(e)
            click.echo(f"overcon: error: {' '.join(msg.split())}", err=True)
            sys.exit(2)
        except Exception as e:  # noqa: BLE001 - last resort: stay one line
            if debug:
                raise
            click.echo(f"overcon: internal error: {type(e).__name__}: {e} (rerun with --debug)", err=True)
            sys.exit(3)
        sys.exit(rv if isinstance(rv, int) else 0)


def _fmt(ctx: click.Context, local: str | None) -> str:
    return local or ctx.obj["format"]


def _catalog(ctx: click.Context) -> Any:
    from overcon_cli.catalog import load_catalog

    if "catalog" not in ctx.obj:
        ctx.obj["catalog"] = load_catalog(ctx.obj["catalog_path"])
    return ctx.obj["catalog"]


format_option = click.option(
    "--format", "fmt", type=click.Choice(FORMATS), default=None, help="Output format (overrides the global one)."
)


@click.group(cls=OverconGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="overcon")
@click.option("--format", "fmt", type=click.Choice(("table", "json", "csv")), default="table", show_default=True,
              help="Output format; results go to stdout.")
@click.option("--catalog", "catalog_path", type=click.Path(file_okay=False), envvar="OVERCON_CATALOG",
              default=None, help="Catalog directory to use instead of the packaged one [env: OVERCON_CATALOG].")
@click.option("--debug", is_flag=True, help="Show tracebacks on errors.")
@click.pass_context
def cli(ctx: click.Context, fmt: str, catalog_path: str | None, debug: bool) -> None:
    """Structural synthesis of overconstrained parallel manipulators with general constraint one."""
    ctx.ensure_object(dict)
    ctx.obj.update(format=fmt, catalog_path=catalog_path, debug=debug)


# ----------------------------------------------------------------------------- catalog


@cli.group("catalog")
def catalog_cmd() -> None:
    """Inspect and validate the catalog of the paper's tables."""


@catalog_cmd.command("list")
@format_option
@click.pass_context
def catalog_list(ctx: click.Context, fmt: str | None) -> None:
    """List every catalog entry by kind."""
    from overcon_cli import render
    from overcon_cli.catalog import FILES

    cat = _catalog(ctx)
    if _fmt(ctx, fmt) == "json":
        render.emit_json({kind: cat.raw[kind] for kind in FILES})
        return
    for kind in FILES:
        rows = [(e["id"], e.get("name") or e.get("notation") or e.get("count", ""), e.get("source", "")) for e in cat.raw[kind]]
        render.table(f"{kind} ({len(rows)})", ["id", "name", "source"], rows)


@catalog_cmd.command("show")
@click.argument("entry_id")
@format_option
@click.pass_context
def catalog_show(ctx: click.Context, entry_id: str, fmt: str | None) -> None:
    """Show one catalog entry by its id."""
    from overcon_cli import render

    found = _catalog(ctx).by_id().get(entry_id)
    if found is None:
        raise click.BadParameter(f"no catalog entry '{entry_id}'", param_hint="ID")
    kind, entry = found
    if _fmt(ctx, fmt) == "json":
        render.emit_json({"kind": kind, **entry})
        return
    render.table(f"{kind}: {entry_id}", ["key", "value"], [(k, v) for k, v in entry.items()])


@catalog_cmd.command("validate")
@click.pass_context
def catalog_validate(ctx: click.Context) -> None:
    """Load and check the catalog; exit 0 when valid, 2 with the first problem otherwise."""
    cat = _catalog(ctx)
    n = sum(len(v) for v in cat.raw.values())
    click.echo(f"catalog {cat.root}: valid ({n} entries)")


# ---------------------------------------------------------------------------- mobility


def _dofs(_: click.Context, __: click.Parameter, value: str | None) -> list[int] | None:
    if value is None:
        return None
    try:
        dofs = [int(x) for x in value.split(",") if x.strip()]
    except ValueError:
        raise click.BadParameter("must be comma-separated integers, e.g. 1,1,1") from None
    if any(f < 0 for f in dofs):
        raise click.BadParameter("joint DoFs must be >= 0")
    return dofs


@cli.command("mobility")
@click.option("--lambda", "lam", type=click.IntRange(2, 6), required=True, help="Subspace number lambda (2..6).")
@click.option("--loops", type=click.IntRange(min=1), default=1, show_default=True, help="Independent loops L.")
@click.option("--dofs", callback=_dofs, default=None, help="Joint DoFs f_i, comma-separated (adds M, Eq. 28).")
@click.option("--ee-joints", type=click.IntRange(min=0), default=None,
              help="1-DoF joints of the end-effector chain (adds Me and M, Eqs. 33-34).")
@format_option
@click.pass_context
def mobility_cmd(ctx: click.Context, lam: int, loops: int, dofs: list[int] | None, ee_joints: int | None, fmt: str | None) -> None:
    """The design procedure of Section 4: d (Eq. 27), j (Eq. 30), M (Eq. 28), Me and M (Eqs. 33-34)."""
    from dataclasses import asdict

    from overcon_cli import mobility, render

    step = mobility.design(lam, loops, dofs, ee_joints)
    data = {k: v for k, v in asdict(step).items() if v is not None}
    if _fmt(ctx, fmt) == "json":
        render.emit_json(data)
        return
    labels = {"lam": "lambda", "loops": "L", "d": "d = 6 - lambda (Eq. 27)", "group_joints": "j = (6 - d) L (Eq. 30)",
              "mobility": "M = (d - 6) L + sum f (Eq. 28)", "ee_joints": "end-effector joints",
              "me": "Me = lambda + sum f (Eq. 34)", "bonding_mobility": "M = Me - lambda (Eq. 33)"}
    render.table("Design procedure", ["quantity", "value"], [(labels[k], v) for k, v in data.items()])


# --------------------------------------------------------------------------- enumerate


@cli.command("enumerate")
@click.option("--mobility", "mob", type=click.Choice(["2", "3", "4", "5", "all"]), default="all", show_default=True,
              help="Manipulator mobility M to list.")
@click.option("--conditions", type=click.Choice(["angular", "linear-angular", "all"]), default="angular",
              show_default=True, help="Angular (Table 7) or linear-angular (Table 8) bondings.")
@click.option("--format", "fmt", type=click.Choice(("table", "json", "csv")), default=None, help="Output format.")
@click.option("--compare-paper", is_flag=True, help="Exit 1 when an angular count differs from Table 7.")
@click.option("--ground", is_flag=True, help="Add the distinct ground-link choices with their two legs.")
@click.pass_context
def enumerate_cmd(ctx: click.Context, mob: str, conditions: str, fmt: str | None, compare_paper: bool, ground: bool) -> None:
    """List every structural bonding of lambda = 5 with its joint-axis conditions."""
    from overcon_cli import enumeration, render

    cat = _catalog(ctx)
    ms = None if mob == "all" else [int(mob)]
    classes = enumeration.CLASSES if conditions == "all" else (conditions,)
    res = enumeration.enumerate_bondings(cat, ms, classes)
    comps = enumeration.compare_with_paper(cat, res) if "angular" in classes else []
    grounds = {}
    if ground:
        from overcon_cli import legs

        grounds = {b.id: legs.ground_choices(b) for b in res.bondings}
    out = _fmt(ctx, fmt)
    if out == "json":
        bondings = []
        for b in res.bondings:
            d = b.as_dict()
            if ground:
                d["ground_choices"] = [g.as_dict() for g in grounds[b.id]]
            bondings.append(d)
        render.emit_json({
            "bondings": bondings,
            "counts": {str(m): row for m, row in res.counts.items()},
            "total": res.total,
            "rule": {"candidates": res.candidates, "rejected": res.rejected},
            "paper": [{"what": c.what, "computed": c.computed, "published": c.published} for c in comps],
        })
    elif out == "csv":
        render.emit_csv(
            ["id", "table", "column", "group", "ee_chain", "mobility", "notation", "ee_link", "conditions"],
            [(b.id, b.table, b.column, b.group, b.ee_chain, b.mobility, b.notation,
              f"{b.ee_link[0]}-{b.ee_link[1]}", "; ".join(b.conditions_ascii)) for b in res.bondings],
        )
    else:
        _enumerate_table(res, comps, grounds)
    if compare_paper and any(not c.agrees for c in comps):
        ctx.exit(1)


def _enumerate_table(res: Any, comps: list[Any], grounds: dict[str, Any]) -> None:
    from overcon_cli import render

    published = {c.what: c.published for c in comps}
    for m in res.counts:
        cols = sorted({(b.table, b.column) for b in res.bondings if b.mobility == m})
        for table, col in cols:
            rows = []
            for b in res.bondings:
                if b.mobility == m and (b.table, b.column) == (table, col):
                    rows.append((b.id, f"5.{b.group_number}", b.notation_unicode, f"{b.ee_link[0]}-{b.ee_link[1]}",
                                 "; ".join(b.conditions)))
                    for g in grounds.get(b.id, []):
                        rows.append(("", "", f"  ground {g.ground}", "", g.describe()))
            render.table(f"M = {m}, Table {table}{col}: {len(rows)} bonding(s)" if not grounds else
                         f"M = {m}, Table {table}{col}", ["id", "group", "bonding", "ee link", "conditions"], rows)
    header = ["M"] + sorted({k for row in res.counts.values() for k in row if k != "total"}) + ["total", "Table 7"]
    rows = []
    for m, row in res.counts.items():
        pub = published.get(f"M = {m}")
        rows.append([m] + [row.get(k, 0) for k in header[1:-2]] + [row["total"], "" if pub is None else pub])
    rows.append(["all"] + [sum(r.get(k, 0) for r in res.counts.values()) for k in header[1:-2]]
                + [res.total, published.get("total", "")])
    render.table("Structural bondings (computed; published Table 7 beside)", header, rows,
                 caption=f"{res.candidates} candidates; rejected: "
                 + ", ".join(f"{k} {v}" for k, v in res.rejected.items()))
    diffs = [c for c in comps if not c.agrees]
    for c in diffs:
        render.text(f"differs from the paper: {c.what}: computed {c.computed}, published {c.published}")


def main() -> None:
    """Console-script entry point."""
    cli.main()

