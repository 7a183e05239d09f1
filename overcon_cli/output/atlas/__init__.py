"""``overcon atlas``: every certified architecture on a static, interactive web site.

:func:`~overcon_cli.output.atlas.content.gather` collects what the site shows from the design
layer (the certified bondings ``overcon enumerate`` counts, the Table 9 examples, the RRRS
families), :func:`~overcon_cli.output.atlas.build.build_site` writes it: ``index.html`` with
client-side filters, one page per bonding, example and family with its drawing (SVG), its
certified motion in 3-D (plotly frames), conditions, certificate, downloads and the command that
re-checks it, and ``assets/`` with plotly.js copied once from the installed plotly package.

Needs jinja2, plotly and matplotlib (``pip install 'overcon[atlas]'``); they are imported only
when a site is built.
"""

from overcon_cli.output.atlas.build import BuildResult, build_site
from overcon_cli.output.atlas.content import SiteData, gather

__all__ = ["BuildResult", "SiteData", "build_site", "gather"]
