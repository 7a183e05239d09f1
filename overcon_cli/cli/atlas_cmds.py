"""``overcon atlas``: every certified architecture as a static, interactive web site.

jinja2, plotly and matplotlib are imported inside the command only, so ``overcon --help`` stays fast.
"""

from __future__ import annotations

import click

from overcon_cli.cli import options
from overcon_cli.cli.options import accepts, common
from overcon_cli.cli.state import state

__all__ = ["COMMANDS", "atlas_cmd"]


@click.command("atlas", short_help="Write every certified architecture as a browsable web site.")
@click.option(
    "-o",
    "--output",
    "out",
    type=click.Path(file_okay=False),
    required=True,
    help="Site directory: created, or a previous atlas replaced (any other non-empty directory is refused).",
)
@options.seed_option("Seed of the certified witness geometries.")
@click.option(
    "-j",
    "--jobs",
    type=click.IntRange(1, 64),
    default=None,
    help="Worker processes for the pages (default: the CPUs available, at most 8).",
)
@options.no_cache_option
@common
@accepts("table", "json")
def atlas_cmd(out: str, seed: int, jobs: int | None, no_cache: bool) -> None:
    """Write the atlas: an index of every certified bonding (angular and linear-angular), the
    Table 9 examples and the six RRRS families, and one page each with its drawing, its certified
    motion in 3-D, conditions, ground choices, certificate, downloads and re-check command.

    The site works offline, from file:// or any static web server (open OUT/index.html); plotly.js
    is copied once into OUT/assets. The same catalog and seed give the same bytes. Needs jinja2,
    plotly and matplotlib (the 'atlas' extra).
    """
    from overcon_cli.output.atlas.build import build_site, check_dependencies, check_target
    from overcon_cli.output.atlas.content import gather
    from overcon_cli.output.formats import dumps_json
    from overcon_cli.output.render import progress

    check_dependencies()
    check_target(out)
    st = state()
    cat = st.catalog()
    site = gather(cat, seed, use_cache=not no_cache)
    st.log(f"{len(site.bondings)} certified bondings; {site.certified.cache_note}")
    total = len(site.bondings) + len(site.example_ids) + len(site.family_ids)
    with progress(total, "building pages") as bar:
        res = build_site(site, out, jobs=jobs, progress=bar.advance)
    if st.fmt == "json":
        click.echo(dumps_json({**res.to_record(), "run": st.run_info()}))
    p = res.pages
    st.info(
        f"wrote {out}: {p['bonding']} bonding, {p['example']} example and {p['family']} family pages, "
        f"{len(res.files)} files, {res.total_bytes / 1e6:.1f} MB; open {out}/index.html"
    )


COMMANDS = [atlas_cmd]
