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


# -------------------------------------------------------------------------- check-rrrs


def _check_one(cat: Any, path: str, samples: int, tol: float) -> dict[str, Any]:
    from overcon_cli import families, rrrs

    p = rrrs.load_params(path)
    c = rrrs.solve(p, samples=samples, tol=tol)
    fams = families.member_of(cat, p) if c.mobile else []
    return {
        "file": path, "name": p.name, "mobile": c.mobile, "mobility": 1 if c.mobile else 0,
        "max_residual": c.max_residual, "motion": [list(iv) for iv in c.motion], "full_rotation": c.full_rotation,
        "branches": [{"motion": [list(iv) for iv in b.motion], "full_rotation": b.full_rotation,
                      "max_residual": float(b.residual.max())} for b in c.branches],
        "families": fams, "table2_rows": families.printed_rows(cat, p) if c.mobile else [],
        "coefficients": rrrs.coefficients(p), "notes": list(c.notes), "error": None, "_closure": c,
    }


@cli.command("check-rrrs")
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--samples", type=click.IntRange(min=8), default=3600, show_default=True, help="Samples of alpha13 over 360 degrees.")
@click.option("--tol", type=click.FloatRange(min=0, min_open=True), default=1e-9, show_default=True,
              help="Closure tolerance relative to the link scale.")
@format_option
@click.option("--table", "table_out", type=click.Path(dir_okay=False), default=None, help="Write the per-sample trace as CSV.")
@click.option("--plot", "plot_out", type=click.Path(dir_okay=False), default=None, help="Plot residual and joint angles (needs matplotlib).")
@click.pass_context
def check_rrrs(ctx: click.Context, files: tuple[str, ...], samples: int, tol: float, fmt: str | None,
               table_out: str | None, plot_out: str | None) -> None:
    """Numeric loop closure of RRRS linkages: mobile or not, motion range, family (Eqs. 7-26).

    Exit 0 when every file is mobile, 1 when some file is not mobile, 2 when some file could not be read.
    """
    from overcon_cli import render
    from overcon_cli.errors import InputError

    if plot_out:
        from overcon_cli import export

        export.require_matplotlib()
    cat = _catalog(ctx)
    results = []
    for path in files:
        try:
            results.append(_check_one(cat, path, samples, tol))
        except InputError as e:
            click.echo(f"overcon: error: {e}", err=True)
            results.append({"file": path, "name": None, "mobile": False, "mobility": 0, "max_residual": None,
                            "motion": [], "full_rotation": False, "families": [], "error": str(e)})
    closures = [(r["file"], r.pop("_closure")) for r in results if "_closure" in r]
    if table_out or plot_out:
        from overcon_cli import export

        if table_out:
            export.trace_csv(closures, table_out)
        if plot_out:
            export.plot_closures(closures, plot_out)
    if _fmt(ctx, fmt) == "json":
        render.emit_json(results[0] if len(results) == 1 else results)
    else:
        rows = []
        for r in results:
            if r["error"]:
                rows.append((r["file"], "", "error", "", "", "", r["error"]))
                continue
            motion = ", ".join(f"{a:.1f}..{b:.1f}" for a, b in r["motion"]) or "-"
            rows.append((r["file"], r["name"], "mobile" if r["mobile"] else "not mobile", f"{r['max_residual']:.2e}",
                         motion, "yes" if r["full_rotation"] else "no", ", ".join(r["families"]) or "-"))
        render.table("RRRS loop closure", ["file", "name", "verdict", "max residual", "motion (deg)", "full turn",
                                           "families"], rows, caption=f"tolerance {tol:g} x link scale, {samples} samples")
    if any(r["error"] for r in results):
        ctx.exit(2)
    if not all(r["mobile"] for r in results):
        ctx.exit(1)


def _setting(_: click.Context, __: click.Parameter, values: tuple[str, ...]) -> dict[str, float]:
    out = {}
    for item in values:
        key, sep, val = item.partition("=")
        try:
            if not sep:
                raise ValueError
            out[key.strip()] = float(val)
        except ValueError:
            raise click.BadParameter(f"'{item}' is not KEY=NUMBER") from None
    return out


@cli.command("synth-rrrs")
@click.argument("family")
@click.option("--set", "settings", multiple=True, callback=_setting, help="KEY=VALUE (angles in degrees), repeatable.")
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None, help="Write params.yaml here (default stdout).")
@click.option("--name", default=None, help="Name written into the file.")
@click.pass_context
def synth_rrrs(ctx: click.Context, family: str, settings: dict[str, float], output: str | None, name: str | None) -> None:
    """Write RRRS parameters that satisfy a Table 2 family's conditions (Eq. 26 for new-asymmetric)."""
    import yaml

    from overcon_cli import families

    cat = _catalog(ctx)
    try:
        fam = cat.family(family)
    except KeyError:
        ids = ", ".join(f.id for f in cat.rrrs_families)
        raise click.BadParameter(f"unknown family '{family}' (known: {ids})", param_hint="FAMILY") from None
    p = families.synthesize(fam, settings, name)
    text = yaml.safe_dump(p.to_mapping("deg"), sort_keys=False)
    if output:
        with open(output, "w", encoding="utf-8") as fh:
            fh.write(text)
        click.echo(f"wrote {output}", err=True)
    else:
        click.echo(text, nl=False)


# ------------------------------------------------------------------------------ verify


@cli.command("verify")
@click.option("--mobility", "mob", type=click.Choice(["2", "3", "4", "5", "all"]), default="all", show_default=True)
@click.option("--conditions", type=click.Choice(["angular", "linear-angular", "all"]), default="angular", show_default=True)
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the random geometry.")
@click.option("--trials", type=click.IntRange(min=1), default=3, show_default=True, help="Random geometries per loop.")
@click.option("--example", "example", default=None, help="Verify a Table 9 manipulator instead (9.1 .. 9.4).")
@click.option("--group", "group", type=click.IntRange(1, 14), default=None, help="Verify structural group N (M = 0).")
@format_option
@click.pass_context
def verify_cmd(ctx: click.Context, mob: str, conditions: str, seed: int, trials: int, example: str | None,
               group: int | None, fmt: str | None) -> None:
    """Certify numerically that enumerated bondings have the mobility the rule claims.

    Exit 0 when every requested loop is certified, 1 otherwise.
    """
    from overcon_cli import enumeration, render, verification

    cat = _catalog(ctx)
    jobs: list[tuple[str, Any, int]] = []
    if example is not None:
        eid = example if example.startswith("ex-") else f"ex-{example}"
        try:
            ex = cat.example(eid)
        except KeyError:
            raise click.BadParameter(f"unknown example '{example}' (known: "
                                     f"{', '.join(e.number for e in cat.example_manipulators)})", param_hint="--example") from None
        jobs.append((ex.id, ex.blocks, ex.mobility))
    elif group is not None:
        g = cat.group(f"sg-{group}")
        jobs.append((g.id, g.blocks, 0))
    else:
        ms = None if mob == "all" else [int(mob)]
        classes = enumeration.CLASSES if conditions == "all" else (conditions,)
        jobs = [(b.id, b.blocks, b.mobility) for b in enumeration.enumerate_bondings(cat, ms, classes).bondings]
    verdicts = []
    with render.progress(len(jobs), "verifying") as bar:
        for ident, blocks, expected in jobs:
            verdicts.append(verification.verify_blocks(ident, blocks, expected, seed, trials))
            bar.advance()
    if _fmt(ctx, fmt) == "json":
        render.emit_json([v.as_dict() for v in verdicts])
    else:
        rows = [(v.id, v.expected_mobility, v.instantaneous_mobility, v.finite_mobility,
                 "-" if v.max_residual is None else f"{v.max_residual:.1e}", " ".join(map(str, v.locked_joints)) or "-",
                 "yes" if v.certified else "NO", v.reason) for v in verdicts]
        ok = sum(v.certified for v in verdicts)
        render.table("Mobility certification", ["id", "expected", "instantaneous", "finite", "max residual", "locked",
                                                "certified", "note"], rows,
                     caption=f"{ok}/{len(verdicts)} certified; seed {seed}, {trials} trial(s) each")
    if not all(v.certified for v in verdicts):
        ctx.exit(1)


def main() -> None:
    """Console-script entry point."""
    cli.main()

